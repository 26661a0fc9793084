// SPDX-License-Identifier: BSD-3-Clause
// The placement columns of vtkFacadeExtractor's façade table, looked up
// once, and the one way a façade's rectangle is read from them: its
// left-bottom corner, Right and Up (unit, in its plane), Width and Height.
// Rasters, their images, the atlas and the solar cells are all laid out
// from that corner, so it is computed here alone.
#ifndef FacadeColumns_h
#define FacadeColumns_h

#include "vtkDataArray.h"
#include "vtkTable.h"

namespace urbanlens
{
struct FacadeColumns
{
  vtkDataArray *Centre = nullptr, *Right = nullptr, *Up = nullptr, *Normal = nullptr,
               *Width = nullptr, *Height = nullptr, *Planarity = nullptr;

  explicit FacadeColumns(vtkTable* facades)
  {
    auto column = [facades](const char* name) {
      return facades ? vtkDataArray::SafeDownCast(facades->GetColumnByName(name)) : nullptr;
    };
    this->Centre = column("Centre");
    this->Right = column("Right");
    this->Up = column("Up");
    this->Normal = column("Normal");
    this->Width = column("Width");
    this->Height = column("Height");
    this->Planarity = column("Planarity"); // optional
  }

  /** Centre, Right, Up, Width and Height are there (Normal is not needed for the rectangle). */
  bool HasRectangle() const
  {
    return this->Centre && this->Right && this->Up && this->Width && this->Height;
  }

  struct Rectangle
  {
    double Corner[3], Right[3], Up[3], Width, Height;
  };

  /** Façade `row`'s rectangle (HasRectangle() must hold). */
  Rectangle Of(vtkIdType row) const
  {
    Rectangle r;
    double c[3];
    this->Centre->GetTuple(row, c);
    this->Right->GetTuple(row, r.Right);
    this->Up->GetTuple(row, r.Up);
    r.Width = this->Width->GetTuple1(row);
    r.Height = this->Height->GetTuple1(row);
    for (int k = 0; k < 3; ++k)
      r.Corner[k] = c[k] - 0.5 * r.Width * r.Right[k] - 0.5 * r.Height * r.Up[k];
    return r;
  }

  /** Planarity of `row` (0 where the table has no such column). */
  double PlanarityOf(vtkIdType row) const
  {
    return this->Planarity ? this->Planarity->GetTuple1(row) : 0.0;
  }
};
}

#endif
