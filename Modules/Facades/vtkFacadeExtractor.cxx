// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFacadeExtractor.h"

#include "FacadePieces.h"
#include "FootprintPolygons.h"
#include "NamedArrays.h"
#include "PolygonTriangulation.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVector.h"
#include "vtkVectorOperators.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <unordered_map>

vtkStandardNewMacro(vtkFacadeExtractor);

namespace
{
// Surface type codes as written by vtkCityGMLBuildingReader.
enum
{
  Wall = 1,
  Roof = 2,
  Ground = 3,
  Closure = 4
};

using urbanlens::Point2;
using urbanlens::Ring2;
using urbanlens::facades::MakePiece;
using urbanlens::facades::MaxPlaneDistance;
using urbanlens::facades::NormalGrid;
using urbanlens::facades::Piece;
using urbanlens::facades::Vec3;

struct Facade
{
  std::vector<const Piece*> Pieces;
  std::string WallId;
  Vec3 Normal, Right, Up, Centre;
  double Width = 0, Height = 0, Bottom = 0, Top = 0, Planarity = 0, Area = 0;
  Point2 Base0, Base1; // base segment, left to right seen from outside
  int Ring = 0;
  bool OnFootprint = true;
  double ArcStart = 0, ArcEnd = 0, ArcMid = 0;
};

// A closed ring with cumulative arc lengths, for projecting points onto it.
struct ArcRing
{
  Ring2 P;
  std::vector<double> S; // S[i] = arc length at P[i]; S[n] = perimeter
  double Length() const { return S.back(); }

  explicit ArcRing(Ring2 ring)
    : P(std::move(ring))
  {
    S.push_back(0);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
      const Point2& a = P[i];
      const Point2& b = P[(i + 1) % P.size()];
      S.push_back(S.back() + std::hypot(b[0] - a[0], b[1] - a[1]));
    }
  }

  // Closest point: returns distance, sets arc length and unit tangent.
  double Project(const Point2& q, double& arc, Point2& tangent) const
  {
    double best = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
      const Point2& a = P[i];
      const Point2& b = P[(i + 1) % P.size()];
      const double dx = b[0] - a[0], dy = b[1] - a[1];
      const double l2 = dx * dx + dy * dy;
      if (l2 <= 0)
        continue;
      double t = ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / l2;
      t = std::min(1.0, std::max(0.0, t));
      const double d = std::hypot(a[0] + t * dx - q[0], a[1] + t * dy - q[1]);
      if (d < best)
      {
        best = d;
        arc = S[i] + t * (S[i + 1] - S[i]);
        const double l = std::sqrt(l2);
        tangent = { dx / l, dy / l };
      }
    }
    return best;
  }
};

// Rotate a ring so that it starts at its south-west-most vertex (min x + y).
void StartAtSouthWest(Ring2& r)
{
  auto it = std::min_element(
    r.begin(), r.end(), [](const Point2& a, const Point2& b) { return a[0] + a[1] < b[0] + b[1]; });
  std::rotate(r.begin(), it, r.end());
}

// Chain wall base segments into closed loops; returns the loop of largest
// area, or an empty ring when no loop closes.
Ring2 ChainSegments(const std::vector<std::pair<Point2, Point2>>& segs, double tol)
{
  std::vector<Point2> nodes;
  auto node = [&](const Point2& p) {
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (std::hypot(nodes[i][0] - p[0], nodes[i][1] - p[1]) <= tol)
        return static_cast<int>(i);
    nodes.push_back(p);
    return static_cast<int>(nodes.size() - 1);
  };
  std::vector<std::array<int, 2>> edges;
  for (const auto& s : segs)
  {
    int a = node(s.first), b = node(s.second);
    if (a != b)
      edges.push_back({ a, b });
  }
  std::vector<std::vector<int>> incident(nodes.size());
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    incident[edges[e][0]].push_back(static_cast<int>(e));
    incident[edges[e][1]].push_back(static_cast<int>(e));
  }
  std::vector<bool> used(edges.size(), false);
  Ring2 best;
  double bestArea = 0;
  for (std::size_t e0 = 0; e0 < edges.size(); ++e0)
  {
    if (used[e0])
      continue;
    std::vector<int> loop = { edges[e0][0] };
    used[e0] = true;
    int current = edges[e0][1];
    bool closed = false;
    while (true)
    {
      if (current == loop.front())
      {
        closed = true;
        break;
      }
      loop.push_back(current);
      int next = -1;
      for (int e : incident[current])
        if (!used[e])
        {
          next = e;
          break;
        }
      if (next < 0)
        break;
      used[next] = true;
      current = edges[next][0] == current ? edges[next][1] : edges[next][0];
    }
    if (closed && loop.size() >= 3)
    {
      Ring2 r;
      for (int i : loop)
        r.push_back(nodes[i]);
      const double a = std::fabs(urbanlens::SignedArea(r));
      if (a > bestArea)
      {
        bestArea = a;
        best = r;
      }
    }
  }
  return best;
}
}

