// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBookmarkStore
 * @brief   Named visual bookmarks of a detail camera and an overview, kept in a small JSON file.
 *
 * A bookmark holds the detail camera (position, focal point, view up, view
 * angle), the overview's display (zoom and centre pixel) and the building
 * it was made on (its gml:id; empty: none, as in older files). The file is
 * plain JSON: `{"bookmarks": [{"name", "building", "position", "focal_point",
 * "view_up", "view_angle", "overview_zoom", "overview_center"}]}`.
 * Save() writes to a temporary file and renames it, so a crash never leaves
 * a broken bookmark file.
 */
#ifndef vtkBookmarkStore_h
#define vtkBookmarkStore_h

#include "UrbanLensInteractionModule.h"
#include "vtkObject.h"

#include <array>
#include <set>
#include <string>
#include <vector>

class URBANLENSINTERACTION_EXPORT vtkBookmarkStore : public vtkObject
{
public:
  static vtkBookmarkStore* New();
  vtkTypeMacro(vtkBookmarkStore, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  struct Bookmark
  {
    std::string Name;
    std::array<double, 3> Position{ { 0, 0, 1 } }, FocalPoint{ { 0, 0, 0 } }, ViewUp{ { 0, 0, 1 } };
    double ViewAngle = 30.0;
    double OverviewZoom = 1.0;
    std::array<double, 2> OverviewCenter{ { 0, 0 } };
    std::string Building; // the selected building's gml:id (the overview shows its panorama)
  };

  /** Adds a bookmark, or replaces the one of the same name. */
  void Set(const Bookmark& b);
  /** Removes bookmark `name`; false where there is none. SaveMerged() then leaves it out of the
   * file too. */
  bool Remove(const std::string& name);
  /**
   * Gives bookmark `from` the name `to`, in its place in the list; false
   * (nothing changed) where there is no `from`, or `to` is empty or another
   * bookmark's name. SaveMerged() then leaves `from` out of the file.
   */
  bool Rename(const std::string& from, const std::string& to);
  const Bookmark* Find(const std::string& name) const;
  const std::vector<Bookmark>& GetBookmarks() const { return this->Bookmarks; }

  /** Writes all bookmarks to `file`; false with ErrorMessage set on failure. */
  bool Save(const std::string& file);

  /**
   * Writes these bookmarks and those `file` already holds under other names
   * (another session's, or ones saved before this store was filled), so
   * that saving never loses a bookmark; same names take this store's. The
   * names removed or renamed here since the last Clear() or Load() are
   * left out: a deleted bookmark does not come back from the file.
   * Refuses, with ErrorMessage set, to replace a file it cannot read as
   * bookmarks. This store is left as it was.
   */
  bool SaveMerged(const std::string& file);

  void Clear();
  /** Replaces the bookmarks by those in `file`; false with ErrorMessage set on failure. */
  bool Load(const std::string& file);
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkBookmarkStore() = default;
  ~vtkBookmarkStore() override = default;

private:
  vtkBookmarkStore(const vtkBookmarkStore&) = delete;
  void operator=(const vtkBookmarkStore&) = delete;

  std::vector<Bookmark> Bookmarks;
  std::set<std::string> Removed; // names SaveMerged leaves out of the file
  std::string ErrorMessage;
};

#endif
