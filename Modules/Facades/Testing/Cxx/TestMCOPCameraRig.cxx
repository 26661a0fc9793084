// SPDX-License-Identifier: BSD-3-Clause
// The rig's layouts and its generalized camera path on real buildings,
// judged by what the camera table and the façade table say, not by the
// rig's own arithmetic.
#include "UrbanLensMCOPCameraTable.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkFacadeExtractor.h"
#include "vtkMCOPCameraRig.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct City
{
  vtkNew<vtkCityGMLBuildingReader> Reader;
  vtkNew<vtkFacadeExtractor> Extractor;
  vtkNew<vtkMCOPCameraRig> Rig;
  explicit City(const char* file)
  {
    this->Reader->SetFileName((std::string(URBANLENS_DATA_DIR) + "/" + file).c_str());
    this->Extractor->SetInputConnection(this->Reader->GetOutputPort());
    this->Rig->SetInputConnection(this->Extractor->GetOutputPort(1));
    this->Extractor->Update();
  }
  int Building(const std::string& id)
  {
    vtkTable* bt = this->Extractor->GetBuildingTable();
    for (vtkIdType b = 0; b < bt->GetNumberOfRows(); ++b)
      if (bt->GetValueByName(b, "BuildingId").ToString() == id)
        return static_cast<int>(b);
    return -1;
  }
  std::vector<UrbanLensMCOPCameraTable::Camera> Cameras(int building)
  {
    this->Rig->SetBuildingIndex(building);
    this->Rig->Update();
    std::vector<UrbanLensMCOPCameraTable::Camera> cameras;
    std::string error;
    EXPECT_TRUE(UrbanLensMCOPCameraTable::Read(this->Rig->GetOutput(), cameras, error)) << error;
    return cameras;
  }
  double Field(const char* name)
  {
    return vtkDataArray::SafeDownCast(this->Rig->GetOutput()->GetFieldData()->GetArray(name))
      ->GetTuple1(0);
  }
  // Footprint rings with at least one façade, from the extractor's ring polygons (port 2).
  std::set<int> FootprintRingsWithFacades(int building, int kind)
  {
    vtkPolyData* fp = this->Extractor->GetFootprints();
    auto* b = vtkIntArray::SafeDownCast(fp->GetCellData()->GetArray("BuildingIndex"));
    auto* r = vtkIntArray::SafeDownCast(fp->GetCellData()->GetArray("RingIndex"));
    auto* k = vtkIntArray::SafeDownCast(fp->GetCellData()->GetArray("RingKind"));
    vtkTable* ft = this->Extractor->GetFacadeTable();
    std::set<int> withFacades;
    for (vtkIdType f = 0; f < ft->GetNumberOfRows(); ++f)
      if (ft->GetValueByName(f, "BuildingIndex").ToInt() == building)
        withFacades.insert(ft->GetValueByName(f, "Ring").ToInt());
    std::set<int> rings;
    for (vtkIdType c = 0; c < fp->GetNumberOfCells(); ++c)
      if (b->GetValue(c) == building && k->GetValue(c) == kind && withFacades.count(r->GetValue(c)))
        rings.insert(r->GetValue(c));
    return rings;
  }
};
}

