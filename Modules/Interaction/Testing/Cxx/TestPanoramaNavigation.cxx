// SPDX-License-Identifier: BSD-3-Clause
// Overview-as-proxy navigation on a real panorama: orthogonal views from
// clicked pixels, HoverCam across a façade corner, sketched paths,
// measurement, and bookmarks through their file.
#include "vtkBookmarkStore.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkFacadeExtractor.h"
#include "vtkMCOPCameraRig.h"
#include "vtkMCOPPanorama.h"
#include "vtkPanoramaNavigation.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Fixture : public ::testing::Test
{
  vtkNew<vtkCityGMLBuildingReader> Reader;
  vtkNew<vtkFacadeExtractor> Extractor;
  vtkNew<vtkCityGMLTriangulator> Triangulator;
  vtkNew<vtkMCOPCameraRig> Rig;
  vtkNew<vtkMCOPPanorama> Panorama;
  vtkNew<vtkPanoramaNavigation> Nav;

  void SetUp() override
  {
    this->Reader->SetFileName((std::string(URBANLENS_DATA_DIR) + "/CityGML_v2.gml").c_str());
    this->Extractor->SetInputConnection(this->Reader->GetOutputPort());
    this->Triangulator->SetInputConnection(this->Reader->GetOutputPort());
    this->Rig->SetInputConnection(this->Extractor->GetOutputPort(1));
    this->Rig->SetLayoutToStrip(); // the baselines and expectations of one row
    this->Rig->SetMaximumSize(800);
    this->Panorama->SetInputConnection(0, this->Triangulator->GetOutputPort());
    this->Panorama->SetCameraRigConnection(this->Rig->GetOutputPort());
    this->Panorama->Update();
    this->Nav->SetPanorama(this->Panorama->GetOutput(), this->Rig->GetOutput());
  }
  double Cam(const char* col, vtkIdType row, int comp = 0)
  {
    return vtkDataArray::SafeDownCast(this->Rig->GetOutput()->GetColumnByName(col))
      ->GetComponent(row, comp);
  }
};

TEST_F(Fixture, ClickGivesAnOrthogonalViewOfTheGBufferPoint)
{
  int dims[3];
  this->Panorama->GetOutput()->GetDimensions(dims);
  // The middle of the third façade's viewport, at a third of the height.
  const double px = 0.5 * (this->Cam("ViewportX0", 2) + this->Cam("ViewportX1", 2)) + 0.5;
  const double py = dims[1] / 3.0 + 0.5;
  vtkPanoramaNavigation::Pose pose;
  ASSERT_TRUE(this->Nav->OrthogonalView(px, py, pose, 12.0));
  vtkDataArray* pos = this->Panorama->GetOutput()->GetPointData()->GetArray("WorldPosition");
  double expected[3];
  pos->GetTuple(
    static_cast<vtkIdType>(std::floor(py)) * dims[0] + static_cast<vtkIdType>(std::floor(px)),
    expected);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(pose.FocalPoint[k], expected[k], 0.01);
  vtkNew<vtkCamera> camera;
  vtkPanoramaNavigation::Apply(pose, camera);
  double dop[3];
  camera->GetDirectionOfProjection(dop);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(dop[k], this->Cam("Direction", 2, k), 1e-6)
      << "looks along the façade's inward normal";
  EXPECT_NEAR(camera->GetDistance(), 12.0, 1e-6);
}

TEST_F(Fixture, HoverCamKeepsItsDistanceAcrossAFacadeCorner)
{
  int dims[3];
  this->Panorama->GetOutput()->GetDimensions(dims);
  const double corner = this->Cam("ViewportX1", 0); // between façades 0 and 1
  std::vector<double> distances;
  std::vector<int> cameras;
  for (double px = corner - 20; px <= corner + 20; px += 1.0)
  {
    vtkPanoramaNavigation::Pose pose;
    double p[3], n[3];
    int cam;
    if (!this->Nav->Pick(px, dims[1] * 0.3, p, n, &cam) ||
      !this->Nav->OrthogonalView(px, dims[1] * 0.3, pose))
      continue;
    distances.push_back(vtkPanoramaNavigation::Distance3D(pose.Position.data(), p));
    cameras.push_back(cam);
  }
  ASSERT_GT(distances.size(), 30u);
  EXPECT_NE(cameras.front(), cameras.back()) << "the sweep must cross the corner";
  for (double d : distances)
    EXPECT_NEAR(d, this->Nav->GetDistance(), 1e-9);
}

