// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLBuildingReaderInternal.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUrbanLensCRS.h"
#include "vtk_expat.h"

#include <sys/stat.h>
#include <zlib.h>

#include <GeographicLib/LocalCartesian.hpp>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/ring.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

vtkStandardNewMacro(vtkCityGMLBuildingReader);

using urbanlens_io::BuildingAttribute;
using urbanlens_io::ParsedCity;
using urbanlens_io::Polygon;
using urbanlens_io::Reference;
using urbanlens_io::Ring;
using urbanlens_io::Surface;
using urbanlens_io::TextureTarget;

namespace
{
// x/y boxes (xmin, xmax, ymin, ymax) for the neighbourhood of asked buildings.
void GrowBox(const Polygon& p, double box[4])
{
  for (const Ring& r : p.Rings)
    for (std::size_t i = 0; i < r.Coords.size(); i += 3)
    {
      box[0] = std::min(box[0], r.Coords[i]);
      box[1] = std::max(box[1], r.Coords[i]);
      box[2] = std::min(box[2], r.Coords[i + 1]);
      box[3] = std::max(box[3], r.Coords[i + 1]);
    }
}

void EmptyBox(double box[4])
{
  box[0] = box[2] = std::numeric_limits<double>::infinity();
  box[1] = box[3] = -std::numeric_limits<double>::infinity();
}

bool BoxesMeet(const double a[4], const double b[4])
{
  return a[0] <= b[1] && a[1] >= b[0] && a[2] <= b[3] && a[3] >= b[2];
}
const char* LocalName(const char* name)
{
  const char* colon = std::strrchr(name, ':');
  return colon ? colon + 1 : name;
}

const char* Attribute(const char** atts, const char* localName)
{
  for (int i = 0; atts[i]; i += 2)
  {
    if (std::strcmp(LocalName(atts[i]), localName) == 0)
    {
      return atts[i + 1];
    }
  }
  return nullptr;
}

std::string StripHash(const char* s)
{
  while (*s == ' ' || *s == '\t' || *s == '\n' || *s == '\r')
  {
    ++s;
  }
  std::string r(*s == '#' ? s + 1 : s);
  while (!r.empty() && std::isspace(static_cast<unsigned char>(r.back())))
  {
    r.pop_back();
  }
  return r;
}

int SurfaceTypeOf(const char* local)
{
  if (!std::strcmp(local, "WallSurface"))
    return vtkCityGMLBuildingReader::WallSurface;
  if (!std::strcmp(local, "RoofSurface"))
    return vtkCityGMLBuildingReader::RoofSurface;
  if (!std::strcmp(local, "GroundSurface"))
    return vtkCityGMLBuildingReader::GroundSurface;
  if (!std::strcmp(local, "ClosureSurface"))
    return vtkCityGMLBuildingReader::ClosureSurface;
  if (!std::strcmp(local, "OuterCeilingSurface"))
    return vtkCityGMLBuildingReader::OuterCeilingSurface;
  if (!std::strcmp(local, "OuterFloorSurface"))
    return vtkCityGMLBuildingReader::OuterFloorSurface;
  if (!std::strcmp(local, "Window") || !std::strcmp(local, "WindowSurface"))
    return vtkCityGMLBuildingReader::WindowSurface;
  if (!std::strcmp(local, "Door") || !std::strcmp(local, "DoorSurface"))
    return vtkCityGMLBuildingReader::DoorSurface;
  if (!std::strcmp(local, "FloorSurface") || !std::strcmp(local, "CeilingSurface") ||
    !std::strcmp(local, "InteriorWallSurface"))
    return vtkCityGMLBuildingReader::OtherSurface;
  return -1;
}

// LoD4 interiors (rooms, their furniture and installations; CityGML 3.0's
// building rooms and furniture): skipped, only the outer shell is read.
// Building attributes kept in the output: 1 for the CityGML properties read
// under their local names, 2 for 1.0/2.0 generic attributes (name="..."),
// 3 for the 3.0 generic-attribute wrapper (<name>, <value> inside), 0 else.
int BuildingAttributeKind(const char* local)
{
  static const char* const simple[] = { "function", "usage", "class", "roofType", "measuredHeight",
    "storeysAboveGround", "storeysBelowGround", "yearOfConstruction", "yearOfDemolition", "name" };
  for (const char* s : simple)
    if (!std::strcmp(local, s))
      return 1;
  static const char* const generic[] = { "stringAttribute", "intAttribute", "doubleAttribute",
    "dateAttribute", "uriAttribute", "measureAttribute" };
  for (const char* s : generic)
    if (!std::strcmp(local, s))
      return 2;
  return !std::strcmp(local, "genericAttribute") ? 3 : 0;
}

bool IsInterior(const char* local)
{
  return !std::strcmp(local, "interiorRoom") || !std::strcmp(local, "interiorFurniture") ||
    !std::strcmp(local, "interiorBuildingInstallation") || !std::strcmp(local, "buildingRoom") ||
    !std::strcmp(local, "buildingFurniture") || !std::strcmp(local, "Room") ||
    !std::strcmp(local, "IntBuildingInstallation") || !std::strcmp(local, "BuildingFurniture");
}

// "lod2MultiSurface", "lod2Solid", ... -> 2; anything else -> -1.
int LodOf(const char* local)
{
  if (local[0] == 'l' && local[1] == 'o' && local[2] == 'd' && local[3] >= '0' && local[3] <= '4' &&
    local[4] != '\0')
  {
    return local[3] - '0';
  }
  return -1;
}

// Parses whitespace (and, for GML 2 coordinates, comma) separated numbers.
// Returns false on a token that is not a number.
bool ParseNumbers(const std::string& text, std::vector<double>& out, bool commas)
{
  const char* p = text.data();
  const char* end = p + text.size();
  auto isSep = [commas](char c) {
    return c == ' ' || c == '\n' || c == '\t' || c == '\r' || (commas && c == ',');
  };
  while (true)
  {
    while (p < end && isSep(*p))
    {
      ++p;
    }
    if (p >= end)
    {
      return true;
    }
    double v;
    auto res = std::from_chars(p, end, v);
    if (res.ec != std::errc())
    {
      // from_chars rejects "NaN"/"INF" spellings only in some forms; accept
      // them here so that the caller can report them as non-finite values.
      const char* tokEnd = p;
      while (tokEnd < end && !isSep(*tokEnd))
      {
        ++tokEnd;
      }
      std::string tok(p, tokEnd);
      char* parsed = nullptr;
      v = std::strtod(tok.c_str(), &parsed);
      if (parsed == tok.c_str() || *parsed != '\0')
      {
        return false;
      }
      p = tokEnd;
    }
    else
    {
      p = res.ptr;
      if (p < end && !isSep(*p))
      {
        return false;
      }
    }
    out.push_back(v);
  }
}

// All parsing state of one RequestData call: nothing survives it.
class Parser : public ParsedCity
{
public:
  Parser(const std::string& file, bool textures)
    : FileName(file)
    , ReadTextures(textures)
  {}

  bool Parse();