// Every building of the Berlin district in rows: rectangles inside the
// image and disjoint, each row one ring with its cameras side by side in
// footprint order from the left edge, every ring's rows together, the
// outer ring first, every courtyard of the footprint in rows of its own,
// and one scale for all (no camera squeezed).
TEST(MCOPCameraRig, RowsKeepEveryRingApartInFootprintOrderOnTheBerlinDistrict)
{
  City city("berlin_open_data_sample_data.citygml");
  city.Rig->SetLayoutToRows();
  city.Rig->SetMaximumSize(1024);
  vtkTable* bt = city.Extractor->GetBuildingTable();
  int courtyardsSeen = 0, wrapped = 0;
  for (vtkIdType b = 0; b < bt->GetNumberOfRows(); ++b)
  {
    if (bt->GetValueByName(b, "Facades").ToInt() == 0)
      continue;
    SCOPED_TRACE(bt->GetValueByName(b, "BuildingId").ToString());
    const auto cams = city.Cameras(static_cast<int>(b));
    int W, H;
    ASSERT_TRUE(UrbanLensMCOPCameraTable::GetPanoramaSize(city.Rig->GetOutput(), W, H));
    EXPECT_EQ(std::max(W, H), 1024);
    const double pixel = city.Field("PixelSize");
    std::vector<int> ringOfRow;
    for (std::size_t i = 0; i < cams.size(); ++i)
    {
      const auto& c = cams[i];
      ASSERT_GE(c.ViewportX0, 0);
      ASSERT_LE(c.ViewportX1, W);
      ASSERT_GE(c.ViewportY0, 0);
      ASSERT_LE(c.ViewportY1, H);
      EXPECT_NEAR((c.ViewportY1 - c.ViewportY0) * pixel, c.WindowHeight, pixel);
      EXPECT_NEAR((c.ViewportX1 - c.ViewportX0) * pixel, c.WindowWidth, 1.01 * pixel);
      for (std::size_t j = 0; j < i; ++j)
      {
        const auto& d = cams[j];
        const bool apart = c.ViewportX1 <= d.ViewportX0 || d.ViewportX1 <= c.ViewportX0 ||
          c.ViewportY1 <= d.ViewportY0 || d.ViewportY1 <= c.ViewportY0;
        ASSERT_TRUE(apart || c.ViewportX0 == c.ViewportX1 || d.ViewportX0 == d.ViewportX1)
          << "cameras " << j << " and " << i << " overlap";
      }
      const bool rowStart = i == 0 || c.LayoutRow != cams[i - 1].LayoutRow;
      if (rowStart)
      {
        EXPECT_EQ(c.ViewportX0, 0) << "a row starts at the left edge";
        EXPECT_EQ(c.LayoutRow, static_cast<int>(ringOfRow.size())) << "rows follow the cameras";
        if (!ringOfRow.empty())
        {
          EXPECT_LT(c.ViewportY1, cams[i - 1].ViewportY0)
            << "a row lies below the one before, a gap between";
          EXPECT_TRUE(c.Ring == ringOfRow.back() ||
            std::find(ringOfRow.begin(), ringOfRow.end(), c.Ring) == ringOfRow.end())
            << "a ring's rows lie together";
        }
        ringOfRow.push_back(c.Ring);
      }
      else
      {
        EXPECT_EQ(c.Ring, cams[i - 1].Ring) << "one ring a row";
        EXPECT_EQ(c.ViewportX0, cams[i - 1].ViewportX1) << "side by side";
        EXPECT_EQ(c.ViewportY0, cams[i - 1].ViewportY0);
        EXPECT_GT(c.FacadeIndex, cams[i - 1].FacadeIndex) << "footprint order along the row";
      }
    }
    EXPECT_EQ(ringOfRow.front(), 0) << "the outer ring first";
    const std::set<int> rings(ringOfRow.begin(), ringOfRow.end());
    for (int courtyard : city.FootprintRingsWithFacades(static_cast<int>(b), 1))
    {
      EXPECT_TRUE(rings.count(courtyard))
        << "courtyard ring " << courtyard << " has rows of its own";
      ++courtyardsSeen;
    }
    wrapped += std::count(ringOfRow.begin(), ringOfRow.end(), 0) > 1;
  }
  EXPECT_GE(courtyardsSeen, 6) << "the district has buildings with courtyards";
  EXPECT_GE(wrapped, 3) << "and long outer rings that wrap";
}

// The building with the most walls: a strip of about 30:1, in rows near
// the target aspect; the strip layout keeps its single row.
TEST(MCOPCameraRig, RowsBringTheLongestBerlinBuildingNearTheTargetAspect)
{
  City city("berlin_open_data_sample_data.citygml");
  const int b = city.Building("BLDG_0003000f001c079c");
  ASSERT_GE(b, 0);
  city.Rig->SetLayoutToStrip();
  auto strip = city.Cameras(b);
  int W, H;
  UrbanLensMCOPCameraTable::GetPanoramaSize(city.Rig->GetOutput(), W, H);
  const double stripAspect = static_cast<double>(W) / H;
  for (const auto& c : strip)
    EXPECT_EQ(c.LayoutRow, 0);
  city.Rig->SetLayoutToRows();
  auto rows = city.Cameras(b);
  UrbanLensMCOPCameraTable::GetPanoramaSize(city.Rig->GetOutput(), W, H);
  const double rowsAspect = static_cast<double>(W) / H;
  std::cout << "strip " << stripAspect << ":1, rows " << rowsAspect << ":1 in "
            << rows.back().LayoutRow + 1 << " rows\n";
  EXPECT_GT(stripAspect, 20);
  EXPECT_GT(rowsAspect, 2.0);
  EXPECT_LT(rowsAspect, 4.5);
  city.Rig->SetTargetAspect(1.0);
  city.Cameras(b);
  UrbanLensMCOPCameraTable::GetPanoramaSize(city.Rig->GetOutput(), W, H);
  EXPECT_LT(static_cast<double>(W) / H, 1.6) << "the target is a setting";
}

