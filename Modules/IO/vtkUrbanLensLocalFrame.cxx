// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensLocalFrame.h"

#include "vtkCityModelReader.h"
#include "vtkObjectFactory.h"
#include "vtkUrbanLensCRS.h"

#include <GeographicLib/LocalCartesian.hpp>

vtkStandardNewMacro(vtkUrbanLensLocalFrame);

void vtkUrbanLensLocalFrame::SetFromReader(vtkCityModelReader* reader)
{
  const double* o = reader->GetLocalOrigin();
  for (int k = 0; k < 3; ++k)
    this->Origin[k] = o[k];
  this->CRS = reader->GetCRS();
  this->Geographic = this->CRS->IsGeographic();
  // The reader's rule: geographic files go to ENU metres, projected ones are
  // scaled from their units (US survey feet, ...) to metres.
  const double h = this->Geographic ? 1.0 : this->CRS->GetUnitFactor();
  const double v = this->Geographic ? 1.0 : this->CRS->GetVerticalUnitFactor();
  this->Unit[0] = this->Unit[1] = h;
  this->Unit[2] = v;
  this->Modified();
}

void vtkUrbanLensLocalFrame::ToCRS(const double local[3], double crs[3]) const
{
  if (this->Geographic)
  {
    const GeographicLib::LocalCartesian enu(this->Origin[0], this->Origin[1], this->Origin[2]);
    enu.Reverse(local[0], local[1], local[2], crs[0], crs[1], crs[2]);
    return;
  }
  for (int k = 0; k < 3; ++k)
    crs[k] = this->Origin[k] + local[k] / this->Unit[k];
}

bool vtkUrbanLensLocalFrame::ToLatLon(const double local[3], double latLonH[3]) const
{
  double crs[3];
  this->ToCRS(local, crs);
  if (this->Geographic)
  {
    for (int k = 0; k < 3; ++k)
      latLonH[k] = crs[k];
    return true;
  }
  return this->CRS && this->CRS->ToGeographic(crs, latLonH);
}

void vtkUrbanLensLocalFrame::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2]
     << "\n";
  os << indent << "Geographic: " << this->Geographic << "\n";
}