  std::string FileName;
  bool ReadTextures;
  std::function<void(double)> Progress;   // the fraction of the file's bytes parsed
  std::unordered_set<std::string> Wanted; // building/part ids whose geometry is kept; empty: all
  std::size_t MaximumTagLength = 1 << 20;
  std::size_t MaximumIdLength = 4096;
  // With a region (x/y box in CRS units), buildings not asked for are kept
  // where their polygons' box meets it: the neighbours a panorama shows.
  bool HasRegion = false;
  double Region[4] = { 0, 0, 0, 0 }; // xmin, xmax, ymin, ymax

private:
  static void XMLCALL StartCallback(void* self, const XML_Char* name, const XML_Char** atts)
  {
    static_cast<Parser*>(self)->Start(name, atts);
  }
  static void XMLCALL EndCallback(void* self, const XML_Char* name)
  {
    static_cast<Parser*>(self)->End(name);
  }
  static void XMLCALL TextCallback(void* self, const XML_Char* s, int len)
  {
    Parser* p = static_cast<Parser*>(self);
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

void Parser::Error(const std::string& element, const std::string& what)
{
  std::ostringstream s;
  s << this->FileName << ":" << XML_GetCurrentLineNumber(this->X) << ": <" << element << "> "
    << what;
  this->Errors.push_back(s.str());
}

int CurrentDimension(const std::vector<int>& dims)
{
  return dims.empty() ? 3 : dims.back();
}

void Parser::Start(const char* name, const char** atts)
{
  ++this->Depth;
  const char* local = LocalName(name);
  if (!this->IdLengthWithinLimit(name, atts))
  {
    return;
  }

  if (!this->SawRoot)
  {
    this->SawRoot = true;
    if (std::strcmp(local, "CityModel") != 0)
    {
      this->Fatal = this->FileName + ": not a CityGML document (root element is <" + name +
        ">, expected <CityModel>)";
      XML_StopParser(this->X, XML_FALSE);
      return;
    }
  }
  if (this->Version.empty())
  {
    for (int i = 0; atts[i]; i += 2)
    {
      const char* v = atts[i + 1];
      if (std::strncmp(atts[i], "xmlns", 5) == 0 && std::strstr(v, "opengis.net/citygml/"))
      {
        if (std::strstr(v, "/1.0"))
          this->Version = "1.0";
        else if (std::strstr(v, "/2.0"))
          this->Version = "2.0";
        else if (std::strstr(v, "/3.0"))
          this->Version = "3.0";
      }
    }
  }
  if (this->SrsName.empty())
  {
    if (const char* srs = Attribute(atts, "srsName"))
    {
      this->SrsName = srs;
    }
  }
  const char* dimAttr = Attribute(atts, "srsDimension");
  if (!dimAttr)
  {
    dimAttr = Attribute(atts, "dimension");
  }
  if (dimAttr)
  {
    this->Dimensions.push_back(this->Depth);
    this->Dimensions.push_back(std::atoi(dimAttr));
  }

  // Appearance (textures): independent of the geometry context.
  if (this->ReadTextures)
  {
    if (!std::strcmp(local, "X3DMaterial"))
    {
      this->MaterialDepth = this->Depth;
      this->MaterialColor = { { 0.8f, 0.8f, 0.8f } };
      this->MaterialTargets.clear();
      return;
    }
    if (this->MaterialDepth >= 0)
    {
      if (!std::strcmp(local, "diffuseColor") || !std::strcmp(local, "target"))
      {
        this->Collect = true;
        this->Text.clear();
        this->CoordKind = local[0] == 'd' ? 6 : 7;
      }
      return;
    }
    if (!std::strcmp(local, "ParameterizedTexture"))
    {
      this->TextureDepth = this->Depth;
      this->TextureImage = -1;
      return;
    }
    if (this->TextureDepth >= 0)
    {
      if (!std::strcmp(local, "imageURI"))
      {
        this->Collect = true;
        this->Text.clear();
        this->CoordKind = 4;
      }
      else if (!std::strcmp(local, "target"))
      {
        const char* uri = Attribute(atts, "uri");
        this->TargetPolygon = uri ? StripHash(uri) : std::string();
      }
      else if (!std::strcmp(local, "textureCoordinates"))
      {
        const char* ring = Attribute(atts, "ring");
        this->TexRing = ring ? StripHash(ring) : std::string();
        this->Collect = true;
        this->Text.clear();
        this->CoordKind = 5;
      }
      return;
    }
  }

  if (this->SkipDepth >= 0)
  {
    return;
  }
  if (!std::strcmp(local, "Building") || !std::strcmp(local, "BuildingPart"))
  {
    const char* id = Attribute(atts, "id");
    if (this->BuildingDepth < 0)
    {
      this->BuildingDepth = this->Depth;
      this->BuildingFirstPolygon = this->Polygons.size();
      this->BuildingFirstSurface = this->Surfaces.size();
      this->BuildingFirstReference = this->References.size();
      this->BuildingFirstAttribute = this->Attributes.size();
      this->BuildingIds.push_back(
        id ? id : "building_" + std::to_string(this->BuildingIds.size() + 1));
      this->BuildingWanted = this->Wanted.empty() || this->Wanted.count(this->BuildingIds.back());
    }
    else
    {
      this->Parts.emplace_back(
        this->Depth, id ? id : "part_" + std::to_string(this->Parts.size() + 1));
      this->BuildingWanted = this->BuildingWanted || this->Wanted.count(this->Parts.back().second);
    }
    return;
  }
  if (this->BuildingDepth < 0)
  {
    return;
  }
  if (this->AttributeDepth >= 0)
  {
    if ((this->AttributeKind == 2 && !std::strcmp(local, "value")) ||
      (this->AttributeKind == 3 && (!std::strcmp(local, "value") || !std::strcmp(local, "name"))))
    {
      this->Collect = true;
      this->Text.clear();
      this->CoordKind = local[0] == 'n' ? 9 : 10;
    }
    return;
  }
  if (this->PolygonDepth < 0 &&
    this->Depth == (this->Parts.empty() ? this->BuildingDepth : this->Parts.back().first) + 1)
  {
    const int kind = BuildingAttributeKind(local);
    if (kind)
    {
      this->AttributeDepth = this->Depth;
      this->AttributeKind = kind;
      this->AttributeValue.clear();
      const char* n = kind == 2 ? Attribute(atts, "name") : nullptr;
      this->AttributeName = kind == 1 ? local : (n ? n : "");
      if (kind == 1)
      {
        this->Collect = true;
        this->Text.clear();
        this->CoordKind = 8;
      }
      return;
    }
  }
  if (IsInterior(local))
  {
    this->SkipDepth = this->Depth;
    return;
  }
  if (this->InstallationDepth < 0 && std::strstr(local, "BuildingInstallation"))
  {
    this->InstallationDepth = this->Depth;
    return;
  }

  if (this->PolygonDepth < 0 &&
    (!std::strcmp(local, "MultiSurface") || !std::strcmp(local, "CompositeSurface") ||
      !std::strcmp(local, "Solid") || !std::strcmp(local, "Shell")))
  {
    if (const char* id = Attribute(atts, "id"))
      this->Containers.emplace_back(this->Depth, id);
    return;
  }
  int lod = LodOf(local);
  if (lod >= 0)
  {
    this->Lods.emplace_back(this->Depth, lod);
    this->LodKind = std::strstr(local, "FootPrint") ? vtkCityGMLBuildingReader::GroundSurface
      : std::strstr(local, "RoofEdge")              ? vtkCityGMLBuildingReader::RoofSurface
                                                    : -1;
    return;
  }
  int st = SurfaceTypeOf(local);
  if (st >= 0 && this->PolygonDepth < 0)
  {
    Surface surface;
    surface.Type = st;
    const char* id = Attribute(atts, "id");
    surface.GmlId = id ? id : std::string();
    surface.Building = static_cast<int>(this->BuildingIds.size()) - 1;
    surface.Owner = this->Parts.empty() ? this->BuildingIds.back() : this->Parts.back().second;
    this->SurfaceStack.emplace_back(this->Depth, static_cast<int>(this->Surfaces.size()));
    this->Surfaces.push_back(std::move(surface));
    return;
  }
  const int currentLod = this->Lods.empty() ? -1 : this->Lods.back().second;
  if (currentLod < 0)
  {
    return;
  }
  const int surfaceIndex = this->SurfaceStack.empty() ? -1 : this->SurfaceStack.back().second;

  if (this->PolygonDepth < 0)
  {
    if (!std::strcmp(local, "surfaceMember") || !std::strcmp(local, "patches") ||
      !std::strcmp(local, "surfaceMembers"))
    {
      const char* href = Attribute(atts, "href");
      if (href && surfaceIndex >= 0)
      {
        this->References.push_back({ StripHash(href), surfaceIndex });
      }
      return;
    }
    if (!std::strcmp(local, "Polygon") || !std::strcmp(local, "Triangle") ||
      !std::strcmp(local, "Rectangle") || !std::strcmp(local, "PolygonPatch"))
    {
      this->PolygonDepth = this->Depth;
      this->Current = Polygon();
      const char* id = Attribute(atts, "id");
      this->Current.Id = id ? id : std::string();
      this->Current.Building = static_cast<int>(this->BuildingIds.size()) - 1;
      this->Current.PartId = this->Parts.empty() ? std::string() : this->Parts.back().second;
      this->Current.LOD = currentLod;
      this->Current.Container =
        this->Containers.empty() ? std::string() : this->Containers.back().second;
      this->Current.Installation = this->InstallationDepth >= 0;
      if (surfaceIndex >= 0)
      {
        this->Current.Surface = surfaceIndex;
        this->Current.SurfaceType = this->Surfaces[surfaceIndex].Type;
      }
      else if (currentLod == 0)
      {
        // CityGML 2.0 lod0FootPrint / lod0RoofEdge say what the polygon is.
        this->Current.LodHint = this->LodKind;
      }
    }
    return;
  }

  // Inside a polygon.
  if (!std::strcmp(local, "LinearRing"))
  {
    this->RingDepth = this->Depth;
    const char* id = Attribute(atts, "id");
    this->RingId = id ? id : std::string();
    this->RingValues.clear();
    this->RingBroken = false;
    return;
  }
  if (!std::strcmp(local, "exterior") || !std::strcmp(local, "outerBoundaryIs"))
  {
    this->Interior = false;
    return;
  }
  if (!std::strcmp(local, "interior") || !std::strcmp(local, "innerBoundaryIs"))
  {
    this->Interior = true;
    return;
  }
  if (this->RingDepth >= 0)
  {
    if (!std::strcmp(local, "posList"))
      this->CoordKind = 1;
    else if (!std::strcmp(local, "pos"))
      this->CoordKind = 2;
    else if (!std::strcmp(local, "coordinates"))
      this->CoordKind = 3;
    else
      return;
    this->Collect = true;
    this->Text.clear();
    this->CoordDim = CurrentDimension(this->Dimensions);
    this->CoordCommas = this->CoordKind == 3;
  }
}

void Parser::FinishRing()
{
  const int dim = this->RingDim;
  Ring ring;
  ring.Id = this->RingId;
  const char* element = "gml:LinearRing";
  // Built only for a message: every ring of a city would pay for it.
  auto where = [this] {
    return " in polygon '" +
      (this->Current.Id.empty() ? std::string("(no id)") : this->Current.Id) + "'";
  };
  std::string problem;
  if (this->RingBroken)
  {
    problem = "has a coordinate that is not a number";
  }
  else if (dim != 2 && dim != 3)
  {
    problem = "has srsDimension " + std::to_string(dim) + " (only 2 and 3 are supported)";
  }
  else if (this->RingValues.size() % dim != 0)
  {
    problem = "has " + std::to_string(this->RingValues.size()) +
      " coordinate values, not a multiple of srsDimension " + std::to_string(dim);
  }
  else if (std::any_of(this->RingValues.begin(), this->RingValues.end(),
             [](double v) { return !std::isfinite(v); }))
  {
    problem = "has NaN or infinite coordinates";
  }
  if (problem.empty())
  {
    const int n = static_cast<int>(this->RingValues.size()) / dim;
    for (int i = 0; i < n; ++i)
    {
      const double p[3] = { this->RingValues[i * dim], this->RingValues[i * dim + 1],
        dim == 3 ? this->RingValues[i * dim + 2] : 0.0 };
      const std::size_t m = ring.Coords.size();
      // Drop repeated consecutive points: they carry no geometry.
      if (m >= 3 && p[0] == ring.Coords[m - 3] && p[1] == ring.Coords[m - 2] &&
        p[2] == ring.Coords[m - 1])
      {
        continue;
      }
      ring.Coords.insert(ring.Coords.end(), p, p + 3);
      ring.SourceIndex.push_back(i);
    }
    // The closing point repeats the first.
    ring.Closed = false;
    while (ring.SourceIndex.size() > 1 &&
      std::equal(ring.Coords.end() - 3, ring.Coords.end(), ring.Coords.begin()))
    {
      ring.Coords.resize(ring.Coords.size() - 3);
      ring.SourceIndex.pop_back();
      ring.Closed = true;
    }
    if (ring.SourceIndex.size() < 3)
    {
      problem = "has " + std::to_string(ring.SourceIndex.size()) +
        " distinct points (a ring needs at least 3)";
    }
  }
  if (!problem.empty())
  {
    if (this->Interior)
    {
      this->Error(element, problem + where() + "; interior ring skipped");
    }
    else
    {
      this->Error(element, problem + where() + "; polygon skipped");
      this->Current.Valid = false;
    }
    return;
  }
  if (!this->Interior)
  {
    if (!this->Current.Rings.empty() && !this->Current.Rings[0].Coords.empty())
    {
      this->Error(element, "is a second exterior ring" + where() + "; ignored");
      return;
    }
    this->Current.Rings.insert(this->Current.Rings.begin(), std::move(ring));
  }
  else
  {
    if (this->Current.Rings.empty())
    {
      this->Current.Rings.emplace_back(); // placeholder for the exterior
    }
    this->Current.Rings.push_back(std::move(ring));
  }
}

void Parser::End(const char* name)
{
  const char* local = LocalName(name);
  if (this->Collect)
  {
    this->Collect = false;
    switch (this->CoordKind)
    {
      case 1:
      case 2:
      case 3:
        this->RingDim = this->CoordDim;
        if (!ParseNumbers(this->Text, this->RingValues, this->CoordCommas))
        {
          this->RingBroken = true;
        }
        break;
      case 4:
        this->TextureUri = StripHash(this->Text.c_str());
        {
          auto it = std::find(this->Images.begin(), this->Images.end(), this->TextureUri);
          this->TextureImage = static_cast<int>(it - this->Images.begin());
          if (it == this->Images.end())
          {
            this->Images.push_back(this->TextureUri);
          }
        }
        break;
      case 6:
      {
        std::vector<double> rgb;
        if (ParseNumbers(this->Text, rgb, false) && rgb.size() >= 3)
          this->MaterialColor = { { static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
            static_cast<float>(rgb[2]) } };
        else
          this->Error(name, "is not an RGB colour; material colour ignored");
        break;
      }
      case 7:
        this->MaterialTargets.push_back(StripHash(this->Text.c_str()));
        break;
      case 5:
      {
        std::vector<double> uv;
        if (!ParseNumbers(this->Text, uv, false) || uv.size() % 2 != 0)
        {
          this->Error(name,
            "has malformed texture coordinates for ring '" + this->TexRing + "'; texture ignored");
        }
        else if (this->TextureImage >= 0 && !this->TexRing.empty() &&
          !this->RingTextures.count(this->TexRing))
        {
          TextureTarget t;
          t.Image = this->TextureImage;
          t.UV.assign(uv.begin(), uv.end());
          this->RingTextures.emplace(this->TexRing, std::move(t));
        }
        break;
      }
      case 8:
      case 10:
        this->AttributeValue = this->Text;
        break;
      case 9:
        this->AttributeName = this->Text;
        break;
      default:
        break;
    }
    this->CoordKind = 0;
  }
  if (this->Depth == this->AttributeDepth)
  {
    auto trim = [](std::string t) {
      const std::size_t b = t.find_first_not_of(" \t\r\n");
      const std::size_t e = t.find_last_not_of(" \t\r\n");
      return b == std::string::npos ? std::string() : t.substr(b, e - b + 1);
    };
    const std::string n = trim(this->AttributeName);
    if (!n.empty())
    {
      this->Attributes.push_back(
        { static_cast<int>(this->BuildingIds.size()) - 1, n, trim(this->AttributeValue) });
    }
    this->AttributeDepth = -1;
    this->AttributeKind = 0;
  }

  if (this->Depth == this->RingDepth)
  {
    if (this->Current.Valid)
    {
      this->FinishRing();
    }
    this->RingDepth = -1;
  }
  else if (this->Depth == this->PolygonDepth)
  {
    this->PolygonDepth = -1;
    if (this->Current.Valid &&
      (this->Current.Rings.empty() || this->Current.Rings[0].Coords.empty()))
    {
      this->Error(
        name, "in polygon '" + this->Current.Id + "' has no exterior ring; polygon skipped");
      this->Current.Valid = false;
    }
    if (this->Current.Valid && !this->HasRegion && !this->IsWanted(this->Current))
    {
      // Not asked for: its geometry is not kept, so that picking one
      // building out of a huge file needs memory for that building only.
    }
    else if (this->Current.Valid)
    {
      this->Polygons.push_back(std::move(this->Current));
    }
    else
    {
      ++this->Skipped;
    }
    this->Current = Polygon();
  }
  else if (this->Depth == this->SkipDepth)
  {
    this->SkipDepth = -1;
  }
  else if (this->Depth == this->InstallationDepth)
  {
    this->InstallationDepth = -1;
  }
  else if (!this->SurfaceStack.empty() && this->SurfaceStack.back().first == this->Depth)
  {
    this->SurfaceStack.pop_back();
  }
  else if (this->Depth == this->TextureDepth)
  {
    this->TextureDepth = -1;
  }
  else if (this->Depth == this->MaterialDepth)
  {
    // The first material naming a target wins (the file's first theme).
    for (const std::string& t : this->MaterialTargets)
      this->Materials.emplace(t, this->MaterialColor);
    this->MaterialDepth = -1;
  }
  else if (!this->Containers.empty() && this->Containers.back().first == this->Depth)
  {
    this->Containers.pop_back();
  }
  else if (!this->Lods.empty() && this->Lods.back().first == this->Depth)
  {
    this->Lods.pop_back();
  }
  else if (!this->Parts.empty() && this->Parts.back().first == this->Depth)
  {
    this->Parts.pop_back();
  }
  else if (this->Depth == this->BuildingDepth)
  {
    this->BuildingDepth = -1;
    if (this->HasRegion)
      this->DropUnwantedOutsideRegion();
    if (!this->BuildingWanted && this->Polygons.size() == this->BuildingFirstPolygon)
    {
      // Nothing of it is kept: neither are its surfaces and attributes, so
      // that memory does not grow with the buildings of the file.
      this->Surfaces.resize(this->BuildingFirstSurface);
      this->References.resize(this->BuildingFirstReference);
      this->Attributes.resize(this->BuildingFirstAttribute);
    }
  }
  if (!this->Dimensions.empty() && this->Dimensions[this->Dimensions.size() - 2] == this->Depth)
  {
    this->Dimensions.resize(this->Dimensions.size() - 2);
  }
  --this->Depth;
}

bool Parser::IsWanted(const Polygon& p) const
{
  return this->Wanted.empty() || this->Wanted.count(this->BuildingIds[p.Building]) ||
    this->Wanted.count(p.PartId);
}

// At the end of a building: the polygons not asked for stay only when their
// box meets the region, so memory holds the asked buildings and their
// neighbourhood, never the whole file.
void Parser::DropUnwantedOutsideRegion()
{
  const auto first =
    this->Polygons.begin() + static_cast<std::ptrdiff_t>(this->BuildingFirstPolygon);
  double box[4];
  EmptyBox(box);
  bool any = false;
  for (auto it = first; it != this->Polygons.end(); ++it)
  {
    if (!this->IsWanted(*it))
    {
      any = true;
      GrowBox(*it, box);
    }
  }
  if (any && !BoxesMeet(box, this->Region))
  {
    this->Polygons.erase(std::remove_if(first, this->Polygons.end(),
                           [this](const Polygon& p) { return !this->IsWanted(p); }),
      this->Polygons.end());
  }
}

// expat (before 2.6) re-scans an unfinished token from its start each time
// more data arrives, so one huge tag costs time quadratic in its length (a
// 100 MB gml:id took a minute and 1.8 GB). No real start tag comes near the
// limit; refusing it before expat sees it keeps the cost linear.
bool Parser::TagLengthWithinLimit(const char* data, std::size_t n, std::size_t total)
{
  const char* p = data;
  const char* end = data + n;
  while (p < end)
  {
    if (!this->InTag)
    {
      p = static_cast<const char*>(std::memchr(p, '<', static_cast<std::size_t>(end - p)));
      if (!p)
        return true;
      this->InTag = true;
      this->TagLength = 0;
      this->TagStart = total - n + static_cast<std::size_t>(p - data);
      ++p;
    }
    const char* close =
      static_cast<const char*>(std::memchr(p, '>', static_cast<std::size_t>(end - p)));
    this->TagLength += static_cast<std::size_t>((close ? close : end) - p);
    if (this->TagLength > this->MaximumTagLength)
    {
      this->Fatal = this->FileName + ": the tag at byte " + std::to_string(this->TagStart) +
        " is longer than " + std::to_string(this->MaximumTagLength) +
        " bytes (MaximumTagLength); not a CityGML file a producer writes";
      return false;
    }
    if (!close)
      return true;
    this->InTag = false;
    p = close + 1;
  }
  return true;
}

// Ids become names of output files and keys everywhere; one that is
// absurdly long is refused with the element it belongs to.
bool Parser::IdLengthWithinLimit(const char* name, const char** atts)
{
  for (int i = 0; atts[i]; i += 2)
  {
    if (std::strcmp(LocalName(atts[i]), "id") == 0 &&
      std::strlen(atts[i + 1]) > this->MaximumIdLength)
    {
      std::ostringstream s;
      s << this->FileName << ":" << XML_GetCurrentLineNumber(this->X) << ": <" << name
        << "> has a gml:id of " << std::strlen(atts[i + 1]) << " bytes (more than MaximumIdLength "
        << this->MaximumIdLength << ")";
      this->Fatal = s.str();
      XML_StopParser(this->X, XML_FALSE);
      return false;
    }
  }
  return true;
}

// zlib's message without the file name it prefixes.
std::string GzMessage(gzFile in)
{
  int code = 0;
  const char* what = gzerror(in, &code);
  std::string m = what && *what ? what : "read error";
  const std::size_t colon = m.rfind(": ");
  return colon == std::string::npos ? m : m.substr(colon + 2);
}

bool Parser::Parse()
{
  // zlib reads gzip-compressed files (.gml.gz) and plain ones alike, streaming.
  gzFile in = gzopen(this->FileName.c_str(), "rb");
  if (!in)
  {
    this->Fatal = this->FileName + ": cannot open file";
    return false;
  }
  gzbuffer(in, 1 << 18);
  this->X = XML_ParserCreate(nullptr);
  XML_SetUserData(this->X, this);
  XML_SetElementHandler(this->X, &Parser::StartCallback, &Parser::EndCallback);
  XML_SetCharacterDataHandler(this->X, &Parser::TextCallback);

  std::vector<char> buffer(1 << 18);
  bool ok = true;
  std::size_t total = 0;
  struct stat st;
  const double fileSize =
    ::stat(this->FileName.c_str(), &st) == 0 ? static_cast<double>(st.st_size) : 0.0;
  while (ok)
  {
    const int got = gzread(in, buffer.data(), static_cast<unsigned>(buffer.size()));
    if (got < 0 || (got < static_cast<int>(buffer.size()) && !gzeof(in)))
    {
      this->Fatal = this->FileName + ": cannot read " + (gzdirect(in) ? "file" : "gzip data") +
        " after " + std::to_string(total) + " bytes: " + GzMessage(in);
      ok = false;
      break;
    }
    total += static_cast<std::size_t>(got);
    const bool last = got < static_cast<int>(buffer.size());
    if (last && !gzdirect(in))
    {
      // A gzip stream cut short reads as end of file with an error state.
      int code = 0;
      const char* what = gzerror(in, &code);
      if (code != Z_OK && code != Z_STREAM_END)
      {
        this->Fatal = this->FileName + ": gzip data is truncated or corrupt after " +
          std::to_string(total) + " bytes: " + GzMessage(in);
        ok = false;
        break;
      }
    }
    if (!this->TagLengthWithinLimit(buffer.data(), static_cast<std::size_t>(got), total))
    {
      ok = false;
      break;
    }
    if (XML_Parse(this->X, buffer.data(), got, last) == XML_STATUS_ERROR)
    {
      if (this->Fatal.empty())
      {
        std::ostringstream s;
        if (total == 0)
        {
          s << this->FileName << ": file is empty";
        }
        else
        {
          s << this->FileName << ":" << XML_GetCurrentLineNumber(this->X) << ":"
            << XML_GetCurrentColumnNumber(this->X)
            << ": XML error: " << XML_ErrorString(XML_GetErrorCode(this->X))
            << (XML_GetErrorCode(this->X) == XML_ERROR_NO_ELEMENTS ? " (file truncated?)" : "");
        }
        this->Fatal = s.str();
      }
      ok = false;
    }
    if (this->Progress && fileSize > 0)
      this->Progress(
        std::min(1.0, static_cast<double>(gzoffset(in)) / fileSize)); // compressed bytes for .gz
    if (last)
    {
      break;
    }
  }
  gzclose(in);
  XML_ParserFree(this->X);
  this->X = nullptr;
  return ok && this->Fatal.empty();
}

// Pick the automatic origin: bounding-box centre, whole metres (or, for
// lat/lon, the centre itself) so that it prints and round-trips cleanly.
void AutomaticOriginOf(const std::vector<Polygon>& polys, bool geographic, double origin[3])
{
  double lo[3] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  for (const Polygon& p : polys)
  {
    for (const Ring& r : p.Rings)
    {
      for (std::size_t i = 0; i < r.Coords.size(); i += 3)
      {
        for (int k = 0; k < 3; ++k)
        {
          lo[k] = std::min(lo[k], r.Coords[i + k]);
          hi[k] = std::max(hi[k], r.Coords[i + k]);
        }
      }
    }
  }
  if (polys.empty())
  {
    origin[0] = origin[1] = origin[2] = 0.0;
    return;
  }
  for (int k = 0; k < 2; ++k)
  {
    origin[k] = 0.5 * (lo[k] + hi[k]);
    if (!geographic)
    {
      origin[k] = std::round(origin[k]);
    }
  }
  origin[2] = std::floor(lo[2]);
}

// Newell normal of a ring (length twice the area), local metric coordinates.
std::array<double, 3> NewellNormal(const std::vector<double>& c)
{
  std::array<double, 3> n{ { 0, 0, 0 } };
  const std::size_t m = c.size() / 3;
  for (std::size_t i = 0; i < m; ++i)
  {
    const double* a = &c[3 * i];
    const double* b = &c[3 * ((i + 1) % m)];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}

// Six times the signed volume a ring's fan contributes (divergence theorem):
// positive overall for a closed shell whose rings turn counter-clockwise seen
// from outside, as GML requires.
double SignedVolume6(const std::vector<double>& c)
{
  double v = 0;
  const std::size_t m = c.size() / 3;
  for (std::size_t i = 1; i + 1 < m; ++i)
  {
    const double* a = &c[0];
    const double* b = &c[3 * i];
    const double* d = &c[3 * (i + 1)];
    v += a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) +
      a[2] * (b[0] * d[1] - b[1] * d[0]);
  }
  return v;
}
}

int vtkCityGMLBuildingReader::ClassifyByNormal(double nz, double polygonMinZ, double buildingMinZ)
{
  if (nz > WallNormalLimit)
  {
    return RoofSurface;
  }
  if (nz < -WallNormalLimit)
  {
    return polygonMinZ <= buildingMinZ + GroundHeightTolerance ? GroundSurface
                                                               : OuterCeilingSurface;
  }
  return WallSurface;
}

namespace
{
// Buildings (or parts) whose geometry at the chosen LoD has no thematic
// surface at all (LoD1 blocks, a bare LoD2 gml:Solid): each polygon becomes
// its own wall, roof or ground surface by its normal, flagged as derived.
// Returns the number of such buildings.
int ClassifyUnthematicPolygons(std::vector<Polygon>& polys)
{
  std::map<std::pair<int, std::string>, std::vector<Polygon*>> units;
  for (Polygon& p : polys)
  {
    units[{ p.Building, p.PartId }].push_back(&p);
  }
  int classified = 0;
  for (auto& u : units)
  {
    std::vector<Polygon*>& members = u.second;
    if (std::any_of(
          members.begin(), members.end(), [](const Polygon* p) { return p->Surface >= 0; }))
    {
      continue;
    }
    members.erase(std::remove_if(members.begin(), members.end(),
                    [](const Polygon* p) { return p->Installation; }),
      members.end());
    if (members.empty())
    {
      continue;
    }
    ++classified;
    if (members.front()->LOD == 0)
    {
      for (Polygon* p : members)
      {
        if (p->LodHint >= 0)
        {
          p->SurfaceType = p->LodHint;
          p->Derived = true;
        }
      }
      continue;
    }
    // A shell written inside out (all rings clockwise) would swap roofs and
    // grounds: its signed volume tells.
    double volume = 0, zmin = std::numeric_limits<double>::max();
    for (const Polygon* p : members)
    {
      for (const Ring& r : p->Rings)
      {
        volume += SignedVolume6(r.Coords);
        for (std::size_t i = 2; i < r.Coords.size(); i += 3)
          zmin = std::min(zmin, r.Coords[i]);
      }
    }
    const double orientation = volume < 0 ? -1.0 : 1.0;
    for (Polygon* p : members)
    {
      const std::vector<double>& c = p->Rings[0].Coords;
      const std::array<double, 3> n = NewellNormal(c);
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len == 0)
      {
        continue;
      }
      double pzmin = std::numeric_limits<double>::max();
      for (std::size_t i = 2; i < c.size(); i += 3)
        pzmin = std::min(pzmin, c[i]);
      p->SurfaceType =
        vtkCityGMLBuildingReader::ClassifyByNormal(orientation * n[2] / len, pzmin, zmin);
      p->Derived = true;
    }
  }
  return classified;
}

// One SurfaceId per thematic-surface element: its gml:id, made unique with a
// "~N" suffix where the file repeats it, or "OWNER/Type[k]" (k-th surface of
// that type in its building or part, file order) where it has none. Polygons
// outside thematic surfaces are surfaces of their own ("OWNER/Polygon[k]"
// where they have no gml:id). Returns how many surfaces repeat an id.
int AssignSurfaceIds(ParsedCity& parser, std::vector<Polygon>& polys)
{
  int repeats = 0;
  std::unordered_map<std::string, int> uses;
  std::map<std::pair<std::string, int>, int> ordinal;
  for (Surface& s : parser.Surfaces)
  {
    if (s.GmlId.empty())
    {
      const int k = ++ordinal[{ s.Owner, s.Type }];
      s.Id = s.Owner + "/" + vtkCityGMLBuildingReader::GetSurfaceTypeName(s.Type) + "[" +
        std::to_string(k) + "]";
    }
    else
    {
      const int n = ++uses[s.GmlId];
      s.Id = n == 1 ? s.GmlId : s.GmlId + "~" + std::to_string(n);
      repeats += n > 1;
    }
  }
  std::map<std::string, int> loose;
  for (Polygon& p : polys)
  {
    if (p.Surface >= 0)
    {
      p.SurfaceId = parser.Surfaces[p.Surface].Id;
    }
    else if (!p.Id.empty())
    {
      p.SurfaceId = p.Id;
    }
    else
    {
      const std::string& owner = p.PartId.empty() ? parser.BuildingIds[p.Building] : p.PartId;
      p.SurfaceId = owner + "/Polygon[" + std::to_string(++loose[owner]) + "]";
    }
  }
  return repeats;
}
}

namespace
{
// Largest magnitude a CRS coordinate of a building may have: UTM northings
// with a zone prefix reach 3.3e7, Gauss-Krüger eastings 5.9e6; heights stay
// within a few km.
constexpr double MaxPlausibleCoordinate = 1.0e8;
constexpr double MaxPlausibleHeight = 1.0e5;
// Local coordinates further than this from the origin mean mixed-up data.
constexpr double MaxLocalDistance = 1.0e6;

std::string Num(double v)
{
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

void SwapAxes(std::vector<Polygon>& polys)
{
  for (Polygon& p : polys)
    for (Ring& r : p.Rings)
      for (std::size_t i = 0; i < r.Coords.size(); i += 3)
        std::swap(r.Coords[i], r.Coords[i + 1]);
}

// Leaves out every building that has a polygon for which bad(polygon)
// holds, with one line naming the first few. Returns how many were left out.
template<typename Bad>
int DropBuildings(std::vector<Polygon>& polys, const std::vector<std::string>& ids, Bad bad,
  const std::string& what, std::vector<std::string>& warnings, const std::string& file)
{
  std::set<int> dropped;
  std::string example;
  for (const Polygon& p : polys)
  {
    if (!dropped.count(p.Building))
    {
      std::string detail;
      if (bad(p, detail))
      {
        if (dropped.empty())
          example = detail;
        dropped.insert(p.Building);
      }
    }
  }
  if (dropped.empty())
    return 0;
  std::ostringstream s;
  s << file << ": " << dropped.size() << (dropped.size() == 1 ? " building" : " buildings")
    << " left out: " << what << " (";
  int n = 0;
  for (int b : dropped)
  {
    if (n++ == 3)
    {
      s << ", ...";
      break;
    }
    s << (n > 1 ? ", " : "") << ids[b];
  }
  s << "; " << example << ")";
  warnings.push_back(s.str());
  polys.erase(std::remove_if(polys.begin(), polys.end(),
                [&](const Polygon& p) { return dropped.count(p.Building) > 0; }),
    polys.end());
  return static_cast<int>(dropped.size());
}

// Six times the signed volume of each building's shell in raw coordinates
// (relative to its first point, for precision): only the sign is used.
std::vector<double> RawVolumes(const std::vector<Polygon>& polys)
{
  std::map<int, std::pair<std::array<double, 3>, double>> acc;
  for (const Polygon& p : polys)
  {
    auto it = acc.find(p.Building);
    if (it == acc.end())
    {
      const double* c = p.Rings[0].Coords.data();
      it =
        acc.emplace(p.Building, std::make_pair(std::array<double, 3>{ { c[0], c[1], c[2] } }, 0.0))
          .first;
    }
    const std::array<double, 3>& o = it->second.first;
    for (const Ring& r : p.Rings)
    {
      std::vector<double> rel(r.Coords);
      for (std::size_t i = 0; i < rel.size(); ++i)
        rel[i] -= o[i % 3];
      it->second.second += SignedVolume6(rel);
    }
  }
  std::vector<double> out;
  for (const auto& a : acc)
    out.push_back(a.second.second);
  return out;
}

// Checks the raw CRS coordinates against the CRS; may swap axes, drop the
// CRS (degrees that are not degrees) or leave buildings out, each with one
// warning. Returns whether the coordinates are (still) geographic.
bool CheckCoordinates(std::vector<Polygon>& polys, const std::vector<std::string>& ids,
  vtkUrbanLensCRS* crs, const std::string& file, std::vector<std::string>& warnings)
{
  DropBuildings(
    polys, ids,
    [](const Polygon& p, std::string& detail) {
      for (const Ring& r : p.Rings)
        for (std::size_t i = 0; i < r.Coords.size(); i += 3)
          if (std::fabs(r.Coords[i]) > MaxPlausibleCoordinate ||
            std::fabs(r.Coords[i + 1]) > MaxPlausibleCoordinate ||
            std::fabs(r.Coords[i + 2]) > MaxPlausibleHeight)
          {
            detail =
              "point " + Num(r.Coords[i]) + " " + Num(r.Coords[i + 1]) + " " + Num(r.Coords[i + 2]);
            return true;
          }
      return false;
    },
    "coordinates too large for any CRS", warnings, file);
  if (polys.empty())
    return crs->IsGeographic();

  double lo[3] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  auto bounds = [&]() {
    for (int k = 0; k < 3; ++k)
      lo[k] = std::numeric_limits<double>::max(), hi[k] = -lo[k];
    for (const Polygon& p : polys)
      for (const Ring& r : p.Rings)
        for (std::size_t i = 0; i < r.Coords.size(); i += 3)
          for (int k = 0; k < 3; ++k)
            lo[k] = std::min(lo[k], r.Coords[i + k]), hi[k] = std::max(hi[k], r.Coords[i + k]);
  };
  bounds();
  const std::string code = "EPSG:" + std::to_string(crs->GetEPSG());

  if (crs->IsGeographic())
  {
    if (crs->GetLongitudeFirst())
    {
      SwapAxes(polys); // the CRS's name says longitude first
      bounds();
    }
    auto within = [&](int k, double limit) { return lo[k] >= -limit && hi[k] <= limit; };
    const bool latLon = within(0, 90) && within(1, 180);
    const bool lonLat = within(0, 180) && within(1, 90);
    if (!latLon && lonLat)
    {
      warnings.push_back(file + ": the first coordinate reaches " +
        Num(std::fabs(lo[0]) > hi[0] ? lo[0] : hi[0]) + ", not a latitude of the geographic CRS " +
        code + ": coordinates read as longitude, latitude (axes swapped)");
      SwapAxes(polys);
    }
    else if (!latLon)
    {
      warnings.push_back(file + ": coordinates up to " +
        Num(std::max(std::fabs(lo[0]), std::fabs(hi[0]))) +
        " cannot be degrees of the geographic CRS " + code +
        " (metres?): read as metres in an unknown CRS, without latitude/longitude; name the right "
        "CRS with --crs");
      crs->SetSrsName("");
      return false;
    }
    else
    {
      // Both orders fit: GML rings turn counter-clockwise seen from outside,
      // which in (latitude, longitude, height), a left-handed frame, gives
      // shells a negative volume. Most shells positive: longitude first.
      int negative = 0, positive = 0;
      for (double v : RawVolumes(polys))
        (v < 0 ? negative : positive) += v != 0;
      if (positive > 0 && positive >= 3 * negative)
      {
        warnings.push_back(file + ": " + std::to_string(positive) + " of " +
          std::to_string(positive + negative) +
          " building shells turn clockwise when read latitude first, as when longitude is written "
          "first: "
          "coordinates read as longitude, latitude (axes swapped) for the geographic CRS " +
          code);
        SwapAxes(polys);
      }
    }
    return true;
  }

  // Projected: the centre should fall within (near) the CRS's area of use.
  double area[4];
  if (crs->CanConvertToGeographic() && crs->GetAreaOfUse(area))
  {
    const double c[3] = { 0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.0 };
    const double swapped[3] = { c[1], c[0], 0.0 };
    auto inside = [&](const double* p, double margin) {
      double llh[3];
      return crs->ToGeographic(p, llh) && llh[1] >= area[0] - margin &&
        llh[1] <= area[2] + margin && llh[0] >= area[1] - margin && llh[0] <= area[3] + margin;
    };
    // Data in a UTM or Gauss-Krüger zone often reaches several degrees
    // beyond the zone's official area of use.
    constexpr double margin = 3.0;
    if (!inside(c, margin) && inside(swapped, 0.0))
    {
      warnings.push_back(file + ": coordinates (centre " + Num(c[0]) + " " + Num(c[1]) +
        ") lie outside the area of use of " + code +
        " but inside it with the axes swapped: read as northing, easting");
      SwapAxes(polys);
    }
    else if (!inside(c, 0.0))
    {
      warnings.push_back(file + ": coordinates (centre " + Num(c[0]) + " " + Num(c[1]) +
        ") lie outside the area of use of " + code + " (longitude " + Num(area[0]) + " to " +
        Num(area[2]) + ", latitude " + Num(area[1]) + " to " + Num(area[3]) +
        "): latitude/longitude may be meaningless; name the right CRS with --crs");
    }
  }
  return false;
}

// After the conversion to the local frame: no building whose coordinates are
// not finite or lie absurdly far from the others goes on to the geometry
// filters (CGAL among them).
int DropImplausibleLocal(std::vector<Polygon>& polys, const std::vector<std::string>& ids,
  std::vector<std::string>& warnings, const std::string& file)
{
  return DropBuildings(
    polys, ids,
    [](const Polygon& p, std::string& detail) {
      for (const Ring& r : p.Rings)
        for (std::size_t i = 0; i < r.Coords.size(); ++i)
          if (!std::isfinite(r.Coords[i]) || std::fabs(r.Coords[i]) > MaxLocalDistance)
          {
            detail = "local coordinate " + Num(r.Coords[i]) + " m";
            return true;
          }
      return false;
    },
    "not finite or over 1000 km from the other buildings in the local frame", warnings, file);
}

// Accepted but broken rings, counted for the report (GDAL and PROJ accept
// such data too; the user should know it is there). A self-intersecting ring
// is tested in its own plane: the 2-D projection along the dominant axis of
// its Newell normal keeps every crossing.
void CountRingDefects(const std::vector<Polygon>& polys, const std::vector<std::string>& ids,
  const std::string& file, std::vector<std::string>& warnings, int& unclosed, int& selfIntersecting)
{
  namespace bg = boost::geometry;
  using Point2 = bg::model::d2::point_xy<double>;
  using OpenRing = bg::model::ring<Point2, true, false>;
  unclosed = selfIntersecting = 0;
  std::string unclosedExample, crossingExample;
  OpenRing flat;
  for (const Polygon& p : polys)
  {
    for (const Ring& r : p.Rings)
    {
      if (r.Coords.empty())
        continue;
      const std::string where = (p.Id.empty() ? "a polygon" : "polygon '" + p.Id + "'") +
        " of building '" + (p.Building >= 0 ? ids[p.Building] : std::string("?")) + "'";
      if (!r.Closed && unclosed++ == 0)
        unclosedExample = where;
      const std::size_t n = r.Coords.size() / 3;
      if (n < 4) // a triangle cannot cross itself
        continue;
      double normal[3] = { 0, 0, 0 };
      for (std::size_t i = 0; i < n; ++i)
      {
        const double* a = &r.Coords[3 * i];
        const double* b = &r.Coords[3 * ((i + 1) % n)];
        normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
        normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
        normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
      }
      // A ring that crosses itself can have a Newell normal near zero (a bow
      // tie's two halves cancel): then the plane of its most spread points.
      const double* p0 = &r.Coords[0];
      auto sub = [&](std::size_t i, double d[3]) {
        for (int k = 0; k < 3; ++k)
          d[k] = r.Coords[3 * i + k] - p0[k];
      };
      std::size_t far = 0;
      double farD = -1, d[3], f[3], c[3], spread[3] = { 0, 0, 0 }, spreadLen = 0;
      for (std::size_t i = 1; i < n; ++i)
      {
        sub(i, d);
        const double len = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if (len > farD)
          farD = len, far = i;
      }
      sub(far, f);
      for (std::size_t i = 1; i < n; ++i)
      {
        sub(i, d);
        c[0] = f[1] * d[2] - f[2] * d[1];
        c[1] = f[2] * d[0] - f[0] * d[2];
        c[2] = f[0] * d[1] - f[1] * d[0];
        const double len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        if (len > spreadLen)
          spreadLen = len, std::copy(c, c + 3, spread);
      }
      const double newell =
        std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
      const double* axis = newell > 1e-3 * spreadLen ? normal : spread;
      int drop = 0;
      for (int k = 1; k < 3; ++k)
        if (std::fabs(axis[k]) > std::fabs(axis[drop]))
          drop = k;
      const int u = (drop + 1) % 3, v = (drop + 2) % 3;
      flat.clear();
      for (std::size_t i = 0; i < n; ++i)
        flat.emplace_back(r.Coords[3 * i + u], r.Coords[3 * i + v]);
      if (bg::intersects(flat) && selfIntersecting++ == 0)
        crossingExample = where;
    }
  }
  if (unclosed)
    warnings.push_back(file + ": " + std::to_string(unclosed) +
      " rings are not closed (the last point does not repeat the first; closed as read), e.g. in " +
      unclosedExample);
  if (selfIntersecting)
    warnings.push_back(file + ": " + std::to_string(selfIntersecting) +
      " rings intersect themselves (kept; their triangulation may be wrong), e.g. in " +
      crossingExample);
}

std::size_t CountBuildings(const std::vector<Polygon>& polys)
{
  std::set<int> buildings;
  for (const Polygon& p : polys)
    buildings.insert(p.Building);
  return buildings.size();
}
}

int urbanlens_io::SurfaceTypeOfName(const char* name)
{
  return SurfaceTypeOf(name);
}

vtkCityGMLBuildingReader::vtkCityGMLBuildingReader()
  : CRS(vtkUrbanLensCRS::New())
{
  this->SetNumberOfInputPorts(0);
}

vtkCityGMLBuildingReader::~vtkCityGMLBuildingReader()
{
  this->SetFileName(nullptr);
  this->SetSrsNameOverride(nullptr);
  this->CRS->Delete();
}

const char* vtkCityGMLBuildingReader::GetSurfaceTypeName(int type)
{
  switch (type)
  {
    case WallSurface:
      return "Wall";
    case RoofSurface:
      return "Roof";
    case GroundSurface:
      return "Ground";
    case ClosureSurface:
      return "Closure";
    case OuterCeilingSurface:
      return "OuterCeiling";
    case OuterFloorSurface:
      return "OuterFloor";
    case WindowSurface:
      return "Window";
    case DoorSurface:
      return "Door";
    default:
      return "Other";
  }
}

void vtkCityGMLBuildingReader::AddBuildingId(const std::string& id)
{
  this->BuildingIds.push_back(id);
  this->Modified();
}

void vtkCityGMLBuildingReader::RemoveAllBuildingIds()
{
  if (!this->BuildingIds.empty())
  {
    this->BuildingIds.clear();
    this->Modified();
  }
}

namespace
{
// `radius` metres in CRS units: divided by the unit factor, or in degrees.
double NeighbourhoodGrowth(const std::string& srsName, double radius)
{
  vtkNew<vtkUrbanLensCRS> crs;
  crs->SetSrsName(srsName.c_str());
  if (crs->IsGeographic())
  {
    // A degree of longitude at 80° latitude: no shorter one is met by city
    // data, so the box grows at least the radius in either axis order.
    return radius / (111320.0 * std::cos(80.0 * 3.14159265358979323846 / 180.0));
  }
  return crs->GetUnitFactor() > 0 ? radius / crs->GetUnitFactor() : radius;
}

// The x/y box of the polygons `wanted` accepts, grown by `grow`.
template<typename Wanted>
void NeighbourhoodOf(
  const std::vector<Polygon>& polys, Wanted wanted, double grow, double region[4])
{
  EmptyBox(region);
  for (const Polygon& p : polys)
    if (wanted(p))
      GrowBox(p, region);
  region[0] -= grow;
  region[1] += grow;
  region[2] -= grow;
  region[3] += grow;
}
}

bool vtkCityGMLBuildingReader::ReadFile(urbanlens_io::ParsedCity& city)
{
  // Parsing is most of the time (the first 80 % of the progress; two passes
  // share it), building the polygons the last fifth.
  auto configured = [this](Parser& parser, double from, double span) {
    parser.Progress = [this, from, span](
                        double fraction) { this->UpdateProgress(from + span * fraction); };
    parser.Wanted.insert(this->BuildingIds.begin(), this->BuildingIds.end());
    parser.MaximumTagLength = static_cast<std::size_t>(this->MaximumTagLength);
    parser.MaximumIdLength = static_cast<std::size_t>(this->MaximumIdLength);
  };
  Parser parser(this->FileName, this->ReadTextures);
  const bool twoPasses = this->NeighbourhoodRadius >= 0 && !this->BuildingIds.empty();
  configured(parser, 0.0, twoPasses ? 0.4 : 0.8);
  bool ok = parser.Parse();
  if (ok && this->NeighbourhoodRadius >= 0 && !this->BuildingIds.empty() &&
    !parser.Polygons.empty())
  {
    // Second pass: the asked buildings' box is known only now. Streaming
    // twice costs time; holding every building of a huge file costs memory.
    double region[4];
    NeighbourhoodOf(
      parser.Polygons, [](const Polygon&) { return true; },
      NeighbourhoodGrowth(
        this->SrsNameOverride && *this->SrsNameOverride ? this->SrsNameOverride : parser.SrsName,
        this->NeighbourhoodRadius),
      region);
    Parser second(this->FileName, this->ReadTextures);
    configured(second, 0.4, 0.4);
    second.HasRegion = true;
    std::copy(region, region + 4, second.Region);
    ok = second.Parse();
    city = std::move(static_cast<ParsedCity&>(second));
    return ok;
  }
  city = std::move(static_cast<ParsedCity&>(parser));
  return ok;
}

void vtkCityGMLBuildingReader::ReportError(const std::string& message)
{
  this->Errors.push_back(message);
  vtkErrorMacro(<< message);
}

int vtkCityGMLBuildingReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  this->Errors.clear();
  this->SkippedPolygons = 0;
  this->UnclosedRings = this->SelfIntersectingRings = this->ImplausibleBuildings = 0;
  this->DuplicateSurfaceIds = 0;
  this->Version.clear();
  this->CRS->SetSrsName("");
  this->UpdateProgress(0.0);

