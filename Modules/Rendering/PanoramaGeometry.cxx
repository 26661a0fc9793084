// SPDX-License-Identifier: BSD-3-Clause
#include "PanoramaGeometry.h"
#include "vtkUrbanLensHugePages.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>

namespace urbanlens
{
namespace
{
// Up to MaximumCullingPixels doubles (64 MB), touched afresh by every
// panorama: advised as huge pages.
using DepthBuffer = std::vector<double, HugePageAllocator<double>>;

// Added to a neighbour's depths on the CPU (culling, draw order): beyond
// any camera's reach, as the far half of the GPU's depth range is.
constexpr double NeighbourDepthOffset = 1e6;

// A corner of a triangle being clipped: camera coordinates (right, up,
// depth) and what is interpolated along its edges.
struct ClipVertex
{
  double E[3];
  double P[3];
  double UV[2];
  double Value;
};

// Corner k of `t` as a clip vertex: its position, texture coordinates and value
// (the camera-frame E is the caller's, computed where it is needed).
void SetCorner(ClipVertex& v, const Triangle& t, int k)
{
  for (int a = 0; a < 3; ++a)
    v.P[a] = t.P[k][a];
  v.UV[0] = t.UV[k][0];
  v.UV[1] = t.UV[k][1];
  v.Value = t.Value[k];
}

ClipVertex Lerp(const ClipVertex& a, const ClipVertex& b, double t)
{
  ClipVertex v;
  for (int k = 0; k < 3; ++k)
  {
    v.E[k] = a.E[k] + t * (b.E[k] - a.E[k]);
    v.P[k] = a.P[k] + t * (b.P[k] - a.P[k]);
  }
  for (int k = 0; k < 2; ++k)
    v.UV[k] = a.UV[k] + t * (b.UV[k] - a.UV[k]);
  v.Value = a.Value + t * (b.Value - a.Value);
  return v;
}

// A triangle clipped by up to six planes has at most nine corners.
struct ClipPolygon
{
  ClipVertex V[9];
  int Count = 0;

  // Keeps the part where sign * E[axis] <= bound (Sutherland-Hodgman).
  void Clip(int axis, double sign, double bound)
  {
    ClipVertex out[9];
    int n = 0;
    for (int i = 0; i < this->Count && n < 9; ++i)
    {
      const ClipVertex& a = this->V[i];
      const ClipVertex& b = this->V[(i + 1) % this->Count];
      const double da = sign * a.E[axis] - bound, db = sign * b.E[axis] - bound;
      if (da <= 0)
        out[n++] = a;
      if ((da < 0 && db > 0) || (da > 0 && db < 0))
      {
        // From the same end whichever way the edge runs: the two triangles
        // of a wall share their diagonal, and so must their clipped pieces,
        // to the last bit (no crack for a pixel centre to fall into).
        const bool flip = std::lexicographical_compare(b.E, b.E + 3, a.E, a.E + 3);
        const ClipVertex& p = flip ? b : a;
        const ClipVertex& q = flip ? a : b;
        const double dp = flip ? db : da, dq = flip ? da : db;
        ClipVertex v = Lerp(p, q, dp / (dp - dq));
        v.E[axis] = sign * bound; // exactly on the plane
        if (n < 9)
          out[n++] = v;
      }
    }
    std::copy(out, out + n, this->V);
    this->Count = n;
  }

  // Clips to |right| <= halfW, |up| <= halfH, near <= depth <= far;
  // false when nothing is left.
  bool ClipToBox(double halfW, double halfH, double nearDepth, double farDepth)
  {
    this->Clip(0, 1, halfW);
    this->Clip(0, -1, halfW);
    this->Clip(1, 1, halfH);
    this->Clip(1, -1, halfH);
    this->Clip(2, 1, farDepth);
    this->Clip(2, -1, -nearDepth);
    return this->Count >= 3;
  }

