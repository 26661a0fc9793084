// SPDX-License-Identifier: BSD-3-Clause
// The CPU side of the panorama: clipping to each camera's box, culling of
// what a camera cannot see, near-first order. No GPU needed.
#include "PanoramaGeometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <set>

namespace
{
using urbanlens::Camera;
using urbanlens::Triangle;
using urbanlens::Vertex;
using P3 = std::array<double, 3>;

double vtkMathRadians(double degrees)
{
  return degrees * 3.14159265358979323846 / 180.0;
}

// A planar quad a-b-c-d as two triangles of one polygon.
void Quad(std::vector<Triangle>& tris, long long polygon, P3 a, P3 b, P3 c, P3 d)
{
  const P3 e = { b[0] - a[0], b[1] - a[1], b[2] - a[2] },
           f = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  P3 n = { e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0] };
  const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (const auto& corners : { std::array<P3, 3>{ a, b, c }, std::array<P3, 3>{ a, c, d } })
  {
    Triangle t{};
    for (int k = 0; k < 3; ++k)
    {
      for (int i = 0; i < 3; ++i)
        t.P[k][i] = static_cast<float>(corners[k][i]);
      t.Value[k] = static_cast<float>(polygon);
    }
    for (int i = 0; i < 3; ++i)
      t.N[i] = static_cast<float>(n[i] / l);
    t.C[3] = 255;
    t.Layer = -1;
    t.Polygon = polygon;
    tris.push_back(t);
  }
}

// A 20 x 8 x 10 m box, front wall at y = 0; the back wall `backHeight` high.
std::vector<Triangle> House(double backHeight)
{
  std::vector<Triangle> tris;
  Quad(tris, 1, { 0, 0, 0 }, { 20, 0, 0 }, { 20, 0, 10 }, { 0, 0, 10 }); // front, faces -y
  Quad(tris, 2, { 20, 8, 0 }, { 0, 8, 0 }, { 0, 8, backHeight }, { 20, 8, backHeight }); // back
  Quad(tris, 3, { 0, 8, 0 }, { 0, 0, 0 }, { 0, 0, 10 }, { 0, 8, 10 });                   // sides
  Quad(tris, 4, { 20, 0, 0 }, { 20, 8, 0 }, { 20, 8, 10 }, { 20, 0, 10 });
  return tris;
}

// Looks at the front wall along +y; the window is 20 m wide, `height` high.
Camera Front(double height)
{
  Camera c;
  c.Pos = { 10, -1, height / 2 };
  c.Dir = { 0, 1, 0 };
  c.Up = { 0, 0, 1 };
  c.Right = urbanlens::Cross(c.Dir, c.Up);
  c.HalfW = 10;
  c.HalfH = height / 2;
  c.Near = 0.5;
  c.Far = 12;
  c.X0 = 0;
  c.X1 = 200;
  c.Y0 = 0; // the whole height of the tests' panoramas, 10 px a metre
  c.Y1 = static_cast<int>(std::lround(10 * height));
  return c;
}

std::set<int> Polygons(const std::vector<Vertex>& v)
{
  std::set<int> s;
  for (const Vertex& x : v)
    s.insert(static_cast<int>(x.Value)); // the test stores the polygon as the value
  return s;
}

TEST(PanoramaGeometry, WhatHidesBehindTheFacadeIsNotDrawn)
{
  const std::vector<Vertex> v =
    urbanlens::AssignToCameras(House(10), { Front(10) }, 100, urbanlens::Culling::Hidden);
  EXPECT_EQ(Polygons(v), std::set<int>({ 1 })) << "the back wall is hidden, the sides are edge-on";
  EXPECT_EQ(v.size(), 6u);
}

