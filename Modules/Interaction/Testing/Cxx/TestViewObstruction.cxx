// SPDX-License-Identifier: BSD-3-Clause
// vtkViewObstruction against an independent oracle: a brute-force ray cast
// through a dense grid of the view, against every triangle, recording the
// buildings hit before the focal plane (Find) or before the target
// building (FindOccluders). Hand-built boxes first (the expected set is
// known by construction), then the Berlin block, whose orthogonal façade
// views the app's Navigate flies to and whose buildings it frames whole.
#include "vtkViewObstruction.h"

#include "vtkCameraHabits.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkFacadeExtractor.h"
#include "vtkMCOPCameraRig.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
// Axis-aligned box as 12 triangles, tagged with building id b.
void AddBox(vtkPoints* pts, vtkCellArray* tris, vtkIntArray* ids, const double lo[3],
  const double hi[3], int b)
{
  const vtkIdType o = pts->GetNumberOfPoints();
  for (int k = 0; k < 8; ++k)
    pts->InsertNextPoint(k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2]);
  const int faces[6][4] = { { 0, 1, 3, 2 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 },
    { 0, 2, 6, 4 }, { 1, 3, 7, 5 } };
  for (const auto& f : faces)
  {
    const vtkIdType t0[3] = { o + f[0], o + f[1], o + f[2] },
                    t1[3] = { o + f[0], o + f[2], o + f[3] };
    tris->InsertNextCell(3, t0);
    tris->InsertNextCell(3, t1);
    ids->InsertNextValue(b);
    ids->InsertNextValue(b);
  }
}

// Möller-Trumbore: ray parameter t of the hit, or -1.
double Hit(
  const double o[3], const double d[3], const double a[3], const double b[3], const double c[3])
{
  double e1[3], e2[3], p[3], s[3], q[3];
  for (int k = 0; k < 3; ++k)
  {
    e1[k] = b[k] - a[k];
    e2[k] = c[k] - a[k];
    s[k] = o[k] - a[k];
  }
  vtkMath::Cross(d, e2, p);
  const double det = vtkMath::Dot(e1, p);
  if (std::fabs(det) < 1e-12)
    return -1;
  const double u = vtkMath::Dot(s, p) / det;
  if (u < 0 || u > 1)
    return -1;
  vtkMath::Cross(s, e1, q);
  const double v = vtkMath::Dot(d, q) / det;
  if (v < 0 || u + v > 1)
    return -1;
  return vtkMath::Dot(e2, q) / det;
}

// The oracle: buildings (other than `excluded`) hit by any ray of an n x m
// grid over the perspective view before `far` (depth along the view
// direction); `first` gets the building first hit by the central ray
// (-1: none before the focal plane).
std::set<int> RayCast(vtkPolyData* pd, vtkCamera* cam, double aspect, double margin, int excluded,
  int n, int m, int* first = nullptr)
{
  double eye[3], dop[3], up[3], right[3];
  cam->GetPosition(eye);
  cam->GetDirectionOfProjection(dop);
  cam->GetViewUp(up);
  vtkMath::Cross(dop, up, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, dop, up);
  const double far = cam->GetDistance() - margin;
  const double ty = std::tan(vtkMath::RadiansFromDegrees(cam->GetViewAngle()) / 2),
               tx = ty * aspect;
  vtkDataArray* ids = pd->GetCellData()->GetArray("BuildingIndex");
  std::vector<std::array<double, 9>> tri;
  std::vector<int> owner;
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    pd->GetCellPoints(c, cell);
    if (cell->GetNumberOfIds() != 3)
      continue;
    std::array<double, 9> t;
    for (int v = 0; v < 3; ++v)
      pd->GetPoint(cell->GetId(v), t.data() + 3 * v);
    tri.push_back(t);
    owner.push_back(static_cast<int>(ids->GetTuple1(c)));
  }
  std::set<int> hit;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
    {
      const double x = -1 + (2.0 * i + 1) / n, y = -1 + (2.0 * j + 1) / m;
      double d[3];
      for (int k = 0; k < 3; ++k)
        d[k] = dop[k] + x * tx * right[k] + y * ty * up[k]; // unit depth per unit t
      for (std::size_t t = 0; t < tri.size(); ++t)
      {
        if (owner[t] == excluded || hit.count(owner[t]))
          continue;
        const double h = Hit(eye, d, tri[t].data(), tri[t].data() + 3, tri[t].data() + 6);
        if (h > 0 && h < far)
          hit.insert(owner[t]);
      }
    }
  if (first)
  {
    *first = -1;
    double best = cam->GetDistance() - 1e-3;
    for (std::size_t t = 0; t < tri.size(); ++t)
    {
      const double h = Hit(eye, dop, tri[t].data(), tri[t].data() + 3, tri[t].data() + 6);
      if (h > 0 && h < best)
      {
        best = h;
        *first = owner[t];
      }
    }
  }
  return hit;
}

