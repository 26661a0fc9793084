// SPDX-License-Identifier: BSD-3-Clause
// Generators of small hostile inputs: CityGML boxes with chosen ids and
// textures, PNG files built byte by byte (valid, truncated, or claiming a
// huge size), 3-D MetaImages and type-wrong JSON. Nothing is copied from a
// real file; each generator writes exactly the defect its test names.
#ifndef HostileCorpus_h
#define HostileCorpus_h

#include <zlib.h>

#include <array>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace hostile
{
inline void Put32(std::string& s, std::uint32_t v)
{
  for (int k = 3; k >= 0; --k)
    s += static_cast<char>((v >> (8 * k)) & 0xff);
}

inline void Chunk(std::string& png, const char* type, const std::string& data)
{
  Put32(png, static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  png += body;
  Put32(png,
    static_cast<std::uint32_t>(
      crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}

/**
 * An 8-bit PNG of w x h pixels with `channels` (1 grey, 3 RGB) holding a
 * gradient; its IHDR may claim another size (a "bomb" claims far more
 * pixels than its data holds). The data chunk is zlib-compressed scanlines.
 */
inline std::string PNG(
  int w, int h, int channels = 3, std::uint32_t claimW = 0, std::uint32_t claimH = 0)
{
  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  Put32(ihdr, claimW ? claimW : static_cast<std::uint32_t>(w));
  Put32(ihdr, claimH ? claimH : static_cast<std::uint32_t>(h));
  ihdr += static_cast<char>(8);                     // bit depth
  ihdr += static_cast<char>(channels == 1 ? 0 : 2); // grey or RGB
  ihdr += std::string(3, '\0');                     // deflate, adaptive filter, no interlace
  Chunk(png, "IHDR", ihdr);
  std::string raw;
  for (int y = 0; y < h; ++y)
  {
    raw += '\0'; // filter: none
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c)
        raw += static_cast<char>((x * 7 + y * 13 + c * 50) & 0xff);
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string z(size, '\0');
  compress(reinterpret_cast<Bytef*>(&z[0]), &size, reinterpret_cast<const Bytef*>(raw.data()),
    static_cast<uLong>(raw.size()));
  z.resize(size);
  Chunk(png, "IDAT", z);
  Chunk(png, "IEND", "");
  return png;
}

/**
 * A baseline little-endian TIFF of `pages` 8-bit grey pages of w x h,
 * uncompressed, one strip each: VTK's reader takes several pages as a volume.
 */
inline std::string TIFF(int w, int h, int pages)
{
  auto put16 = [](std::string& s, unsigned v) {
    s += static_cast<char>(v & 0xff);
    s += static_cast<char>((v >> 8) & 0xff);
  };
  auto put32 = [&](std::string& s, unsigned v) {
    put16(s, v & 0xffff);
    put16(s, v >> 16);
  };
  const unsigned pixels = static_cast<unsigned>(w * h), entries = 8, ifdSize = 2 + entries * 12 + 4;
  std::string t = "II";
  put16(t, 42);
  put32(t, 8); // first IFD right after the header
  for (int p = 0; p < pages; ++p)
  {
    const unsigned ifd = static_cast<unsigned>(t.size()), data = ifd + ifdSize;
    put16(t, entries);
    auto entry = [&](unsigned tag, unsigned type, unsigned value) {
      put16(t, tag);
      put16(t, type);
      put32(t, 1);
      put32(t, value); // SHORT values sit in the low bytes
    };
    entry(256, 4, static_cast<unsigned>(w)); // ImageWidth
    entry(257, 4, static_cast<unsigned>(h)); // ImageLength
    entry(258, 3, 8);                        // BitsPerSample
    entry(259, 3, 1);                        // Compression: none
    entry(262, 3, 1);                        // Photometric: black is zero
    entry(273, 4, data);                     // StripOffsets
    entry(278, 4, static_cast<unsigned>(h)); // RowsPerStrip
    entry(279, 4, pixels);                   // StripByteCounts
    put32(t, p + 1 < pages ? data + pixels : 0);
    for (unsigned i = 0; i < pixels; ++i)
      t += static_cast<char>((i * 17 + p * 40) & 0xff);
  }
  return t;
}

/** A 3-D MetaImage (w x h x d bytes, data in the same file). */
inline std::string MetaImage3D(int w, int h, int d)
{
  std::string s = "ObjectType = Image\nNDims = 3\nDimSize = " + std::to_string(w) + " " +
    std::to_string(h) + " " + std::to_string(d) +
    "\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
  for (int i = 0; i < w * h * d; ++i)
    s += static_cast<char>(i & 0xff);
  return s;
}

inline std::string Ring(const std::string& id, const std::vector<std::array<double, 3>>& p)
{
  std::string s = "<gml:LinearRing gml:id=\"" + id + "\"><gml:posList srsDimension=\"3\">";
  for (const auto& q : p)
    s += std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " ";
  s += std::to_string(p[0][0]) + " " + std::to_string(p[0][1]) + " " + std::to_string(p[0][2]);
  return s + "</gml:posList></gml:LinearRing>";
}

/**
 * CityGML 2.0 with one 10 x 10 x 5 m box per id (side by side, 20 m apart),
 * four WallSurfaces, a roof and a ground surface. With `texture`, every wall
 * carries a ParameterizedTexture of that image URI.
 */
inline std::string Boxes(const std::vector<std::string>& ids, const std::string& texture = "")
{
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<core:CityModel "
                  "xmlns:core=\"http://www.opengis.net/citygml/2.0\" "
                  "xmlns:bldg=\"http://www.opengis.net/citygml/building/2.0\" "
                  "xmlns:app=\"http://www.opengis.net/citygml/appearance/2.0\" "
                  "xmlns:gml=\"http://www.opengis.net/gml\">\n"
                  "<gml:boundedBy><gml:Envelope srsName=\"EPSG:25833\" "
                  "srsDimension=\"3\"><gml:lowerCorner>390000 "
                  "5820000 30</gml:lowerCorner><gml:upperCorner>390010 5820010 "
                  "35</gml:upperCorner></gml:Envelope>"
                  "</gml:boundedBy>\n";
  std::string appearance;
  for (std::size_t b = 0; b < ids.size(); ++b)
  {
    const double x = 390000 + 20.0 * b, y = 5820000, z = 30;
    const std::array<double, 3> c[4] = { { x, y, z }, { x + 10, y, z }, { x + 10, y + 10, z },
      { x, y + 10, z } };
    const std::string tag = "b" + std::to_string(b);
    s += "<core:cityObjectMember><bldg:Building gml:id=\"" + ids[b] + "\">\n";
    auto surface = [&](const char* type, const std::string& id,
                     const std::vector<std::array<double, 3>>& p) {
      s += std::string("<bldg:boundedBy><bldg:") + type + " gml:id=\"" + id +
        "\"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember><gml:Polygon gml:id=\"" +
        id + "_p\"><gml:exterior>" + Ring(id + "_r", p) +
        "</gml:exterior></gml:Polygon></gml:surfaceMember></gml:MultiSurface></"
        "bldg:lod2MultiSurface></bldg:" +
        type + "></bldg:boundedBy>\n";
    };
    for (int k = 0; k < 4; ++k)
    {
      const auto& a = c[k];
      const auto& e = c[(k + 1) % 4];
      const std::string id = tag + "_w" + std::to_string(k);
      surface("WallSurface", id, { a, e, { e[0], e[1], z + 5 }, { a[0], a[1], z + 5 } });
      if (!texture.empty())
        appearance += "<app:surfaceDataMember><app:ParameterizedTexture><app:imageURI>" + texture +
          "</app:imageURI><app:target uri=\"#" + id +
          "_p\"><app:TexCoordList><app:textureCoordinates ring=\"#" + id +
          "_r\">0 0 1 0 1 1 0 1 0 0</app:textureCoordinates></app:TexCoordList></app:target>"
          "</app:ParameterizedTexture></app:surfaceDataMember>\n";
    }
    std::vector<std::array<double, 3>> roof, ground;
    for (int k = 0; k < 4; ++k)
    {
      roof.push_back({ c[k][0], c[k][1], z + 5 });
      ground.push_back(c[3 - k]);
    }
    surface("RoofSurface", tag + "_roof", roof);
    surface("GroundSurface", tag + "_ground", ground);
    if (!appearance.empty())
      s += "<app:appearance><app:Appearance><app:theme>photo</app:theme>" + appearance +
        "</app:Appearance></app:appearance>\n";
    appearance.clear();
    s += "</bldg:Building></core:cityObjectMember>\n";
  }
  return s + "</core:CityModel>\n";
}

inline void Write(const std::string& file, const std::string& bytes)
{
  std::ofstream(file, std::ios::binary) << bytes;
}
}

#endif