  // Signed area in the camera's (right, up) plane, counter-clockwise positive.
  double Area() const
  {
    double a = 0;
    for (int k = 0; k < this->Count; ++k)
    {
      const ClipVertex& p = this->V[k];
      const ClipVertex& q = this->V[(k + 1) % this->Count];
      a += p.E[0] * q.E[1] - q.E[0] * p.E[1];
    }
    return 0.5 * a;
  }
};

// One triangle clipped to one camera's box: a convex polygon of
// `Count` corners from `First` on.
struct Piece
{
  double Depth; // nearest corner
  double Area;  // signed, in the camera's plane (its sign: the winding on screen)
  std::size_t Triangle, First, Count;
};

// How far (pixels) the GPU may place an edge from where the CPU computes
// it: llvmpipe's 1/256 px snapping plus float32 rounding in the vertex
// shader, which grows with the coordinates (`largest`, metres, against the
// camera's half window) and with the panorama's size; four times that,
// and never under 0.01 px.
double Margin(const Camera& cam, double largest, int width, int height)
{
  constexpr double ulp = 1.2e-7;
  const double x =
    2 * ulp * (3 * largest / cam.HalfW + 2) * 0.5 * (cam.X1 - cam.X0) + ulp * 0.5 * width;
  const double y =
    2 * ulp * (3 * largest / cam.HalfH + 2) * 0.5 * (cam.Y1 - cam.Y0) + ulp * 0.5 * height;
  return std::max(0.01, 1.0 / 256 + 4 * std::max(x, y));
}

// Drops the pieces that cannot show a single pixel of this camera: those
// that cover no pixel centre, and those behind nearer pieces at every
// pixel centre they might cover. Behind every façade stand the building's
// other walls and its neighbours; on llvmpipe each hidden triangle would
// still cost its setup, binning and a depth test per pixel (on the Berlin
// district, nine drawn triangles in ten were hidden).
//
// A small software depth buffer of the camera's viewport decides it, made
// conservative so that the GPU's picture stays the same:
// - a piece sets the depth only at centres it surely covers: inside it by
//   `margin`, far above the GPU's sub-pixel error; or, near the one edge it
//   shares with the next triangle of its polygon (a wall's diagonal), where
//   the two together surely cover it, and then the farther of their depths;
// - a piece is tested at every centre it might cover (within `margin`
//   outside it) and goes only if it is 1 mm behind everywhere (coplanar
//   surfaces keep their draw order), counting each depth with its slope
//   over the margin, and the float rounding of depths, against it.
// Whatever sets a depth is itself kept, since it is nearest there.
//
// With `rowSpans` each row of a piece is split where its edges allow: the
// pixels the exact test would surely find inside (or surely outside) are
// settled by a bound per row and edge, only those near an edge are tested
// one by one. The decisions are those of the test at every pixel, to the
// bit (the bounds keep a safety of a pixel and of the rounding), so the
// stream is the same; without it every pixel of the box is tested (the
// tests' oracle and the benchmark's alternative).
void CullHidden(std::vector<Piece>& pieces, const std::vector<Triangle>& tris,
  const std::vector<ClipVertex>& clipped, const Camera& cam, int panoramaHeight, int panoramaWidth,
  DepthBuffer& depthBuffer, bool rowSpans)
{
  // The camera's own pixel grid: its rectangle of the panorama.
  const int width = cam.X1 - cam.X0, height = cam.Y1 - cam.Y0;
  if (width <= 0 || height <= 0 || pieces.empty())
    return;
  double largest = 0;
  for (const Piece& piece : pieces)
    for (std::size_t k = 0; k < piece.Count; ++k)
      for (int a = 0; a < 3; ++a)
        largest = std::max(largest, std::fabs(clipped[piece.First + k].P[a]));
  const double margin = Margin(cam, largest, panoramaWidth, panoramaHeight);
  if (!(margin < 0.25))
    return; // coordinates too large to be sure of anything: draw it all
  // Depths: 1 mm, plus the float rounding of the vertex shader's depth.
  const double zTolerance = 1e-3 + 8 * 1.2e-7 * (largest + std::fabs(cam.Far));
  const double sx = width / (2 * cam.HalfW), sy = height / (2 * cam.HalfH);
  struct Shape
  {
    int Count;
    double X[9], Y[9];       // corners in pixels
    double A[9], B[9], C[9]; // edge k: A x + B y + C >= 0 inside, in pixels from the edge
    int Neighbour[9];        // the piece across edge k that tiles with this one, or -1
    int NeighbourEdge[9];    // that piece's edge along edge k
    bool Plane;              // false: seen (nearly) edge-on, no depth to trust
    double Z0, Dx, Dy;       // depth at pixel (x, y) = Z0 + Dx x + Dy y
    double Slack;            // how far the GPU's depth may be off: its slope over the margin
    int Box[4];              // pixel range that might be covered
    double Depth(double x, double y) const { return this->Z0 + this->Dx * x + this->Dy * y; }
    double Distance(int k, double x, double y) const
    {
      return this->A[k] * x + this->B[k] * y + this->C[k];
    }
  };
  auto shape = [&](const Piece& piece, Shape& s) {
    s.Count = static_cast<int>(piece.Count);
    for (int k = 0; k < s.Count; ++k)
    {
      const ClipVertex& v = clipped[piece.First + k];
      s.X[k] = (v.E[0] + cam.HalfW) * sx;
      s.Y[k] = (v.E[1] + cam.HalfH) * sy;
      s.Neighbour[k] = s.NeighbourEdge[k] = -1;
    }
    // Pixels scale both axes by positive factors: the winding is the same.
    const double orientation = piece.Area >= 0 ? 1.0 : -1.0;
    for (int k = 0; k < s.Count; ++k)
    {
      const int l = (k + 1) % s.Count;
      const double ex = s.X[l] - s.X[k], ey = s.Y[l] - s.Y[k];
      const double length = std::hypot(ex, ey);
      if (length < 1e-9)
      {
        // A corner twice (clipping through a vertex): no edge.
        s.A[k] = s.B[k] = 0;
        s.C[k] = 1e300;
        continue;
      }
      s.A[k] = -orientation * ey / length;
      s.B[k] = orientation * ex / length;
      s.C[k] = -(s.A[k] * s.X[k] + s.B[k] * s.Y[k]);
    }
    // The plane of the piece's own triangle (a polygon's normal may be off
    // it by a degree or more: non-planar walls), as depth over pixels.
    const Triangle& t = tris[piece.Triangle];
    Vec3 e[3];
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 d = { t.P[k][0] - cam.Pos[0], t.P[k][1] - cam.Pos[1], t.P[k][2] - cam.Pos[2] };
      e[k] = { Dot(d, cam.Right), Dot(d, cam.Up), Dot(d, cam.Dir) };
    }
    const Vec3 n = Cross({ e[1][0] - e[0][0], e[1][1] - e[0][1], e[1][2] - e[0][2] },
      { e[2][0] - e[0][0], e[2][1] - e[0][1], e[2][2] - e[0][2] });
    const double length = std::sqrt(Dot(n, n));
    s.Plane = length > 0 && std::fabs(n[2]) > 1e-6 * length;
    s.Dx = s.Plane ? -n[0] / n[2] / sx : 0;
    s.Dy = s.Plane ? -n[1] / n[2] / sy : 0;
    // A wall seen at a grazing angle changes depth fast across a pixel: the
    // GPU's sub-pixel error there is a depth error too.
    s.Slack = margin * (std::fabs(s.Dx) + std::fabs(s.Dy));
    s.Z0 = e[0][2] - s.Dx * (e[0][0] + cam.HalfW) * sx - s.Dy * (e[0][1] + cam.HalfH) * sy;
    // Behind every own piece, as the shader's depth ranges have it.
    if (cam.IsNeighbour(t.Building))
      s.Z0 += NeighbourDepthOffset;
    double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
    for (int k = 0; k < s.Count; ++k)
    {
      lo[0] = std::min(lo[0], s.X[k]);
      hi[0] = std::max(hi[0], s.X[k]);
      lo[1] = std::min(lo[1], s.Y[k]);
      hi[1] = std::max(hi[1], s.Y[k]);
    }
    // Pixel centres (i + 0.5) within the box grown by the margin, clamped
    // before they become integers.
    auto index = [](double v, int last) {
      return static_cast<int>(std::min<double>(std::max(v, -1.0), last + 1.0));
    };
    s.Box[0] = std::max(0, index(std::ceil(lo[0] - margin - 0.5), width - 1));
    s.Box[1] = std::min(width - 1, index(std::floor(hi[0] + margin - 0.5), width - 1));
    s.Box[2] = std::max(0, index(std::ceil(lo[1] - margin - 0.5), height - 1));
    s.Box[3] = std::min(height - 1, index(std::floor(hi[1] + margin - 0.5), height - 1));
  };
  std::vector<Shape> shapes(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i)
    shape(pieces[i], shapes[i]);

