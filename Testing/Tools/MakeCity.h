// SPDX-License-Identifier: BSD-3-Clause
// A synthetic LoD2 city in CityGML 2.0: N gable-roofed houses on a jittered
// grid in EPSG:25833 (UTM zone 33N, Berlin-sized coordinates), each with a
// ground surface, four walls (two gables), two roof planes, gml:ids on the
// building and every surface, and bldg:function / roofType / measuredHeight.
// Deterministic: the same (count, seed) writes the same bytes on every
// platform (its own SplitMix64 and fixed-format numbers, no <random>
// distributions, whose output the standard leaves to the library).
// Shared by Testing/Tools/MakeCity.cxx and the `urbanlens bench` city row.
#ifndef MakeCity_h
#define MakeCity_h

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace urbanlens
{
class CityMaker
{
public:
  explicit CityMaker(std::uint64_t seed)
    : State(seed)
  {}

  /** The id `MakeCity` gives building `index` (0-based). */
  static std::string BuildingId(long long index)
  {
    char id[32];
    std::snprintf(id, sizeof(id), "BLDG_%07lld", index);
    return id;
  }

  /** Writes `count` buildings to `out`; false when a write failed. */
  bool Write(std::FILE* out, long long count)
  {
    this->Out = out;
    const int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(double(count)))));
    const double x0 = 386000.0, y0 = 5816000.0, pitch = 24.0;
    char buffer[512];
    std::snprintf(buffer, sizeof(buffer),
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<core:CityModel xmlns:core=\"http://www.opengis.net/citygml/2.0\" "
      "xmlns:bldg=\"http://www.opengis.net/citygml/building/2.0\" "
      "xmlns:gml=\"http://www.opengis.net/gml\">\n"
      "<gml:name>synthetic LoD2 city, %lld buildings</gml:name>\n"
      "<gml:boundedBy><gml:Envelope srsName=\"EPSG:25833\" srsDimension=\"3\">"
      "<gml:lowerCorner>%.2f %.2f 30</gml:lowerCorner>"
      "<gml:upperCorner>%.2f %.2f 80</gml:upperCorner></gml:Envelope></gml:boundedBy>\n",
      count, x0, y0, x0 + columns * pitch, y0 + columns * pitch);
    this->Put(buffer);
    static const char* functions[] = { "31001_1000", "31001_1000", "31001_1000", "31001_2000",
      "31001_3000", "31001_1010" };
    for (long long b = 0; b < count; ++b)
    {
      const double cx = x0 + (b % columns + 0.5) * pitch + this->Uniform(-2.0, 2.0);
      const double cy = y0 + (b / columns + 0.5) * pitch + this->Uniform(-2.0, 2.0);
      const double width = this->Uniform(8.0, 14.0), depth = this->Uniform(10.0, 18.0);
      const double angle = this->Uniform(-0.35, 0.35);
      const double ground = 34.0 + this->Uniform(0.0, 3.0);
      const double eaves = ground + this->Uniform(5.0, 14.0);
      const double ridge = eaves + this->Uniform(2.5, 5.5);
      const char* function = functions[this->Next() % 6];
      // Footprint corners counter-clockwise from above; the ridge runs
      // along the depth (local y) through the middle of the width.
      const double c = std::cos(angle), s = std::sin(angle);
      auto at = [&](double u, double v, double z, double* p) {
        p[0] = cx + c * u - s * v;
        p[1] = cy + s * u + c * v;
        p[2] = z;
      };
      const double hw = 0.5 * width, hd = 0.5 * depth;
      double g[4][3], e[4][3], r[2][3];
      const double corner[4][2] = { { -hw, -hd }, { hw, -hd }, { hw, hd }, { -hw, hd } };
      for (int k = 0; k < 4; ++k)
      {
        at(corner[k][0], corner[k][1], ground, g[k]);
        at(corner[k][0], corner[k][1], eaves, e[k]);
      }
      at(0, -hd, ridge, r[0]);
      at(0, hd, ridge, r[1]);
      const std::string id = BuildingId(b);
      std::snprintf(buffer, sizeof(buffer),
        "<core:cityObjectMember>\n<bldg:Building gml:id=\"%s\">\n"
        "<bldg:function>%s</bldg:function>\n<bldg:roofType>1030</bldg:roofType>\n"
        "<bldg:measuredHeight uom=\"m\">%.2f</bldg:measuredHeight>\n",
        id.c_str(), function, ridge - ground);
      this->Put(buffer);
      // Rings outward-facing (counter-clockwise seen from outside), closed.
      const double* groundRing[] = { g[0], g[3], g[2], g[1], g[0] };
      this->Surface("GroundSurface", id, "G", groundRing, 5);
      // Bottom edge in footprint order, then up: the ring faces outward.
      const double* gable1[] = { g[0], g[1], e[1], r[0], e[0], g[0] };
      const double* wall1[] = { g[1], g[2], e[2], e[1], g[1] };
      const double* gable2[] = { g[2], g[3], e[3], r[1], e[2], g[2] };
      const double* wall2[] = { g[3], g[0], e[0], e[3], g[3] };
      this->Surface("WallSurface", id, "W1", gable1, 6);
      this->Surface("WallSurface", id, "W2", wall1, 5);
      this->Surface("WallSurface", id, "W3", gable2, 6);
      this->Surface("WallSurface", id, "W4", wall2, 5);
      const double* roof1[] = { e[1], e[2], r[1], r[0], e[1] };
      const double* roof2[] = { e[3], e[0], r[0], r[1], e[3] };
      this->Surface("RoofSurface", id, "R1", roof1, 5);
      this->Surface("RoofSurface", id, "R2", roof2, 5);
      this->Put("</bldg:Building>\n</core:cityObjectMember>\n");
    }
    this->Put("</core:CityModel>\n");
    return this->Ok;
  }

private:
  std::uint64_t Next()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform(double a, double b) { return a + (b - a) * ((this->Next() >> 11) * 0x1.0p-53); }
  void Put(const char* text)
  {
    if (std::fputs(text, this->Out) < 0)
      this->Ok = false;
  }
  void Surface(
    const char* type, const std::string& id, const char* suffix, const double* const* ring, int n)
  {
    char buffer[2048];
    int used = std::snprintf(buffer, sizeof(buffer),
      "<bldg:boundedBy>\n<bldg:%s gml:id=\"%s_%s\">\n<bldg:lod2MultiSurface>\n<gml:MultiSurface>\n"
      "<gml:surfaceMember>\n<gml:Polygon>\n<gml:exterior>\n<gml:LinearRing>\n"
      "<gml:posList srsDimension=\"3\">",
      type, id.c_str(), suffix);
    for (int k = 0; k < n; ++k)
      used += std::snprintf(buffer + used, sizeof(buffer) - used,
        k ? " %.2f %.2f %.2f" : "%.2f %.2f %.2f", ring[k][0], ring[k][1], ring[k][2]);
    std::snprintf(buffer + used, sizeof(buffer) - used,
      "</gml:posList>\n</gml:LinearRing>\n</gml:exterior>\n</gml:Polygon>\n</gml:surfaceMember>\n"
      "</gml:MultiSurface>\n</bldg:lod2MultiSurface>\n</bldg:%s>\n</bldg:boundedBy>\n",
      type);
    this->Put(buffer);
  }

  std::uint64_t State;
  std::FILE* Out = nullptr;
  bool Ok = true;
};
}

#endif