// The share of the view's height between the façade window's top and bottom
// at the picked point, projected with the camera's own composite matrix.
TEST_F(Fixture, HoverCamFramesTheFacadeInTwoThirdsOfTheViewHeight)
{
  EXPECT_NEAR(this->Nav->GetHoverCamFill(), 2.0 / 3.0, 1e-12) << "the default";
  int dims[3];
  this->Panorama->GetOutput()->GetDimensions(dims);
  const double aspect = 1.5;
  for (const double angle : { 30.0, 45.0 })
    for (const double fill : { 2.0 / 3.0, 0.4 })
    {
      this->Nav->SetViewAngle(angle);
      this->Nav->SetHoverCamFill(fill);
      for (vtkIdType c = 0; c < 3; ++c)
      {
        const double px = 0.5 * (this->Cam("ViewportX0", c) + this->Cam("ViewportX1", c)) + 0.5;
        const double py = dims[1] * 0.25 + 0.5; // low on the wall
        double p[3], n[3];
        ASSERT_TRUE(this->Nav->Pick(px, py, p, n));
        vtkPanoramaNavigation::Pose pose;
        ASSERT_TRUE(this->Nav->HoverCamView(px, py, pose));
        vtkNew<vtkCamera> camera;
        vtkPanoramaNavigation::Apply(pose, camera);
        camera->SetViewAngle(angle);
        camera->SetClippingRange(0.1, 1000);
        const double h = this->Cam("WindowHeight", c), zMid = this->Cam("FocalPoint", c, 2);
        double ndc[2];
        for (int e = 0; e < 2; ++e)
        {
          const double world[4] = { p[0], p[1], zMid + (e ? 0.5 : -0.5) * h, 1 };
          double clip[4];
          camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1)->MultiplyPoint(world, clip);
          ndc[e] = clip[1] / clip[3];
        }
        EXPECT_NEAR((ndc[1] - ndc[0]) / 2.0, fill, 1e-3)
          << "camera " << c << ", view angle " << angle;
        EXPECT_NEAR(0.5 * (ndc[0] + ndc[1]), 0.0, 1e-3) << "the window is centred vertically";
        EXPECT_NEAR(camera->GetDistance(), this->Nav->HoverCamDistance(static_cast<int>(c)), 1e-9);
      }
    }
  this->Nav->SetHoverCamFill(5.0);
  EXPECT_EQ(this->Nav->GetHoverCamFill(), 1.0) << "clamped";
  std::ostringstream os;
  this->Nav->Print(os);
  for (const char* setting : { "Distance: ", "HoverCamFill: 1", "ViewAngle: 45" })
    EXPECT_NE(os.str().find(setting), std::string::npos) << setting;
}

TEST_F(Fixture, SketchGivesAPathThroughTheSketchedPoints)
{
  int dims[3];
  this->Panorama->GetOutput()->GetDimensions(dims);
  std::vector<std::array<double, 2>> sketch;
  for (int i = 0; i < 10; ++i)
    sketch.push_back({ { 20.0 + i * (dims[0] - 40.0) / 9, dims[1] * 0.25 } });
  auto path = this->Nav->SketchPath(sketch);
  ASSERT_EQ(path.size(), sketch.size());
  for (std::size_t i = 0; i < path.size(); ++i)
  {
    double p[3], n[3];
    ASSERT_TRUE(this->Nav->Pick(sketch[i][0], sketch[i][1], p, n));
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(path[i].FocalPoint[k], p[k], 1e-9);
  }
}

