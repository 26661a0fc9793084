// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::Rendering: the geometry vtkPanoramaPass draws,
// prepared on the CPU. Every triangle is clipped to each camera's box,
// culled where that camera cannot see it and ordered near first; what is
// left becomes the vertex stream of the one draw call.
#ifndef PanoramaGeometry_h
#define PanoramaGeometry_h

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace urbanlens
{
// One vertex of one triangle as drawn for one camera (52 bytes).
struct Vertex
{
  float Position[3];
  float Normal[3];
  unsigned char Color[4];
  float Camera;
  float UV[2];
  float Layer;   // photo texture layer, -1 for none
  float Value;   // thematic value from a VTK array (NaN: none)
  float Surface; // the thematic surface's number (exact below 2^24)
};

// An input triangle in world coordinates, with its face normal and what
// its vertices carry.
struct Triangle
{
  float P[3][3];
  float N[3];
  unsigned char C[4];
  float UV[3][2];
  float Layer;
  float Value[3];
  long long Polygon; // source polygon: its triangles share it
  float Surface;     // its thematic surface (the reader's SurfaceId), numbered
  int Building = -1; // the reader's BuildingIndex (-1: unknown, no neighbour rule)
};

using Vec3 = std::array<double, 3>;
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

// One orthographic camera of the rig: its frame, its box (half window,
// near, far) and its rectangle [X0, X1) x [Y0, Y1) of the panorama.
//
// A camera of building `Building` (>= 0) sees the triangles of other
// buildings only from depth `NeighbourNear` on (its façade plane and a
// tolerance behind it), and only where its own building leaves the pixel
// empty (NeighbourCameraMark). A party wall's camera stands inside the neighbour:
// the neighbour's coplanar wall, its roof edges on that plane and what of
// it lies in the near slab would otherwise cover the building's own wall.
struct Camera
{
  Vec3 Pos, Right, Up, Dir;
  double HalfW, HalfH, Near, Far;
  int X0, X1, Y0, Y1;
  int Building = -1;
  double NeighbourNear = 0;
  // Whether a triangle of `building` is a neighbour's for this camera.
  bool IsNeighbour(int building) const
  {
    return this->Building >= 0 && building >= 0 && building != this->Building;
  }
  // The near depth for a triangle of building `building`.
  double NearFor(int building) const
  {
    return this->IsNeighbour(building) ? std::max(this->Near, this->NeighbourNear) : this->Near;
  }
};

// A neighbour's piece comes behind every one of the camera's own building,
// wherever both cover a pixel (the shader draws them in the far half of the
// depth range): a vertex's Camera is the camera's id plus this.
constexpr float NeighbourCameraMark = 0.25f;

// What the CPU does before the GPU draws.
enum class Culling
{
  None,  // every triangle for every camera as it is, for the GPU to clip
  Clip,  // clipped to each camera's box; edge-on ones and slivers left out
  Hidden // and pieces hidden at every pixel left out too
};

/**
 * Hidden culling keeps a depth buffer (8 bytes a pixel) of each camera's
 * rectangle: a camera larger than this (2^23 px, 64 MB; 2048 x 2048 fits
 * twice) is clipped but not tested for hidden pieces. The picture is the
 * same (culling only leaves out what cannot show); the memory of a tiled
 * gigapixel panorama stays bounded (a 0.84 GP panorama had cameras of
 * 28 M px: 225 MB for the buffer alone).
 */
constexpr long long MaximumCullingPixels = 1LL << 23;

/**
 * The vertex stream for all cameras, each camera's pieces near first
 * (unless Culling::None). `height` is the panorama's, in pixels. Triangles with
 * a non-finite coordinate are left out; so are cameras with an empty box.
 *
 * With `spatialIndex` (the default) each camera only looks at the
 * triangles an R-tree of their bounding boxes finds near its box, in
 * their input order; without it at every triangle (the tests' oracle: the
 * stream is the same to the bit).
 *
 * With `rowSpans` (the default) hidden culling settles the pixels surely
 * inside or outside a piece a row at a time and tests only those near its
 * edges; without it every pixel of the piece's box (the oracle again: the
 * same stream to the bit).
 */
std::vector<Vertex> AssignToCameras(const std::vector<Triangle>& tris,
  const std::vector<Camera>& cameras, int height, Culling culling, bool spatialIndex = true,
  bool rowSpans = true);
}

#endif