  if (!this->FileName || !*this->FileName)
  {
    this->ReportError("no FileName set");
    return 0;
  }

  ParsedCity parser;
  bool parsed = false;
  try
  {
    parsed = this->ReadFile(parser);
  }
  catch (const std::exception& e)
  {
    parser.Fatal = std::string(this->FileName) + ": " + e.what();
  }
  for (const std::string& e : parser.Errors)
  {
    this->ReportError(e);
  }
  for (const std::string& w : parser.Warnings)
  {
    vtkWarningMacro(<< w);
  }
  this->SkippedPolygons = parser.Skipped;
  if (!parsed || !parser.Fatal.empty())
  {
    this->ReportError(
      parser.Fatal.empty() ? std::string(this->FileName) + ": could not be read" : parser.Fatal);
    return 0;
  }
  this->Version = parser.Version.empty() ? "unknown" : parser.Version;
  const bool overridden = this->SrsNameOverride && *this->SrsNameOverride;
  const std::string srsName = overridden ? std::string(this->SrsNameOverride) : parser.SrsName;
  if (!this->CRS->SetSrsName(srsName))
  {
    vtkWarningMacro(<< this->FileName << ": coordinate reference system '" << srsName << "'"
                    << (overridden ? " (given instead of the file's)" : "")
                    << " not understood; coordinates are used as they are");
  }
  bool geographic = this->CRS->IsGeographic();
  std::size_t buildingsBefore = 0; // for the implausible-building count

