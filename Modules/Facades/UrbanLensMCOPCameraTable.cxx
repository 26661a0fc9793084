// SPDX-License-Identifier: BSD-3-Clause
#include "UrbanLensMCOPCameraTable.h"

#include "NamedArrays.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>

void UrbanLensMCOPCameraTable::FacadeFrame::Pack(float f[Floats]) const
{
  for (int k = 0; k < 3; ++k)
  {
    f[k] = static_cast<float>(this->Origin[k]);
    f[4 + k] = static_cast<float>(this->Right[k]);
    f[8 + k] = static_cast<float>(this->Up[k]);
  }
  f[3] = static_cast<float>(this->Width);
  f[7] = static_cast<float>(this->Height);
  f[11] = static_cast<float>(this->Layer);
  f[12] = static_cast<float>(this->RasterSize[0]);
  f[13] = static_cast<float>(this->RasterSize[1]);
  f[14] = static_cast<float>(this->Tolerance);
  f[15] = 0.0f;
}

vtkSmartPointer<vtkTable> UrbanLensMCOPCameraTable::New(
  const std::vector<Camera>& cameras, int width, int height)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  AddColumns(table, cameras);
  SetPanoramaSize(table, width, height);
  return table;
}

void UrbanLensMCOPCameraTable::AddColumns(vtkTable* table, const std::vector<Camera>& cameras)
{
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
  auto cY0 = integer("ViewportY0");
  auto cY1 = integer("ViewportY1");
  auto cRing = integer("Ring");
  auto cLayoutRow = integer("LayoutRow");
  auto cCount = integer("FacadeCount");
  for (const Camera& c : cameras)
  {
    cRow->InsertNextValue(c.FacadeRow);
    cBuilding->InsertNextValue(c.BuildingIndex);
    cIndex->InsertNextValue(c.FacadeIndex);
    cPos->InsertNextTuple(c.Position);
    cFocal->InsertNextTuple(c.FocalPoint);
    cUp->InsertNextTuple(c.ViewUp);
    cDir->InsertNextTuple(c.Direction);
    cW->InsertNextValue(c.WindowWidth);
    cH->InsertNextValue(c.WindowHeight);
    cNear->InsertNextValue(c.ClipNear);
    cFar->InsertNextValue(c.ClipFar);
    cX0->InsertNextValue(c.ViewportX0);
    cX1->InsertNextValue(c.ViewportX1);
    cY0->InsertNextValue(c.ViewportY0);
    cY1->InsertNextValue(c.ViewportY1);
    cRing->InsertNextValue(c.Ring);
    cLayoutRow->InsertNextValue(c.LayoutRow);
    cCount->InsertNextValue(c.FacadeCount);
  }
  for (vtkAbstractArray* a :
    std::initializer_list<vtkAbstractArray*>{ cRow, cBuilding, cIndex, cPos, cFocal, cUp, cDir, cW,
      cH, cNear, cFar, cX0, cX1, cY0, cY1, cRing, cLayoutRow, cCount })
    table->AddColumn(a);
}

void UrbanLensMCOPCameraTable::SetPanoramaSize(vtkTable* table, int width, int height)
{
  auto size = urbanlens::NamedArray<vtkIntArray>("PanoramaSize", 2);
  const int wh[2] = { width, height };
  size->InsertNextTypedTuple(wh);
  table->GetFieldData()->AddArray(size);
}

bool UrbanLensMCOPCameraTable::GetPanoramaSize(vtkTable* table, int& width, int& height)
{
  auto* size =
    table ? vtkIntArray::SafeDownCast(table->GetFieldData()->GetArray("PanoramaSize")) : nullptr;
  const bool ok = size && size->GetNumberOfValues() >= 2;
  width = ok ? size->GetValue(0) : 0;
  height = ok ? size->GetValue(1) : 0;
  return ok;
}

