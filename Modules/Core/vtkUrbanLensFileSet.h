// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensFileSet
 * @brief   Files that appear in place together, only when all are complete.
 *
 * Every UrbanLens writer follows one rule: a file is written under a
 * temporary name beside its target and renamed onto the target only when
 * it is complete, so a crash, a full disk or a refused write leaves the
 * previous file (or none), never half of one. Files that belong together
 * (a panorama's PNG and EXR, a solar run's rasters and index) are staged
 * as one set and moved together, so a failure never leaves a new file
 * beside a stale partner.
 *
 * Stage() gives the temporary name of a target: `<target>.part<pid><extension>`
 * (the extension lets writers that choose their format by the name, such
 * as VTK's, see the right one). The CLI removes every `*.part<pid>*` file
 * of its process when a signal ends it, so that naming scheme is part of
 * the contract (GetTemporaryMarker()). Commit() renames the staged files in
 * staging order; Discard(), and destruction without Commit(), removes the
 * temporaries. Messages are one line naming the target, with the OS's
 * reason ("<target>: cannot write: Is a directory").
 */
#ifndef vtkUrbanLensFileSet_h
#define vtkUrbanLensFileSet_h

#include "UrbanLensCoreModule.h"
#include "vtkObject.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

class URBANLENSCORE_EXPORT vtkUrbanLensFileSet : public vtkObject
{
public:
  static vtkUrbanLensFileSet* New();
  vtkTypeMacro(vtkUrbanLensFileSet, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** ".part<pid>": the marker every temporary name of this process holds. */
  static std::string GetTemporaryMarker();

  /**
   * The temporary name of `target`, staged to be moved onto it by Commit().
   * Empty, with GetErrorMessage(), when `target` is a folder: a file cannot
   * replace it, and finding that before anything is written or moved keeps
   * a set whole. Nothing is created here; the caller writes the file.
   */
  std::string Stage(const std::string& target, const std::string& extension = std::string());

  /** Stages `target` and writes `text` to its temporary; false with GetErrorMessage(). */
  bool StageText(const std::string& target, const std::string& text);

  /**
   * Moves every staged file onto its target, in staging order. A target
   * taken by a folder since it was staged fails the set before anything
   * moves; on a failing rename the files not yet moved are removed (those
   * moved stay: see GetNumberOfMoved()). False with GetErrorMessage(). The
   * set is empty afterwards either way.
   */
  bool Commit();

  /** Removes the staged temporaries (those that exist) and empties the set. */
  void Discard();

  /** Files staged and not yet committed or discarded. */
  int GetNumberOfStaged() const { return static_cast<int>(this->Staged.size()); }
  /** Files the last Commit() moved into place (all on success). */
  int GetNumberOfMoved() const { return this->NumberOfMoved; }
  /**
   * `message` (a writer's error about a staged file) with each staged
   * temporary name, and any temporary a writer made from it in turn
   * (`<temporary>.part<pid>`), replaced by its target: the user reads the
   * name they gave, not one that never appears on their disk.
   */
  std::string NameTargets(const std::string& message) const;

  /** The last failure, one line naming the target; empty after a success. */
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  /**
   * The single-file case: `write` writes the file to the temporary name it
   * is given (false with its own message in `error`); the temporary is then
   * moved onto `target`, or removed on any failure. A `write` that throws
   * std::exception (as OpenEXR does) fails with what it had put in `error`
   * (e.g. "<target>: cannot write OpenEXR: ") followed by the exception's text.
   */
  static bool WriteFile(const std::string& target, const std::string& extension,
    const std::function<bool(const std::string& temporary, std::string& error)>& write,
    std::string& error);
  /** `text` as the file `target`, written and moved in place as above. */
  static bool WriteText(const std::string& target, const std::string& text, std::string& error);

protected:
  vtkUrbanLensFileSet() = default;
  ~vtkUrbanLensFileSet() override;

private:
  vtkUrbanLensFileSet(const vtkUrbanLensFileSet&) = delete;
  void operator=(const vtkUrbanLensFileSet&) = delete;

  // True, with the message, when `target` is a folder (no file can replace it).
  bool RefuseFolder(const std::string& target);

  std::vector<std::pair<std::string, std::string>> Staged; // (temporary, target), in staging order
  int NumberOfMoved = 0;
  std::string ErrorMessage;
};

#endif
