// SPDX-License-Identifier: BSD-3-Clause
// The element handlers of the CityGML parser: what each start and end tag
// means for the building, surface, polygon, ring, attribute, texture or
// material being read.
#include "UrbanLensCityGMLParser.h"

#include "UrbanLensCitySurfaces.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace
{
using urbanlens_io::LocalName;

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

int CurrentDimension(const std::vector<int>& dims)
{
  return dims.empty() ? 3 : dims.back();
}
}

namespace urbanlens_io
{
void CityGMLParser::Start(const char* name, const char** atts)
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
      this->DefaultedBuildingIds += id ? 0 : 1;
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
    this->LodKind = std::strstr(local, "FootPrint") ? vtkCityModelReader::GroundSurface
      : std::strstr(local, "RoofEdge")              ? vtkCityModelReader::RoofSurface
                                                    : -1;
    return;
  }
  int st = SurfaceTypeOfName(local);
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

void CityGMLParser::FinishRing()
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

void CityGMLParser::End(const char* name)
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
}