std::set<int> AsSet(const std::vector<int>& v)
{
  return std::set<int>(v.begin(), v.end());
}
}

TEST(ViewObstruction, HandBuiltBoxes)
{
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> tris;
  vtkNew<vtkIntArray> ids;
  ids->SetName("BuildingIndex");
  // The camera at y = -30 looks north at the target's façade y = 0, x in [-5, 5].
  const double target[2][3] = { { -5, 0, 0 }, { 5, 10, 10 } };
  const double between[2][3] = { { 2, -20, 0 }, { 8, -12, 6 } };   // in front, off centre
  const double beside[2][3] = { { 30, -20, 0 }, { 40, -10, 10 } }; // outside the side planes
  const double behindCam[2][3] = { { -5, -45, 0 }, { 5, -35, 10 } };
  const double flush[2][3] = { { 5, 0, 0 }, { 15, 10, 10 } }; // the next house in the row
  const double sliver[2][3] = { { -20, -3, 4 },
    { -7.5, -1, 5 } }; // reaches 2 m into the view's left side
  AddBox(pts, tris, ids, target[0], target[1], 0);
  AddBox(pts, tris, ids, between[0], between[1], 1);
  AddBox(pts, tris, ids, beside[0], beside[1], 2);
  AddBox(pts, tris, ids, behindCam[0], behindCam[1], 3);
  AddBox(pts, tris, ids, flush[0], flush[1], 4);
  AddBox(pts, tris, ids, sliver[0], sliver[1], 5);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(tris);
  pd->GetCellData()->AddArray(ids);

  vtkNew<vtkCamera> cam;
  cam->SetPosition(0, -30, 5);
  cam->SetFocalPoint(0, 0, 5);
  cam->SetViewUp(0, 0, 1);
  cam->SetViewAngle(30);
  const double aspect = 4.0 / 3.0;

  vtkNew<vtkViewObstruction> finder;
  finder->SetInputData(pd);
  finder->SetExcludedBuilding(0);
  const std::set<int> found = AsSet(finder->Find(cam, aspect));
  EXPECT_EQ(found, (std::set<int>{ 1, 5 }));
  EXPECT_EQ(found, RayCast(pd, cam, aspect, finder->GetMargin(), 0, 200, 150))
    << "the ray-cast oracle agrees";

  // Without exclusion the target's own front wall lies in the margin slab.
  finder->SetExcludedBuilding(-1);
  EXPECT_EQ(AsSet(finder->Find(cam, aspect)), (std::set<int>{ 1, 5 }));
  // A narrow view misses the off-centre blocker and the sliver.
  cam->SetViewAngle(3);
  EXPECT_TRUE(finder->Find(cam, aspect).empty());
  EXPECT_TRUE(RayCast(pd, cam, aspect, 0.5, 0, 200, 150).empty());

  // Parallel projection: the view box 2 x ParallelScale high.
  cam->ParallelProjectionOn();
  cam->SetParallelScale(3); // x in [-4, 4]: reaches the blocker at x >= 2
  EXPECT_EQ(AsSet(finder->Find(cam, aspect)), (std::set<int>{ 1 }));
  cam->SetParallelScale(1.4); // x in [-1.87, 1.87]
  EXPECT_TRUE(finder->Find(cam, aspect).empty());

  std::ostringstream os;
  finder->Print(os);
  for (const char* setting :
    { "BuildingArrayName: BuildingIndex", "ExcludedBuilding: -1", "Margin: 0.5", "Input: " })
    EXPECT_NE(os.str().find(setting), std::string::npos) << setting;
}