  // The pixels [first, last] of row `cy`, within [lo, hi], at which every
  // edge's distance, as Distance() computes it, is at least `bound`: for
  // sure (`sure`: the range may miss some) or possibly (the range holds all
  // of them). Each edge's distance is linear along the row; its threshold
  // is moved by the rounding of both computations (`eps`) and by a pixel.
  auto rowRange = [&](const Shape& s, double cy, double bound, bool sure, int lo, int hi,
                    int& first, int& last) {
    first = lo;
    last = hi;
    // A row of a few pixels is tested faster than its bounds are found
    // (a city block's hundreds of narrow cameras).
    if (!rowSpans || s.Box[1] - s.Box[0] < 24)
    {
      if (sure)
        last = first - 1; // nothing sure: every pixel to the exact test
      return;
    }
    for (int k = 0; k < s.Count && first <= last; ++k)
    {
      if (s.C[k] == 1e300)
        continue; // no edge: every distance is huge
      const double r = s.B[k] * cy + s.C[k];
      const double eps = 1e-9 * (1 + std::fabs(s.A[k]) * (width + 2) + std::fabs(r));
      const double t = sure ? bound + eps : bound - eps;
      if (s.A[k] == 0)
      {
        // The exact test computes r here, to the bit.
        if (!(r >= t))
          last = first - 1;
        continue;
      }
      // A cx + r >= t, with cx = x + 0.5: a threshold on x.
      const double q =
        std::min<double>(std::max<double>((t - r) / s.A[k] - 0.5, lo - 2.0), hi + 2.0);
      if (s.A[k] > 0)
        first = std::max(first, static_cast<int>(std::ceil(q)) + (sure ? 1 : -1));
      else
        last = std::min(last, static_cast<int>(std::floor(q)) - (sure ? 1 : -1));
    }
  };