  // Building selection (Building or BuildingPart gml:id).
  std::vector<Polygon>& polys = parser.Polygons;
  if (!this->BuildingIds.empty())
  {
    std::set<std::string> wanted(this->BuildingIds.begin(), this->BuildingIds.end());
    std::set<std::string> found;
    for (const std::string& id : parser.BuildingIds)
    {
      if (wanted.count(id))
        found.insert(id);
    }
    for (const Polygon& p : polys)
    {
      if (wanted.count(p.PartId))
        found.insert(p.PartId);
    }
    for (const std::string& id : this->BuildingIds)
    {
      if (!found.count(id))
      {
        std::ostringstream s;
        s << this->FileName << ": no building or building part with gml:id '" << id << "' ("
          << parser.BuildingIds.size() << " buildings";
        for (std::size_t i = 0; i < parser.BuildingIds.size() && i < 5; ++i)
        {
          s << (i ? ", " : "; e.g. ") << parser.BuildingIds[i];
        }
        s << ")";
        this->ReportError(s.str());
        return 0;
      }
    }
    auto isWanted = [&](const Polygon& p) {
      return wanted.count(parser.BuildingIds[p.Building]) || wanted.count(p.PartId);
    };
    // Other buildings stay where their box meets the asked ones' grown box
    // (the CityGML parser already kept only those; CityJSON holds all).
    std::vector<char> neighbour(parser.BuildingIds.size(), 0);
    if (this->NeighbourhoodRadius >= 0)
    {
      double region[4];
      NeighbourhoodOf(polys, isWanted,
        NeighbourhoodGrowth(overridden ? std::string(this->SrsNameOverride) : parser.SrsName,
          this->NeighbourhoodRadius),
        region);
      std::vector<std::array<double, 4>> boxes(parser.BuildingIds.size());
      for (auto& b : boxes)
        EmptyBox(b.data());
      for (const Polygon& p : polys)
        if (!isWanted(p))
          GrowBox(p, boxes[p.Building].data());
      for (std::size_t b = 0; b < boxes.size(); ++b)
        neighbour[b] = BoxesMeet(boxes[b].data(), region);
    }
    polys.erase(std::remove_if(polys.begin(), polys.end(),
                  [&](const Polygon& p) { return !isWanted(p) && !neighbour[p.Building]; }),
      polys.end());
  }