// The Berlin block: orthogonal views of each façade of one building from
// the distance of the app's Navigate; the exact finder agrees with the ray
// cast, and once its buildings are taken away no central ray meets a
// neighbour before the façade.
TEST(ViewObstruction, BerlinBlockAgreesWithTheRayCast)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(
    (std::string(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml").c_str());
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkCityGMLTriangulator> triangulator;
  triangulator->SetInputConnection(reader->GetOutputPort());
  triangulator->Update();
  extractor->Update();
  vtkTable* buildings = extractor->GetBuildingTable();
  int index = -1;
  for (vtkIdType r = 0; r < buildings->GetNumberOfRows(); ++r)
    if (buildings->GetValueByName(r, "BuildingId").ToString() == "BLDG_0003000f001c079c")
      index = static_cast<int>(r);
  ASSERT_GE(index, 0);
  vtkNew<vtkMCOPCameraRig> rig;
  rig->SetInputConnection(extractor->GetOutputPort(1));
  rig->SetBuildingIndex(index);
  rig->Update();
  vtkTable* cams = rig->GetOutput();
  vtkDataArray* focal = vtkDataArray::SafeDownCast(cams->GetColumnByName("FocalPoint"));
  vtkDataArray* dir = vtkDataArray::SafeDownCast(cams->GetColumnByName("Direction"));
  ASSERT_GT(cams->GetNumberOfRows(), 3);

  vtkPolyData* all = triangulator->GetOutput();
  vtkNew<vtkViewObstruction> finder;
  finder->SetInputData(all);
  finder->SetExcludedBuilding(index);
  const double aspect = 4.0 / 3.0, distance = 25.0;
  double findMs = 0;
  int blockedBefore = 0, blockedAfter = 0, views = 0, withBlockers = 0, extra = 0;
  for (vtkIdType c = 0; c < cams->GetNumberOfRows(); ++c)
  {
    double f[3], d[3];
    focal->GetTuple(c, f);
    dir->GetTuple(c, d);
    vtkNew<vtkCamera> cam;
    cam->SetFocalPoint(f);
    cam->SetPosition(f[0] - distance * d[0], f[1] - distance * d[1], f[2] - distance * d[2]);
    cam->SetViewUp(0, 0, 1);
    cam->SetViewAngle(30);
    const auto t0 = std::chrono::steady_clock::now();
    const std::set<int> found = AsSet(finder->Find(cam, aspect));
    findMs +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    int first = -1;
    const std::set<int> oracle =
      RayCast(all, cam, aspect, finder->GetMargin(), index, 64, 48, &first);
    ++views;
    withBlockers += !found.empty();
    for (int b : oracle)
      EXPECT_TRUE(found.count(b)) << "camera " << c << ": building " << b
                                  << " is hit by a ray but not found";
    // The grid can step over a sliver the exact clip finds; never more than one per view.
    std::set<int> unseen;
    std::set_difference(found.begin(), found.end(), oracle.begin(), oracle.end(),
      std::inserter(unseen, unseen.end()));
    EXPECT_LE(unseen.size(), 1u) << "camera " << c;
    extra += static_cast<int>(unseen.size());
    const bool blocked = first >= 0 && first != index;
    blockedBefore += blocked;
    blockedAfter += blocked && !found.count(first);
  }
  std::cout << "Berlin BLDG_0003000f001c079c: " << views << " façade views at " << distance
            << " m, " << withBlockers
            << " with neighbours in the view volume, central ray on a neighbour in "
            << blockedBefore << ", after hiding " << blockedAfter
            << "; found beyond the ray grid: " << extra << "; " << findMs / views
            << " ms per Find over " << all->GetNumberOfCells() << " cells\n";
  EXPECT_EQ(blockedAfter, 0);
  EXPECT_GT(blockedBefore, 0) << "the block has façades behind neighbours (the case this is for)";
}

namespace
{
// The oracle for FindOccluders: along each ray of an n x m grid over the
// perspective view, the first hit on building `target`, and every other
// building hit before it by more than `tolerance` (depth along the view
// direction): those that hide a visible part. With `anyPart`, before the
// target's last hit instead: those in front of any of its polygons, also
// one it hides itself. `covered` counts the rays that meet the target.
std::set<int> OccludersByRayCast(vtkPolyData* pd, vtkCamera* cam, double aspect, int target,
  double tolerance, int n, int m, int* covered = nullptr, bool anyPart = false)
{
  double eye[3], dop[3], up[3], right[3];
  cam->GetPosition(eye);
  cam->GetDirectionOfProjection(dop);
  cam->GetViewUp(up);
  vtkMath::Cross(dop, up, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, dop, up);
  const double ty = std::tan(vtkMath::RadiansFromDegrees(cam->GetViewAngle()) / 2),
               tx = ty * aspect;
  vtkDataArray* ids = pd->GetCellData()->GetArray("BuildingIndex");
  std::vector<std::array<double, 9>> mine, others;
  std::vector<int> owner;
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    pd->GetCellPoints(c, cell);
    if (cell->GetNumberOfIds() != 3)
      continue;
    std::array<double, 9> t;
    for (int v = 0; v < 3; ++v)
      pd->GetPoint(cell->GetId(v), t.data() + 3 * v);
    const int b = static_cast<int>(ids->GetTuple1(c));
    if (b == target)
      mine.push_back(t);
    else
    {
      others.push_back(t);
      owner.push_back(b);
    }
  }
  std::set<int> hit;
  int rays = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
    {
      const double x = -1 + (2.0 * i + 1) / n, y = -1 + (2.0 * j + 1) / m;
      double d[3];
      for (int k = 0; k < 3; ++k)
        d[k] = dop[k] + x * tx * right[k] + y * ty * up[k]; // unit depth per unit t
      double own = 1e30, last = -1;
      for (const auto& t : mine)
      {
        const double h = Hit(eye, d, t.data(), t.data() + 3, t.data() + 6);
        if (h > 0)
        {
          own = std::min(own, h);
          last = std::max(last, h);
        }
      }
      if (own >= 1e30)
        continue;
      if (anyPart)
        own = last;
      ++rays;
      for (std::size_t t = 0; t < others.size(); ++t)
      {
        if (hit.count(owner[t]))
          continue;
        const double h = Hit(eye, d, others[t].data(), others[t].data() + 3, others[t].data() + 6);
        if (h > 0 && h < own - tolerance)
          hit.insert(owner[t]);
      }
    }
  if (covered)
    *covered = rays;
  return hit;
}

// The cells of building `b` (or all but it), with only the points they use.
vtkSmartPointer<vtkPolyData> Cells(vtkPolyData* pd, int b, bool others)
{
  vtkDataArray* ids = pd->GetCellData()->GetArray("BuildingIndex");
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> kept;
  kept->SetName("BuildingIndex");
  std::vector<vtkIdType> renumbered(pd->GetNumberOfPoints(), -1);
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
    if ((static_cast<int>(ids->GetTuple1(c)) == b) != others)
    {
      pd->GetCellPoints(c, cell);
      for (vtkIdType i = 0; i < cell->GetNumberOfIds(); ++i)
      {
        vtkIdType& to = renumbered[cell->GetId(i)];
        if (to < 0)
          to = points->InsertNextPoint(pd->GetPoint(cell->GetId(i)));
        cell->SetId(i, to);
      }
      polys->InsertNextCell(cell);
      kept->InsertNextValue(static_cast<int>(ids->GetTuple1(c)));
    }
  out->SetPoints(points);
  out->SetPolys(polys);
  out->GetCellData()->AddArray(kept);
  return out;
}

// The app's start view of `bounds`: from the south-east and above, about four radii away.
void StartView(vtkCamera* cam, const double b[6])
{
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double r = 0.5 *
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  cam->SetFocalPoint(c);
  cam->SetPosition(c[0] + 2.1 * r, c[1] - 2.9 * r, c[2] + 1.8 * r);
  cam->SetViewUp(0, 0, 1);
  cam->SetViewAngle(30);
}
}

// A building framed whole (its centre the focal point): only what hides
// part of it counts, not whatever stands in the view before the focal
// plane (Find's test). Hand-built boxes, against the ray cast.
TEST(ViewObstruction, OccludersOfAFramedBuilding)
{
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> tris;
  vtkNew<vtkIntArray> ids;
  ids->SetName("BuildingIndex");
  const double boxes[][2][3] = {
    { { -5, 0, 0 }, { 5, 10, 10 } },                // 0: the target
    { { 2, -14, 0 }, { 10, -8, 14 } },              // 1: a tower in front of its south-east corner
    { { 11.4, -3.2, 10.6 }, { 13.4, -1.2, 12.6 } }, // 2: in the view, right of the target's image
    { { -5, 14, 0 }, { 5, 22, 6 } },                // 3: lower, behind it
    { { 5, 0, 0 }, { 15, 10, 10 } },                // 4: the next house of the row, a shared wall
    { { 25, -40, 0 }, { 35, -30, 10 } },            // 5: behind the south-east camera
  };
  for (int b = 0; b < 6; ++b)
    AddBox(pts, tris, ids, boxes[b][0], boxes[b][1], b);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(tris);
  pd->GetCellData()->AddArray(ids);
  vtkSmartPointer<vtkPolyData> target = Cells(pd, 0, false), neighbours = Cells(pd, 0, true);

  vtkNew<vtkViewObstruction> finder;
  finder->SetInputData(neighbours);
  const double aspect = 4.0 / 3.0;
  vtkNew<vtkCamera> cam;
  const double bounds[6] = { -5, 5, 0, 10, 0, 10 };
  StartView(cam, bounds);
  // From the south-east the row's next house stands in front of the shared
  // wall and the tower in front of the façade; box 2 is in the view
  // volume before the focal plane (Find names it) but beside the target.
  const std::set<int> se = AsSet(finder->FindOccluders(cam, aspect, target));
  EXPECT_EQ(se, (std::set<int>{ 1, 4 }));
  EXPECT_TRUE(AsSet(finder->Find(cam, aspect)).count(2)) << "in the volume Find tests";
  EXPECT_EQ(se, OccludersByRayCast(pd, cam, aspect, 0, finder->GetDepthTolerance(), 240, 180))
    << "the ray-cast oracle agrees";

  // From the south: the row's façades are flush, the shared wall is seen
  // edge-on; the tower still stands in front.
  cam->SetFocalPoint(0, 5, 5);
  cam->SetPosition(0, -40, 5);
  const std::set<int> south = AsSet(finder->FindOccluders(cam, aspect, target));
  EXPECT_EQ(south, (std::set<int>{ 1 }));
  EXPECT_EQ(south, OccludersByRayCast(pd, cam, aspect, 0, finder->GetDepthTolerance(), 240, 180));
  // Parallel projection: a narrow box of the view misses the tower (x >= 2).
  cam->ParallelProjectionOn();
  cam->SetParallelScale(1.4); // x in [-1.87, 1.87]
  EXPECT_TRUE(finder->FindOccluders(cam, aspect, target).empty());
  cam->SetParallelScale(6); // x in [-8, 8]
  EXPECT_EQ(AsSet(finder->FindOccluders(cam, aspect, target)), (std::set<int>{ 1 }));
  cam->ParallelProjectionOff();

  // The tolerance: a sheet 3 cm in front of a façade (both of no
  // thickness: two faces each) hides nothing at the default 5 cm, and
  // hides it at 1 cm.
  auto sheet = [](double y, double x0, double x1, double z0, double z1, int b) {
    vtkNew<vtkPoints> p;
    vtkNew<vtkCellArray> t;
    vtkNew<vtkIntArray> i;
    i->SetName("BuildingIndex");
    const double lo[3] = { x0, y, z0 }, hi[3] = { x1, y, z1 };
    AddBox(p, t, i, lo, hi, b);
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(p);
    pd->SetPolys(t);
    pd->GetCellData()->AddArray(i);
    return pd;
  };
  vtkSmartPointer<vtkPolyData> facade = sheet(0, -5, 5, 0, 10, 0);
  finder->SetInputData(sheet(-0.03, -2, 2, 2, 6, 7));
  EXPECT_TRUE(finder->FindOccluders(cam, aspect, facade).empty());
  finder->SetDepthTolerance(0.01);
  EXPECT_EQ(finder->FindOccluders(cam, aspect, facade), std::vector<int>{ 7 });
  finder->SetDepthTolerance(-1);
  EXPECT_EQ(finder->GetDepthTolerance(), 0.0) << "clamped";

  std::ostringstream os;
  finder->Print(os);
  EXPECT_NE(os.str().find("DepthTolerance: 0"), std::string::npos) << os.str();
}

// The Berlin block framed as the app frames a building (the start view,
// the four standard views, the top view) for a terraced house and a
// courtyard block: the exact finder names every neighbour the ray cast
// sees in front of the building; what more it names stands in front of a
// part the building hides itself (its courtyard), or is a sliver between
// the rays (at most two a view).
TEST(ViewObstruction, BerlinFramedViewsAgreeWithTheRayCast)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(
    (std::string(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml").c_str());
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkCityGMLTriangulator> triangulator;
  triangulator->SetInputConnection(reader->GetOutputPort());
  triangulator->Update();
  extractor->Update();
  vtkTable* buildings = extractor->GetBuildingTable();
  vtkPolyData* all = triangulator->GetOutput();
  const double aspect = 16.0 / 9.0;
  double findMs = 0;
  int views = 0, withOccluders = 0, extra = 0, selfHidden = 0;
  for (const char* id : { "BLDG_0003000e002837e8", "BLDG_0003000f001c079c" })
  {
    int index = -1;
    for (vtkIdType r = 0; r < buildings->GetNumberOfRows(); ++r)
      if (buildings->GetValueByName(r, "BuildingId").ToString() == id)
        index = static_cast<int>(r);
    ASSERT_GE(index, 0) << id;
    vtkSmartPointer<vtkPolyData> target = Cells(all, index, false);
    vtkNew<vtkViewObstruction> finder;
    finder->SetInputData(Cells(all, index, true));
    double b[6];
    target->GetBounds(b);
    const double standard[][2] = { { 90, 20 }, { 0, 20 }, { 270, 20 }, { 180, 20 }, { 0, 90 } };
    for (int v = -1; v < 5; ++v)
    {
      vtkNew<vtkCamera> cam;
      if (v < 0)
        StartView(cam, b);
      else
        vtkCameraHabits::Frame(cam, b, standard[v][0], standard[v][1], aspect);
      const auto t0 = std::chrono::steady_clock::now();
      const std::set<int> found = AsSet(finder->FindOccluders(cam, aspect, target));
      findMs +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      int covered = 0;
      const std::set<int> oracle =
        OccludersByRayCast(all, cam, aspect, index, finder->GetDepthTolerance(), 96, 54, &covered);
      ASSERT_GT(covered, 50) << id << " view " << v << ": the building is framed";
      ++views;
      withOccluders += !found.empty();
      for (int o : oracle)
        EXPECT_TRUE(found.count(o)) << id << " view " << v << ": building " << o
                                    << " hides part of it along a ray but is not found";
      // What more is found lies in front of a part the building hides
      // itself (the block's courtyard), or is a sliver between the rays.
      const std::set<int> anyPart = OccludersByRayCast(
        all, cam, aspect, index, finder->GetDepthTolerance(), 96, 54, nullptr, true);
      std::set<int> more, unseen;
      std::set_difference(
        found.begin(), found.end(), oracle.begin(), oracle.end(), std::inserter(more, more.end()));
      std::set_difference(more.begin(), more.end(), anyPart.begin(), anyPart.end(),
        std::inserter(unseen, unseen.end()));
      EXPECT_LE(unseen.size(), 2u) << id << " view " << v << ": slivers between the rays";
      extra += static_cast<int>(unseen.size());
      selfHidden += static_cast<int>(more.size() - unseen.size());
    }
  }
  std::cout << "Berlin framed views: " << views << ", " << withOccluders
            << " with neighbours hiding part of the building; found as in front of a part the "
               "building hides itself: "
            << selfHidden << "; beyond the ray grid: " << extra << "; " << findMs / views
            << " ms per FindOccluders over " << all->GetNumberOfCells() << " cells\n";
  EXPECT_GT(withOccluders, 0) << "the block hides its buildings (the case this is for)";
}
