// SPDX-License-Identifier: BSD-3-Clause
// The atlas of the app's thematic detail view: tiles in façade order, the
// colour map's colours, no-data stripes, and texture coordinates that land
// each façade corner on its own tile's corner.
#include "vtkCityGMLBuildingReader.h"
#include "vtkFacadeAtlas.h"
#include "vtkFacadeExtractor.h"
#include "vtkFacadeRasters.h"
#include "vtkThematicColorMap.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace
{
struct Atlas
{
  vtkNew<vtkCityGMLBuildingReader> Reader;
  vtkNew<vtkFacadeExtractor> Extractor;
  vtkNew<vtkFacadeRasters> Rasters;
  vtkNew<vtkFacadeAtlas> Mapping;
  Atlas()
  {
    this->Reader->SetFileName(URBANLENS_DATA_DIR "/CityGML_v2.gml");
    this->Extractor->SetInputConnection(this->Reader->GetOutputPort());
    this->Extractor->Update();
    this->Mapping->SetInputConnection(this->Extractor->GetOutputPort(0));
    this->Mapping->SetFacadeTable(this->Extractor->GetFacadeTable());
    this->Mapping->SetRasters(this->Rasters);
    this->Mapping->SetTileSize(8);
  }
  const unsigned char* Pixel(int x, int y)
  {
    return static_cast<unsigned char*>(this->Mapping->GetAtlas()->GetScalarPointer(x, y, 0));
  }
};
}

TEST(FacadeAtlas, TilesShowEachFacadesRasterThroughTheColourMap)
{
  Atlas a;
  vtkTable* ft = a.Extractor->GetFacadeTable();
  const int facades = static_cast<int>(ft->GetNumberOfRows());
  ASSERT_GE(facades, 4);
  // Façade r gets a constant raster of value r / (facades - 1); the last
  // one none (no data).
  for (int r = 0; r + 1 < facades; ++r)
  {
    vtkFacadeRasters::Raster raster;
    raster.Width = 3;
    raster.Height = 2;
    raster.Values.assign(6, static_cast<float>(r) / (facades - 1));
    a.Rasters->SetRaster(r, raster);
  }
  a.Mapping->Update();
  const int grid = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(facades))));
  int dims[3];
  a.Mapping->GetAtlas()->GetDimensions(dims);
  ASSERT_EQ(dims[0], 8 * grid);
  ASSERT_EQ(dims[1], 8 * grid);
  unsigned char table[1024];
  ASSERT_TRUE(vtkThematicColorMap::GetTable("viridis", table));
  for (int r = 0; r < facades; ++r)
  {
    const int x = (r % grid) * 8 + 3, y = (r / grid) * 8 + 5;
    const unsigned char* p = a.Pixel(x, y);
    if (r + 1 < facades)
    {
      const int e = static_cast<int>(std::lround(255.0 * r / (facades - 1)));
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(p[k], table[4 * e + k], 1) << "façade " << r << " channel " << k;
    }
    else
    {
      EXPECT_TRUE(p[0] == 107 || p[0] == 158) << "no data shows the grey stripes";
      EXPECT_EQ(p[0], p[1]);
    }
  }
}

TEST(FacadeAtlas, FacadeCornersLandOnTheirTilesCorners)
{
  Atlas a;
  a.Mapping->Update();
  vtkPolyData* out = a.Mapping->GetOutput();
  vtkDataArray* tc = out->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  ASSERT_GT(out->GetNumberOfCells(), 0);
  vtkTable* ft = a.Extractor->GetFacadeTable();
  const int facades = static_cast<int>(ft->GetNumberOfRows());
  const int grid = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(facades))));
  // Independent of the mapping: the façade whose plane a polygon lies in
  // is the one whose centre is nearest along its normal; each point's (s, t)
  // must lie inside that façade's tile.
  vtkDataArray* centres = vtkDataArray::SafeDownCast(ft->GetColumnByName("Centre"));
  vtkDataArray* normals = vtkDataArray::SafeDownCast(ft->GetColumnByName("Normal"));
  long inside = 0, points = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    out->GetCellPoints(c, n, ids);
    double mean[3] = { 0, 0, 0 };
    for (vtkIdType i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k)
        mean[k] += out->GetPoint(ids[i])[k] / n;
    int best = -1;
    double bestOff = std::numeric_limits<double>::max();
    for (int r = 0; r < facades; ++r)
    {
      double ce[3], nr[3];
      centres->GetTuple(r, ce);
      normals->GetTuple(r, nr);
      double off = 0, dist = 0;
      for (int k = 0; k < 3; ++k)
      {
        off += (mean[k] - ce[k]) * nr[k];
        dist += (mean[k] - ce[k]) * (mean[k] - ce[k]);
      }
      const double score = std::fabs(off) + 1e-3 * std::sqrt(dist);
      if (score < bestOff)
      {
        bestOff = score;
        best = r;
      }
    }
    // Metric too: the walls are vertical, so between two points of one
    // façade s moves by their horizontal distance over the façade's width
    // and t by their height difference over its height (table values).
    const double fw = ft->GetValueByName(best, "Width").ToDouble(),
                 fh = ft->GetValueByName(best, "Height").ToDouble();
    for (vtkIdType i = 1; i < n; ++i)
    {
      const double* p0 = out->GetPoint(ids[0]);
      const double q0[3] = { p0[0], p0[1], p0[2] };
      const double* p1 = out->GetPoint(ids[i]);
      const double horizontal = std::hypot(p1[0] - q0[0], p1[1] - q0[1]);
      const double ds = (tc->GetComponent(ids[i], 0) - tc->GetComponent(ids[0], 0)) * grid;
      const double dt = (tc->GetComponent(ids[i], 1) - tc->GetComponent(ids[0], 1)) * grid;
      EXPECT_NEAR(std::fabs(ds) * fw, horizontal, 1e-3) << "cell " << c;
      EXPECT_NEAR(std::fabs(dt) * fh, std::fabs(p1[2] - q0[2]), 1e-3) << "cell " << c;
    }
    for (vtkIdType i = 0; i < n; ++i, ++points)
    {
      const double s = tc->GetComponent(ids[i], 0) * grid, t = tc->GetComponent(ids[i], 1) * grid;
      // (TCoords are floats: a tile edge is within 1e-6.)
      inside += s >= best % grid - 1e-6 && s <= best % grid + 1 + 1e-6 && t >= best / grid - 1e-6 &&
        t <= best / grid + 1 + 1e-6;
    }
  }
  EXPECT_EQ(inside, points);
  // The first façade's corners span its tile: s from 0 to 1 / grid.
  double lo = 1, hi = 0;
  for (vtkIdType i = 0; i < tc->GetNumberOfTuples(); ++i)
  {
    if (tc->GetComponent(i, 1) * grid > 1 + 1e-6)
      continue; // a tile of the next row
    const double s = tc->GetComponent(i, 0);
    if (s * grid <= 1 + 1e-6)
    {
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
  }
  EXPECT_NEAR(lo, 0.0, 1e-6);
  EXPECT_NEAR(hi, 1.0 / grid, 1e-6);
}