TEST_F(Fixture, DistanceAndAreaMeasurements)
{
  int dims[3];
  this->Panorama->GetOutput()->GetDimensions(dims);
  // Two pixels of one row of one façade's orthographic camera lie on its
  // plane, as far apart as their pixel distance times the camera's metres
  // per column (its window width over its viewport's columns): an oracle
  // independent of the picking and of the distance.
  const double left = this->Cam("ViewportX0", 0), right = this->Cam("ViewportX1", 0);
  const double column = this->Cam("WindowWidth", 0) / (right - left);
  const double xa = left + 5.5, xb = xa + 30;
  ASSERT_LT(xb, right);
  double a[3], b[3], n[3];
  ASSERT_TRUE(this->Nav->Pick(xa, 10.5, a, n));
  ASSERT_TRUE(this->Nav->Pick(xb, 10.5, b, n));
  EXPECT_NEAR(vtkPanoramaNavigation::Distance3D(a, b), 30 * column, 1e-3);
  const double s = this->Rig->GetOutput()->GetFieldData()->GetArray("PixelSize")->GetTuple1(0);
  // A rectangle inside one façade: its area is its pixel count times the
  // pixel area, i.e. width x height in metres.
  const double x0 = this->Cam("ViewportX0", 0) + 5, y0 = 5;
  const double area = this->Nav->RectangleArea(x0, y0, x0 + 19.99, y0 + 9.99);
  EXPECT_NEAR(area, 20 * 10 * s * s, 1e-9);
}

// PixelOf against the G-buffer's own array: the point of a façade pixel
// gives back that pixel's centre (or a pixel holding the very same point);
// a point 1 m in front of the wall is shown nowhere.
TEST_F(Fixture, PixelOfIsTheReverseOfThePositionArray)
{
  vtkImageData* g = this->Panorama->GetOutput();
  int dims[3];
  g->GetDimensions(dims);
  vtkDataArray* pos = g->GetPointData()->GetArray("WorldPosition");
  vtkDataArray* cam = g->GetPointData()->GetArray("CameraId");
  int checked = 0;
  for (int j = 3; j < dims[1]; j += 37)
    for (int i = 5; i < dims[0]; i += 53)
    {
      const vtkIdType id = static_cast<vtkIdType>(j) * dims[0] + i;
      if (cam->GetTuple1(id) < 0)
        continue;
      double p[3];
      pos->GetTuple(id, p);
      double px, py;
      ASSERT_TRUE(this->Nav->PixelOf(p, px, py));
      const vtkIdType found =
        static_cast<vtkIdType>(std::floor(py)) * dims[0] + static_cast<vtkIdType>(std::floor(px));
      double q[3];
      pos->GetTuple(found, q);
      EXPECT_TRUE(found == id || (q[0] == p[0] && q[1] == p[1] && q[2] == p[2])) << i << " " << j;
      EXPECT_EQ(px - std::floor(px), 0.5);
      ++checked;
      // In front of the wall by 1 m (its camera looks against the normal).
      double n[3];
      vtkDataArray::SafeDownCast(this->Rig->GetOutput()->GetColumnByName("Direction"))
        ->GetTuple(static_cast<vtkIdType>(cam->GetTuple1(id)), n);
      const double off[3] = { p[0] - n[0], p[1] - n[1], p[2] - n[2] };
      EXPECT_FALSE(this->Nav->PixelOf(off, px, py, 0.1)) << i << " " << j;
    }
  EXPECT_GT(checked, 20);
}

TEST(BookmarkStore, RoundTripThroughTheFile)
{
  vtkNew<vtkBookmarkStore> store;
  vtkBookmarkStore::Bookmark a;
  a.Name = "overview";
  a.Position = { { 1.5, -20.25, 7 } };
  a.FocalPoint = { { 0.125, 3, 2 } };
  a.ViewAngle = 42;
  a.OverviewZoom = 2.5;
  a.OverviewCenter = { { 100.5, 30 } };
  a.Building = "BLDG_0003000e002837e8";
  store->Set(a);
  vtkBookmarkStore::Bookmark b = a;
  b.Name = "north façade";
  b.Position = { { 5, 50, 3 } };
  store->Set(b);
  const std::string file = std::string(URBANLENS_TEMP_DIR) + "/bookmarks.json";
  ASSERT_TRUE(store->Save(file)) << store->GetErrorMessage();
  vtkNew<vtkBookmarkStore> loaded;
  ASSERT_TRUE(loaded->Load(file)) << loaded->GetErrorMessage();
  ASSERT_EQ(loaded->GetBookmarks().size(), 2u);
  const auto* c = loaded->Find("north façade");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->Position, b.Position);
  EXPECT_EQ(c->FocalPoint, b.FocalPoint);
  EXPECT_EQ(c->ViewAngle, 42);
  EXPECT_EQ(c->OverviewZoom, 2.5);
  EXPECT_EQ(c->OverviewCenter, b.OverviewCenter);
  EXPECT_EQ(c->Building, "BLDG_0003000e002837e8") << "a bookmark knows its building";
  EXPECT_FALSE(loaded->Load(std::string(URBANLENS_DATA_DIR) + "/CityGML_v2.gml"));
  EXPECT_NE(loaded->GetErrorMessage().find("not a bookmark file"), std::string::npos);
  EXPECT_EQ(loaded->GetBookmarks().size(), 2u) << "a failed load keeps what was there";
}