vtkFacadeExtractor::vtkFacadeExtractor()
{
  this->SetNumberOfOutputPorts(4);
}

int vtkFacadeExtractor::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1 || port == 3)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

vtkTable* vtkFacadeExtractor::GetFacadeTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

vtkPolyData* vtkFacadeExtractor::GetFootprints()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(2));
}

vtkTable* vtkFacadeExtractor::GetBuildingTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(3));
}

namespace
{
// The settings the steps below need, as RequestData reads them.
struct Settings
{
  double PlanarityTolerance, CosAngleTolerance, FootprintTolerance, SnapGrid, GroundSnapDistance,
    MinimumCourtyardWidth, MinimumWidth, MinimumArea;
  vtkIdType LargePolygonPoints;
};

// Ear clipping's limit for big polygons whose edges cross (as the triangulator's).
constexpr vtkIdType EarClippingPoints = 10000;

// Step 1: what one building's cells give: its surfaces by type, its
// heights, its ground polygons (by PolygonIndex) and its walls' outer rings
// (walls in the order first seen).
struct BuildingCells
{
  std::set<std::string> Surfaces[5];
  double ZMin = std::numeric_limits<double>::max(), ZMax = -std::numeric_limits<double>::max();
  double GroundZ = std::numeric_limits<double>::max();
  std::map<vtkIdType, urbanlens::PolygonWithHoles2> Grounds;
  std::vector<std::string> WallOrder;
  std::map<std::string, std::vector<vtkIdType>> WallCells;
};

BuildingCells GatherBuilding(vtkPolyData* input, const std::vector<vtkIdType>& cells,
  vtkUnsignedCharArray* types, vtkStringArray* surfaceIds, vtkIntArray* ringIndex)
{
  BuildingCells bc;
  auto* polygonIndex = vtkIdTypeArray::SafeDownCast(input->GetCellData()->GetArray("PolygonIndex"));
  for (vtkIdType c : cells)
  {
    const int t = types->GetValue(c);
    if (t >= Wall && t <= Closure)
      bc.Surfaces[t].insert(surfaceIds->GetValue(c));
    vtkIdType npts;
    const vtkIdType* ids;
    input->GetCellPoints(c, npts, ids);
    Ring2 ring;
    for (vtkIdType i = 0; i < npts; ++i)
    {
      double p[3];
      input->GetPoint(ids[i], p);
      bc.ZMin = std::min(bc.ZMin, p[2]);
      bc.ZMax = std::max(bc.ZMax, p[2]);
      ring.push_back({ p[0], p[1] });
      if (t == Ground)
        bc.GroundZ = std::min(bc.GroundZ, p[2]);
    }
    if (t == Ground)
    {
      const vtkIdType key = polygonIndex ? polygonIndex->GetValue(c) : c;
      if (ringIndex->GetValue(c) == 0)
        bc.Grounds[key].Outer = ring;
      else
        bc.Grounds[key].Holes.push_back(ring);
    }
    else if (t == Wall && ringIndex->GetValue(c) == 0)
    {
      const std::string& sid = surfaceIds->GetValue(c);
      auto it = bc.WallCells.find(sid);
      if (it == bc.WallCells.end())
      {
        bc.WallOrder.push_back(sid);
        bc.WallCells[sid].push_back(c);
      }
      else
      {
        it->second.push_back(c);
      }
    }
  }
  if (bc.GroundZ == std::numeric_limits<double>::max())
    bc.GroundZ = bc.ZMin;
  return bc;
}

// Step 2: each wall's polygons as planar pieces; a polygon that is not
// planar is triangulated and its triangles find their planes.
void SplitWallsIntoPlanarPieces(vtkObject* self, const std::string& bid, vtkPolyData* input,
  const BuildingCells& bc, const Settings& set, std::vector<Piece>& pieces,
  std::vector<std::vector<std::size_t>>& piecesOfWall)
{
  std::vector<std::array<vtkIdType, 3>> big;
  for (const std::string& sid : bc.WallOrder)
  {
    piecesOfWall.emplace_back();
    for (vtkIdType c : bc.WallCells.at(sid))
    {
      vtkIdType npts;
      const vtkIdType* ids;
      input->GetCellPoints(c, npts, ids);
      std::vector<Vec3> pts(npts);
      for (vtkIdType i = 0; i < npts; ++i)
        input->GetPoint(ids[i], pts[i].GetData());
      Piece whole;
      if (!MakePiece(pts, sid, whole))
        continue;
      if (MaxPlaneDistance(whole.Points, whole.Normal, whole.Centroid) <= set.PlanarityTolerance)
      {
        pieces.push_back(std::move(whole));
        piecesOfWall.back().push_back(pieces.size() - 1);
        continue;
      }
      if (npts > set.LargePolygonPoints)
      {
        // Ear clipping is quadratic: a bent wall of 100 000 points took minutes.
        big.clear();
        if (urbanlens::TriangulateLargePolygon(input->GetPoints(),
              { std::vector<vtkIdType>(ids, ids + npts) }, whole.Normal.GetData(), big))
        {
          for (const auto& t : big)
          {
            Piece tri;
            Vec3 corner[3];
            for (int k = 0; k < 3; ++k)
              input->GetPoint(t[k], corner[k].GetData());
            if (MakePiece({ corner[0], corner[1], corner[2] }, sid, tri))
            {
              pieces.push_back(std::move(tri));
              piecesOfWall.back().push_back(pieces.size() - 1);
            }
          }
          continue;
        }
        if (npts > EarClippingPoints)
        {
          vtkWarningWithObjectMacro(
            self, << "building " << bid << ": wall " << sid << ": a polygon of " << npts
                  << " points whose edges cross is left out of its façades");
          continue;
        }
      }
      vtkNew<vtkPolygon> poly;
      poly->GetPoints()->SetNumberOfPoints(npts);
      poly->GetPointIds()->SetNumberOfIds(npts);
      for (vtkIdType i = 0; i < npts; ++i)
      {
        poly->GetPoints()->SetPoint(i, pts[i].GetData());
        poly->GetPointIds()->SetId(i, i);
      }
      vtkNew<vtkIdList> tris;
      poly->Triangulate(tris);
      for (vtkIdType k = 0; k + 2 < tris->GetNumberOfIds(); k += 3)
      {
        Piece tri;
        if (MakePiece(
              { pts[tris->GetId(k)], pts[tris->GetId(k + 1)], pts[tris->GetId(k + 2)] }, sid, tri))
        {
          pieces.push_back(std::move(tri));
          piecesOfWall.back().push_back(pieces.size() - 1);
        }
      }
    }
  }
}

// Step 3: the pieces of each wall grouped into planes (largest first), each
// plane a façade with its frame, extent and planarity; too narrow or too
// small ones are left out.
std::vector<Facade> GroupPiecesIntoFacades(const std::vector<Piece>& pieces,
  const std::vector<std::vector<std::size_t>>& piecesOfWall,
  const std::vector<std::string>& wallOrder, const Settings& set)
{
  std::vector<Facade> facades;
  for (std::size_t w = 0; w < wallOrder.size(); ++w)
  {
    std::vector<std::size_t> order = piecesOfWall[w];
    std::stable_sort(order.begin(), order.end(),
      [&](std::size_t a, std::size_t c) { return pieces[a].Area > pieces[c].Area; });
    struct Cluster
    {
      Vec3 Normal;
      Vec3 Point;
      std::vector<const Piece*> Members;
    };
    std::vector<Cluster> clusters;
    NormalGrid grid(set.CosAngleTolerance);
    std::vector<std::size_t> near;
    for (std::size_t idx : order)
    {
      const Piece& p = pieces[idx];
      // The first cluster (in the order made) that takes the piece; only
      // those with a normal near the piece's can.
      std::size_t home = clusters.size();
      grid.Near(p.Normal, near);
      for (std::size_t k : near)
      {
        const Cluster& cl = clusters[k];
        if (k < home && cl.Normal.Dot(p.Normal) >= set.CosAngleTolerance &&
          MaxPlaneDistance(p.Points, cl.Normal, cl.Point) <= set.PlanarityTolerance)
          home = k;
      }
      if (home == clusters.size())
      {
        clusters.push_back({ p.Normal, p.Centroid, {} });
        grid.Add(p.Normal, home);
      }
      clusters[home].Members.push_back(&p);
    }
    for (Cluster& cl : clusters)
    {
      Facade f;
      f.WallId = wallOrder[w];
      f.Pieces = cl.Members;
      Vec3 n = { 0, 0, 0 }, c = { 0, 0, 0 };
      for (const Piece* p : cl.Members)
      {
        n = n + p->Normal * p->Area;
        c = c + p->Centroid * p->Area;
        f.Area += p->Area;
      }
      if (f.Area <= 0)
        continue;
      f.Normal = n.Normalized();
      c = c * (1.0 / f.Area);
      const Vec3 right = Vec3(0, 0, 1).Cross(f.Normal);
      f.Right = right.Norm() > 1e-6 ? right.Normalized() : Vec3(1, 0, 0);
      f.Up = f.Normal.Cross(f.Right);
      double a0 = std::numeric_limits<double>::max(), a1 = -a0, b0 = a0, b1 = -a0;
      f.Bottom = a0;
      f.Top = -a0;
      for (const Piece* p : cl.Members)
      {
        for (const Vec3& q : p->Points)
        {
          const Vec3 d = q - c;
          a0 = std::min(a0, d.Dot(f.Right));
          a1 = std::max(a1, d.Dot(f.Right));
          b0 = std::min(b0, d.Dot(f.Up));
          b1 = std::max(b1, d.Dot(f.Up));
          f.Bottom = std::min(f.Bottom, q[2]);
          f.Top = std::max(f.Top, q[2]);
          f.Planarity = std::max(f.Planarity, std::fabs(d.Dot(f.Normal)));
        }
      }
      f.Width = a1 - a0;
      f.Height = b1 - b0;
      f.Centre = c + (f.Right * (0.5 * (a0 + a1)) + f.Up * (0.5 * (b0 + b1)));
      const Vec3 p0 = c + f.Right * a0, p1 = c + f.Right * a1;
      f.Base0 = { p0[0], p0[1] };
      f.Base1 = { p1[0], p1[1] };
      if (f.Width >= set.MinimumWidth && f.Area >= set.MinimumArea)
        facades.push_back(std::move(f));
    }
  }
  return facades;
}

// Step 4: the footprint: the union of the ground polygons or, without
// them, the walls' bases chained into a loop (their convex hull where they
// do not close). Returns whether there is one.
bool BuildFootprint(vtkObject* self, const std::string& bid, const BuildingCells& bc,
  const std::vector<Facade>& facades, const Settings& set, urbanlens::FootprintResult& fp,
  bool& derived)
{
  bool haveFootprint = false;
  derived = false;
  if (!bc.Grounds.empty())
  {
    std::vector<urbanlens::PolygonWithHoles2> polys;
    for (auto& g : bc.Grounds)
      if (!g.second.Outer.empty())
        polys.push_back(g.second);
    haveFootprint = urbanlens::UnionPolygons(
      polys, set.SnapGrid, set.GroundSnapDistance, set.MinimumCourtyardWidth, fp);
    for (const std::string& w : fp.Warnings)
      vtkWarningWithObjectMacro(self, << "building " << bid << ": " << w);
  }
  if (!haveFootprint && !facades.empty())
  {
    derived = true;
    std::vector<std::pair<Point2, Point2>> segs;
    std::vector<Point2> all;
    for (const Facade& f : facades)
    {
      if (std::fabs(f.Normal[2]) < 0.5)
      {
        segs.emplace_back(f.Base0, f.Base1);
        all.push_back(f.Base0);
        all.push_back(f.Base1);
      }
    }
    Ring2 loop = ChainSegments(segs, std::max(0.05, 0.2 * set.FootprintTolerance));
    if (!loop.empty())
    {
      haveFootprint = urbanlens::UnionPolygons(
        { { loop, {} } }, set.SnapGrid, set.GroundSnapDistance, set.MinimumCourtyardWidth, fp);
    }
    if (!haveFootprint && all.size() >= 3)
    {
      vtkWarningWithObjectMacro(
        self, << "building " << bid
              << ": no GroundSurface and the wall bases do not close; the footprint is "
                 "their convex hull");
      haveFootprint = urbanlens::UnionPolygons({ { urbanlens::ConvexHull(all), {} } }, set.SnapGrid,
        set.GroundSnapDistance, set.MinimumCourtyardWidth, fp);
    }
  }
  if (!haveFootprint)
  {
    vtkWarningWithObjectMacro(
      self, << "building " << bid << ": no footprint (no usable ground surface or walls)");
  }
  return haveFootprint;
}

// Step 5: each façade placed on the footprint ring its base runs along,
// turned outward (to the right of the ring), and ordered by ring and arc
// length. The rings are rotated to start at their south-west-most vertex.
void PlaceOnFootprint(
  std::vector<Facade>& facades, urbanlens::FootprintResult& fp, const Settings& set)
{
  std::vector<ArcRing> rings;
  for (Ring2& r : fp.Rings)
  {
    StartAtSouthWest(r);
    rings.emplace_back(r);
  }

  for (Facade& f : facades)
  {
    if (rings.empty())
      break;
    const Point2 mid = { 0.5 * (f.Base0[0] + f.Base1[0]), 0.5 * (f.Base0[1] + f.Base1[1]) };
    double best = std::numeric_limits<double>::max();
    Point2 tangent = { 1, 0 };
    // The ring that the whole base lies along: smallest largest distance
    // of the base's two ends and midpoint.
    for (std::size_t r = 0; r < rings.size(); ++r)
    {
      double arc, a0, a1;
      Point2 t, t0, t1;
      const double d = std::max(rings[r].Project(mid, arc, t),
        std::max(rings[r].Project(f.Base0, a0, t0), rings[r].Project(f.Base1, a1, t1)));
      if (d < best - 1e-9)
      {
        best = d;
        f.Ring = static_cast<int>(r);
        f.ArcMid = arc;
        tangent = t;
      }
    }
    const double along = f.Right[0] * tangent[0] + f.Right[1] * tangent[1];
    if (along < 0)
    {
      // The polygon was written inward: outward is to the right of the ring.
      f.Normal = f.Normal * -1.0;
      f.Right = f.Right * -1.0;
      std::swap(f.Base0, f.Base1);
    }
    // On the footprint: the whole base close to the ring and running along
    // it (a wall between two parts can end near a ring without following it).
    f.OnFootprint = best <= set.FootprintTolerance && std::fabs(along) >= 0.9;
    Point2 t;
    rings[f.Ring].Project(f.Base0, f.ArcStart, t);
    rings[f.Ring].Project(f.Base1, f.ArcEnd, t);
  }
  std::stable_sort(facades.begin(), facades.end(), [](const Facade& a, const Facade& c) {
    if (a.Ring != c.Ring)
      return a.Ring < c.Ring;
    if (std::fabs(a.ArcMid - c.ArcMid) > 1e-6)
      return a.ArcMid < c.ArcMid;
    return a.Bottom < c.Bottom;
  });
}

// Step 6: the four outputs, filled a building at a time.
struct Outputs
{
  vtkNew<vtkPoints> gPoints;
  vtkNew<vtkCellArray> gPolys;
  vtkNew<vtkIntArray> gFacadeId, gFacadeIndex, gBuilding;
  vtkNew<vtkStringArray> gSurface;