  // Walks row `y` of `s` within its box: `exact(x)` at the pixels that may
  // be within `outer` of the piece but not surely within `inner`, `sure(x)`
  // at those surely within `inner`; the others are surely outside. Stops,
  // returning true, as soon as either returns true.
  auto walkRow = [&](const Shape& s, int y, double outer, double inner, auto&& sure, auto&& exact) {
    const double cy = y + 0.5;
    int first, last, sureFirst, sureLast;
    rowRange(s, cy, outer, false, s.Box[0], s.Box[1], first, last);
    rowRange(s, cy, inner, true, first, last, sureFirst, sureLast);
    if (sureFirst > sureLast)
      sureFirst = sureLast = last + 1; // nothing sure: one exact run
    else
      ++sureLast;
    for (int x = first; x < sureFirst; ++x)
      if (exact(x))
        return true;
    for (int x = sureFirst; x < sureLast; ++x)
      if (sure(x))
        return true;
    for (int x = sureLast; x <= last; ++x)
      if (exact(x))
        return true;
    return false;
  };

  // Neighbours that tile: two triangles of one polygon with an edge of the
  // same two corners (to the bit; clipping computes them alike) and on
  // opposite sides of it, their depths meeting there. The GPU then covers
  // every centre near that edge with one of the two. (Not a fold of a
  // non-planar polygon, where both lie on one side.)
  {
    std::vector<std::size_t> order(pieces.size());
    for (std::size_t i = 0; i < order.size(); ++i)
      order[i] = i;
    auto polygon = [&](std::size_t i) { return tris[pieces[i].Triangle].Polygon; };
    std::stable_sort(order.begin(), order.end(),
      [&](std::size_t a, std::size_t b) { return polygon(a) < polygon(b); });
    for (std::size_t g = 0; g < order.size();)
    {
      std::size_t end = g;
      while (end < order.size() && polygon(order[end]) == polygon(order[g]))
        ++end;
      for (std::size_t a = g; a < end; ++a)
        for (std::size_t b = g; b < end; ++b)
        {
          const std::size_t ia = order[a], ib = order[b];
          if (a == b || pieces[ia].Triangle == pieces[ib].Triangle)
            continue;
          Shape& p = shapes[ia];
          const Shape& q = shapes[ib];
          if (!p.Plane || !q.Plane)
            continue;
          for (int k = 0; k < p.Count; ++k)
          {
            const int kn = (k + 1) % p.Count;
            if (p.C[k] == 1e300)
              continue;
            for (int m = 0; m < q.Count; ++m)
            {
              const int mn = (m + 1) % q.Count;
              if (!(q.X[m] == p.X[kn] && q.Y[m] == p.Y[kn] && q.X[mn] == p.X[k] &&
                    q.Y[mn] == p.Y[k]))
                continue;
              bool opposite = true, any = false;
              for (int j = 0; j < q.Count; ++j)
              {
                if (j == m || j == mn)
                  continue;
                const double d = p.Distance(k, q.X[j], q.Y[j]);
                any = any || d < -1e-9;
                opposite = opposite && d < 1e-9;
              }
              const bool meet =
                std::fabs(p.Depth(p.X[k], p.Y[k]) - q.Depth(p.X[k], p.Y[k])) < 1e-4 &&
                std::fabs(p.Depth(p.X[kn], p.Y[kn]) - q.Depth(p.X[kn], p.Y[kn])) < 1e-4;
              if (opposite && any && meet)
              {
                p.Neighbour[k] = static_cast<int>(ib);
                p.NeighbourEdge[k] = m;
              }
            }
          }
        }
      g = end;
    }
  }

