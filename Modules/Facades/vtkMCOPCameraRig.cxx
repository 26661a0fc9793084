#include "vtkMCOPCameraRig.h"

#include "vtkMCOPCameraTable.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkMCOPCameraRig);

int vtkMCOPCameraRig::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* facades = vtkTable::GetData(inputVector[0]);
  vtkTable* rig = vtkTable::GetData(outputVector);
  auto column = [facades](const char* name) {
    return vtkDataArray::SafeDownCast(facades->GetColumnByName(name));
  };
  vtkDataArray* building = column("BuildingIndex");
  vtkDataArray* index = column("FacadeIndex");
  vtkDataArray* centre = column("Centre");
  vtkDataArray* normal = column("Normal");
  vtkDataArray* up = column("Up");
  vtkDataArray* width = column("Width");
  vtkDataArray* bottom = column("Bottom");
  vtkDataArray* top = column("Top");
  if (!building || !index || !centre || !normal || !up || !width || !bottom || !top)
  {
    vtkErrorMacro(<< "input is not a façade table (connect port 1 of vtkFacadeExtractor)");
    return 0;
  }
  std::vector<vtkIdType> rows;
  for (vtkIdType r = 0; r < facades->GetNumberOfRows(); ++r)
  {
    if (this->BuildingIndex < 0 || static_cast<int>(building->GetTuple1(r)) == this->BuildingIndex)
      rows.push_back(r);
  }
  if (rows.empty())
  {
    vtkErrorMacro(<< "building " << this->BuildingIndex << " has no façades (no WallSurface)");
    return 0;
  }

  double zBottom = std::numeric_limits<double>::max(), zTop = -zBottom, total = 0;
  for (vtkIdType r : rows)
  {
    zBottom = std::min(zBottom, bottom->GetTuple1(r));
    zTop = std::max(zTop, top->GetTuple1(r));
    total += width->GetTuple1(r);
  }
  const double height = std::max(zTop - zBottom, 1e-3);
  const double pixel = std::max(total, height) / this->MaximumSize;
  const int panoramaWidth = std::max(1, static_cast<int>(std::lround(total / pixel)));
  const int panoramaHeight = std::max(1, static_cast<int>(std::lround(height / pixel)));

  std::vector<vtkMCOPCameraTable::Camera> cameras;
  double cumulative = 0;
  const double zMid = 0.5 * (zBottom + zTop);
  for (vtkIdType r : rows)
  {
    double c[3], n[3], u[3];
    centre->GetTuple(r, c);
    normal->GetTuple(r, n);
    up->GetTuple(r, u);
    // Focal point: the façade centre, moved along the façade's up direction
    // to the common window's middle height.
    const double shift = std::fabs(u[2]) > 1e-6 ? (zMid - c[2]) / u[2] : 0.0;
    const double focal[3] = { c[0] + shift * u[0], c[1] + shift * u[1], c[2] + shift * u[2] };
    const double position[3] = { focal[0] + this->NearDistance * n[0],
      focal[1] + this->NearDistance * n[1], focal[2] + this->NearDistance * n[2] };
    const double direction[3] = { -n[0], -n[1], -n[2] };
    double far = this->FarDistance;
    if (far < 0)
    {
      // Automatic: the deepest façade of the selection behind this plane.
      far = 0;
      for (vtkIdType s : rows)
      {
        if (static_cast<int>(building->GetTuple1(s)) != static_cast<int>(building->GetTuple1(r)))
          continue;
        double cs[3];
        centre->GetTuple(s, cs);
        const double ws = 0.5 * width->GetTuple1(s);
        const double depth = (c[0] - cs[0]) * n[0] + (c[1] - cs[1]) * n[1] + (c[2] - cs[2]) * n[2];
        far = std::max(far, depth + ws);
      }
      far += 1.0;
    }
    const double w = width->GetTuple1(r);
    const int x0 = static_cast<int>(std::lround(cumulative / pixel));
    cumulative += w;
    const int x1 = static_cast<int>(std::lround(cumulative / pixel));

    vtkMCOPCameraTable::Camera cam;
    cam.FacadeRow = static_cast<int>(r);
    cam.BuildingIndex = static_cast<int>(building->GetTuple1(r));
    cam.FacadeIndex = static_cast<int>(index->GetTuple1(r));
    std::copy(position, position + 3, cam.Position);
    std::copy(focal, focal + 3, cam.FocalPoint);
    std::copy(u, u + 3, cam.ViewUp);
    std::copy(direction, direction + 3, cam.Direction);
    cam.WindowWidth = w;
    cam.WindowHeight = height;
    cam.ClipNear = 1e-3;
    cam.ClipFar = this->NearDistance + far;
    cam.ViewportX0 = x0;
    cam.ViewportX1 = std::min(x1, panoramaWidth);
    cameras.push_back(cam);
  }
  vtkMCOPCameraTable::AddColumns(rig, cameras);

  vtkFieldData* fd = rig->GetFieldData();
  fd->PassData(facades->GetFieldData());
  vtkMCOPCameraTable::SetPanoramaSize(rig, panoramaWidth, panoramaHeight);
  auto single = [fd](const char* name, double v) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(v);
    fd->AddArray(a);
  };
  single("PixelSize", pixel);
  single("WindowBottom", zBottom);
  single("WindowTop", zTop);
  return 1;
}

void vtkMCOPCameraRig::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BuildingIndex: " << this->BuildingIndex << (this->BuildingIndex < 0 ? " (all)" : "")
     << "\n";
  os << indent << "MaximumSize: " << this->MaximumSize << "\n";
  os << indent << "NearDistance: " << this->NearDistance << "\n";
  os << indent << "FarDistance: " << this->FarDistance << (this->FarDistance < 0 ? " (automatic)" : "")
     << "\n";
}