  vtkSmartPointer<vtkIntArray> tBuilding = urbanlens::NamedArray<vtkIntArray>("BuildingIndex");
  vtkSmartPointer<vtkStringArray> tBuildingId = urbanlens::NamedArray<vtkStringArray>("BuildingId");
  vtkSmartPointer<vtkIntArray> tIndex = urbanlens::NamedArray<vtkIntArray>("FacadeIndex");
  vtkSmartPointer<vtkIntArray> tRing = urbanlens::NamedArray<vtkIntArray>("Ring");
  vtkSmartPointer<vtkIntArray> tRingKind = urbanlens::NamedArray<vtkIntArray>("RingKind");
  vtkSmartPointer<vtkIntArray> tOn = urbanlens::NamedArray<vtkIntArray>("OnFootprint");
  vtkSmartPointer<vtkStringArray> tWall = urbanlens::NamedArray<vtkStringArray>("WallIds");
  vtkSmartPointer<vtkDoubleArray> tCentre = urbanlens::NamedArray<vtkDoubleArray>("Centre", 3);
  vtkSmartPointer<vtkDoubleArray> tNormal = urbanlens::NamedArray<vtkDoubleArray>("Normal", 3);
  vtkSmartPointer<vtkDoubleArray> tRight = urbanlens::NamedArray<vtkDoubleArray>("Right", 3);
  vtkSmartPointer<vtkDoubleArray> tUp = urbanlens::NamedArray<vtkDoubleArray>("Up", 3);
  vtkSmartPointer<vtkDoubleArray> tWidth = urbanlens::NamedArray<vtkDoubleArray>("Width");
  vtkSmartPointer<vtkDoubleArray> tHeight = urbanlens::NamedArray<vtkDoubleArray>("Height");
  vtkSmartPointer<vtkDoubleArray> tBottom = urbanlens::NamedArray<vtkDoubleArray>("Bottom");
  vtkSmartPointer<vtkDoubleArray> tTop = urbanlens::NamedArray<vtkDoubleArray>("Top");
  vtkSmartPointer<vtkDoubleArray> tArc0 = urbanlens::NamedArray<vtkDoubleArray>("ArcStart");
  vtkSmartPointer<vtkDoubleArray> tArc1 = urbanlens::NamedArray<vtkDoubleArray>("ArcEnd");
  vtkSmartPointer<vtkDoubleArray> tPlanarity = urbanlens::NamedArray<vtkDoubleArray>("Planarity");

