// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::IO: vtkCityGMLBuildingReader's parser. One streaming
// expat pass over a CityGML 1.0, 2.0 or 3.0 file (plain or gzip) into the
// format-independent ParsedCity. Elements are matched by local name, so
// 1.0/2.0 `bldg:boundedBy` and 3.0 `core:boundary` read alike. The element
// handlers are in UrbanLensCityGMLParser.cxx; the input (zlib, expat, the
// limits against crafted files, the progress) in UrbanLensCityGMLStream.cxx.
#ifndef UrbanLensCityGMLParser_h
#define UrbanLensCityGMLParser_h

#include "UrbanLensParsedCity.h"
#include "vtk_expat.h"

#include <array>
#include <cstring>
#include <functional>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

namespace urbanlens_io
{
class CityGMLParser;

/** What ParseInTwo did. */
enum class TwoHalves
{
  Parsed,    // both halves parsed; `first` holds the whole city
  Cancelled, // the caller's Cancelled said so
  Failed,    // a half failed: parse the file whole, for its own messages
  NotSplit   // no place to split (gzip, a root tag or members it cannot see): parse it whole
};

/**
 * Parses a plain CityGML file in two halves on two threads (this one and
 * another), split before the first top-level cityObjectMember after the
 * middle: each half is a document of its own (the second gets the root's
 * start tag with its namespaces first, the first the root's end tag last),
 * and the second half's city is appended to the first's with its indices
 * shifted (ParsedCity's AppendCity), so the result is the one-pass parse's.
 * Where a half fails (the other then stops), or the second half meets a
 * building without a gml:id (named by its place in the file), it returns
 * Failed: the caller parses the file whole.
 * `first` and `second` are set up alike (file, textures, Wanted, limits,
 * callbacks); progress and cancelling go through `first`'s callbacks, on
 * this thread only.
 */
TwoHalves ParseInTwo(CityGMLParser& first, CityGMLParser& second);

/** "bldg:Building" -> "Building". */
inline const char* LocalName(const char* name)
{
  const char* colon = std::strrchr(name, ':');
  return colon ? colon + 1 : name;
}

// All parsing state of one RequestData call: nothing survives it.
class CityGMLParser : public ParsedCity
{
public:
  CityGMLParser(const std::string& file, bool textures)
    : FileName(file)
    , ReadTextures(textures)
  {}

  /** Reads FileName; false, with Fatal set, when nothing could be read. */
  bool Parse();

  std::string FileName;
  bool ReadTextures;
  std::function<void(double)> Progress;   // the fraction of the file's bytes parsed
  std::function<bool()> Cancelled;        // asked after each block: true stops (no error)
  std::unordered_set<std::string> Wanted; // building/part ids whose geometry is kept; empty: all
  std::size_t MaximumTagLength = 1 << 20;
  std::size_t MaximumIdLength = 4096;
  // With a region (x/y box in CRS units), buildings not asked for are kept
  // where their polygons' box meets it: the neighbours a panorama shows.
  bool HasRegion = false;
  double Region[4] = { 0, 0, 0, 0 }; // xmin, xmax, ymin, ymax
  // A part of a plain file (ParseInTwo): expat is fed Prefix, the file's
  // bytes [RangeBegin, RangeEnd), then Suffix. Lines and byte offsets in
  // messages stay the file's.
  std::string Prefix, Suffix;
  std::size_t RangeBegin = 0;
  std::size_t RangeEnd = std::string::npos;
  // Buildings without a gml:id, named "building_N" by their place.
  int DefaultedBuildingIds = 0;

private:
  static void XMLCALL StartCallback(void* self, const XML_Char* name, const XML_Char** atts)
  {
    static_cast<CityGMLParser*>(self)->Start(name, atts);
  }
  static void XMLCALL EndCallback(void* self, const XML_Char* name)
  {
    static_cast<CityGMLParser*>(self)->End(name);
  }
  static void XMLCALL TextCallback(void* self, const XML_Char* s, int len)
  {
    CityGMLParser* p = static_cast<CityGMLParser*>(self);
    if (p->Collect)
    {
      p->Text.append(s, len);
    }
  }

  void Start(const char* name, const char** atts);
  void End(const char* name);
  bool IsWanted(const Polygon& p) const;
  void DropUnwantedOutsideRegion();
  bool TagLengthWithinLimit(const char* data, std::size_t n, std::size_t total);
  bool IdLengthWithinLimit(const char* name, const char** atts);
  void Error(const std::string& element, const std::string& what);
  void FinishRing();
  // The file's line of expat's current place (a part's expat counts from its Prefix).
  unsigned long SourceLine();
  long LineShift = 0;
  bool LineShiftKnown = false;

  XML_Parser X = nullptr;
  int Depth = 0;
  bool SawRoot = false;

  // Context, each as the depth at which it was entered (-1: not inside).
  int BuildingDepth = -1;
  std::vector<std::pair<int, std::string>> Parts;
  std::vector<std::pair<int, int>> Lods;
  std::vector<std::pair<int, int>> SurfaceStack; // (depth, index into Surfaces), innermost last
  int SkipDepth = -1;                            // inside a LoD4 interior
  int AttributeDepth = -1;                       // inside a building attribute element
  int AttributeKind =
    0; // 1 simple (its text), 2 gen 1.0/2.0 (name=, <value>), 3 gen 3.0 (<name>, <value>)
  std::string AttributeName, AttributeValue;
  int LodKind = -1;            // surface type a lod0FootPrint/lod0RoofEdge implies
  int InstallationDepth = -1;  // inside a BuildingInstallation
  std::vector<int> Dimensions; // (depth, srsDimension) pairs flattened
  int PolygonDepth = -1;
  Polygon Current;
  int RingDepth = -1;
  bool Interior = false;
  std::string RingId;
  std::vector<double> RingValues;
  bool RingBroken = false;
  int RingDim = 3;

  int TextureDepth = -1;
  int MaterialDepth = -1;
  std::array<float, 3> MaterialColor{ { 0.8f, 0.8f, 0.8f } };
  std::vector<std::string> MaterialTargets;
  std::vector<std::pair<int, std::string>> Containers; // (depth, gml:id) of geometry aggregates
  int TextureImage = -1;
  std::string TextureUri;
  std::string TargetPolygon;
  std::string TexRing;

  bool Collect = false;
  std::string Text;
  std::size_t BuildingFirstPolygon = 0; // Polygons.size() when the building began
  std::size_t BuildingFirstSurface = 0, BuildingFirstReference = 0, BuildingFirstAttribute = 0;
  bool BuildingWanted = true; // the building or one of its parts is asked for
  bool InTag = false;         // between '<' and '>' (across buffers)
  std::size_t TagLength = 0;  // bytes of the open tag so far
  std::size_t TagStart = 0;   // its offset in the file
  int CoordDim = 3;
  bool CoordCommas = false;
  int CoordKind = 0; // 1 posList, 2 pos, 3 coordinates, 4 imageURI, 5 textureCoordinates
};
}

#endif
