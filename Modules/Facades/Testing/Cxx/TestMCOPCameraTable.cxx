// SPDX-License-Identifier: BSD-3-Clause
// The camera table's one type against the table the rig writes, and the
// thematic façade frame against the way the panorama's shader reads it.
#include "UrbanLensMCOPCameraTable.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkFacadeExtractor.h"
#include "vtkMCOPCameraRig.h"

#include "vtkDataArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace
{
// What a reader without the type has to do: fetch a column by its name.
double Raw(vtkTable* t, const char* column, vtkIdType row, int component = 0)
{
  return vtkDataArray::SafeDownCast(t->GetColumnByName(column))->GetComponent(row, component);
}
}

TEST(MCOPCameraTable, ReadsEveryColumnTheRigWrites)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(URBANLENS_DATA_DIR "/CityGML_v2.gml");
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkMCOPCameraRig> rig;
  rig->SetInputConnection(extractor->GetOutputPort(1));
  rig->SetLayoutToStrip(); // one row: the viewports tile it side by side
  rig->Update();
  vtkTable* table = rig->GetOutput();
  std::vector<UrbanLensMCOPCameraTable::Camera> cameras;
  std::string error;
  ASSERT_TRUE(UrbanLensMCOPCameraTable::Read(table, cameras, error)) << error;
  ASSERT_EQ(static_cast<vtkIdType>(cameras.size()), table->GetNumberOfRows());
  ASSERT_GT(cameras.size(), 3u);
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    const auto& c = cameras[r];
    EXPECT_EQ(c.FacadeRow, Raw(table, "FacadeRow", r));
    EXPECT_EQ(c.BuildingIndex, Raw(table, "BuildingIndex", r));
    EXPECT_EQ(c.FacadeIndex, Raw(table, "FacadeIndex", r));
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(c.Position[k], Raw(table, "Position", r, k));
      EXPECT_EQ(c.FocalPoint[k], Raw(table, "FocalPoint", r, k));
      EXPECT_EQ(c.ViewUp[k], Raw(table, "ViewUp", r, k));
      EXPECT_EQ(c.Direction[k], Raw(table, "Direction", r, k));
    }
    EXPECT_EQ(c.WindowWidth, Raw(table, "WindowWidth", r));
    EXPECT_EQ(c.WindowHeight, Raw(table, "WindowHeight", r));
    EXPECT_EQ(c.ClipNear, Raw(table, "ClipNear", r));
    EXPECT_EQ(c.ClipFar, Raw(table, "ClipFar", r));
    EXPECT_EQ(c.ViewportX0, Raw(table, "ViewportX0", r));
    EXPECT_EQ(c.ViewportX1, Raw(table, "ViewportX1", r));
    EXPECT_EQ(c.ViewportY0, Raw(table, "ViewportY0", r));
    EXPECT_EQ(c.ViewportY1, Raw(table, "ViewportY1", r));
    EXPECT_EQ(c.Ring, Raw(table, "Ring", r));
    EXPECT_EQ(c.LayoutRow, Raw(table, "LayoutRow", r));
    EXPECT_EQ(c.FacadeCount, Raw(table, "FacadeCount", r));
  }
  // Viewports tile the panorama side by side.
  int w, h;
  ASSERT_TRUE(UrbanLensMCOPCameraTable::GetPanoramaSize(table, w, h));
  EXPECT_EQ(cameras.front().ViewportX0, 0);
  EXPECT_EQ(cameras.back().ViewportX1, w);
  for (std::size_t i = 1; i < cameras.size(); ++i)
    EXPECT_EQ(cameras[i].ViewportX0, cameras[i - 1].ViewportX1);
  for (const auto& c : cameras)
  {
    EXPECT_EQ(c.ViewportY0, 0);
    EXPECT_EQ(c.ViewportY1, h) << "a strip's cameras span its height";
  }
}