  vtkNew<vtkPoints> fPoints;
  vtkNew<vtkCellArray> fPolys;
  vtkSmartPointer<vtkIntArray> fBuilding = urbanlens::NamedArray<vtkIntArray>("BuildingIndex");
  vtkSmartPointer<vtkIntArray> fRing = urbanlens::NamedArray<vtkIntArray>("RingIndex");
  vtkSmartPointer<vtkIntArray> fKind = urbanlens::NamedArray<vtkIntArray>("RingKind");

  vtkSmartPointer<vtkIntArray> bIndex = urbanlens::NamedArray<vtkIntArray>("BuildingIndex");
  vtkSmartPointer<vtkStringArray> bId = urbanlens::NamedArray<vtkStringArray>("BuildingId");
  vtkSmartPointer<vtkIntArray> bWalls = urbanlens::NamedArray<vtkIntArray>("Walls");
  vtkSmartPointer<vtkIntArray> bRoofs = urbanlens::NamedArray<vtkIntArray>("Roofs");
  vtkSmartPointer<vtkIntArray> bGrounds = urbanlens::NamedArray<vtkIntArray>("Grounds");
  vtkSmartPointer<vtkIntArray> bClosures = urbanlens::NamedArray<vtkIntArray>("Closures");
  vtkSmartPointer<vtkIntArray> bFacades = urbanlens::NamedArray<vtkIntArray>("Facades");
  vtkSmartPointer<vtkDoubleArray> bArea = urbanlens::NamedArray<vtkDoubleArray>("FootprintArea");
  vtkSmartPointer<vtkIntArray> bDerived = urbanlens::NamedArray<vtkIntArray>("FootprintDerived");
  vtkSmartPointer<vtkDoubleArray> bGround = urbanlens::NamedArray<vtkDoubleArray>("GroundHeight");
  vtkSmartPointer<vtkDoubleArray> bHeight = urbanlens::NamedArray<vtkDoubleArray>("Height");

