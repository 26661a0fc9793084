// SPDX-License-Identifier: BSD-3-Clause
// Writes a CityGML file whose longest wall ring is grown to N points on its
// own edges (UrbanLensDenseRing.h), for profiling and reproducing issue 26:
//   MakeDenseRing Data/CityGML_v2.gml ring200k.gml 200000 [--once] [--bulge M]
// (--once: every point written once instead of twice in a row; --bulge M:
// every point moved up to M metres out of the wall's plane, a bent wall).
#include "UrbanLensDenseRing.h"

#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

int main(int argc, char* argv[])
{
  urbanlens_dense::Options options;
  bool good = argc >= 4;
  for (int i = 4; good && i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--once"))
      options.Repeat = false;
    else if (!std::strcmp(argv[i], "--bulge") && i + 1 < argc)
      options.Bulge = std::atof(argv[++i]);
    else
      good = false;
  }
  if (!good)
  {
    std::cerr << "usage: MakeDenseRing SOURCE.gml OUT.gml POINTS [--once] [--bulge M]\n";
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in)
  {
    std::cerr << "MakeDenseRing: cannot read " << argv[1] << "\n";
    return 3;
  }
  options.Points = std::strtoull(argv[3], nullptr, 10);
  const urbanlens_dense::Result r = urbanlens_dense::Densify(text.str(), options);
  if (!r.Error.empty())
  {
    std::cerr << "MakeDenseRing: " << argv[1] << ": " << r.Error << "\n";
    return 3;
  }
  std::ofstream out(argv[2], std::ios::binary);
  out << r.Text;
  if (!out)
  {
    std::cerr << "MakeDenseRing: cannot write " << argv[2] << "\n";
    return 4;
  }
  std::cout << argv[2] << ": wall " << r.WallId << ", " << r.Corners << " corners -> " << r.Distinct
            << " distinct points, " << r.Written << " positions\n";
  return 0;
}