// Generalized: the façades of every camera lie within the tolerance of its
// plane and inside its window (brute force over the façade table), every
// façade is under exactly one camera in footprint order, and fewer
// cameras remain; tolerance 0 is one camera per façade.
TEST(MCOPCameraRig, GeneralizedCamerasSeeTheirFacadesWithinTheTolerance)
{
  struct Case
  {
    const char* File;
    const char* Building;
    double Tolerance;
  };
  for (const Case& k : { Case{ "LoD2_32_330_5731_1_NW.gml", "", 0.3 },
         Case{ "berlin_open_data_sample_data.citygml", "BLDG_0003000f001c079c", 0.5 },
         Case{ "berlin_open_data_sample_data.citygml",
           "DEB_LOD2_UUID_c35a998b-a396-4642-86bf-b64e3dbf4b5b", 0.5 } })
  {
    SCOPED_TRACE(k.File);
    City city(k.File);
    const int b = *k.Building ? city.Building(k.Building) : 0;
    ASSERT_GE(b, 0);
    const auto exact = city.Cameras(b);
    city.Rig->SetGeneralizeTolerance(k.Tolerance);
    const auto cams = city.Cameras(b);
    EXPECT_EQ(city.Field("FacadesSelected"), static_cast<double>(exact.size()));
    EXPECT_LT(cams.size(), 0.8 * exact.size()) << "generalizing must merge cameras";
    std::cout << k.File << " " << k.Building << ": " << exact.size() << " -> " << cams.size()
              << " cameras\n";
    vtkTable* ft = city.Extractor->GetFacadeTable();
    auto vec = [ft](const char* name, int row, double v[3]) {
      vtkDataArray::SafeDownCast(ft->GetColumnByName(name))->GetTuple(row, v);
    };
    int next = exact.front().FacadeRow;
    for (const auto& c : cams)
    {
      EXPECT_EQ(c.FacadeRow, next) << "every façade under one camera, in order";
      next = c.FacadeRow + c.FacadeCount;
      const double right[3] = { c.Direction[1] * c.ViewUp[2] - c.Direction[2] * c.ViewUp[1],
        c.Direction[2] * c.ViewUp[0] - c.Direction[0] * c.ViewUp[2],
        c.Direction[0] * c.ViewUp[1] - c.Direction[1] * c.ViewUp[0] };
      for (int f = c.FacadeRow; f < c.FacadeRow + c.FacadeCount; ++f)
      {
        double centre[3], fr[3];
        vec("Centre", f, centre);
        vec("Right", f, fr);
        const double half = 0.5 * ft->GetValueByName(f, "Width").ToDouble();
        for (double s : { -half, half })
        {
          const double e[3] = { centre[0] + s * fr[0] - c.FocalPoint[0],
            centre[1] + s * fr[1] - c.FocalPoint[1], 0 };
          const double off = e[0] * c.Direction[0] + e[1] * c.Direction[1];
          const double x = e[0] * right[0] + e[1] * right[1];
          EXPECT_LE(std::fabs(off), k.Tolerance + 1e-6)
            << "façade " << f << " off its camera's plane";
          EXPECT_LE(std::fabs(x), 0.5 * c.WindowWidth + k.Tolerance + 1e-6)
            << "façade " << f << " outside the window";
          // It stands in front of the camera's near plane, behind its far plane.
          const double dx = centre[0] + s * fr[0] - c.Position[0],
                       dy = centre[1] + s * fr[1] - c.Position[1];
          const double depth = dx * c.Direction[0] + dy * c.Direction[1];
          EXPECT_GT(depth, c.ClipNear);
          EXPECT_LT(depth, c.ClipFar);
        }
      }
    }
    EXPECT_EQ(next, exact.back().FacadeRow + 1);
    city.Rig->SetGeneralizeTolerance(0);
    EXPECT_EQ(city.Cameras(b).size(), exact.size());
  }
}

TEST(MCOPCameraRig, PrintSelfShowsEverySetting)
{
  vtkNew<vtkMCOPCameraRig> rig;
  std::ostringstream os;
  rig->Print(os);
  for (const char* s : { "BuildingIndex", "MaximumSize", "NearDistance", "FarDistance",
         "Layout: Rows", "TargetAspect", "RowGap", "GeneralizeTolerance" })
    EXPECT_NE(os.str().find(s), std::string::npos) << s;
}

// All buildings in one panorama: each building's rings in rows of their
// own, and Along stays within a building's ring.
TEST(MCOPCameraRig, AllBuildingsKeepTheirRingsApart)
{
  City city("3880_5819.gml");
  const auto cams = city.Cameras(-1);
  std::set<int> buildings;
  for (std::size_t i = 0; i < cams.size(); ++i)
  {
    buildings.insert(cams[i].BuildingIndex);
    if (i > 0 && cams[i].LayoutRow == cams[i - 1].LayoutRow)
      EXPECT_EQ(cams[i].BuildingIndex, cams[i - 1].BuildingIndex) << "camera " << i;
  }
  ASSERT_EQ(buildings.size(), 3u);
  // From the last camera of building 0, on: back to building 0's first.
  std::size_t last = 0;
  while (last + 1 < cams.size() && cams[last + 1].BuildingIndex == cams[0].BuildingIndex)
    ++last;
  double px, py;
  const int to = UrbanLensMCOPCameraTable::Along(cams, static_cast<int>(last),
    cams[last].ViewportX1 - 0.5, cams[last].ViewportY0 + 1, 1.0, px, py);
  EXPECT_EQ(cams[to].BuildingIndex, cams[0].BuildingIndex);
}