  int FacadeRow = 0;

  Outputs()
  {
    gFacadeId->SetName("FacadeId");
    gFacadeIndex->SetName("FacadeIndex");
    gBuilding->SetName("BuildingIndex");
    gSurface->SetName("SurfaceId");
  }

  void AddBuilding(int b, const std::string& bid, const BuildingCells& bc, bool empty,
    const std::vector<Facade>& facades, const urbanlens::FootprintResult& fp, bool haveFootprint,
    bool derived)
  {
    const double groundZ = bc.GroundZ, zmax = bc.ZMax;
    const auto& surfaces = bc.Surfaces;
    int& facadeRow = this->FacadeRow;
    for (std::size_t i = 0; i < facades.size(); ++i)
    {
      const Facade& f = facades[i];
      tBuilding->InsertNextValue(b);
      tBuildingId->InsertNextValue(bid);
      tIndex->InsertNextValue(static_cast<int>(i));
      tRing->InsertNextValue(f.Ring);
      tRingKind->InsertNextValue(
        f.Ring < static_cast<int>(fp.RingKind.size()) ? fp.RingKind[f.Ring] : 0);
      tOn->InsertNextValue(f.OnFootprint ? 1 : 0);
      tWall->InsertNextValue(f.WallId);
      tCentre->InsertNextTuple(f.Centre.GetData());
      tNormal->InsertNextTuple(f.Normal.GetData());
      tRight->InsertNextTuple(f.Right.GetData());
      tUp->InsertNextTuple(f.Up.GetData());
      tWidth->InsertNextValue(f.Width);
      tHeight->InsertNextValue(f.Height);
      tBottom->InsertNextValue(f.Bottom);
      tTop->InsertNextValue(f.Top);
      tArc0->InsertNextValue(f.ArcStart);
      tArc1->InsertNextValue(f.ArcEnd);
      tPlanarity->InsertNextValue(f.Planarity);
      for (const Piece* p : f.Pieces)
      {
        std::vector<vtkIdType> ids;
        for (const Vec3& q : p->Points)
          ids.push_back(gPoints->InsertNextPoint(q.GetData()));
        gPolys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
        gFacadeId->InsertNextValue(facadeRow);
        gFacadeIndex->InsertNextValue(static_cast<int>(i));
        gBuilding->InsertNextValue(b);
        gSurface->InsertNextValue(p->SurfaceId);
      }
      ++facadeRow;
    }
    for (std::size_t r = 0; r < fp.Rings.size(); ++r)
    {
      std::vector<vtkIdType> ids;
      for (const Point2& p : fp.Rings[r])
        ids.push_back(fPoints->InsertNextPoint(p[0], p[1], groundZ));
      fPolys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      fBuilding->InsertNextValue(b);
      fRing->InsertNextValue(static_cast<int>(r));
      fKind->InsertNextValue(fp.RingKind[r]);
    }
    bIndex->InsertNextValue(b);
    bId->InsertNextValue(bid);
    bWalls->InsertNextValue(static_cast<int>(surfaces[Wall].size()));
    bRoofs->InsertNextValue(static_cast<int>(surfaces[Roof].size()));
    bGrounds->InsertNextValue(static_cast<int>(surfaces[Ground].size()));
    bClosures->InsertNextValue(static_cast<int>(surfaces[Closure].size()));
    bFacades->InsertNextValue(static_cast<int>(facades.size()));
    bArea->InsertNextValue(haveFootprint ? fp.Area : 0.0);
    bDerived->InsertNextValue(derived ? 1 : 0);
    bGround->InsertNextValue(empty ? 0.0 : groundZ);
    bHeight->InsertNextValue(empty ? 0.0 : zmax - groundZ);
  }

