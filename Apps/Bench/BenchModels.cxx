// SPDX-License-Identifier: BSD-3-Clause
#include "BenchModels.h"

#include "CityLoader.h"

#include "UrbanLensMCOPCameraTable.h"
#include "vtkBuildingPolygonBuilder.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkFacadeExtractor.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkMCOPCameraRig.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace urbanlens
{
namespace bench
{
const char* const BigFileRow = "big";
const char* const CityViewRow = "Berlin district x 25 (5 x 5 grid)";
const char* const WeightsRow = "weights, 20 000 buildings";
const char* const CityScaleRow = "city scale, 100 000 buildings";
const char* const RingRow = "ring";

const std::vector<ModelFile>& PanoramaModels()
{
  static const std::vector<ModelFile> models = {
    { "SIG3D house", "Building_LOD2-EPSG25832.gml", "", false },
    { "80-wall round", "LoD2_32_330_5731_1_NW.gml", "", false },
    { "Berlin, most walls", "berlin_open_data_sample_data.citygml", "BLDG_0003000f001c079c",
      false },
    { "Berlin, all 61 as one block", "berlin_open_data_sample_data.citygml", "", true },
  };
  return models;
}

std::vector<int> TowerWalls(bool quick)
{
  return quick ? std::vector<int>{ 5, 40, 160 } : std::vector<int>{ 5, 20, 40, 80, 160, 320, 600 };
}

std::string TowerName(int walls)
{
  return "tower, " + std::to_string(walls) + " walls";
}

const std::vector<const char*>& ReaderFiles()
{
  static const std::vector<const char*> files = { "berlin_open_data_sample_data.citygml",
    "lod2_buildings_v3.gml", "LoD2_32_330_5731_1_NW.gml",
    "DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", "CityGML_v2.gml",
    "Building_LOD2-EPSG25832.gml", "FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml" };
  return files;
}

std::vector<std::string> RowNames(bool quick)
{
  std::vector<std::string> names;
  for (const ModelFile& m : PanoramaModels())
    names.emplace_back(m.Name);
  for (int walls : TowerWalls(quick))
    names.push_back(TowerName(walls));
  names.insert(names.end(), ReaderFiles().begin(), ReaderFiles().end());
  if (!quick)
    names.emplace_back(BigFileRow);
  names.emplace_back(CityViewRow);
  names.emplace_back(WeightsRow);
  if (!quick)
    names.emplace_back(CityScaleRow);
  names.emplace_back(RingRow);
  return names;
}

Model FromFile(const ModelFile& file, const std::string& dataDir)
{
  LoadedCity city;
  Model m;
  m.Name = file.Name;
  if (!LoadCity(dataDir + "/" + file.File, "", true, city))
  {
    PrintMessages(city.Messages);
    return m;
  }
  vtkNew<vtkCityGMLTriangulator> tri;
  tri->SetInputConnection(city.Reader->GetOutputPort());
  tri->Update();
  m.Geometry = tri->GetOutput();
  m.Facades = city.Extractor->GetFacadeTable();
  m.Building = file.All ? -1 : 0;
  vtkTable* bt = city.Extractor->GetBuildingTable();
  for (vtkIdType b = 0; b < bt->GetNumberOfRows(); ++b)
    if (bt->GetValueByName(b, "BuildingId").ToString() == file.BuildingId)
      m.Building = static_cast<int>(b);
  return m;
}

// As the reader would deliver it, for the camera-count scaling.
Model Tower(int n)
{
  const double width = 3.0, height = 10.0, radius = width * n / (2 * M_PI);
  vtkNew<vtkBuildingPolygonBuilder> builder;
  builder->AddBuilding("Tower");
  vtkBuildingPolygonBuilder::Ring roof, ground;
  for (int i = 0; i < n; ++i)
  {
    const double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
    const std::array<double, 3> p0 = { radius * std::cos(a0), radius * std::sin(a0), 0 };
    const std::array<double, 3> p1 = { radius * std::cos(a1), radius * std::sin(a1), 0 };
    builder->AddPolygon({ p0, p1, { p1[0], p1[1], height }, { p0[0], p0[1], height } },
      vtkCityGMLBuildingReader::WallSurface, "W" + std::to_string(i));
    roof.push_back({ p0[0], p0[1], height });
    ground.insert(ground.begin(), p0);
  }
  builder->AddPolygon(roof, vtkCityGMLBuildingReader::RoofSurface, "R");
  builder->AddPolygon(ground, vtkCityGMLBuildingReader::GroundSurface, "G");
  vtkSmartPointer<vtkPolyData> pd = builder->Build();

  Model m;
  m.Name = TowerName(n);
  vtkNew<vtkFacadeExtractor> ex;
  ex->SetInputData(pd);
  ex->Update();
  m.Facades = ex->GetFacadeTable();
  vtkNew<vtkCityGMLTriangulator> tri;
  tri->SetInputData(pd);
  tri->Update();
  m.Geometry = tri->GetOutput();
  return m;
}

vtkSmartPointer<vtkTable> RigFor(const Model& m, double pixels, int maxSide)
{
  vtkNew<vtkMCOPCameraRig> rig;
  rig->SetInputData(m.Facades);
  rig->SetBuildingIndex(m.Building);
  rig->SetMaximumSize(1000);
  rig->Update();
  auto* size =
    vtkIntArray::SafeDownCast(rig->GetOutput()->GetFieldData()->GetArray("PanoramaSize"));
  const double aspect = static_cast<double>(std::max(size->GetValue(0), size->GetValue(1))) /
    std::min(size->GetValue(0), size->GetValue(1));
  const int side = std::min(maxSide, static_cast<int>(std::lround(std::sqrt(pixels * aspect))));
  rig->SetMaximumSize(side);
  rig->Update();
  vtkSmartPointer<vtkTable> out = vtkSmartPointer<vtkTable>::New();
  out->DeepCopy(rig->GetOutput());
  return out;
}

vtkSmartPointer<vtkTable> OneCameraRig(vtkPolyData* geometry, int W, int H)
{
  double b[6];
  geometry->GetBounds(b);
  const double height = b[5] - b[4], width = height * W / H;
  const double cx = 0.5 * (b[0] + b[1]), cz = 0.5 * (b[4] + b[5]);
  UrbanLensMCOPCameraTable::Camera cam;
  const double position[3] = { cx, b[2] - 1, cz }, focal[3] = { cx, b[2], cz };
  std::copy(position, position + 3, cam.Position);
  std::copy(focal, focal + 3, cam.FocalPoint);
  cam.WindowWidth = std::max(width, b[1] - b[0]);
  cam.WindowHeight = height;
  cam.ClipNear = 1e-3;
  cam.ClipFar = b[3] - b[2] + 2;
  cam.ViewportX0 = 0;
  cam.ViewportX1 = W;
  return UrbanLensMCOPCameraTable::New({ cam }, W, H);
}

std::string BigReplicatedFile(const std::string& source, double bytes)
{
  std::ifstream in(source, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::size_t a = text.find("<cityObjectMember");
  const std::string close = "</cityObjectMember>";
  const std::size_t b = text.rfind(close);
  if (a == std::string::npos || b == std::string::npos)
    return "";
  const std::string head = text.substr(0, a), body = text.substr(a, b + close.size() - a),
                    tail = text.substr(b + close.size());
  char name[] = "/tmp/urbanlens-bench-big-XXXXXX";
  const int fd = ::mkstemp(name);
  if (fd < 0)
    return "";
  ::close(fd);
  std::ofstream out(name, std::ios::binary);
  out << head;
  double written = static_cast<double>(head.size());
  for (int k = 0; written < bytes; ++k)
  {
    std::string copy;
    copy.reserve(body.size() + body.size() / 20);
    const std::string prefix = "r" + std::to_string(k) + "_";
    for (std::size_t i = 0; i < body.size();)
    {
      if (body.compare(i, 8, "gml:id=\"") == 0)
      {
        copy += "gml:id=\"" + prefix;
        i += 8;
      }
      else if (body.compare(i, 7, "href=\"#") == 0)
      {
        copy += "href=\"#" + prefix;
        i += 7;
      }
      else
        copy += body[i++];
    }
    out << copy;
    written += static_cast<double>(copy.size());
  }
  out << tail;
  return out ? std::string(name) : std::string();
}

vtkSmartPointer<vtkPolyData> Replicate(vtkPolyData* city, int nx, int ny)
{
  double b[6];
  city->GetBounds(b);
  const double dx = (b[1] - b[0]) * 1.1, dy = (b[3] - b[2]) * 1.1;
  auto* ids = vtkStringArray::SafeDownCast(city->GetFieldData()->GetAbstractArray("BuildingIds"));
  auto* building = vtkIntArray::SafeDownCast(city->GetCellData()->GetArray("BuildingIndex"));
  const vtkIdType nb = ids->GetNumberOfValues(), np = city->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->Allocate(np * nx * ny);
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkStringArray> outIds;
  outIds->SetName("BuildingIds");
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->GetCellData()->CopyAllocate(city->GetCellData(), city->GetNumberOfCells() * nx * ny);
  vtkIdType cellOut = 0;
  vtkNew<vtkIdList> cell;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
    {
      const vtkIdType offset = points->GetNumberOfPoints();
      const int copy = i * ny + j;
      for (vtkIdType p = 0; p < np; ++p)
      {
        double x[3];
        city->GetPoint(p, x);
        points->InsertNextPoint(x[0] + i * dx, x[1] + j * dy, x[2]);
      }
      for (vtkIdType c = 0; c < city->GetNumberOfCells(); ++c)
      {
        city->GetCellPoints(c, cell);
        for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
          cell->SetId(k, cell->GetId(k) + offset);
        polys->InsertNextCell(cell);
        out->GetCellData()->CopyData(city->GetCellData(), c, cellOut++);
      }
      for (vtkIdType k = 0; k < nb; ++k)
        outIds->InsertNextValue(ids->GetValue(k) + "#" + std::to_string(copy));
    }
  out->SetPoints(points);
  out->SetPolys(polys);
  auto* outBuilding = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("BuildingIndex"));
  for (vtkIdType c = 0; c < cellOut; ++c)
    outBuilding->SetValue(c,
      building->GetValue(c % city->GetNumberOfCells()) +
        static_cast<int>((c / city->GetNumberOfCells()) * nb));
  out->GetFieldData()->AddArray(outIds);
  return out;
}
}
}