// A camera beyond the depth buffer's pixel limit is clipped but keeps its
// hidden pieces (the same picture; memory bounded for gigapixel tiles).
TEST(PanoramaGeometry, HugeCamerasAreClippedButNotDepthTested)
{
  Camera big = Front(10);
  big.X1 = 4000; // 4000 x 2100 px: just above 2^23
  big.Y1 = 2100;
  ASSERT_GT(static_cast<long long>(big.X1) * big.Y1, urbanlens::MaximumCullingPixels);
  const std::vector<Vertex> v =
    urbanlens::AssignToCameras(House(10), { big }, 2100, urbanlens::Culling::Hidden);
  EXPECT_EQ(Polygons(v), std::set<int>({ 1, 2 }))
    << "the back wall is kept, the sides are still edge-on";
  Camera fits = big;
  fits.Y1 = 2000; // 4000 x 2000 px: under it, culled as usual
  const std::vector<Vertex> w =
    urbanlens::AssignToCameras(House(10), { fits }, 2000, urbanlens::Culling::Hidden);
  EXPECT_EQ(Polygons(w), std::set<int>({ 1 }));
}

TEST(PanoramaGeometry, WhatRisesAboveTheFacadeIsDrawnAndComesLater)
{
  const std::vector<Vertex> v =
    urbanlens::AssignToCameras(House(14), { Front(14) }, 140, urbanlens::Culling::Hidden);
  EXPECT_EQ(Polygons(v), std::set<int>({ 1, 2 }));
  // Near first: the front wall's vertices lead.
  ASSERT_GE(v.size(), 6u);
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(static_cast<int>(v[i].Value), 1) << i;
}

TEST(PanoramaGeometry, PiecesAreClippedToTheCameraBox)
{
  // A ground-high wall far wider than the window, partly beyond `far`.
  std::vector<Triangle> tris;
  Quad(tris, 7, { -50, 3, 0 }, { 70, 3, 0 }, { 70, 20, 10 }, { -50, 20, 10 });
  const Camera c = Front(10);
  const std::vector<Vertex> v =
    urbanlens::AssignToCameras(tris, { c }, 100, urbanlens::Culling::Hidden);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.size() % 3, 0u);
  for (const Vertex& x : v)
  {
    const double d[3] = { x.Position[0] - c.Pos[0], x.Position[1] - c.Pos[1],
      x.Position[2] - c.Pos[2] };
    EXPECT_LE(std::fabs(d[0]), c.HalfW + 1e-4);
    EXPECT_LE(std::fabs(d[2]), c.HalfH + 1e-4);
    EXPECT_GE(d[1], c.Near - 1e-4);
    EXPECT_LE(d[1], c.Far + 1e-4);
    EXPECT_EQ(x.Camera, 0.0f);
  }
}

TEST(PanoramaGeometry, CoplanarSurfacesKeepTheirOrder)
{
  // A closure surface exactly on the front wall: neither hides the other.
  std::vector<Triangle> tris = House(10);
  Quad(tris, 9, { 0, 0, 0 }, { 20, 0, 0 }, { 20, 0, 10 }, { 0, 0, 10 });
  const std::vector<Vertex> v =
    urbanlens::AssignToCameras(tris, { Front(10) }, 100, urbanlens::Culling::Hidden);
  EXPECT_EQ(Polygons(v), std::set<int>({ 1, 9 }));
}

TEST(PanoramaGeometry, WithoutCullingEveryTriangleGoesToEveryCamera)
{
  Camera right = Front(10);
  right.X0 = 200;
  right.X1 = 300;
  const std::vector<Triangle> tris = House(10);
  const std::vector<Vertex> v =
    urbanlens::AssignToCameras(tris, { Front(10), right }, 100, urbanlens::Culling::None);
  EXPECT_EQ(v.size(), 2 * 3 * tris.size());
}

