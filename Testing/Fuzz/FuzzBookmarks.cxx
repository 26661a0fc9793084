// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the bookmark file. Whatever Load accepts must survive
// Save and Load unchanged (a property, not just "no crash").
#include "FuzzCommon.h"

#include "vtkBookmarkStore.h"
#include "vtkNew.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string file = fuzz::WriteInput("bookmarks.json", data, size);
  vtkNew<vtkBookmarkStore> store;
  if (!store->Load(file))
    return 0;
  const std::string copy = fuzz::Folder() + "/copy.json";
  if (!store->Save(copy))
    std::abort();
  vtkNew<vtkBookmarkStore> again;
  if (!again->Load(copy) || again->GetBookmarks().size() != store->GetBookmarks().size())
    std::abort();
  for (std::size_t i = 0; i < store->GetBookmarks().size(); ++i)
  {
    const vtkBookmarkStore::Bookmark& a = store->GetBookmarks()[i];
    const vtkBookmarkStore::Bookmark& b = again->GetBookmarks()[i];
    if (a.Name != b.Name || a.Position != b.Position || a.FocalPoint != b.FocalPoint ||
      a.ViewUp != b.ViewUp || a.ViewAngle != b.ViewAngle || a.OverviewZoom != b.OverviewZoom ||
      a.OverviewCenter != b.OverviewCenter)
      std::abort();
  }
  return 0;
}