bool UrbanLensMCOPCameraTable::Read(
  vtkTable* table, std::vector<Camera>& cameras, std::string& error)
{
  auto col = [table](const char* name) {
    return vtkDataArray::SafeDownCast(table->GetColumnByName(name));
  };
  for (const char* needed : { "Position", "Direction", "ViewUp", "WindowWidth", "WindowHeight",
         "ClipNear", "ClipFar", "ViewportX0", "ViewportX1" })
  {
    if (!col(needed))
    {
      error = std::string("the camera table has no column ") + needed;
      return false;
    }
  }
  vtkDataArray *row = col("FacadeRow"), *building = col("BuildingIndex"),
               *index = col("FacadeIndex"), *pos = col("Position"), *focal = col("FocalPoint"),
               *up = col("ViewUp"), *dir = col("Direction"), *ww = col("WindowWidth"),
               *wh = col("WindowHeight"), *cn = col("ClipNear"), *cf = col("ClipFar"),
               *x0 = col("ViewportX0"), *x1 = col("ViewportX1"), *y0 = col("ViewportY0"),
               *y1 = col("ViewportY1"), *ring = col("Ring"), *layoutRow = col("LayoutRow"),
               *count = col("FacadeCount");
  // A table of one row of cameras (before rectangles) spans the full height.
  int width = 0, height = 0;
  GetPanoramaSize(table, width, height);
  const vtkIdType n = table->GetNumberOfRows();
  cameras.assign(static_cast<std::size_t>(n), Camera());
  for (vtkIdType r = 0; r < n; ++r)
  {
    Camera& c = cameras[r];
    if (row)
      c.FacadeRow = static_cast<int>(row->GetTuple1(r));
    if (building)
      c.BuildingIndex = static_cast<int>(building->GetTuple1(r));
    if (index)
      c.FacadeIndex = static_cast<int>(index->GetTuple1(r));
    pos->GetTuple(r, c.Position);
    if (focal)
      focal->GetTuple(r, c.FocalPoint);
    up->GetTuple(r, c.ViewUp);
    dir->GetTuple(r, c.Direction);
    c.WindowWidth = ww->GetTuple1(r);
    c.WindowHeight = wh->GetTuple1(r);
    c.ClipNear = cn->GetTuple1(r);
    c.ClipFar = cf->GetTuple1(r);
    c.ViewportX0 = static_cast<int>(x0->GetTuple1(r));
    c.ViewportX1 = static_cast<int>(x1->GetTuple1(r));
    c.ViewportY0 = y0 ? static_cast<int>(y0->GetTuple1(r)) : 0;
    c.ViewportY1 = y1 ? static_cast<int>(y1->GetTuple1(r)) : -1;
    if (c.ViewportY1 < 0)
      c.ViewportY1 = height;
    if (ring)
      c.Ring = static_cast<int>(ring->GetTuple1(r));
    if (layoutRow)
      c.LayoutRow = static_cast<int>(layoutRow->GetTuple1(r));
    if (count)
      c.FacadeCount = static_cast<int>(count->GetTuple1(r));
  }
  error.clear();
  return true;
}

int UrbanLensMCOPCameraTable::CameraAt(const std::vector<Camera>& cameras, double px, double py)
{
  for (std::size_t k = 0; k < cameras.size(); ++k)
  {
    const Camera& c = cameras[k];
    if (px >= c.ViewportX0 && px < c.ViewportX1 && py >= c.ViewportY0 && py < c.ViewportY1)
      return static_cast<int>(k);
  }
  return -1;
}

void UrbanLensMCOPCameraTable::PixelToWindow(
  const Camera& c, double px, double py, double& x, double& y)
{
  const int w = std::max(1, c.ViewportX1 - c.ViewportX0),
            h = std::max(1, c.ViewportY1 - c.ViewportY0);
  x = ((px - c.ViewportX0) / w - 0.5) * c.WindowWidth;
  y = ((py - c.ViewportY0) / h - 0.5) * c.WindowHeight;
}

void UrbanLensMCOPCameraTable::WindowToPixel(
  const Camera& c, double x, double y, double& px, double& py)
{
  const int w = c.ViewportX1 - c.ViewportX0, h = c.ViewportY1 - c.ViewportY0;
  px = c.ViewportX0 + (c.WindowWidth > 0 ? x / c.WindowWidth + 0.5 : 0.5) * w;
  py = c.ViewportY0 + (c.WindowHeight > 0 ? y / c.WindowHeight + 0.5 : 0.5) * h;
}

int UrbanLensMCOPCameraTable::Along(const std::vector<Camera>& cameras, int camera, double px,
  double py, double dx, double& outPx, double& outPy)
{
  if (camera < 0 || camera >= static_cast<int>(cameras.size()))
    return -1;
  // The ring's cameras in footprint order (the table's order).
  std::vector<int> ring;
  for (std::size_t k = 0; k < cameras.size(); ++k)
    if (cameras[k].Ring == cameras[camera].Ring &&
      cameras[k].BuildingIndex == cameras[camera].BuildingIndex)
      ring.push_back(static_cast<int>(k));
  std::size_t at =
    static_cast<std::size_t>(std::find(ring.begin(), ring.end(), camera) - ring.begin());
  const Camera* c = &cameras[camera];
  // The height within the window is kept: rows may lie at other pixel rows.
  const double t =
    c->ViewportY1 > c->ViewportY0 ? (py - c->ViewportY0) / (c->ViewportY1 - c->ViewportY0) : 0.5;
  double x = px - c->ViewportX0 + dx; // columns from the camera's left edge
  // Whole turns of the ring are skipped (a ring of empty cameras ends the walk).
  long long turn = 0;
  for (int k : ring)
    turn += cameras[k].ViewportX1 - cameras[k].ViewportX0;
  if (turn <= 0)
    return -1;
  while (x >= c->ViewportX1 - c->ViewportX0 || x < 0)
  {
    if (std::fabs(x) > 2.0 * turn)
      x = std::fmod(x, static_cast<double>(turn));
    if (x < 0)
    {
      at = (at + ring.size() - 1) % ring.size();
      c = &cameras[ring[at]];
      x += c->ViewportX1 - c->ViewportX0;
    }
    else if (x >= c->ViewportX1 - c->ViewportX0)
    {
      x -= c->ViewportX1 - c->ViewportX0;
      at = (at + 1) % ring.size();
      c = &cameras[ring[at]];
    }
  }
  outPx = c->ViewportX0 + x;
  outPy = c->ViewportY0 + t * (c->ViewportY1 - c->ViewportY0);
  return ring[at];
}
