// The CPU side of the panorama: clipping to each camera's box, culling of
// what a camera cannot see, near-first order. No GPU needed.
#include "PanoramaGeometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace
{
using urbanlens::Camera;
using urbanlens::Triangle;
using urbanlens::Vertex;
using P3 = std::array<double, 3>;

// A planar quad a-b-c-d as two triangles of one polygon.
void Quad(std::vector<Triangle>& tris, long long polygon, P3 a, P3 b, P3 c, P3 d)
{
  const P3 e = { b[0] - a[0], b[1] - a[1], b[2] - a[2] }, f = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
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
  Quad(tris, 1, { 0, 0, 0 }, { 20, 0, 0 }, { 20, 0, 10 }, { 0, 0, 10 });                  // front, faces -y
  Quad(tris, 2, { 20, 8, 0 }, { 0, 8, 0 }, { 0, 8, backHeight }, { 20, 8, backHeight });  // back
  Quad(tris, 3, { 0, 8, 0 }, { 0, 0, 0 }, { 0, 0, 10 }, { 0, 8, 10 });                    // sides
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
  const std::vector<Vertex> v = urbanlens::AssignToCameras(House(10), { Front(10) }, 100, true);
  EXPECT_EQ(Polygons(v), std::set<int>({ 1 })) << "the back wall is hidden, the sides are edge-on";
  EXPECT_EQ(v.size(), 6u);
}

TEST(PanoramaGeometry, WhatRisesAboveTheFacadeIsDrawnAndComesLater)
{
  const std::vector<Vertex> v = urbanlens::AssignToCameras(House(14), { Front(14) }, 140, true);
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
  const std::vector<Vertex> v = urbanlens::AssignToCameras(tris, { c }, 100, true);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.size() % 3, 0u);
  for (const Vertex& x : v)
  {
    const double d[3] = { x.Position[0] - c.Pos[0], x.Position[1] - c.Pos[1], x.Position[2] - c.Pos[2] };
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
  const std::vector<Vertex> v = urbanlens::AssignToCameras(tris, { Front(10) }, 100, true);
  EXPECT_EQ(Polygons(v), std::set<int>({ 1, 9 }));
}

TEST(PanoramaGeometry, WithoutCullingEveryTriangleGoesToEveryCamera)
{
  Camera right = Front(10);
  right.X0 = 200;
  right.X1 = 300;
  const std::vector<Triangle> tris = House(10);
  const std::vector<Vertex> v = urbanlens::AssignToCameras(tris, { Front(10), right }, 100, false);
  EXPECT_EQ(v.size(), 2 * 3 * tris.size());
}

TEST(PanoramaGeometry, CamerasNarrowerThanAPixelGetNothing)
{
  Camera c = Front(10);
  c.X1 = c.X0;
  EXPECT_TRUE(urbanlens::AssignToCameras(House(10), { c }, 100, true).empty());
  Camera flat = Front(10);
  flat.HalfH = 0;
  EXPECT_TRUE(urbanlens::AssignToCameras(House(10), { flat }, 100, true).empty());
}
}
