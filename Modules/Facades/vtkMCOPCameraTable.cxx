#include "vtkMCOPCameraTable.h"

#include "NamedArrays.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkTable.h"

void vtkMCOPCameraTable::FacadeFrame::Pack(float f[Floats]) const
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

vtkSmartPointer<vtkTable> vtkMCOPCameraTable::New(
  const std::vector<Camera>& cameras, int width, int height)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  AddColumns(table, cameras);
  SetPanoramaSize(table, width, height);
  return table;
}

void vtkMCOPCameraTable::AddColumns(vtkTable* table, const std::vector<Camera>& cameras)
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
  }
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ cRow, cBuilding, cIndex,
         cPos, cFocal, cUp, cDir, cW, cH, cNear, cFar, cX0, cX1 })
    table->AddColumn(a);
}

void vtkMCOPCameraTable::SetPanoramaSize(vtkTable* table, int width, int height)
{
  auto size = urbanlens::NamedArray<vtkIntArray>("PanoramaSize", 2);
  const int wh[2] = { width, height };
  size->InsertNextTypedTuple(wh);
  table->GetFieldData()->AddArray(size);
}

bool vtkMCOPCameraTable::GetPanoramaSize(vtkTable* table, int& width, int& height)
{
  auto* size =
    table ? vtkIntArray::SafeDownCast(table->GetFieldData()->GetArray("PanoramaSize")) : nullptr;
  const bool ok = size && size->GetNumberOfValues() >= 2;
  width = ok ? size->GetValue(0) : 0;
  height = ok ? size->GetValue(1) : 0;
  return ok;
}

bool vtkMCOPCameraTable::Read(vtkTable* table, std::vector<Camera>& cameras, std::string& error)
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
               *x0 = col("ViewportX0"), *x1 = col("ViewportX1");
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
  }
  error.clear();
  return true;
}