TEST(PanoramaGeometry, CamerasNarrowerThanAPixelGetNothing)
{
  Camera c = Front(10);
  c.X1 = c.X0;
  EXPECT_TRUE(
    urbanlens::AssignToCameras(House(10), { c }, 100, urbanlens::Culling::Hidden).empty());
  Camera flat = Front(10);
  flat.HalfH = 0;
  EXPECT_TRUE(
    urbanlens::AssignToCameras(House(10), { flat }, 100, urbanlens::Culling::Hidden).empty());
  Camera thin = Front(10);
  thin.Far = thin.Near;
  EXPECT_TRUE(
    urbanlens::AssignToCameras(House(10), { thin }, 100, urbanlens::Culling::Hidden).empty());
}

// A panel 2 cm in front of a wall whose polygon normal is 0.5 degree off
// its triangles' plane: the panel shows and must stay.
TEST(PanoramaGeometry, APanelJustInFrontOfAWallWithAnOffNormalStays)
{
  std::vector<Triangle> tris;
  Quad(tris, 1, { 0, 0, 0 }, { 20, 0, 0 }, { 20, 0, 10 }, { 0, 0, 10 });
  const double tilt = vtkMathRadians(0.5);
  for (Triangle& t : tris)
  {
    t.N[0] = static_cast<float>(std::sin(tilt));
    t.N[1] = static_cast<float>(-std::cos(tilt));
  }
  Quad(tris, 2, { 8, -0.02, 2 }, { 12, -0.02, 2 }, { 12, -0.02, 6 }, { 8, -0.02, 6 });
  const std::vector<Vertex> v =
    urbanlens::AssignToCameras(tris, { Front(10) }, 100, urbanlens::Culling::Hidden);
  EXPECT_EQ(Polygons(v), std::set<int>({ 1, 2 }));
}

// A non-planar polygon whose two triangles fold over each other in the
// view: their shared edge is no seam the GPU closes, so a pixel centre a
// hair inside it is not surely covered, and the wall behind must stay.
TEST(PanoramaGeometry, AFoldedPolygonHidesOnlyWhatItSurelyCovers)
{
  std::vector<Triangle> tris;
  // The shared edge runs 2e-6 px right of the centres of pixel column 50.
  const float edge = 5.0500002f;
  Quad(tris, 1, { 0, 0, 0 }, { edge, 0, 0 }, { edge, 0, 10 }, { 0, 0, 10 });
  tris.pop_back();
  Triangle fold = tris.back();
  // Wound consistently with the first (the shared edge runs the other way),
  // bent back so that it lies on the same side of that edge in the view.
  const float p[3][3] = { { edge, 0, 10 }, { edge, 0, 0 }, { 2, 3, 5 } };
  std::copy(&p[0][0], &p[0][0] + 9, &fold.P[0][0]);
  tris.push_back(fold);
  // A narrow wall behind, on the centres of column 50 only.
  Quad(tris, 5, { 5.0, 6, 0 }, { 5.1, 6, 0 }, { 5.1, 6, 10 }, { 5.0, 6, 10 });
  const std::vector<Vertex> v =
    urbanlens::AssignToCameras(tris, { Front(10) }, 100, urbanlens::Culling::Hidden);
  EXPECT_TRUE(Polygons(v).count(5))
    << "only the fold's own triangle, a hair from its edge, is in front";
}

// One stray vertex far away (bad data) must not blank the panorama.
TEST(PanoramaGeometry, AStrayFarVertexLeavesTheRestAlone)
{
  std::vector<Triangle> tris = House(10);
  Quad(tris, 8, { 1e30f, 0, 0 }, { 1e30f, 1, 0 }, { 1e30f, 1, 1 }, { 1e30f, 0, 1 });
  Quad(tris, 9, { 0, 0, 0 }, { std::numeric_limits<double>::infinity(), 0, 0 }, { 1, 0, 1 },
    { 0, 0, 1 });
  const std::vector<Vertex> v =
    urbanlens::AssignToCameras(tris, { Front(10) }, 100, urbanlens::Culling::Hidden);
  EXPECT_TRUE(Polygons(v).count(1)) << "the front wall is still drawn";
  EXPECT_FALSE(Polygons(v).count(9)) << "a triangle with an infinite corner is left out";
}

