// SPDX-License-Identifier: BSD-3-Clause
// vtkFacadeExtractor's planar pieces of walls and the grid that clusters
// them by normal (private to the module).
#ifndef FacadePieces_h
#define FacadePieces_h

#include "vtkVector.h"
#include "vtkVectorOperators.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

namespace urbanlens
{
namespace facades
{
// vtkVector3d's operators compute as the hand-written ones did, to the bit
// (the façade table's numbers are compared across versions).
using Vec3 = vtkVector3d;

// One planar piece of a wall: a polygon, or a triangle of a non-planar polygon.
struct Piece
{
  std::vector<Vec3> Points;
  Vec3 Normal;   // unit
  Vec3 Centroid; // area centroid (vertex mean is enough for clustering)
  double Area;
  std::string SurfaceId;
};

// Newell normal (unnormalised, length = 2 * area) and vertex mean.
inline Vec3 NewellNormal(const std::vector<Vec3>& p)
{
  Vec3 n = { 0, 0, 0 };
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}

inline Vec3 Mean(const std::vector<Vec3>& p)
{
  Vec3 c = { 0, 0, 0 };
  for (const Vec3& q : p)
    c = c + q;
  return c * (1.0 / static_cast<double>(p.size()));
}

inline double MaxPlaneDistance(const std::vector<Vec3>& p, const Vec3& n, const Vec3& c)
{
  double d = 0;
  for (const Vec3& q : p)
    d = std::max(d, std::fabs((q - c).Dot(n)));
  return d;
}

inline bool MakePiece(std::vector<Vec3> pts, const std::string& sid, Piece& piece)
{
  Vec3 n = NewellNormal(pts);
  const double len = n.Norm();
  if (len < 1e-9)
  {
    return false;
  }
  piece.Points = std::move(pts);
  piece.Normal = n * (1.0 / len);
  piece.Area = 0.5 * len;
  piece.Centroid = Mean(piece.Points);
  piece.SurfaceId = sid;
  return true;
}

// The clusters of one wall by normal: a cube grid over the unit vectors
// with cells as wide as the chord of the angle tolerance, so that every
// normal within the tolerance of a query lies in the 27 cells around it.
// A wall triangulated into 100 000 pieces no longer tests each against
// every cluster.
class NormalGrid
{
public:
  explicit NormalGrid(double cosTolerance)
  {
    // Chord of the tolerance, a little more for rounding.
    const double chord = std::sqrt(std::max(0.0, 2.0 - 2.0 * cosTolerance));
    this->Cell = std::max(1e-3, 1.001 * chord + 1e-9);
  }
  void Add(const Vec3& n, std::size_t cluster)
  {
    this->Cells[this->Key(n, 0, 0, 0)].push_back(cluster);
  }
  // Clusters in the cells around n, in no particular order.
  void Near(const Vec3& n, std::vector<std::size_t>& out) const
  {
    out.clear();
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k)
        {
          auto it = this->Cells.find(this->Key(n, i, j, k));
          if (it != this->Cells.end())
            out.insert(out.end(), it->second.begin(), it->second.end());
        }
  }

private:
  long long Key(const Vec3& n, int i, int j, int k) const
  {
    // Unit vectors: at most 2 / Cell + 3 cells a side (< 2^20 for any tolerance).
    auto c = [this](double x, int d) {
      return static_cast<long long>(std::floor((x + 1.0) / this->Cell)) + d + 2;
    };
    return (c(n[0], i) << 42) | (c(n[1], j) << 21) | c(n[2], k);
  }
  double Cell;
  std::unordered_map<long long, std::vector<std::size_t>> Cells;
};
}
}

#endif
