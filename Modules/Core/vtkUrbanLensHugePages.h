// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensHugePages
 * @brief   Memory for the panorama's big buffers, advised as transparent huge pages.
 *
 * A fresh panorama touches hundreds of megabytes for the first time: the
 * read-back arrays, the staging buffer, the EXR's converted colour, the
 * culling depth buffer. On Linux every first touch of a 4 KiB page is a
 * page fault, and in a virtual machine a costly one: at 4.9 MP the first
 * read-back into fresh arrays took 15-20 times the warm one. Memory that
 * is 2 MiB aligned and advised with MADV_HUGEPAGE faults once per 2 MiB
 * where the kernel's transparent huge pages are "madvise" (Debian's
 * default) or "always". Where they are "never", or on other systems, the
 * advice is a no-op and the memory is ordinary.
 *
 * Memory from Allocate() is released with free(), so VTK arrays given it
 * with VTK_DATA_ARRAY_FREE own it. Buffers under 2 MiB are plain malloc().
 */
#ifndef vtkUrbanLensHugePages_h
#define vtkUrbanLensHugePages_h

#include "UrbanLensCoreModule.h"
#include "vtkObject.h"

#include <cstddef>
#include <string>

class vtkDataArray;

class URBANLENSCORE_EXPORT vtkUrbanLensHugePages : public vtkObject
{
public:
  static vtkUrbanLensHugePages* New();
  vtkTypeMacro(vtkUrbanLensHugePages, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The granularity of the advice: 2 MiB. */
  static constexpr std::size_t PageSize = std::size_t(2) << 20;

  /**
   * `bytes` of uninitialised memory (2 MiB aligned and advised when at
   * least PageSize), nullptr when none is left. Release with free().
   */
  static void* Allocate(std::size_t bytes);

  /**
   * Gives `array` (any of VTK's plain AOS arrays) `tuples` tuples of its
   * component count in memory from Allocate(), which the array then owns
   * (its old values are dropped, the new ones uninitialised). False, with
   * the array left as it was, where the type is not an AOS array or no
   * memory is left.
   */
  static bool AllocateTuples(vtkDataArray* array, vtkIdType tuples);

  /**
   * The kernel's transparent huge page setting: "always", "madvise" or
   * "never"; empty where there is none (not Linux).
   */
  static std::string KernelSetting();

  /**
   * AnonHugePages of the mapping that holds `p`, in kB, from the kernel's
   * own account (/proc/self/smaps); -1 where `p` is in no mapping or there
   * is no such account.
   */
  static long HugeKilobytesAt(const void* p);

  /**
   * Whether the kernel may back the mapping that holds `p` with huge pages
   * (THPeligible in /proc/self/smaps): the mapping's setting, where the
   * huge pages a touch gets depend on what memory is free too.
   */
  static bool HugePagesAllowedAt(const void* p);

  /**
   * Whether plain malloc() now gives big blocks huge pages: the mapping of
   * a fresh 40 MiB block, as HugePagesAllowedAt() sees it. True where the
   * kernel's setting is "always", or "madvise" with glibc's tunable
   * glibc.malloc.hugetlb=1, which the launchers of urbanlens and UrbanLens
   * set (see Apps/Launcher). Then the pages Mesa's llvmpipe allocates for
   * render targets, VTK's arrays and every other big buffer fault once per
   * 2 MiB instead of once per 4 KiB.
   */
  static bool MallocGivesHugePages();

  /**
   * Hands the heap's free pages back to the kernel (glibc's malloc_trim;
   * elsewhere nothing). A structure of millions of small blocks, such as a
   * reader's parse of a whole city, leaves its freed memory inside the heap,
   * where it counts in the resident set until the allocator reuses it; call
   * this once such a structure is gone. Returns whether memory was handed
   * back.
   */
  static bool ReleaseFreeHeap();

protected:
  vtkUrbanLensHugePages() = default;
  ~vtkUrbanLensHugePages() override = default;

private:
  vtkUrbanLensHugePages(const vtkUrbanLensHugePages&) = delete;
  void operator=(const vtkUrbanLensHugePages&) = delete;
};

#ifndef __VTK_WRAP__
#include <cstdlib>
#include <new>

namespace urbanlens
{
/** A std::allocator whose big blocks come from vtkUrbanLensHugePages::Allocate(). */
template<class T>
struct HugePageAllocator
{
  using value_type = T;
  HugePageAllocator() = default;
  template<class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept
  {}
  T* allocate(std::size_t n)
  {
    void* p = vtkUrbanLensHugePages::Allocate(n * sizeof(T));
    if (!p)
      throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }
  template<class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept
  {
    return true;
  }
  template<class U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept
  {
    return false;
  }
};
}
#endif

#endif