  void Finish(vtkPolyData* input, vtkPolyData* facadeGeometry, vtkTable* facadeTable,
    vtkPolyData* footprints, vtkTable* buildingTable)
  {
    facadeGeometry->SetPoints(gPoints);
    facadeGeometry->SetPolys(gPolys);
    facadeGeometry->GetCellData()->AddArray(gFacadeId);
    facadeGeometry->GetCellData()->AddArray(gFacadeIndex);
    facadeGeometry->GetCellData()->AddArray(gBuilding);
    facadeGeometry->GetCellData()->AddArray(gSurface);
    facadeGeometry->GetFieldData()->PassData(input->GetFieldData());

    for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ tBuilding, tBuildingId,
           tIndex, tRing, tOn, tWall, tCentre, tNormal, tRight, tUp, tWidth, tHeight, tBottom, tTop,
           tArc0, tArc1, tPlanarity, tRingKind })
      facadeTable->AddColumn(a);
    facadeTable->GetFieldData()->PassData(input->GetFieldData());

    footprints->SetPoints(fPoints);
    footprints->SetPolys(fPolys);
    footprints->GetCellData()->AddArray(fBuilding);
    footprints->GetCellData()->AddArray(fRing);
    footprints->GetCellData()->AddArray(fKind);

    for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ bIndex, bId, bWalls,
           bRoofs, bGrounds, bClosures, bFacades, bArea, bDerived, bGround, bHeight })
      buildingTable->AddColumn(a);
  }
};
}

