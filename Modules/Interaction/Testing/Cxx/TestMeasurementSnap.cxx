// SPDX-License-Identifier: BSD-3-Clause
// vtkMeasurementSnap on polygons built here, with the expected points known
// by construction: a 10 x 6 m wall (polygon 0) with a window hole (a second
// ring of polygon 0), and a second wall (polygon 1) beside it.
#include "vtkMeasurementSnap.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace
{
vtkSmartPointer<vtkPolyData> Walls()
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdTypeArray> index;
  index->SetName("PolygonIndex");
  auto ring = [&](std::initializer_list<std::array<double, 3>> corners, vtkIdType polygon) {
    std::vector<vtkIdType> ids;
    for (const auto& c : corners)
      ids.push_back(pts->InsertNextPoint(c.data()));
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    index->InsertNextValue(polygon);
  };
  // The wall in the plane y = 0, x in [0, 10], z in [0, 6].
  ring({ { { 0, 0, 0 } }, { { 10, 0, 0 } }, { { 10, 0, 6 } }, { { 0, 0, 6 } } }, 0);
  // Its window: x in [4, 6], z in [2, 4].
  ring({ { { 4, 0, 2 } }, { { 4, 0, 4 } }, { { 6, 0, 4 } }, { { 6, 0, 2 } } }, 0);
  // Another wall, x = 10.3 (a vertex 0.3 m from the first wall's corner).
  ring({ { { 10.3, 0, 0 } }, { { 10.3, 5, 0 } }, { { 10.3, 5, 6 } }, { { 10.3, 0, 6 } } }, 1);
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  pd->GetCellData()->AddArray(index);
  return pd;
}
}

TEST(MeasurementSnap, VertexThenEdgeWithinTheToleranceOfTheClickedPolygonOnly)
{
  auto walls = Walls();
  vtkNew<vtkMeasurementSnap> snap;
  snap->SetPolygons(walls);
  snap->SetTolerance(0.5);
  double out[3];
  // 0.3 m from the corner (10, 0, 6), 0.3 m from the other wall's (10.3, 0, 6): its own corner.
  const double nearCorner[3] = { 9.8, 0, 5.8 };
  EXPECT_EQ(snap->Snap(0, nearCorner, out), vtkMeasurementSnap::Vertex);
  EXPECT_EQ(out[0], 10.0);
  EXPECT_EQ(out[1], 0.0);
  EXPECT_EQ(out[2], 6.0);
  // The window's corner (a hole's vertex) counts as the polygon's.
  const double nearWindow[3] = { 4.2, 0, 3.9 };
  EXPECT_EQ(snap->Snap(0, nearWindow, out), vtkMeasurementSnap::Vertex);
  EXPECT_EQ(out[0], 4.0);
  EXPECT_EQ(out[2], 4.0);
  // No vertex within 0.5 m, the bottom edge 0.2 m below: onto it, straight down.
  const double nearEdge[3] = { 2.5, 0, 0.2 };
  EXPECT_EQ(snap->Snap(0, nearEdge, out), vtkMeasurementSnap::Edge);
  EXPECT_EQ(out[0], 2.5);
  EXPECT_EQ(out[1], 0.0);
  EXPECT_EQ(out[2], 0.0);
  // The window's left edge, 0.3 m to its left.
  const double nearWindowEdge[3] = { 3.7, 0, 3.0 };
  EXPECT_EQ(snap->Snap(0, nearWindowEdge, out), vtkMeasurementSnap::Edge);
  EXPECT_NEAR(out[0], 4.0, 1e-12);
  EXPECT_NEAR(out[2], 3.0, 1e-12);
  // Edges off: the point stays.
  snap->SnapToEdgesOff();
  EXPECT_EQ(snap->Snap(0, nearEdge, out), vtkMeasurementSnap::None);
  EXPECT_EQ(out[2], 0.2);
  snap->SnapToEdgesOn();
  // Nothing within the tolerance: the point itself.
  const double middle[3] = { 2.0, 0, 1.0 };
  EXPECT_EQ(snap->Snap(0, middle, out), vtkMeasurementSnap::None);
  EXPECT_EQ(out[0], 2.0);
  EXPECT_EQ(out[2], 1.0);
  // Only the clicked polygon's vertices: from (10.2, 0, 5.9) the other
  // wall's corner is nearer (0.14 m) than this one's (0.22 m).
  const double between[3] = { 10.2, 0, 5.9 };
  EXPECT_EQ(snap->Snap(0, between, out), vtkMeasurementSnap::Vertex);
  EXPECT_EQ(out[0], 10.0);
  EXPECT_EQ(snap->Snap(1, between, out), vtkMeasurementSnap::Vertex);
  double stored[3];
  walls->GetPoint(11, stored); // (10.3, 0, 6) as the points hold it (floats)
  EXPECT_EQ(out[0], stored[0]) << "the ring's point bit for bit";
  EXPECT_EQ(out[2], stored[2]);
  // Tolerance 0 (clamped from below): off.
  snap->SetTolerance(-1);
  EXPECT_EQ(snap->GetTolerance(), 0.0);
  EXPECT_EQ(snap->Snap(0, nearCorner, out), vtkMeasurementSnap::None);
  std::ostringstream printed;
  snap->Print(printed);
  EXPECT_NE(printed.str().find("Tolerance: 0"), std::string::npos);
  EXPECT_NE(printed.str().find("SnapToEdges: On"), std::string::npos);
}

// Metres per pixel: 10 m in front of a 90° camera, 2 tan 45° x 10 m over
// 100 pixels; a parallel camera of scale 5 shows 10 m over the height.
TEST(MeasurementSnap, MetresPerPixelOfBothProjections)
{
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, -10, 0);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewAngle(90);
  const double p[3] = { 3, 0, 2 }; // off-axis: the depth counts, not the distance
  EXPECT_NEAR(vtkMeasurementSnap::MetresPerPixel(camera, p, 100), 0.2, 1e-12);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(5);
  EXPECT_NEAR(vtkMeasurementSnap::MetresPerPixel(camera, p, 200), 0.05, 1e-12);
  EXPECT_EQ(vtkMeasurementSnap::MetresPerPixel(camera, p, 0), 0.0);
}
