#include "vtkMCOPCameraRig.h"

#include "NamedArrays.h"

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

  auto vec = [](const char* name) { return urbanlens::NamedArray<vtkDoubleArray>(name, 3); };
  auto scalar = [](const char* name) { return urbanlens::NamedArray<vtkDoubleArray>(name); };
  auto integer = [](const char* name) { return urbanlens::NamedArray<vtkIntArray>(name); };
  auto cRow = integer("FacadeRow");
  auto cBuilding = integer("BuildingIndex");
  auto cIndex = integer("FacadeIndex");
  auto cPos = vec("Position");
  auto cFocal = vec("FocalPoint");
  auto cUp = vec("ViewUp");
  auto cDir = vec("Direction");
  auto cW = scalar("WindowWidth");
  auto cH = scalar("WindowHeight");
  auto cNear = scalar("ClipNear");
  auto cFar = scalar("ClipFar");
  auto cX0 = integer("ViewportX0");
  auto cX1 = integer("ViewportX1");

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

    cRow->InsertNextValue(static_cast<int>(r));
    cBuilding->InsertNextValue(static_cast<int>(building->GetTuple1(r)));
    cIndex->InsertNextValue(static_cast<int>(index->GetTuple1(r)));
    cPos->InsertNextTuple(position);
    cFocal->InsertNextTuple(focal);
    cUp->InsertNextTuple(u);
    cDir->InsertNextTuple(direction);
    cW->InsertNextValue(w);
    cH->InsertNextValue(height);
    cNear->InsertNextValue(1e-3);
    cFar->InsertNextValue(this->NearDistance + far);
    cX0->InsertNextValue(x0);
    cX1->InsertNextValue(std::min(x1, panoramaWidth));
  }
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ cRow, cBuilding, cIndex, cPos,
         cFocal, cUp, cDir, cW, cH, cNear, cFar, cX0, cX1 })
    rig->AddColumn(a);

  vtkFieldData* fd = rig->GetFieldData();
  fd->PassData(facades->GetFieldData());
  vtkNew<vtkIntArray> size;
  size->SetName("PanoramaSize");
  size->SetNumberOfComponents(2);
  const int wh[2] = { panoramaWidth, panoramaHeight };
  size->InsertNextTypedTuple(wh);
  fd->AddArray(size);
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