// Clipping without the hidden-piece test keeps the back wall (for
// comparison runs), the full test drops it.
TEST(PanoramaGeometry, ClipOnlyKeepsHiddenPieces)
{
  const std::vector<Vertex> clip =
    urbanlens::AssignToCameras(House(10), { Front(10) }, 100, urbanlens::Culling::Clip);
  EXPECT_EQ(Polygons(clip), std::set<int>({ 1, 2 }));
}
}

// A random block of houses (a box of five quads each) and cameras turned
// every way, tilted ones too, whose world box is much larger than their slab.
void RandomBlock(unsigned seed, std::vector<Triangle>& tris, std::vector<Camera>& cameras)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> place(0, 300), size(4, 25), height(3, 40),
    turn(0, 2 * 3.14159265358979);
  long long polygon = 0;
  for (int h = 0; h < 150; ++h)
  {
    const double x = place(random), y = place(random), w = size(random), d = size(random),
                 z = height(random);
    const double a = turn(random), c = std::cos(a), s = std::sin(a);
    auto at = [&](double u, double v, double up) -> P3 {
      return { x + c * u - s * v, y + s * u + c * v, up };
    };
    Quad(tris, ++polygon, at(0, 0, 0), at(w, 0, 0), at(w, 0, z), at(0, 0, z));
    Quad(tris, ++polygon, at(w, 0, 0), at(w, d, 0), at(w, d, z), at(w, 0, z));
    Quad(tris, ++polygon, at(w, d, 0), at(0, d, 0), at(0, d, z), at(w, d, z));
    Quad(tris, ++polygon, at(0, d, 0), at(0, 0, 0), at(0, 0, z), at(0, d, z));
    Quad(tris, ++polygon, at(0, 0, z), at(w, 0, z), at(w, d, z), at(0, d, z));
  }
  int x0 = 0;
  for (int k = 0; k < 120; ++k)
  {
    Camera cam;
    const double a = turn(random), tilt = k % 4 == 0 ? 0.6 * std::sin(turn(random)) : 0.0;
    cam.Dir = { std::cos(a) * std::cos(tilt), std::sin(a) * std::cos(tilt), std::sin(tilt) };
    cam.Up = { -std::cos(a) * std::sin(tilt), -std::sin(a) * std::sin(tilt), std::cos(tilt) };
    cam.Right = urbanlens::Cross(cam.Dir, cam.Up);
    cam.Pos = { place(random), place(random), height(random) / 2 };
    cam.HalfW = size(random) / 2;
    cam.HalfH = 12;
    cam.Near = 0.5;
    cam.Far = 5 + place(random) / 5;
    cam.X0 = x0;
    cam.X1 = x0 += static_cast<int>(10 * 2 * cam.HalfW);
    cam.Y0 = 0;
    cam.Y1 = 240;
    cameras.push_back(cam);
  }
}

// The R-tree only narrows which triangles each camera looks at: on a random
// block of houses, with cameras turned every way (tilted ones too, whose
// world box is much larger than their slab), the vertex stream is the
// brute-force one to the bit, for both cullings. (The oracle is the same
// function looking at every triangle.)
TEST(PanoramaGeometry, TheSpatialIndexChangesNothing)
{
  std::vector<Triangle> tris;
  std::vector<Camera> cameras;
  RandomBlock(13, tris, cameras);
  for (auto culling : { urbanlens::Culling::Clip, urbanlens::Culling::Hidden })
  {
    const std::vector<Vertex> indexed =
      urbanlens::AssignToCameras(tris, cameras, 240, culling, true);
    const std::vector<Vertex> brute =
      urbanlens::AssignToCameras(tris, cameras, 240, culling, false);
    ASSERT_GT(brute.size(), 3000u) << "the cameras see something";
    ASSERT_EQ(indexed.size(), brute.size());
    EXPECT_EQ(std::memcmp(indexed.data(), brute.data(), brute.size() * sizeof(Vertex)), 0);
  }
}