  depthBuffer.assign(
    static_cast<std::size_t>(width) * height, std::numeric_limits<double>::infinity());
  for (const Shape& s : shapes)
  {
    if (!s.Plane)
      continue;
    for (int y = s.Box[2]; y <= s.Box[3]; ++y)
    {
      const double cy = y + 0.5;
      double* row = depthBuffer.data() + static_cast<std::size_t>(y) * width;
      // Outside by 1e-12 anywhere: not set. Inside by the margin everywhere: set.
      auto set = [&](int x) {
        row[x] = std::min(row[x], s.Depth(x + 0.5, cy) + s.Slack);
        return false;
      };
      auto exact = [&](int x) {
        const double cx = x + 0.5;
        int near = -1, count = 0;
        bool outside = false;
        for (int k = 0; k < s.Count && !outside; ++k)
        {
          const double d = s.Distance(k, cx, cy);
          outside = d < -1e-12;
          if (d < margin)
          {
            near = k;
            ++count;
          }
        }
        if (outside || count > 1)
          return false;
        double z = s.Depth(cx, cy) + s.Slack;
        if (count == 1)
        {
          // Near one edge: covered only together with the piece across it,
          // if this centre is well inside that one's other edges.
          const int q = s.Neighbour[near];
          if (q < 0)
            return false;
          const Shape& o = shapes[static_cast<std::size_t>(q)];
          bool within = true;
          for (int k = 0; k < o.Count && within; ++k)
            within = k == s.NeighbourEdge[near] || o.Distance(k, cx, cy) >= margin;
          if (!within)
            return false;
          z = std::max(z, o.Depth(cx, cy) + o.Slack);
        }
        row[x] = std::min(row[x], z);
        return false;
      };
      walkRow(s, y, -1e-12, margin, set, exact);
    }
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i)
  {
    const Shape& s = shapes[i];
    bool visible = !s.Plane;
    for (int y = s.Box[2]; y <= s.Box[3] && !visible; ++y)
    {
      const double cy = y + 0.5;
      const double* row = depthBuffer.data() + static_cast<std::size_t>(y) * width;
      auto nearer = [&](int x) { return s.Depth(x + 0.5, cy) - s.Slack < row[x] + zTolerance; };
      auto exact = [&](int x) {
        bool inside = true;
        for (int k = 0; k < s.Count && inside; ++k)
          inside = s.Distance(k, x + 0.5, cy) >= -margin;
        return inside && nearer(x);
      };
      visible = walkRow(s, y, -margin, -margin, nearer, exact);
    }
    if (visible)
      pieces[kept++] = pieces[i];
  }
  pieces.resize(kept);
}

// The triangles near each camera's box. Every camera used to look at every
// triangle: 793 cameras x 10 000 triangles on a city block, most of them
// nowhere near.
class TriangleIndex
{
public:
  explicit TriangleIndex(const std::vector<Triangle>& tris)
  {
    std::vector<Entry> entries;
    entries.reserve(tris.size());
    for (std::size_t i = 0; i < tris.size(); ++i)
    {
      const Triangle& t = tris[i];
      Point lo(t.P[0][0], t.P[0][1], t.P[0][2]), hi = lo;
      for (int k = 1; k < 3; ++k)
      {
        lo.set<0>(std::min<double>(lo.get<0>(), t.P[k][0]));
        lo.set<1>(std::min<double>(lo.get<1>(), t.P[k][1]));
        lo.set<2>(std::min<double>(lo.get<2>(), t.P[k][2]));
        hi.set<0>(std::max<double>(hi.get<0>(), t.P[k][0]));
        hi.set<1>(std::max<double>(hi.get<1>(), t.P[k][1]));
        hi.set<2>(std::max<double>(hi.get<2>(), t.P[k][2]));
      }
      entries.emplace_back(Box(lo, hi), i);
    }
    // Bulk loading (packing): one pass, a better tree than inserting.
    this->Tree = RTree(entries.begin(), entries.end());
  }