  // Semantics by reference: a thematic surface may point (xlink:href) at a
  // polygon that is written inline elsewhere, e.g. inside lod2Solid.
  {
    std::unordered_map<std::string, int> byId;
    for (const Reference& r : parser.References)
    {
      byId.emplace(r.PolygonId, r.Surface);
    }
    for (Polygon& p : polys)
    {
      if (p.Surface < 0 && !p.Id.empty())
      {
        auto it = byId.find(p.Id);
        if (it != byId.end())
        {
          p.Surface = it->second;
          p.SurfaceType = parser.Surfaces[it->second].Type;
        }
      }
    }
  }
  // The same polygon read twice (inline in two places) is kept once; a
  // repeated gml:id on different geometry (invalid, but FME writes it) is not
  // the same polygon and is kept.
  // A copy in a thematic surface gives the kept one its semantics (lod2Solid
  // comes before boundedBy in CityGML 2.0).
  {
    std::unordered_map<std::string_view, std::size_t> first;
    std::unordered_multimap<std::string_view, std::size_t> more; // same id, other geometry
    first.reserve(polys.size());
    std::vector<char> drop(polys.size(), 0);
    for (std::size_t i = 0; i < polys.size(); ++i)
    {
      Polygon& p = polys[i];
      if (p.Id.empty())
        continue;
      const std::string_view id(p.Id);
      auto it = first.emplace(id, i);
      if (it.second)
        continue;
      auto same = [&](std::size_t j) {
        if (polys[j].Rings[0].Coords != p.Rings[0].Coords)
          return false;
        if (polys[j].Surface < 0 && p.Surface >= 0)
        {
          polys[j].Surface = p.Surface;
          polys[j].SurfaceType = p.SurfaceType;
        }
        return true;
      };
      bool duplicate = same(it.first->second);
      for (auto r = more.equal_range(id); !duplicate && r.first != r.second; ++r.first)
        duplicate = same(r.first->second);
      if (duplicate)
        drop[i] = 1;
      else
        more.emplace(id, i);
    }
    first.clear();
    more.clear();
    std::size_t w = 0;
    for (std::size_t i = 0; i < polys.size(); ++i)
    {
      if (drop[i])
        continue;
      if (w != i)
        polys[w] = std::move(polys[i]);
      ++w;
    }
    polys.resize(w);
  }