// Three cameras of the outer ring in two rows and one of a courtyard, by
// hand: rectangles [0,100) and [100,150) x [60,100), [0,80) x [10,50);
// the courtyard's [0,40) x [0,8).
std::vector<UrbanLensMCOPCameraTable::Camera> TwoRowsAndACourtyard()
{
  std::vector<UrbanLensMCOPCameraTable::Camera> c(4);
  const int r[4][5] = { { 0, 100, 60, 100, 0 }, { 100, 150, 60, 100, 0 }, { 0, 80, 10, 50, 0 },
    { 0, 40, 0, 8, 1 } };
  for (int k = 0; k < 4; ++k)
  {
    c[k].ViewportX0 = r[k][0];
    c[k].ViewportX1 = r[k][1];
    c[k].ViewportY0 = r[k][2];
    c[k].ViewportY1 = r[k][3];
    c[k].Ring = r[k][4];
    c[k].WindowWidth = (r[k][1] - r[k][0]) / 10.0;
    c[k].WindowHeight = (r[k][3] - r[k][2]) / 10.0;
  }
  return c;
}

TEST(MCOPCameraTable, CameraAtFindsTheRectangleAndNothingInTheGaps)
{
  const auto c = TwoRowsAndACourtyard();
  EXPECT_EQ(UrbanLensMCOPCameraTable::CameraAt(c, 99.5, 60.0), 0);
  EXPECT_EQ(UrbanLensMCOPCameraTable::CameraAt(c, 100.0, 99.9), 1);
  EXPECT_EQ(UrbanLensMCOPCameraTable::CameraAt(c, 79.9, 10.0), 2);
  EXPECT_EQ(UrbanLensMCOPCameraTable::CameraAt(c, 39.0, 7.5), 3);
  EXPECT_EQ(UrbanLensMCOPCameraTable::CameraAt(c, 20.0, 55.0), -1) << "the gap between the rows";
  EXPECT_EQ(UrbanLensMCOPCameraTable::CameraAt(c, 120.0, 30.0), -1) << "right of a short row";
  EXPECT_EQ(UrbanLensMCOPCameraTable::CameraAt(c, 150.0, 80.0), -1) << "x1 is not in the rectangle";
  // 10 px a metre: pixel (25, 30) of camera 2 is 1.5 m left of and at the height of its centre.
  double x, y, px, py;
  UrbanLensMCOPCameraTable::PixelToWindow(c[2], 25, 30, x, y);
  EXPECT_DOUBLE_EQ(x, -1.5);
  EXPECT_DOUBLE_EQ(y, 0.0);
  UrbanLensMCOPCameraTable::WindowToPixel(c[2], x, y, px, py);
  EXPECT_DOUBLE_EQ(px, 25);
  EXPECT_DOUBLE_EQ(py, 30);
}

TEST(MCOPCameraTable, AlongCrossesRowEndsAndGoesRoundClosedRings)
{
  const auto c = TwoRowsAndACourtyard();
  double px, py;
  // 10 px before the end of row 0, 20 px on: 10 px into row 1, at the same
  // height of the window (half way up: 80 in row 0, 30 in row 1).
  EXPECT_EQ(UrbanLensMCOPCameraTable::Along(c, 1, 140, 80, 20, px, py), 2);
  EXPECT_DOUBLE_EQ(px, 10);
  EXPECT_DOUBLE_EQ(py, 30);
  // Back again.
  EXPECT_EQ(UrbanLensMCOPCameraTable::Along(c, 2, 10, 30, -20, px, py), 1);
  EXPECT_DOUBLE_EQ(px, 140);
  EXPECT_DOUBLE_EQ(py, 80);
  // The outer ring is closed: past its last camera comes its first.
  EXPECT_EQ(UrbanLensMCOPCameraTable::Along(c, 2, 75, 10, 10, px, py), 0);
  EXPECT_DOUBLE_EQ(px, 5);
  EXPECT_DOUBLE_EQ(py, 60);
  // Never into the courtyard; round the courtyard's one camera: 30 + 45 - 40.
  EXPECT_EQ(UrbanLensMCOPCameraTable::Along(c, 3, 30, 4, 45, px, py), 3);
  EXPECT_DOUBLE_EQ(px, 35);
  EXPECT_DOUBLE_EQ(py, 4);
  // Several turns at once (the ring is 230 px long).
  EXPECT_EQ(UrbanLensMCOPCameraTable::Along(c, 0, 5, 70, 3 * 230 + 100, px, py), 1);
  EXPECT_DOUBLE_EQ(px, 105);
  EXPECT_EQ(UrbanLensMCOPCameraTable::Along(c, 7, 5, 70, 1, px, py), -1);
}