// Renamed and removed bookmarks stay gone through SaveMerged, which
// otherwise keeps every name the file holds (another session's): the file
// is read back by a fresh store, and another session's bookmark survives.
TEST(BookmarkStore, RenameAndRemoveAreLeftOutOfTheMergedFile)
{
  const std::string file = std::string(URBANLENS_TEMP_DIR) + "/bookmarks-edited.json";
  vtkNew<vtkBookmarkStore> store;
  vtkBookmarkStore::Bookmark b;
  for (const char* name : { "roof", "gable", "court" })
  {
    b.Name = name;
    b.Position[0] += 1;
    store->Set(b);
  }
  ASSERT_TRUE(store->Save(file)) << store->GetErrorMessage();
  // Another session adds to the file meanwhile.
  vtkNew<vtkBookmarkStore> other;
  ASSERT_TRUE(other->Load(file));
  b.Name = "theirs";
  other->Set(b);
  ASSERT_TRUE(other->Save(file));

  EXPECT_FALSE(store->Rename("nothing", "x"));
  EXPECT_FALSE(store->Rename("roof", "gable")) << "a name in use";
  EXPECT_FALSE(store->Rename("roof", "")) << "no name";
  const double gablePosition = store->Find("gable")->Position[0];
  ASSERT_TRUE(store->Rename("gable", "west gable"));
  EXPECT_EQ(store->GetBookmarks()[1].Name, "west gable") << "in its place";
  EXPECT_EQ(store->Find("gable"), nullptr);
  ASSERT_TRUE(store->Remove("court"));
  EXPECT_FALSE(store->Remove("court"));
  ASSERT_TRUE(store->SaveMerged(file)) << store->GetErrorMessage();

  vtkNew<vtkBookmarkStore> reloaded;
  ASSERT_TRUE(reloaded->Load(file)) << reloaded->GetErrorMessage();
  std::set<std::string> names;
  for (const auto& m : reloaded->GetBookmarks())
    names.insert(m.Name);
  EXPECT_EQ(names, (std::set<std::string>{ "roof", "west gable", "theirs" }));
  ASSERT_NE(reloaded->Find("west gable"), nullptr);
  EXPECT_EQ(reloaded->Find("west gable")->Position[0], gablePosition) << "the same view, renamed";

  // A name used again after its removal is saved again.
  b.Name = "court";
  store->Set(b);
  ASSERT_TRUE(store->SaveMerged(file));
  ASSERT_TRUE(reloaded->Load(file));
  EXPECT_NE(reloaded->Find("court"), nullptr);
  std::ostringstream os;
  store->Print(os);
  EXPECT_NE(os.str().find("west gable"), std::string::npos) << os.str();
}
}

