// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensHugePages.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkObjectFactory.h"

#include <cstdlib>
#if defined(__linux__)
#include <sys/mman.h>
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

void vtkUrbanLensHugePages::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PageSize: " << PageSize << " bytes\n";
}