  // Level of detail per building (or building part): the requested one, or
  // the highest the building has.
  std::map<std::pair<int, std::string>, int> unitLod;
  {
    std::map<std::pair<int, std::string>, std::set<int>> lodsOf;
    for (const Polygon& p : polys)
    {
      lodsOf[{ p.Building, p.PartId }].insert(p.LOD);
    }
    int missing = 0;
    std::string example;
    for (const auto& u : lodsOf)
    {
      if (this->LOD < 0)
      {
        unitLod[u.first] = *u.second.rbegin();
      }
      else if (u.second.count(this->LOD))
      {
        unitLod[u.first] = this->LOD;
      }
      else
      {
        unitLod[u.first] = -1;
        if (missing++ == 0)
        {
          example = u.first.second.empty() ? parser.BuildingIds[u.first.first] : u.first.second;
          example += " has LoD";
          for (int l : u.second)
            example += " " + std::to_string(l);
        }
      }
    }
    if (missing)
    {
      vtkWarningMacro(<< this->FileName << ": " << missing << " of " << lodsOf.size()
                      << " buildings have no LoD" << this->LOD
                      << " geometry and are left out (e.g. " << example << ")");
    }
    polys.erase(std::remove_if(polys.begin(), polys.end(),
                  [&](const Polygon& p) {
                    return unitLod[{ p.Building, p.PartId }] != p.LOD;
                  }),
      polys.end());
  }