int vtkFacadeExtractor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkCellData* cd = input->GetCellData();
  auto* types = vtkUnsignedCharArray::SafeDownCast(cd->GetArray("SurfaceType"));
  auto* surfaceIds = vtkStringArray::SafeDownCast(cd->GetAbstractArray("SurfaceId"));
  auto* buildingIndex = vtkIntArray::SafeDownCast(cd->GetArray("BuildingIndex"));
  auto* ringIndex = vtkIntArray::SafeDownCast(cd->GetArray("RingIndex"));
  auto* buildingIds =
    vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("BuildingIds"));
  if (!types || !surfaceIds || !buildingIndex || !ringIndex || !buildingIds)
  {
    vtkErrorMacro(<< "input lacks the CityGML semantics (SurfaceType, SurfaceId, BuildingIndex, "
                     "RingIndex, BuildingIds): connect a vtkCityGMLBuildingReader");
    return 0;
  }
  const int numBuildings = static_cast<int>(buildingIds->GetNumberOfValues());
  std::vector<std::vector<vtkIdType>> cellsOf(numBuildings);
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const int b = buildingIndex->GetValue(c);
    if (b >= 0 && b < numBuildings)
      cellsOf[b].push_back(c);
  }
  const Settings set = { this->PlanarityTolerance,
    std::cos(vtkMath::RadiansFromDegrees(this->AngleTolerance)), this->FootprintTolerance,
    this->SnapGrid, this->GroundSnapDistance, this->MinimumCourtyardWidth, this->MinimumWidth,
    this->MinimumArea, this->LargePolygonPoints };

  Outputs out;
  for (int b = 0; b < numBuildings; ++b)
  {
    this->UpdateProgress(static_cast<double>(b) / numBuildings);
    if (this->GetAbortExecute())
      return 1; // cancelled: the outputs stay empty
    const std::string bid = buildingIds->GetValue(b);
    const BuildingCells bc = GatherBuilding(input, cellsOf[b], types, surfaceIds, ringIndex);
    std::vector<Piece> pieces;
    std::vector<std::vector<std::size_t>> piecesOfWall;
    SplitWallsIntoPlanarPieces(this, bid, input, bc, set, pieces, piecesOfWall);
    std::vector<Facade> facades = GroupPiecesIntoFacades(pieces, piecesOfWall, bc.WallOrder, set);
    urbanlens::FootprintResult fp;
    bool derived = false;
    const bool haveFootprint = BuildFootprint(this, bid, bc, facades, set, fp, derived);
    PlaceOnFootprint(facades, fp, set);
    out.AddBuilding(b, bid, bc, cellsOf[b].empty(), facades, fp, haveFootprint, derived);
  }
  out.Finish(input, vtkPolyData::GetData(outputVector, 0), vtkTable::GetData(outputVector, 1),
    vtkPolyData::GetData(outputVector, 2), vtkTable::GetData(outputVector, 3));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkFacadeExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PlanarityTolerance: " << this->PlanarityTolerance << "\n";
  os << indent << "AngleTolerance: " << this->AngleTolerance << "\n";
  os << indent << "FootprintTolerance: " << this->FootprintTolerance << "\n";
  os << indent << "SnapGrid: " << this->SnapGrid << "\n";
  os << indent << "GroundSnapDistance: " << this->GroundSnapDistance << "\n";
  os << indent << "MinimumCourtyardWidth: " << this->MinimumCourtyardWidth << "\n";
  os << indent << "MinimumWidth: " << this->MinimumWidth << "\n";
  os << indent << "MinimumArea: " << this->MinimumArea << "\n";
  os << indent << "LargePolygonPoints: " << this->LargePolygonPoints << "\n";
}
