// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMCOPCameraRig.h"

#include "FootprintGeneralization.h"
#include "MCOPLayout.h"
#include "UrbanLensMCOPCameraTable.h"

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
  vtkDataArray* right = column("Right");
  vtkDataArray* ring = column("Ring");
  vtkDataArray* ringKind = column("RingKind");
  if (!building || !index || !centre || !normal || !up || !width || !bottom || !top || !right)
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

  double zBottom = std::numeric_limits<double>::max(), zTop = -zBottom;
  for (vtkIdType r : rows)
  {
    zBottom = std::min(zBottom, bottom->GetTuple1(r));
    zTop = std::max(zTop, top->GetTuple1(r));
  }
  const double height = std::max(zTop - zBottom, 1e-3);
  const double zMid = 0.5 * (zBottom + zTop);

  // The camera path: one camera per façade, or per group of façades along
  // one line of the generalized footprint.
  std::vector<urbanlens::FacadeBase> bases(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    double c[3], rt[3];
    centre->GetTuple(rows[i], c);
    right->GetTuple(rows[i], rt);
    const double half = 0.5 * width->GetTuple1(rows[i]);
    bases[i].Start = { c[0] - half * rt[0], c[1] - half * rt[1] };
    bases[i].End = { c[0] + half * rt[0], c[1] + half * rt[1] };
    bases[i].Ring = ring ? static_cast<int>(ring->GetTuple1(rows[i])) : 0;
  }
  const std::vector<urbanlens::FacadeGroup> groups =
    urbanlens::GroupFacades(bases, this->GeneralizeTolerance);

  // The building's façade centres, for the automatic far distance.
  auto deepest = [&](const double c[3], const double n[3], int b) {
    double far = 0;
    for (vtkIdType s : rows)
    {
      if (static_cast<int>(building->GetTuple1(s)) != b)
        continue;
      double cs[3];
      centre->GetTuple(s, cs);
      const double ws = 0.5 * width->GetTuple1(s);
      const double depth = (c[0] - cs[0]) * n[0] + (c[1] - cs[1]) * n[1] + (c[2] - cs[2]) * n[2];
      far = std::max(far, depth + ws);
    }
    return far + 1.0;
  };

  std::vector<UrbanLensMCOPCameraTable::Camera> cameras;
  std::vector<urbanlens::LayoutItem> items;
  for (const urbanlens::FacadeGroup& g : groups)
  {
    const vtkIdType r = rows[g.First];
    const int b = static_cast<int>(building->GetTuple1(r));
    double c[3], n[3], u[3], w;
    // Merged façades stand back from their line by up to the tolerance:
    // the camera stands that much farther out, and reaches that much deeper.
    double slack = 0;
    if (g.Count == 1)
    {
      centre->GetTuple(r, c);
      normal->GetTuple(r, n);
      up->GetTuple(r, u);
      w = width->GetTuple1(r);
    }
    else
    {
      const double dx = g.End[0] - g.Start[0], dy = g.End[1] - g.Start[1];
      w = std::hypot(dx, dy);
      c[0] = 0.5 * (g.Start[0] + g.End[0]);
      c[1] = 0.5 * (g.Start[1] + g.End[1]);
      c[2] = zMid;
      // Outward: to the right of the travel direction, like every façade.
      n[0] = dy / w;
      n[1] = -dx / w;
      n[2] = 0;
      u[0] = u[1] = 0;
      u[2] = 1;
      slack = this->GeneralizeTolerance;
    }
    // Focal point: the façade centre, moved along the façade's up direction
    // to the common window's middle height.
    const double shift = std::fabs(u[2]) > 1e-6 ? (zMid - c[2]) / u[2] : 0.0;
    const double focal[3] = { c[0] + shift * u[0], c[1] + shift * u[1], c[2] + shift * u[2] };
    const double stand = this->NearDistance + slack;
    const double position[3] = { focal[0] + stand * n[0], focal[1] + stand * n[1],
      focal[2] + stand * n[2] };
    const double direction[3] = { -n[0], -n[1], -n[2] };
    // Automatic far: the deepest façade of the building behind this plane.
    const double far = this->FarDistance < 0 ? deepest(c, n, b) + slack : this->FarDistance;

    UrbanLensMCOPCameraTable::Camera cam;
    cam.FacadeRow = static_cast<int>(r);
    cam.FacadeCount = g.Count;
    cam.BuildingIndex = b;
    cam.FacadeIndex = static_cast<int>(index->GetTuple1(r));
    cam.Ring = bases[g.First].Ring;
    std::copy(position, position + 3, cam.Position);
    std::copy(focal, focal + 3, cam.FocalPoint);
    std::copy(u, u + 3, cam.ViewUp);
    std::copy(direction, direction + 3, cam.Direction);
    cam.WindowWidth = w;
    cam.WindowHeight = height;
    cam.ClipNear = 1e-3;
    cam.ClipFar = stand + far;
    cameras.push_back(cam);
    // All buildings in one panorama (BuildingIndex -1): each one's rings apart.
    items.push_back({ w, this->Layout == Strip ? 0 : cam.Ring + (1 << 16) * std::max(0, b) });
  }

  // The layout: rows of cameras, each camera a rectangle of the target.
  double total = 0;
  for (const urbanlens::LayoutItem& item : items)
    total += item.Width;
  std::vector<urbanlens::LayoutRow> layoutRows;
  int gap = 0;
  if (this->Layout == Strip)
  {
    layoutRows = urbanlens::WrapRows(items, total * 2 + 1);
  }
  else
  {
    // The gap's share of a row's height, for choosing the wrap (the gap
    // is in pixels, the metres it takes are known only with the pixel size).
    gap = this->RowGap;
    const double gapShare = static_cast<double>(gap) / this->MaximumSize * std::max(total, height);
    layoutRows = urbanlens::WrapRows(items,
      urbanlens::ChooseRowLimit(items, height, std::min(gapShare, height), this->TargetAspect));
  }
  const int numRows = static_cast<int>(layoutRows.size());
  double widest = 0;
  for (const urbanlens::LayoutRow& row : layoutRows)
    widest = std::max(widest, row.Width);
  // The longest side is MaximumSize pixels, gaps included.
  const int gaps = numRows * gap;
  double pixel = std::max(widest, numRows * height) / this->MaximumSize;
  if (gaps > 0)
  {
    if (this->MaximumSize > 2 * gaps)
      pixel = std::max(widest / this->MaximumSize, numRows * height / (this->MaximumSize - gaps));
    else
      gap = 0; // no room for gaps at this size
  }
  const int rowPixels = std::max(1, static_cast<int>(std::lround(height / pixel)));
  int panoramaWidth = 1;
  for (const urbanlens::LayoutRow& row : layoutRows)
    panoramaWidth = std::max(panoramaWidth, static_cast<int>(std::lround(row.Width / pixel)));
  const int panoramaHeight = numRows == 1 && gap == 0
    ? std::max(1, static_cast<int>(std::lround(height / pixel)))
    : numRows * (rowPixels + gap);
  vtkNew<vtkIntArray> rowTable;
  rowTable->SetName("LayoutRows");
  rowTable->SetNumberOfComponents(6);
  for (int k = 0; k < numRows; ++k)
  {
    const urbanlens::LayoutRow& row = layoutRows[k];
    // Row 0 at the top; each row's gap (marks, labels) below it.
    const int y1 = panoramaHeight - k * (rowPixels + gap);
    const int y0 = std::max(0, y1 - rowPixels);
    double cumulative = 0;
    for (int i = row.First; i <= row.Last; ++i)
    {
      UrbanLensMCOPCameraTable::Camera& cam = cameras[i];
      const int x0 = static_cast<int>(std::lround(cumulative / pixel));
      cumulative += cam.WindowWidth;
      const int x1 = static_cast<int>(std::lround(cumulative / pixel));
      cam.ViewportX0 = x0;
      cam.ViewportX1 = std::min(x1, panoramaWidth);
      cam.ViewportY0 = y0;
      cam.ViewportY1 = y1;
      cam.LayoutRow = k;
    }
    const int kind =
      ringKind ? static_cast<int>(ringKind->GetTuple1(rows[groups[row.First].First])) : 0;
    const int entry[6] = { this->Layout == Strip ? -1 : cameras[row.First].Ring,
      this->Layout == Strip ? -1 : kind, y0, y1, row.First, row.Last };
    rowTable->InsertNextTypedTuple(entry);
  }
  UrbanLensMCOPCameraTable::AddColumns(rig, cameras);
  // The kind of every ring (index = ring), whatever the layout.
  vtkNew<vtkIntArray> kinds;
  kinds->SetName("RingKinds");
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    const int ringOf = bases[i].Ring;
    while (kinds->GetNumberOfValues() <= ringOf)
      kinds->InsertNextValue(-1);
    kinds->SetValue(ringOf, ringKind ? static_cast<int>(ringKind->GetTuple1(rows[i])) : 0);
  }

  vtkFieldData* fd = rig->GetFieldData();
  fd->PassData(facades->GetFieldData());
  UrbanLensMCOPCameraTable::SetPanoramaSize(rig, panoramaWidth, panoramaHeight);
  auto single = [fd](const char* name, double v) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(v);
    fd->AddArray(a);
  };
  single("PixelSize", pixel);
  single("WindowBottom", zBottom);
  single("WindowTop", zTop);
  single("GeneralizeTolerance", this->GeneralizeTolerance);
  single("FacadesSelected", static_cast<double>(rows.size()));
  vtkNew<vtkIntArray> layout;
  layout->SetName("Layout");
  layout->InsertNextValue(this->Layout);
  fd->AddArray(layout);
  fd->AddArray(rowTable);
  fd->AddArray(kinds);
  return 1;
}

void vtkMCOPCameraRig::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BuildingIndex: " << this->BuildingIndex
     << (this->BuildingIndex < 0 ? " (all)" : "") << "\n";
  os << indent << "MaximumSize: " << this->MaximumSize << "\n";
  os << indent << "NearDistance: " << this->NearDistance << "\n";
  os << indent << "Layout: " << (this->Layout == Strip ? "Strip" : "Rows") << "\n";
  os << indent << "TargetAspect: " << this->TargetAspect << "\n";
  os << indent << "RowGap: " << this->RowGap << "\n";
  os << indent << "GeneralizeTolerance: " << this->GeneralizeTolerance
     << (this->GeneralizeTolerance > 0 ? "" : " (one camera per façade)") << "\n";
  os << indent << "FarDistance: " << this->FarDistance
     << (this->FarDistance < 0 ? " (automatic)" : "") << "\n";
}