TEST(MCOPCameraTable, WrittenTableReadsBackAndNamesAMissingColumn)
{
  UrbanLensMCOPCameraTable::Camera a;
  a.FacadeRow = 4;
  a.Position[0] = 1.5;
  a.WindowWidth = 12;
  a.WindowHeight = 7;
  a.ClipNear = 0.25;
  a.ClipFar = 30;
  a.ViewportX1 = 90;
  UrbanLensMCOPCameraTable::Camera b = a;
  b.FacadeRow = 5;
  b.ViewportX0 = 90;
  b.ViewportX1 = 200;
  vtkSmartPointer<vtkTable> table = UrbanLensMCOPCameraTable::New({ a, b }, 200, 70);
  EXPECT_EQ(vtkIntArray::SafeDownCast(table->GetColumnByName("ViewportX0"))->GetValue(1), 90);
  std::vector<UrbanLensMCOPCameraTable::Camera> back;
  std::string error;
  ASSERT_TRUE(UrbanLensMCOPCameraTable::Read(table, back, error)) << error;
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].FacadeRow, 5);
  EXPECT_EQ(back[1].ViewportX0, 90);
  EXPECT_EQ(back[0].Position[0], 1.5);
  EXPECT_EQ(back[0].ClipNear, 0.25);
  int w = 0, h = 0;
  ASSERT_TRUE(UrbanLensMCOPCameraTable::GetPanoramaSize(table, w, h));
  EXPECT_EQ(w, 200);
  EXPECT_EQ(h, 70);

  table->RemoveColumnByName("ClipFar");
  EXPECT_FALSE(UrbanLensMCOPCameraTable::Read(table, back, error));
  EXPECT_NE(error.find("ClipFar"), std::string::npos) << error;
}

// The shader takes texel 0 = (origin, width), 1 = (right, height), 2 = (up,
// layer), 3 = (raster nx, ny, tolerance): a point 2 m right of and 1 m above
// the origin must come out at (u, v) = (2, 1) by its reading.
TEST(MCOPCameraTable, FacadeFrameIsPackedAsTheShaderReadsIt)
{
  UrbanLensMCOPCameraTable::FacadeFrame frame;
  const double origin[3] = { 10, 20, 3 }, right[3] = { 0.6, 0.8, 0 }, up[3] = { 0, 0, 1 };
  std::copy(origin, origin + 3, frame.Origin);
  std::copy(right, right + 3, frame.Right);
  std::copy(up, up + 3, frame.Up);
  frame.Width = 8;
  frame.Height = 5;
  frame.Layer = 2;
  frame.RasterSize[0] = 16;
  frame.RasterSize[1] = 10;
  frame.Tolerance = 0.03;
  float f[UrbanLensMCOPCameraTable::FacadeFrame::Floats];
  frame.Pack(f);
  const double p[3] = { 10 + 2 * 0.6, 20 + 2 * 0.8, 3 + 1 };
  double u = 0, v = 0;
  for (int k = 0; k < 3; ++k)
  {
    u += (p[k] - f[k]) * f[4 + k];
    v += (p[k] - f[k]) * f[8 + k];
  }
  EXPECT_NEAR(u, 2, 1e-5);
  EXPECT_NEAR(v, 1, 1e-5);
  EXPECT_EQ(f[3], 8.0f);  // f0.w: width
  EXPECT_EQ(f[7], 5.0f);  // f1.w: height
  EXPECT_EQ(f[11], 2.0f); // f2.w: layer
  EXPECT_EQ(f[12], 16.0f);
  EXPECT_EQ(f[13], 10.0f);
  EXPECT_FLOAT_EQ(f[14], 0.03f);
}