  // The indices, ascending, of the triangles whose boxes meet the world
  // box around the camera's box. That box is grown by 1 cm and by the
  // rounding of the camera-frame test, so that every triangle the exact
  // test would keep is among them; the rest the exact test drops anyway.
  void Near(const Camera& cam, std::vector<std::size_t>& out) const
  {
    double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
    for (double r : { -cam.HalfW, cam.HalfW })
      for (double u : { -cam.HalfH, cam.HalfH })
        for (double d : { cam.Near, cam.Far })
          for (int a = 0; a < 3; ++a)
          {
            const double x = cam.Pos[a] + r * cam.Right[a] + u * cam.Up[a] + d * cam.Dir[a];
            lo[a] = std::min(lo[a], x);
            hi[a] = std::max(hi[a], x);
          }
    for (int a = 0; a < 3; ++a)
    {
      const double pad = 1e-2 + 1e-9 * (std::fabs(lo[a]) + std::fabs(hi[a]));
      lo[a] -= pad;
      hi[a] += pad;
    }
    this->Hits.clear();
    this->Tree.query(boost::geometry::index::intersects(
                       Box(Point(lo[0], lo[1], lo[2]), Point(hi[0], hi[1], hi[2]))),
      std::back_inserter(this->Hits));
    out.clear();
    for (const Entry& e : this->Hits)
      out.push_back(e.second);
    // The input order: pieces at equal depth keep their draw order.
    std::sort(out.begin(), out.end());
  }

private:
  using Point = boost::geometry::model::point<double, 3, boost::geometry::cs::cartesian>;
  using Box = boost::geometry::model::box<Point>;
  using Entry = std::pair<Box, std::size_t>;
  using RTree = boost::geometry::index::rtree<Entry, boost::geometry::index::rstar<16>>;
  RTree Tree;
  mutable std::vector<Entry> Hits;
};

Vertex MakeVertex(const Triangle& t, const ClipVertex& c, std::size_t camera, bool neighbour)
{
  Vertex v;
  for (int k = 0; k < 3; ++k)
    v.Position[k] = static_cast<float>(c.P[k]);
  std::copy(t.N, t.N + 3, v.Normal);
  std::copy(t.C, t.C + 4, v.Color);
  v.Camera = static_cast<float>(camera) + (neighbour ? NeighbourCameraMark : 0.0f);
  v.UV[0] = static_cast<float>(c.UV[0]);
  v.UV[1] = static_cast<float>(c.UV[1]);
  v.Layer = t.Layer;
  v.Value = static_cast<float>(c.Value);
  v.Surface = t.Surface;
  return v;
}
}

