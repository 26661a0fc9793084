#include "PanoramaGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace urbanlens
{
namespace
{
// A corner of a triangle being clipped: camera coordinates (right, up,
// depth) and what is interpolated along its edges.
struct ClipVertex
{
  double E[3];
  double P[3];
  double UV[2];
  double Value;
};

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
};

// One triangle clipped to one camera's box: a convex polygon of
// `Count` corners from `First` on.
struct Piece
{
  double Depth; // nearest corner
  std::size_t Triangle, First, Count;
};

using Point2 = std::array<double, 2>;
// Signed area of a polygon (counter-clockwise positive).
double Area2(const std::vector<Point2>& polygon)
{
  double a = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i)
  {
    const Point2& p = polygon[i];
    const Point2& q = polygon[(i + 1) % polygon.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

// Drops the pieces that cannot show a single pixel of this camera: those
// that cover no pixel centre, and those behind nearer pieces at every
// pixel centre they might cover. Behind every façade stand the building's
// other walls and its neighbours; on llvmpipe each hidden triangle would
// still cost its setup, binning and a depth test per pixel (on the Berlin
// district, nine drawn triangles in ten were hidden).
//
// A small software depth buffer of the camera's viewport decides it, made
// conservative so that the GPU's picture stays the same: a piece sets the
// depth only at the centres it surely covers (inside it by a margin far
// above the GPU's sub-pixel precision), a piece is tested at every centre
// it might cover (within that margin outside it), and it goes only if it is
// behind by 1 mm everywhere (coplanar surfaces keep their draw order).
// Whatever sets a depth is itself kept, since it is nearest there.
// How far (pixels) the GPU may place an edge from where the CPU computes
// it: llvmpipe's 1/256 px snapping plus float32 rounding in the vertex
// shader, which grows with the coordinates (`largest`, metres, against the
// camera's half window) and with the panorama's width; four times that,
// and never under 0.01 px.
double Margin(const Camera& cam, double largest, int width)
{
  constexpr double ulp = 1.2e-7;
  const double clip = 2 * ulp * (3 * largest / cam.HalfW + 2); // in clip units
  const double pixels = clip * 0.5 * (cam.X1 - cam.X0) + ulp * 0.5 * width;
  return std::max(0.01, 1.0 / 256 + 4 * pixels);
}

void CullHidden(std::vector<Piece>& pieces, const std::vector<Triangle>& tris, const std::vector<ClipVertex>& clipped,
  const Camera& cam, int height, double margin, std::vector<float>& depthBuffer)
{
  const int width = cam.X1 - cam.X0;
  if (width <= 0 || height <= 0 || pieces.empty())
    return;
  const double sx = width / (2 * cam.HalfW), sy = height / (2 * cam.HalfH);
  struct Shape
  {
    int Count;
    double X[9], Y[9];      // corners in pixels
    double A[9], B[9], C[9]; // edge k: A x + B y + C >= 0 inside, in pixels from the edge
    double Margin[9];        // how far inside edge k a centre must be to be surely covered
    double Z0, Dx, Dy;      // depth at pixel (x, y) = Z0 + Dx x + Dy y
    int Box[4];             // pixel range that might be covered
  };
  auto shape = [&](const Piece& piece, Shape& s) {
    s.Count = static_cast<int>(piece.Count);
    double area = 0;
    for (int k = 0; k < s.Count; ++k)
    {
      const ClipVertex& v = clipped[piece.First + k];
      s.X[k] = (v.E[0] + cam.HalfW) * sx;
      s.Y[k] = (v.E[1] + cam.HalfH) * sy;
    }
    for (int k = 0; k < s.Count; ++k)
    {
      const int l = (k + 1) % s.Count;
      area += s.X[k] * s.Y[l] - s.X[l] * s.Y[k];
    }
    const double orientation = area >= 0 ? 1.0 : -1.0;
    for (int k = 0; k < s.Count; ++k)
    {
      const int l = (k + 1) % s.Count;
      const double ex = s.X[l] - s.X[k], ey = s.Y[l] - s.Y[k];
      const double length = std::hypot(ex, ey);
      s.Margin[k] = margin;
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
    // The piece's plane (it is part of one triangle) as depth over pixels.
    const Triangle& t = tris[piece.Triangle];
    const Vec3 n = { t.N[0], t.N[1], t.N[2] };
    const double nz = Dot(n, cam.Dir);
    const ClipVertex& v0 = clipped[piece.First];
    s.Dx = -Dot(n, cam.Right) / nz / sx;
    s.Dy = -Dot(n, cam.Up) / nz / sy;
    s.Z0 = v0.E[2] - s.Dx * s.X[0] - s.Dy * s.Y[0];
    double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
    for (int k = 0; k < s.Count; ++k)
    {
      lo[0] = std::min(lo[0], s.X[k]);
      hi[0] = std::max(hi[0], s.X[k]);
      lo[1] = std::min(lo[1], s.Y[k]);
      hi[1] = std::max(hi[1], s.Y[k]);
    }
    // Pixel centres (i + 0.5) within the box grown by the margin.
    s.Box[0] = std::max(0, static_cast<int>(std::ceil(lo[0] - margin - 0.5)));
    s.Box[1] = std::min(width - 1, static_cast<int>(std::floor(hi[0] + margin - 0.5)));
    s.Box[2] = std::max(0, static_cast<int>(std::ceil(lo[1] - margin - 0.5)));
    s.Box[3] = std::min(height - 1, static_cast<int>(std::floor(hi[1] + margin - 0.5)));
  };
  auto inside = [](const Shape& s, double x, double y, double by) {
    for (int k = 0; k < s.Count; ++k)
      if (s.A[k] * x + s.B[k] * y + s.C[k] < by)
        return false;
    return true;
  };
  auto surelyInside = [](const Shape& s, double x, double y) {
    for (int k = 0; k < s.Count; ++k)
      if (s.A[k] * x + s.B[k] * y + s.C[k] < s.Margin[k])
        return false;
    return true;
  };
  std::vector<Shape> shapes(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i)
    shape(pieces[i], shapes[i]);
  // An edge between two triangles of one polygon (a diagonal of a wall) is
  // inside that polygon: the GPU covers a centre on it with one of the two,
  // so it needs no margin. Without this, the pixels along every diagonal
  // would count as uncovered and nothing behind a wall would go.
  {
    std::vector<std::size_t> order(pieces.size());
    for (std::size_t i = 0; i < order.size(); ++i)
      order[i] = i;
    auto polygon = [&](std::size_t i) { return tris[pieces[i].Triangle].Polygon; };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return polygon(a) < polygon(b); });
    for (std::size_t g = 0; g < order.size();)
    {
      std::size_t end = g;
      while (end < order.size() && polygon(order[end]) == polygon(order[g]))
        ++end;
      for (std::size_t a = g; a < end; ++a)
        for (std::size_t b = g; b < end; ++b)
        {
          if (a == b || pieces[order[a]].Triangle == pieces[order[b]].Triangle)
            continue;
          Shape& p = shapes[order[a]];
          const Shape& q = shapes[order[b]];
          for (int k = 0; k < p.Count; ++k)
          {
            const int kn = (k + 1) % p.Count;
            for (int m = 0; m < q.Count; ++m)
            {
              // q's edge m runs along p's edge k and covers it whole.
              const int mn = (m + 1) % q.Count;
              auto onLine = [&](double x, double y) { return std::fabs(p.A[k] * x + p.B[k] * y + p.C[k]) < 1e-6; };
              if (!onLine(q.X[m], q.Y[m]) || !onLine(q.X[mn], q.Y[mn]))
                continue;
              const double dx = p.X[kn] - p.X[k], dy = p.Y[kn] - p.Y[k];
              const double len2 = dx * dx + dy * dy;
              auto along = [&](double x, double y) { return ((x - p.X[k]) * dx + (y - p.Y[k]) * dy) / len2; };
              const double t0 = along(q.X[m], q.Y[m]), t1 = along(q.X[mn], q.Y[mn]);
              if (std::min(t0, t1) <= 1e-9 && std::max(t0, t1) >= 1 - 1e-9)
                p.Margin[k] = -1e-9;
            }
          }
        }
      g = end;
    }
  }
  depthBuffer.assign(static_cast<std::size_t>(width) * height, std::numeric_limits<float>::infinity());
  for (const Shape& s : shapes)
    for (int y = s.Box[2]; y <= s.Box[3]; ++y)
      for (int x = s.Box[0]; x <= s.Box[1]; ++x)
      {
        const double cx = x + 0.5, cy = y + 0.5;
        if (surelyInside(s, cx, cy))
        {
          float& z = depthBuffer[static_cast<std::size_t>(y) * width + x];
          z = std::min(z, static_cast<float>(s.Z0 + s.Dx * cx + s.Dy * cy));
        }
      }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i)
  {
    const Shape& s = shapes[i];
    bool visible = false;
    for (int y = s.Box[2]; y <= s.Box[3] && !visible; ++y)
      for (int x = s.Box[0]; x <= s.Box[1] && !visible; ++x)
      {
        const double cx = x + 0.5, cy = y + 0.5;
        visible = inside(s, cx, cy, -margin) &&
          s.Z0 + s.Dx * cx + s.Dy * cy < depthBuffer[static_cast<std::size_t>(y) * width + x] + 1e-3;
      }
    if (visible)
      pieces[kept++] = pieces[i];
  }
  pieces.resize(kept);
}

Vertex MakeVertex(const Triangle& t, const ClipVertex& c, std::size_t camera)
{
  Vertex v;
  for (int k = 0; k < 3; ++k)
    v.Position[k] = static_cast<float>(c.P[k]);
  std::copy(t.N, t.N + 3, v.Normal);
  std::copy(t.C, t.C + 4, v.Color);
  v.Camera = static_cast<float>(camera);
  v.UV[0] = static_cast<float>(c.UV[0]);
  v.UV[1] = static_cast<float>(c.UV[1]);
  v.Layer = t.Layer;
  v.Value = static_cast<float>(c.Value);
  return v;
}
}

