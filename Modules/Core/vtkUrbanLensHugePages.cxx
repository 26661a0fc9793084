// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensHugePages.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkObjectFactory.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#if defined(__linux__)
#include <sys/mman.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#endif

vtkStandardNewMacro(vtkUrbanLensHugePages);

void* vtkUrbanLensHugePages::Allocate(std::size_t bytes)
{
  if (bytes < PageSize)
    return std::malloc(bytes > 0 ? bytes : 1);
  // Whole huge pages, so that the last one is not shared with (and split
  // for) whatever malloc places after the block.
  const std::size_t rounded = (bytes + PageSize - 1) / PageSize * PageSize;
  void* p = nullptr;
  if (posix_memalign(&p, PageSize, rounded) != 0)
    return nullptr;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Advice only: where the kernel will not, the pages stay small.
  madvise(p, rounded, MADV_HUGEPAGE);
#endif
  return p;
}

namespace
{
template<class T>
bool GiveMemory(vtkAOSDataArrayTemplate<T>* array, vtkIdType tuples)
{
  const vtkIdType values = tuples * array->GetNumberOfComponents();
  T* memory =
    static_cast<T*>(vtkUrbanLensHugePages::Allocate(static_cast<std::size_t>(values) * sizeof(T)));
  if (!memory)
    return false;
  array->SetArray(memory, values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return true;
}
}

bool vtkUrbanLensHugePages::AllocateTuples(vtkDataArray* array, vtkIdType tuples)
{
  // Only VTK's plain arrays hand their memory over (SetArray).
  if (!array || tuples < 0 || array->GetArrayType() != vtkAbstractArray::AoSDataArrayTemplate)
    return false;
  switch (array->GetDataType())
  {
    vtkTemplateMacro(
      return GiveMemory(static_cast<vtkAOSDataArrayTemplate<VTK_TT>*>(array), tuples));
  }
  return false;
}

std::string vtkUrbanLensHugePages::KernelSetting()
{
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  const auto open = line.find('['), close = line.find(']');
  return open == std::string::npos || close == std::string::npos || close < open
    ? std::string()
    : line.substr(open + 1, close - open - 1);
}

namespace
{
// The value of `field` ("AnonHugePages:") in the /proc/self/smaps entry of
// the mapping that holds `p`; -1 where there is none.
long SmapsField(const void* p, const std::string& field)
{
  const auto address = reinterpret_cast<std::uintptr_t>(p);
  std::ifstream in("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(in, line))
  {
    // A mapping's first line is its range, "lo-hi perms ...".
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> lo >> dash >> hi && dash == '-')
    {
      inside = lo <= address && address < hi;
      continue;
    }
    if (inside && line.rfind(field, 0) == 0)
      return std::stol(line.substr(field.size()));
  }
  return -1;
}
}

long vtkUrbanLensHugePages::HugeKilobytesAt(const void* p)
{
  return SmapsField(p, "AnonHugePages:");
}

bool vtkUrbanLensHugePages::HugePagesAllowedAt(const void* p)
{
  return SmapsField(p, "THPeligible:") == 1;
}

bool vtkUrbanLensHugePages::MallocGivesHugePages()
{
  // Above glibc's largest mmap threshold (32 MiB on 64 bits) the block is a
  // mapping of its own, so what is seen is malloc's doing, not a neighbour's.
  // The mapping's setting, not what a touch got: that depends on free memory.
  constexpr std::size_t bytes = std::size_t(40) << 20;
  char* p = static_cast<char*>(std::malloc(bytes));
  if (!p)
    return false;
  const bool allowed = HugePagesAllowedAt(p + bytes / 2);
  std::free(p);
  return allowed;
}

bool vtkUrbanLensHugePages::ReleaseFreeHeap()
{
#if defined(__GLIBC__)
  return malloc_trim(0) != 0;
#else
  return false;
#endif
}

void vtkUrbanLensHugePages::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PageSize: " << PageSize << " bytes\n";
  os << indent << "KernelSetting: " << KernelSetting() << "\n";
}