// Row spans only skip the per-pixel test where its answer is sure: the
// stream is the one of testing every pixel, to the bit. Random blocks give
// edges at every angle; the front camera's scene puts corners on pixel
// centres, a hair off them and at the margin, edges a hair off the pixel
// axes, and walls at grazing angles, where a bound off by a rounding would
// flip a pixel. (The oracle is the same function testing every pixel.)
TEST(PanoramaGeometry, RowSpansChangeNothing)
{
  auto same = [](const std::vector<Triangle>& tris, const std::vector<Camera>& cameras, int height,
                const char* what) {
    const std::vector<Vertex> clip =
      urbanlens::AssignToCameras(tris, cameras, height, urbanlens::Culling::Clip);
    const std::vector<Vertex> spans =
      urbanlens::AssignToCameras(tris, cameras, height, urbanlens::Culling::Hidden, true, true);
    const std::vector<Vertex> every =
      urbanlens::AssignToCameras(tris, cameras, height, urbanlens::Culling::Hidden, true, false);
    EXPECT_LT(every.size(), clip.size() * 3 / 4) << what << ": culling has something to do";
    EXPECT_GT(every.size(), 0u) << what;
    ASSERT_EQ(spans.size(), every.size()) << what;
    EXPECT_EQ(std::memcmp(spans.data(), every.data(), every.size() * sizeof(Vertex)), 0) << what;
  };
  for (unsigned seed : { 13u, 14u, 15u })
  {
    std::vector<Triangle> tris;
    std::vector<Camera> cameras;
    RandomBlock(seed, tris, cameras);
    same(tris, cameras, 240, "random block");
  }
  // Front(10): 10 px a metre, pixel centres at (i + 0.5) / 10 m from the
  // window's left and bottom (x = 0, z = 0 here).
  std::mt19937 random(7);
  std::uniform_int_distribution<int> column(-3, 203), row(-3, 103);
  std::uniform_real_distribution<double> depth(0.6, 11.5), unit(0, 1);
  const double offsets[] = { 0, 1e-13, -1e-13, 1e-9, -1e-9, 0.01, -0.01, 0.0099999, 0.25, 0.5 };
  auto corner = [&]() {
    const double ox = offsets[random() % 10] * (random() % 2 ? 1 : -1) / 10,
                 oz = offsets[random() % 10] * (random() % 2 ? 1 : -1) / 10;
    return std::array<double, 2>{ (column(random) + 0.5) / 10 + ox, (row(random) + 0.5) / 10 + oz };
  };
  std::vector<Triangle> tris;
  long long polygon = 0;
  for (int n = 0; n < 600; ++n)
  {
    const double y = depth(random);
    auto a = corner(), b = corner(), c = corner();
    if (n % 5 == 0)
      b[0] = a[0] + 1e-7; // an edge a hair off the vertical
    if (n % 5 == 1)
      c[1] = b[1] - 1e-7; // and one a hair off the horizontal
    // Mostly facing the camera; some tilted, some at grazing angles.
    const double tilt = n % 3 == 0 ? 0.0 : (n % 3 == 1 ? 0.3 : 20.0) * (unit(random) - 0.5);
    auto at = [&](const std::array<double, 2>& p) -> P3 {
      return { p[0], y + tilt * (p[0] - 10) / 20, p[1] };
    };
    const P3 pa = at(a), pb = at(b), pc = at(c);
    if (n % 4 == 0)
      Quad(tris, ++polygon, pa, pb, pc,
        { pa[0] + pc[0] - pb[0], pa[1] + pc[1] - pb[1], pa[2] + pc[2] - pb[2] });
    else
    {
      const size_t before = tris.size();
      Quad(tris, ++polygon, pa, pb, pc, pc);
      tris.resize(before + 1); // one triangle
    }
  }
  same(tris, { Front(10) }, 100, "corners on pixel centres");
}
