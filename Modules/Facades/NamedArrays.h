// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::Facades: named arrays for the columns of the
// output tables, which are many and all made the same way.
#ifndef NamedArrays_h
#define NamedArrays_h

#include "vtkSmartPointer.h"

namespace urbanlens
{
template<typename T>
vtkSmartPointer<T> NamedArray(const char* name, int components = 1)
{
  auto a = vtkSmartPointer<T>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}
}

#endif