  // Plausibility of the coordinates for the declared CRS: axis order, degrees
  // that are not degrees, absurd values. What cannot be placed is reported
  // and left out; nothing non-finite or absurd goes further.
  {
    std::vector<std::string> warnings;
    buildingsBefore = CountBuildings(polys);
    geographic = CheckCoordinates(polys, parser.BuildingIds, this->CRS, this->FileName, warnings);
    for (const std::string& w : warnings)
      vtkWarningMacro(<< w);
  }

  if (polys.empty() && !parser.BuildingIds.empty() && !unitLod.empty())
  {
    // Buildings with geometry, none of it usable: nothing to work on.
    this->ReportError(std::string(this->FileName) + ": none of its " +
      std::to_string(parser.BuildingIds.size()) + " buildings has usable " +
      (this->LOD < 0 ? std::string("") : "LoD" + std::to_string(this->LOD) + " ") + "geometry");
    return 0;
  }
  if (polys.empty())
  {
    if (this->LOD < 0)
      vtkWarningMacro(<< this->FileName << ": no building polygons found (in any LoD)");
    else
      vtkWarningMacro(<< this->FileName << ": no LOD" << this->LOD << " building polygons found");
  }

  // Local origin.
  double origin[3];
  if (this->OriginMode == UserOrigin)
  {
    std::copy(this->Origin, this->Origin + 3, origin);
  }
  else
  {
    AutomaticOriginOf(polys, geographic, origin);
  }
  std::copy(origin, origin + 3, this->LocalOrigin);
  double originLLH[3] = { std::nan(""), std::nan(""), std::nan("") };
  if (!polys.empty() || this->OriginMode == UserOrigin)
  {
    if (!this->CRS->ToGeographic(origin, originLLH))
    {
      originLLH[0] = originLLH[1] = originLLH[2] = std::nan("");
    }
  }
  GeographicLib::LocalCartesian enu;
  if (geographic)
  {
    enu.Reset(origin[0], origin[1], origin[2]);
  }
  // Every ring into the local metric frame, in double precision (float32
  // only on output): the classification below needs metric normals. CRS
  // units (US survey feet, ...) become metres.
  const double unit[3] = { geographic ? 1.0 : this->CRS->GetUnitFactor(),
    geographic ? 1.0 : this->CRS->GetUnitFactor(),
    geographic ? 1.0 : this->CRS->GetVerticalUnitFactor() };
  for (Polygon& p : polys)
  {
    for (Ring& r : p.Rings)
    {
      for (std::size_t i = 0; i < r.Coords.size(); i += 3)
      {
        double* c = &r.Coords[i];
        if (geographic)
        {
          enu.Forward(c[0], c[1], c[2], c[0], c[1], c[2]);
        }
        else
        {
          for (int k = 0; k < 3; ++k)
          {
            c[k] = (c[k] - origin[k]) * unit[k];
          }
        }
      }
    }
  }

  {
    std::vector<std::string> warnings;
    DropImplausibleLocal(polys, parser.BuildingIds, warnings, this->FileName);
    this->ImplausibleBuildings = static_cast<int>(buildingsBefore - CountBuildings(polys));
    CountRingDefects(polys, parser.BuildingIds, this->FileName, warnings, this->UnclosedRings,
      this->SelfIntersectingRings);
    for (const std::string& w : warnings)
      vtkWarningMacro(<< w);
    if (polys.empty() && !unitLod.empty())
    {
      this->ReportError(
        std::string(this->FileName) + ": no building with usable coordinates remains");
      return 0;
    }
  }
  const int derivedUnits = ClassifyUnthematicPolygons(polys);
  const int duplicates = AssignSurfaceIds(parser, polys);
  this->DuplicateSurfaceIds = duplicates;
  if (duplicates > 0)
  {
    vtkWarningMacro(
      << this->FileName << ": " << duplicates
      << " thematic surfaces repeat the gml:id of an earlier one (invalid GML); each is "
         "kept as its own surface (SurfaceId gets a '~N' suffix, SurfaceGmlId keeps the id "
         "as written)");
  }
  (void)derivedUnits;