std::vector<Vertex> AssignToCameras(
  const std::vector<Triangle>& tris, const std::vector<Camera>& cameras, int height, bool cull)
{
  std::vector<Vertex> vertices;
  vertices.reserve(tris.size() * 3 * 2);
  std::vector<float> depthScratch;
  double largest = 0;
  for (const Triangle& t : tris)
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a)
        largest = std::max(largest, static_cast<double>(std::fabs(t.P[k][a])));
  int width = 0;
  for (const Camera& cam : cameras)
    width = std::max(width, cam.X1);
  for (std::size_t c = 0; c < cameras.size(); ++c)
  {
    const Camera& cam = cameras[c];
    if (cam.X1 <= cam.X0 || !(cam.HalfW > 0) || !(cam.HalfH > 0))
      continue; // narrower than a pixel, or a degenerate window
    if (!cull)
    {
      // Every triangle for every camera; the GPU clips (gl_ClipDistance).
      for (const Triangle& t : tris)
        for (int k = 0; k < 3; ++k)
        {
          const ClipVertex v = { {}, { t.P[k][0], t.P[k][1], t.P[k][2] }, { t.UV[k][0], t.UV[k][1] }, t.Value[k] };
          vertices.push_back(MakeVertex(t, v, c));
        }
      continue;
    }
    // Each triangle is clipped here to the camera's box. Unclipped, those
    // crossing the window's sides (most, with hundreds of narrow cameras)
    // send llvmpipe down its clipping pipeline, which costs far more per
    // vertex than the draw itself.
    std::vector<Piece> pieces;
    std::vector<ClipVertex> clipped;
    const double pixelSize = 2 * cam.HalfW / (cam.X1 - cam.X0);
    const double minimumPieceArea = 1e-3 * pixelSize * pixelSize;
    for (std::size_t i = 0; i < tris.size(); ++i)
    {
      const Triangle& t = tris[i];
      // Seen exactly edge-on (a flat roof from a horizontal camera), a
      // triangle covers no pixel: skip it (its vertices would still cost).
      const Vec3 n = { t.N[0], t.N[1], t.N[2] };
      if (std::fabs(Dot(n, cam.Dir)) < 1e-6)
        continue;
      ClipPolygon polygon;
      for (int k = 0; k < 3; ++k)
      {
        ClipVertex& v = polygon.V[k];
        const Vec3 d = { t.P[k][0] - cam.Pos[0], t.P[k][1] - cam.Pos[1], t.P[k][2] - cam.Pos[2] };
        v.E[0] = Dot(d, cam.Right);
        v.E[1] = Dot(d, cam.Up);
        v.E[2] = Dot(d, cam.Dir);
        v.P[0] = t.P[k][0];
        v.P[1] = t.P[k][1];
        v.P[2] = t.P[k][2];
        v.UV[0] = t.UV[k][0];
        v.UV[1] = t.UV[k][1];
        v.Value = t.Value[k];
      }
      polygon.Count = 3;
      if (!polygon.ClipToBox(cam.HalfW, cam.HalfH, cam.Near, cam.Far))
        continue;
      // What is left of a wall round the window's corner is a sliver
      // along the window's side: no pixel centre lies in it.
      {
        std::vector<Point2> outline;
        for (int k = 0; k < polygon.Count; ++k)
          outline.push_back({ polygon.V[k].E[0], polygon.V[k].E[1] });
        if (std::fabs(Area2(outline)) < minimumPieceArea)
          continue;
      }
      Piece piece{ 1e300, i, clipped.size(), static_cast<std::size_t>(polygon.Count) };
      for (int k = 0; k < polygon.Count; ++k)
      {
        piece.Depth = std::min(piece.Depth, polygon.V[k].E[2]);
        clipped.push_back(polygon.V[k]);
      }
      pieces.push_back(piece);
    }
    CullHidden(pieces, tris, clipped, cam, height, Margin(cam, largest, width), depthScratch);
    // Near pieces first: on a software rasterizer, fragments behind what
    // is already drawn fail the early depth test and skip shading.
    std::stable_sort(
      pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) { return a.Depth < b.Depth; });
    for (const Piece& piece : pieces)
    {
      const Triangle& t = tris[piece.Triangle];
      for (std::size_t k = 1; k + 1 < piece.Count; ++k)
        for (std::size_t corner : { std::size_t(0), k, k + 1 })
          vertices.push_back(MakeVertex(t, clipped[piece.First + corner], c));
    }
  }
  return vertices;
}
}