// HoverCam along the footprint of a building laid out in rows, with a
// courtyard: gliding on from the last façade of a row lands on the first
// façade of the next row, and from the courtyard's last façade on its
// first; each pose looks at what that façade's camera saw there.
TEST(Glide, CrossesRowEndsAndGoesRoundTheCourtyard)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(
    (std::string(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml").c_str());
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkCityGMLTriangulator> triangulator;
  triangulator->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkMCOPCameraRig> rig;
  rig->SetInputConnection(extractor->GetOutputPort(1));
  rig->SetLayoutToRows();
  rig->SetMaximumSize(900);
  extractor->Update();
  vtkTable* bt = extractor->GetBuildingTable();
  for (vtkIdType b = 0; b < bt->GetNumberOfRows(); ++b)
    if (bt->GetValueByName(b, "BuildingId").ToString() ==
      "DEB_LOD2_UUID_c35a998b-a396-4642-86bf-b64e3dbf4b5b")
      rig->SetBuildingIndex(static_cast<int>(b));
  vtkNew<vtkMCOPPanorama> panorama;
  panorama->SetInputConnection(0, triangulator->GetOutputPort());
  panorama->SetCameraRigConnection(rig->GetOutputPort());
  panorama->Update();
  vtkNew<vtkPanoramaNavigation> nav;
  nav->SetPanorama(panorama->GetOutput(), rig->GetOutput());
  vtkTable* t = rig->GetOutput();
  auto cam = [t](const char* col, vtkIdType row, int comp = 0) {
    return vtkDataArray::SafeDownCast(t->GetColumnByName(col))->GetComponent(row, comp);
  };
  vtkDataArray* ids = panorama->GetOutput()->GetPointData()->GetArray("CameraId");
  int dims[3];
  panorama->GetOutput()->GetDimensions(dims);
  // The cameras that end a row, and the courtyard's.
  std::vector<vtkIdType> rowEnds, courtyard;
  for (vtkIdType c = 0; c < t->GetNumberOfRows(); ++c)
  {
    if (c + 1 < t->GetNumberOfRows() && cam("LayoutRow", c + 1) != cam("LayoutRow", c) &&
      cam("Ring", c + 1) == cam("Ring", c))
      rowEnds.push_back(c);
    if (cam("Ring", c) > 0)
      courtyard.push_back(c);
  }
  ASSERT_FALSE(rowEnds.empty()) << "the outer ring wraps";
  ASSERT_GE(courtyard.size(), 4u) << "the building has a courtyard in a row of its own";
  // A pixel low in a camera's window (walls are there, roofs vary above).
  auto low = [&](vtkIdType c) {
    return cam("ViewportY0", c) + 0.2 * (cam("ViewportY1", c) - cam("ViewportY0", c));
  };
  auto check = [&](vtkIdType from, vtkIdType expected) {
    SCOPED_TRACE("from camera " + std::to_string(from));
    const double px = cam("ViewportX1", from) - 1.5, py = low(from);
    double qx, qy;
    vtkPanoramaNavigation::Pose pose;
    bool viewed = false;
    // 4 px on: 2.5 px past this camera's end.
    ASSERT_EQ(nav->Glide(px, py, 4.0, qx, qy, pose, viewed), expected);
    EXPECT_DOUBLE_EQ(qx, cam("ViewportX0", expected) + 2.5);
    EXPECT_NEAR((qy - cam("ViewportY0", expected)) /
        (cam("ViewportY1", expected) - cam("ViewportY0", expected)),
      0.2, 1e-9);
    // What the G-buffer shows there is the expected camera's, and the pose
    // is the orthogonal view of it: along that camera's direction.
    const vtkIdType pixel =
      static_cast<vtkIdType>(std::floor(qy)) * dims[0] + static_cast<vtkIdType>(std::floor(qx));
    if (ids->GetTuple1(pixel) < 0)
      return; // nothing drawn at that spot (a gap in the model)
    ASSERT_TRUE(viewed);
    EXPECT_EQ(ids->GetTuple1(pixel), expected);
    const double d[3] = { pose.FocalPoint[0] - pose.Position[0],
      pose.FocalPoint[1] - pose.Position[1], pose.FocalPoint[2] - pose.Position[2] };
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(d[k] / n, cam("Direction", expected, k), 1e-6);
  };
  for (vtkIdType end : rowEnds)
    check(end, end + 1);
  check(courtyard.back(), courtyard.front());
  // Back from the first camera of the second row to the end of the first.
  double qx, qy;
  vtkPanoramaNavigation::Pose pose;
  bool viewed;
  EXPECT_EQ(nav->Glide(cam("ViewportX0", rowEnds[0] + 1) + 1.0, low(rowEnds[0] + 1), -3.0, qx, qy,
              pose, viewed),
    rowEnds[0]);
  EXPECT_DOUBLE_EQ(qx, cam("ViewportX1", rowEnds[0]) - 2.0);
  // In a gap between rows there is no camera to glide from.
  EXPECT_EQ(nav->Glide(10, cam("ViewportY0", 0) - 2, 4.0, qx, qy, pose, viewed), -1);
}