  // Output.
  vtkIdType numRings = 0, numPoints = 0;
  for (const Polygon& p : polys)
  {
    for (const Ring& r : p.Rings)
    {
      numRings += r.Coords.empty() ? 0 : 1;
      numPoints += static_cast<vtkIdType>(r.Coords.size() / 3);
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(numPoints);
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(numRings, numPoints);

  auto makeString = [&](const char* name) {
    vtkNew<vtkStringArray> a;
    a->SetName(name);
    a->SetNumberOfValues(numRings);
    output->GetCellData()->AddArray(a);
    return a.GetPointer();
  };
  vtkNew<vtkUnsignedCharArray> surfaceType;
  surfaceType->SetName("SurfaceType");
  surfaceType->SetNumberOfValues(numRings);
  vtkNew<vtkIntArray> buildingIndex;
  buildingIndex->SetName("BuildingIndex");
  buildingIndex->SetNumberOfValues(numRings);
  vtkNew<vtkIdTypeArray> polygonIndex;
  polygonIndex->SetName("PolygonIndex");
  polygonIndex->SetNumberOfValues(numRings);
  vtkNew<vtkIntArray> ringIndex;
  ringIndex->SetName("RingIndex");
  ringIndex->SetNumberOfValues(numRings);
  vtkNew<vtkUnsignedCharArray> lod;
  lod->SetName("LOD");
  lod->SetNumberOfValues(numRings);
  vtkNew<vtkIntArray> textureIndex;
  textureIndex->SetName("TextureIndex");
  textureIndex->SetNumberOfValues(numRings);
  vtkStringArray* surfaceId = makeString("SurfaceId");
  vtkStringArray* surfaceGmlId = makeString("SurfaceGmlId");
  vtkNew<vtkUnsignedCharArray> derived;
  derived->SetName("SurfaceDerived");
  derived->SetNumberOfValues(numRings);
  vtkStringArray* polygonId = makeString("PolygonId");
  vtkStringArray* buildingId = makeString("BuildingId");
  vtkStringArray* partId = makeString("BuildingPartId");
  vtkNew<vtkUnsignedCharArray> materialColor;
  materialColor->SetName("MaterialColor"); // RGBA; alpha 0 where no X3DMaterial applies
  materialColor->SetNumberOfComponents(4);
  materialColor->SetNumberOfTuples(numRings);
  bool anyMaterial = false;
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  // Allocated at the first textured ring: most city files have none, and at
  // 100 000 buildings the zeros were 29 MB at the reader's peak.
  bool anyTexture = false;

  // Output building indices follow the file order of the buildings kept.
  std::vector<int> buildingMap(parser.BuildingIds.size(), -1);
  vtkNew<vtkStringArray> buildingIds;
  buildingIds->SetName("BuildingIds");
  for (const Polygon& p : polys)
  {
    if (buildingMap[p.Building] < 0)
    {
      buildingMap[p.Building] =
        static_cast<int>(buildingIds->InsertNextValue(parser.BuildingIds[p.Building]));
    }
  }

  vtkIdType pointId = 0, cellId = 0;
  std::vector<vtkIdType> ids;
  for (std::size_t pi = 0; pi < polys.size(); ++pi)
  {
    const Polygon& p = polys[pi];
    for (std::size_t ri = 0; ri < p.Rings.size(); ++ri)
    {
      const Ring& r = p.Rings[ri];
      if (r.Coords.empty())
      {
        continue;
      }
      const std::size_t n = r.Coords.size() / 3;
      ids.resize(n);
      for (std::size_t i = 0; i < n; ++i)
      {
        points->SetPoint(pointId, &r.Coords[3 * i]);
        ids[i] = pointId++;
      }
      int tex = -1;
      auto texIt = r.Id.empty() ? parser.RingTextures.end() : parser.RingTextures.find(r.Id);
      if (texIt != parser.RingTextures.end())
      {
        const TextureTarget& t = texIt->second;
        const int sourceCount = static_cast<int>(t.UV.size() / 2);
        if (r.SourceIndex.back() < sourceCount)
        {
          tex = t.Image;
          anyTexture = true;
          if (tcoords->GetNumberOfTuples() != numPoints)
          {
            tcoords->SetNumberOfTuples(numPoints);
            tcoords->Fill(0.0);
          }
          for (std::size_t i = 0; i < n; ++i)
          {
            const int s = r.SourceIndex[i];
            tcoords->SetTypedTuple(ids[i], &t.UV[2 * s]);
          }
        }
        else
        {
          this->ReportError(std::string(this->FileName) + ": texture coordinates of ring '" + r.Id +
            "' have " + std::to_string(sourceCount) + " points, the ring more; texture ignored");
        }
      }
      cells->InsertNextCell(static_cast<vtkIdType>(n), ids.data());
      surfaceType->SetValue(cellId, static_cast<unsigned char>(p.SurfaceType));
      surfaceId->SetValue(cellId, p.SurfaceId);
      surfaceGmlId->SetValue(cellId, p.Surface >= 0 ? parser.Surfaces[p.Surface].GmlId : p.Id);
      derived->SetValue(cellId, p.Derived ? 1 : 0);
      polygonId->SetValue(cellId, p.Id);
      buildingId->SetValue(cellId, parser.BuildingIds[p.Building]);
      partId->SetValue(cellId, p.PartId);
      buildingIndex->SetValue(cellId, buildingMap[p.Building]);
      polygonIndex->SetValue(cellId, static_cast<vtkIdType>(pi));
      ringIndex->SetValue(cellId, static_cast<int>(ri));
      lod->SetValue(cellId, static_cast<unsigned char>(p.LOD));
      textureIndex->SetValue(cellId, tex);
      unsigned char rgba[4] = { 0, 0, 0, 0 };
      static const std::string none;
      const std::string& surfaceGml = p.Surface >= 0 ? parser.Surfaces[p.Surface].GmlId : none;
      for (const std::string* key : { &p.Id, &surfaceGml, &p.Container })
      {
        auto m = key->empty() ? parser.Materials.end() : parser.Materials.find(*key);
        if (m != parser.Materials.end())
        {
          for (int k = 0; k < 3; ++k)
            rgba[k] = static_cast<unsigned char>(
              std::lround(255.0f * std::min(1.0f, std::max(0.0f, m->second[k]))));
          rgba[3] = 255;
          anyMaterial = true;
          break;
        }
      }
      materialColor->SetTypedTuple(cellId, rgba);
      ++cellId;
    }
  }
  output->SetPoints(points);
  output->SetPolys(cells);
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(surfaceType);
  cd->AddArray(buildingIndex);
  cd->AddArray(polygonIndex);
  cd->AddArray(ringIndex);
  cd->AddArray(lod);
  cd->AddArray(textureIndex);
  cd->AddArray(derived);
  cd->SetScalars(surfaceType);
  if (anyMaterial)
    cd->AddArray(materialColor);
  if (anyTexture)
  {
    output->GetPointData()->SetTCoords(tcoords);
  }

  // Field data: everything a downstream filter needs to go back to the CRS.
  vtkFieldData* fd = output->GetFieldData();
  auto addString = [fd](const char* name, const std::string& value) {
    vtkNew<vtkStringArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    fd->AddArray(a);
  };
  auto addInt = [fd](const char* name, int value) {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    fd->AddArray(a);
  };
  auto addVec = [fd](const char* name, const double v[3]) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(3);
    a->InsertNextTuple(v);
    fd->AddArray(a);
  };
  addString("FileName", this->FileName);
  addString("CityGMLVersion", this->Version);
  addString("SrsName", srsName);
  addString("FileSrsName", parser.SrsName);
  addString("CRSDescription", this->CRS->GetDescription());
  addString("CRSKind", vtkUrbanLensCRS::KindToString(this->CRS->GetKind()));
  addInt("EPSG", this->CRS->GetEPSG());
  addInt("VerticalEPSG", this->CRS->GetVerticalEPSG());
  addVec("Origin", origin);
  addVec(
    "UnitFactor", unit); // metres per CRS unit along x, y, z: local = (crs - Origin) * UnitFactor
  addVec("OriginLatLonHeight", originLLH);
  addString("LocalFrame", geographic ? "enu" : "shifted");
  fd->AddArray(buildingIds);
  {
    // The LoD each output building was read from (its parts may differ: the highest).
    vtkNew<vtkIntArray> buildingLod;
    buildingLod->SetName("BuildingLOD");
    buildingLod->SetNumberOfValues(buildingIds->GetNumberOfValues());
    buildingLod->Fill(-1);
    for (const Polygon& p : polys)
    {
      const int b = buildingMap[p.Building];
      buildingLod->SetValue(b, std::max(buildingLod->GetValue(b), p.LOD));
    }
    fd->AddArray(buildingLod);
  }
  {
    // One row per attribute of an output building (its parts' included).
    vtkNew<vtkIntArray> index;
    index->SetName("BuildingAttributeIndex");
    vtkNew<vtkStringArray> name, value;
    name->SetName("BuildingAttributeName");
    value->SetName("BuildingAttributeValue");
    for (const BuildingAttribute& a : parser.Attributes)
    {
      const int b = a.Building >= 0 ? buildingMap[a.Building] : -1;
      if (b < 0)
        continue;
      index->InsertNextValue(b);
      name->InsertNextValue(a.Name);
      value->InsertNextValue(a.Value);
    }
    fd->AddArray(index);
    fd->AddArray(name);
    fd->AddArray(value);
  }
  vtkNew<vtkStringArray> textures;
  textures->SetName("TextureFiles");
  std::string dir(this->FileName);
  std::size_t slash = dir.find_last_of('/');
  dir = slash == std::string::npos ? std::string() : dir.substr(0, slash + 1);
  for (const std::string& image : parser.Images)
  {
    textures->InsertNextValue(!image.empty() && image[0] == '/' ? image : dir + image);
  }
  fd->AddArray(textures);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCityGMLBuildingReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent
     << "LOD: " << (this->LOD < 0 ? std::string("highest per building") : std::to_string(this->LOD))
     << "\n";
  os << indent << "BuildingIds:";
  for (const std::string& id : this->BuildingIds)
  {
    os << " " << id;
  }
  os << (this->BuildingIds.empty() ? " (all)\n" : "\n");
  os << indent << "SrsNameOverride: " << (this->SrsNameOverride ? this->SrsNameOverride : "(none)")
     << "\n";
  os << indent << "OriginMode: " << (this->OriginMode == UserOrigin ? "User" : "Automatic") << "\n";
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2]
     << "\n";
  os << indent << "ReadTextures: " << (this->ReadTextures ? "On" : "Off") << "\n";
  os << indent << "NeighbourhoodRadius: " << this->NeighbourhoodRadius
     << (this->NeighbourhoodRadius < 0 ? " (asked buildings only)" : " m") << "\n";
  os << indent << "MaximumTagLength: " << this->MaximumTagLength << "\n";
  os << indent << "MaximumIdLength: " << this->MaximumIdLength << "\n";
  os << indent << "LocalOrigin (last update): " << this->LocalOrigin[0] << " "
     << this->LocalOrigin[1] << " " << this->LocalOrigin[2] << "\n";
  os << indent << "CityGMLVersion (last update): " << this->Version << "\n";
  os << indent << "CRS:\n";
  this->CRS->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Errors (last update): " << this->Errors.size() << "\n";
  os << indent << "SkippedPolygons (last update): " << this->SkippedPolygons << "\n";
  os << indent << "UnclosedRings (last update): " << this->UnclosedRings << "\n";
  os << indent << "SelfIntersectingRings (last update): " << this->SelfIntersectingRings << "\n";
  os << indent << "ImplausibleBuildings (last update): " << this->ImplausibleBuildings << "\n";
  os << indent << "DuplicateSurfaceIds (last update): " << this->DuplicateSurfaceIds << "\n";
}