std::vector<Vertex> AssignToCameras(const std::vector<Triangle>& input,
  const std::vector<Camera>& cameras, int height, Culling culling, bool spatialIndex, bool rowSpans)
{
  // Triangles with a non-finite coordinate or normal cover nothing sure.
  std::vector<Triangle> tris;
  tris.reserve(input.size());
  for (const Triangle& t : input)
  {
    bool finite = std::isfinite(t.N[0]) && std::isfinite(t.N[1]) && std::isfinite(t.N[2]);
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a)
        finite = finite && std::isfinite(t.P[k][a]);
    if (finite)
      tris.push_back(t);
  }
  std::vector<Vertex> vertices;
  vertices.reserve(tris.size() * 3 * 2);
  // Reused from camera to camera.
  std::vector<Piece> pieces;
  std::vector<ClipVertex> clipped;
  DepthBuffer depthScratch;
  // Each triangle's own unit normal (zero when degenerate), for all cameras.
  std::vector<Vec3> planeNormals(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i)
  {
    const Triangle& t = tris[i];
    const Vec3 n = Cross({ t.P[1][0] - t.P[0][0], t.P[1][1] - t.P[0][1], t.P[1][2] - t.P[0][2] },
      { t.P[2][0] - t.P[0][0], t.P[2][1] - t.P[0][1], t.P[2][2] - t.P[0][2] });
    const double length = std::sqrt(Dot(n, n));
    planeNormals[i] =
      length > 0 ? Vec3{ n[0] / length, n[1] / length, n[2] / length } : Vec3{ 0, 0, 0 };
  }
  int width = 0;
  for (const Camera& cam : cameras)
    width = std::max(width, cam.X1);
  std::unique_ptr<TriangleIndex> index;
  if (spatialIndex && culling != Culling::None)
    index.reset(new TriangleIndex(tris));
  std::vector<std::size_t> near;
  for (std::size_t c = 0; c < cameras.size(); ++c)
  {
    const Camera& cam = cameras[c];
    if (cam.X1 <= cam.X0 || cam.Y1 <= cam.Y0 || !(cam.HalfW > 0) || !(cam.HalfH > 0) ||
      !(cam.Far > cam.Near))
      continue; // narrower than a pixel, or a degenerate box
    if (culling == Culling::None)
    {
      // Every triangle for every camera; the GPU clips (gl_ClipDistance).
      // Only a neighbour's near plane is the CPU's: the GPU knows one per camera.
      for (const Triangle& t : tris)
      {
        const double nearDepth = cam.NearFor(t.Building);
        ClipPolygon polygon;
        polygon.Count = 3;
        for (int k = 0; k < 3; ++k)
        {
          ClipVertex& v = polygon.V[k];
          const Vec3 d = { t.P[k][0] - cam.Pos[0], t.P[k][1] - cam.Pos[1], t.P[k][2] - cam.Pos[2] };
          v.E[0] = Dot(d, cam.Right);
          v.E[1] = Dot(d, cam.Up);
          v.E[2] = Dot(d, cam.Dir);
          SetCorner(v, t, k);
        }
        if (nearDepth != cam.Near)
          polygon.Clip(2, -1, -nearDepth);
        for (int k = 1; k + 1 < polygon.Count; ++k)
          for (int corner : { 0, k, k + 1 })
            vertices.push_back(MakeVertex(t, polygon.V[corner], c, cam.IsNeighbour(t.Building)));
      }
      continue;
    }
    // Each triangle is clipped here to the camera's box. Unclipped, those
    // crossing the window's sides (most, with hundreds of narrow cameras)
    // send llvmpipe down its clipping pipeline, which costs far more per
    // vertex than the draw itself.
    pieces.clear();
    clipped.clear();
    const double pixelSize = 2 * cam.HalfW / (cam.X1 - cam.X0);
    const double minimumPieceArea = 1e-3 * pixelSize * pixelSize;
    if (index)
      index->Near(cam, near);
    const std::size_t candidates = index ? near.size() : tris.size();
    for (std::size_t j = 0; j < candidates; ++j)
    {
      const std::size_t i = index ? near[j] : j;
      const Triangle& t = tris[i];
      ClipPolygon polygon;
      double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
      for (int k = 0; k < 3; ++k)
      {
        ClipVertex& v = polygon.V[k];
        const Vec3 d = { t.P[k][0] - cam.Pos[0], t.P[k][1] - cam.Pos[1], t.P[k][2] - cam.Pos[2] };
        v.E[0] = Dot(d, cam.Right);
        v.E[1] = Dot(d, cam.Up);
        v.E[2] = Dot(d, cam.Dir);
        for (int a = 0; a < 3; ++a)
        {
          lo[a] = std::min(lo[a], v.E[a]);
          hi[a] = std::max(hi[a], v.E[a]);
        }
      }
      const double nearDepth = cam.NearFor(t.Building);
      // Most triangles are nowhere near most cameras' boxes.
      if (hi[0] < -cam.HalfW || lo[0] > cam.HalfW || hi[1] < -cam.HalfH || lo[1] > cam.HalfH ||
        hi[2] < nearDepth || lo[2] > cam.Far)
        continue;
      // Seen exactly edge-on (a flat roof from a horizontal camera), a
      // triangle covers no pixel: skip it (its vertices would still cost).
      // Its own plane decides, not its polygon's normal.
      const Vec3& n = planeNormals[i];
      if (!(Dot(n, n) > 0) || std::fabs(Dot(n, cam.Dir)) < 1e-6)
        continue;
      for (int k = 0; k < 3; ++k)
      {
        SetCorner(polygon.V[k], t, k);
      }
      polygon.Count = 3;
      if (!polygon.ClipToBox(cam.HalfW, cam.HalfH, nearDepth, cam.Far))
        continue;
      // What is left of a wall round the window's corner is a sliver
      // along the window's side: no pixel centre lies in it.
      const double area = polygon.Area();
      if (std::fabs(area) < minimumPieceArea)
        continue;
      Piece piece{ 1e300, area, i, clipped.size(), static_cast<std::size_t>(polygon.Count) };
      for (int k = 0; k < polygon.Count; ++k)
      {
        piece.Depth = std::min(piece.Depth, polygon.V[k].E[2]);
        clipped.push_back(polygon.V[k]);
      }
      if (cam.IsNeighbour(t.Building))
        piece.Depth += NeighbourDepthOffset; // drawn after the own building's
      pieces.push_back(piece);
    }
    if (culling == Culling::Hidden &&
      static_cast<long long>(cam.X1 - cam.X0) * (cam.Y1 - cam.Y0) <= MaximumCullingPixels)
      CullHidden(pieces, tris, clipped, cam, height, width, depthScratch, rowSpans);
    // Near pieces first: on a software rasterizer, fragments behind what
    // is already drawn fail the early depth test and skip shading.
    std::stable_sort(pieces.begin(), pieces.end(),
      [](const Piece& a, const Piece& b) { return a.Depth < b.Depth; });
    for (const Piece& piece : pieces)
    {
      const Triangle& t = tris[piece.Triangle];
      for (std::size_t k = 1; k + 1 < piece.Count; ++k)
        for (std::size_t corner : { std::size_t(0), k, k + 1 })
          vertices.push_back(
            MakeVertex(t, clipped[piece.First + corner], c, cam.IsNeighbour(t.Building)));
    }
  }
  return vertices;
}
}
