// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCityJSONBuildingReader.h"

#include "UrbanLensCitySurfaces.h"
#include "UrbanLensParsedCity.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkObjectFactory.h"
#include "vtk_jsoncpp.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <sstream>

vtkStandardNewMacro(vtkCityJSONBuildingReader);

using urbanlens_io::BuildingAttribute;
using urbanlens_io::ParsedCity;
using urbanlens_io::Polygon;
using urbanlens_io::Ring;
using urbanlens_io::Surface;

namespace
{
// The whole file, gzip or plain (zlib reads both), or false.
bool ReadAll(const std::string& file, std::string& text, std::string& error)
{
  gzFile in = gzopen(file.c_str(), "rb");
  if (!in)
  {
    error = file + ": cannot open file";
    return false;
  }
  char buffer[1 << 16];
  int got;
  while ((got = gzread(in, buffer, sizeof(buffer))) > 0)
  {
    text.append(buffer, static_cast<std::size_t>(got));
  }
  int code = Z_OK;
  gzerror(in, &code);
  gzclose(in);
  if (got < 0 || (code != Z_OK && code != Z_STREAM_END))
  {
    error = file + ": cannot read the file (corrupt or truncated gzip data?)";
    return false;
  }
  return true;
}

std::string AsText(const Json::Value& v)
{
  if (v.isString())
    return v.asString();
  if (v.isNull())
    return "";
  Json::StreamWriterBuilder w;
  w["indentation"] = "";
  return Json::writeString(w, v);
}

// CityJSON LoD ("2.2", 2, "1") as a number.
double LodValue(const Json::Value& v)
{
  if (v.isNumeric())
    return v.asDouble();
  if (v.isString())
    return std::atof(v.asCString());
  return -1;
}

class Converter
{
public:
  Converter(const std::string& file, ParsedCity& city)
    : File(file)
    , City(city)
  {}

  bool Convert(const Json::Value& root);

  std::size_t MaximumIdLength = 4096;
  bool ReadTextures = true;
  // Called with the share of the objects converted; false stops (cancelled).
  std::function<bool(double)> Step;

private:
  void AddObject(const std::string& id, const Json::Value& object, int building,
    const std::string& part, bool installation, int depth);
  void Walk(const Json::Value& b, const Json::Value& values, const Json::Value& texture, int level,
    const Json::Value& surfaces, const std::string& where);
  void AddRingTexture(const Json::Value& t, Ring& ring, const std::string& where);
  bool MakeRing(const Json::Value& ring, Ring& out, std::string& problem) const;

  std::string File;
  ParsedCity& City;
  const Json::Value* Objects = nullptr;
  const Json::Value* Vertices = nullptr;
  double Scale[3] = { 1, 1, 1 }, Translate[3] = { 0, 0, 0 };
  // Geometry templates: their vertices are real coordinates; an instance
  // maps them by its 4x4 matrix (row-major) and adds its reference point.
  const Json::Value* Templates = nullptr;
  const Json::Value* TemplateVertices = nullptr;
  const double* Matrix = nullptr;
  double Reference[3] = { 0, 0, 0 };
  // Appearance: the file's textures as indices into City.Images, and the
  // texture vertices (u, v) that ring textures index.
  std::vector<int> TextureImages;
  const Json::Value* TextureVertices = nullptr;
  int TexturedRings = 0;
  // Context of the geometry being walked.
  int Building = -1;
  std::string Part, Owner;
  bool Installation = false;
  int Lod = 0;

  bool Instance(const Json::Value& geom, const Json::Value*& templ, double matrix[16],
    double reference[3], std::string& problem) const;
};

bool Converter::MakeRing(const Json::Value& ring, Ring& out, std::string& problem) const
{
  if (!ring.isArray())
  {
    problem = "a ring that is not an array of vertex indices";
    return false;
  }
  const Json::ArrayIndex nv = this->Vertices->size();
  for (Json::ArrayIndex i = 0; i < ring.size(); ++i)
  {
    const Json::Value& vi = ring[i];
    if (!vi.isIntegral() || vi.asInt64() < 0 || static_cast<Json::ArrayIndex>(vi.asInt64()) >= nv)
    {
      problem =
        "vertex index " + AsText(vi) + " (the file has " + std::to_string(nv) + " vertices)";
      return false;
    }
    const Json::Value& v = (*this->Vertices)[static_cast<Json::ArrayIndex>(vi.asInt64())];
    if (!v.isArray() || v.size() < 3 || !v[0].isNumeric() || !v[1].isNumeric() || !v[2].isNumeric())
    {
      problem = "vertex " + AsText(vi) + " that is not three numbers";
      return false;
    }
    double p[3];
    if (this->Matrix)
    {
      const double* m = this->Matrix;
      for (int k = 0; k < 3; ++k)
        p[k] = m[4 * k] * v[0].asDouble() + m[4 * k + 1] * v[1].asDouble() +
          m[4 * k + 2] * v[2].asDouble() + m[4 * k + 3] + this->Reference[k];
    }
    else
    {
      for (Json::ArrayIndex k = 0; k < 3; ++k)
        p[k] = v[k].asDouble() * this->Scale[k] + this->Translate[k];
    }
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      problem = "NaN or infinite coordinates";
      return false;
    }
    const std::size_t m = out.Coords.size();
    if (m >= 3 && std::equal(p, p + 3, out.Coords.end() - 3))
      continue; // repeated consecutive point
    out.Coords.insert(out.Coords.end(), p, p + 3);
    out.SourceIndex.push_back(static_cast<int>(i));
  }
  while (out.SourceIndex.size() > 1 &&
    std::equal(out.Coords.end() - 3, out.Coords.end(), out.Coords.begin()))
  {
    out.Coords.resize(out.Coords.size() - 3);
    out.SourceIndex.pop_back();
  }
  if (out.SourceIndex.size() < 3)
  {
    problem = std::to_string(out.SourceIndex.size()) + " distinct points (a ring needs at least 3)";
    return false;
  }
  return true;
}

// level: how many array levels lie above a surface (1 MultiSurface, 2
// Solid, 3 MultiSolid); values mirrors boundaries without the ring level.
// One ring's texture, [texture, uv index per written vertex]: kept under a
// generated ring id, as CityGML's ParameterizedTexture is under the ring's.
void Converter::AddRingTexture(const Json::Value& t, Ring& ring, const std::string& where)
{
  if (t.isNull() || (t.isArray() && t.size() > 0 && t[0].isNull()))
    return; // this ring has no texture in the theme
  std::string problem;
  urbanlens_io::TextureTarget target;
  if (!t.isArray() || t.size() < 2 || !t[0].isIntegral() || t[0].asInt64() < 0 ||
    t[0].asInt64() >= static_cast<Json::Int64>(this->TextureImages.size()))
  {
    problem = "a texture reference that is not [texture index, uv indices...]";
  }
  else
  {
    target.Image = this->TextureImages[static_cast<std::size_t>(t[0].asInt64())];
    const Json::ArrayIndex nuv = this->TextureVertices ? this->TextureVertices->size() : 0;
    for (Json::ArrayIndex i = 1; i < t.size() && problem.empty(); ++i)
    {
      const Json::Value& ui = t[i];
      if (!ui.isIntegral() || ui.asInt64() < 0 || ui.asInt64() >= static_cast<Json::Int64>(nuv))
      {
        problem = "texture vertex " + AsText(ui) + " (the file has " + std::to_string(nuv) + ")";
        break;
      }
      const Json::Value& uv = (*this->TextureVertices)[static_cast<Json::ArrayIndex>(ui.asInt64())];
      if (!uv.isArray() || uv.size() < 2 || !uv[0].isNumeric() || !uv[1].isNumeric())
      {
        problem = "texture vertex " + AsText(ui) + " that is not two numbers";
        break;
      }
      target.UV.push_back(uv[0].asFloat());
      target.UV.push_back(uv[1].asFloat());
    }
  }
  if (!problem.empty())
  {
    this->City.Errors.push_back(this->File + ": " + where + ": " + problem + "; texture ignored");
    return;
  }
  ring.Id = "cityjson-ring-" + std::to_string(++this->TexturedRings);
  this->City.RingTextures.emplace(ring.Id, std::move(target));
}

void Converter::Walk(const Json::Value& b, const Json::Value& values, const Json::Value& texture,
  int level, const Json::Value& surfaces, const std::string& where)
{
  if (!b.isArray())
  {
    this->City.Errors.push_back(
      this->File + ": " + where + ": boundaries are not nested arrays; skipped");
    return;
  }
  if (level > 0)
  {
    for (Json::ArrayIndex i = 0; i < b.size(); ++i)
    {
      const Json::Value& v =
        values.isArray() && i < values.size() ? values[i] : Json::Value::nullSingleton();
      const Json::Value& t =
        texture.isArray() && i < texture.size() ? texture[i] : Json::Value::nullSingleton();
      this->Walk(b[i], v, t, level - 1, surfaces, where);
    }
    return;
  }
  // b is one surface: exterior ring, then holes.
  Polygon poly;
  poly.Building = this->Building;
  poly.PartId = this->Part;
  poly.LOD = this->Lod;
  poly.Installation = this->Installation;
  for (Json::ArrayIndex r = 0; r < b.size(); ++r)
  {
    Ring ring;
    std::string problem;
    if (!this->MakeRing(b[r], ring, problem))
    {
      this->City.Errors.push_back(this->File + ": " + where + ": a " + (r ? "hole" : "surface") +
        " has " + problem + (r ? "; hole skipped" : "; surface skipped"));
      if (r == 0)
      {
        ++this->City.Skipped;
        return;
      }
      continue;
    }
    if (texture.isArray() && r < texture.size())
      this->AddRingTexture(texture[r], ring, where);
    poly.Rings.push_back(std::move(ring));
  }
  if (poly.Rings.empty())
  {
    return;
  }
  if (values.isIntegral() && surfaces.isArray() && values.asInt64() >= 0 &&
    static_cast<Json::ArrayIndex>(values.asInt64()) < surfaces.size())
  {
    const Json::Value& sem = surfaces[static_cast<Json::ArrayIndex>(values.asInt64())];
    const int type = sem.isObject() && sem["type"].isString()
      ? urbanlens_io::SurfaceTypeOfName(sem["type"].asCString())
      : -1;
    if (type >= 0)
    {
      // Semantic objects are shared by many polygons: each polygon is a surface.
      Surface s;
      s.Type = type;
      s.Building = this->Building;
      s.Owner = this->Owner;
      poly.Surface = static_cast<int>(this->City.Surfaces.size());
      poly.SurfaceType = type;
      this->City.Surfaces.push_back(std::move(s));
    }
  }
  this->City.Polygons.push_back(std::move(poly));
}

// A GeometryInstance: its template, matrix and reference point (a vertex of
// the file, so compressed like the others), or why it cannot be used.
bool Converter::Instance(const Json::Value& geom, const Json::Value*& templ, double matrix[16],
  double reference[3], std::string& problem) const
{
  const Json::Value& index = geom["template"];
  if (!this->Templates || !this->Templates->isArray() || !this->TemplateVertices ||
    !this->TemplateVertices->isArray())
  {
    problem =
      "the file has no \"geometry-templates\" with \"templates\" and \"vertices-templates\"";
    return false;
  }
  if (!index.isIntegral() || index.asInt64() < 0 ||
    index.asInt64() >= static_cast<Json::Int64>(this->Templates->size()))
  {
    problem = "template " + AsText(index) + " (the file has " +
      std::to_string(this->Templates->size()) + ")";
    return false;
  }
  templ = &(*this->Templates)[static_cast<Json::ArrayIndex>(index.asInt64())];
  const Json::Value& m = geom["transformationMatrix"];
  if (!m.isArray() || m.size() != 16)
  {
    problem = "a transformationMatrix that is not 16 numbers";
    return false;
  }
  for (Json::ArrayIndex k = 0; k < 16; ++k)
  {
    if (!m[k].isNumeric() || !std::isfinite(m[k].asDouble()))
    {
      problem = "a transformationMatrix that is not 16 numbers";
      return false;
    }
    matrix[k] = m[k].asDouble();
  }
  const Json::Value& b = geom["boundaries"];
  const Json::ArrayIndex nv = this->Vertices->size();
  if (!b.isArray() || b.size() != 1 || !b[0].isIntegral() || b[0].asInt64() < 0 ||
    b[0].asInt64() >= static_cast<Json::Int64>(nv))
  {
    problem = "boundaries that are not one reference vertex index";
    return false;
  }
  const Json::Value& v = (*this->Vertices)[static_cast<Json::ArrayIndex>(b[0].asInt64())];
  if (!v.isArray() || v.size() < 3 || !v[0].isNumeric() || !v[1].isNumeric() || !v[2].isNumeric())
  {
    problem = "a reference vertex that is not three numbers";
    return false;
  }
  for (Json::ArrayIndex k = 0; k < 3; ++k)
    reference[k] = v[k].asDouble() * this->Scale[k] + this->Translate[k];
  return true;
}

void Converter::AddObject(const std::string& id, const Json::Value& object, int building,
  const std::string& part, bool installation, int depth)
{
  this->Building = building;
  this->Part = part;
  this->Owner = part.empty() ? this->City.BuildingIds[building] : part;
  this->Installation = installation;
  // Attributes of the building and its parts, as written.
  const Json::Value& attributes = object["attributes"];
  if (attributes.isObject() && !installation)
  {
    for (const std::string& name : attributes.getMemberNames())
      this->City.Attributes.push_back(
        BuildingAttribute{ building, name, AsText(attributes[name]) });
  }
  // Per whole LoD, the geometry with the highest sub-LoD (3D BAG: 1.2, 1.3,
  // 2.2); an instance counts with its template's LoD.
  const Json::Value& geometries = object["geometry"];
  std::map<int, std::pair<double, Json::ArrayIndex>> best;
  struct Placed
  {
    const Json::Value* Template = nullptr;
    double Matrix[16];
    double Reference[3];
  };
  std::map<Json::ArrayIndex, Placed> instances;
  for (Json::ArrayIndex g = 0; geometries.isArray() && g < geometries.size(); ++g)
  {
    const Json::Value* geomp = &geometries[g];
    const std::string type = (*geomp)["type"].isString() ? (*geomp)["type"].asString() : "";
    if (type == "GeometryInstance")
    {
      Placed placed;
      std::string problem;
      if (!this->Instance(*geomp, placed.Template, placed.Matrix, placed.Reference, problem))
      {
        this->City.Errors.push_back(
          this->File + ": CityObject '" + id + "' GeometryInstance has " + problem + "; skipped");
        ++this->City.Skipped;
        continue;
      }
      geomp = placed.Template;
      instances[g] = placed;
    }
    const Json::Value& geom = *geomp;
    const double lod = LodValue(geom["lod"]);
    if (lod < 0 || lod > 4.99)
      continue;
    const int whole = static_cast<int>(std::floor(lod));
    auto it = best.find(whole);
    if (it == best.end() || lod > it->second.first)
      best[whole] = { lod, g };
  }
  for (const auto& b : best)
  {
    const auto placed = instances.find(b.second.second);
    const bool instance = placed != instances.end();
    const Json::Value& geom = instance ? *placed->second.Template : geometries[b.second.second];
    const std::string type = geom["type"].isString() ? geom["type"].asString() : "";
    int level = 0;
    if (type == "MultiSurface" || type == "CompositeSurface")
      level = 1;
    else if (type == "Solid")
      level = 2;
    else if (type == "MultiSolid" || type == "CompositeSolid")
      level = 3;
    else
      continue; // points and lines carry no surfaces
    this->Lod = b.first;
    const Json::Value& semantics = geom["semantics"];
    const Json::Value* vertices = this->Vertices;
    if (instance)
    {
      this->Vertices = this->TemplateVertices;
      this->Matrix = placed->second.Matrix;
      std::copy(placed->second.Reference, placed->second.Reference + 3, this->Reference);
    }
    // The first texture theme (by name): one photo layer, as for CityGML.
    const Json::Value& themes = geom["texture"];
    const Json::Value& texture = themes.isObject() && !themes.getMemberNames().empty()
      ? themes[themes.getMemberNames()[0]]["values"]
      : Json::Value::nullSingleton();
    this->Walk(geom["boundaries"], semantics["values"], texture, level, semantics["surfaces"],
      "CityObject '" + id + "' LoD " + AsText(geom["lod"]) + " " + type +
        (instance ? " (template instance)" : ""));
    this->Vertices = vertices;
    this->Matrix = nullptr;
  }
  // Parts and installations below this object.
  const Json::Value& children = object["children"];
  for (Json::ArrayIndex c = 0; depth < 8 && children.isArray() && c < children.size(); ++c)
  {
    if (!children[c].isString())
      continue;
    const std::string childId = children[c].asString();
    const Json::Value& child = (*this->Objects)[childId];
    const std::string childType = child["type"].isString() ? child["type"].asString() : "";
    if (childType == "BuildingPart")
      this->AddObject(childId, child, building, childId, installation, depth + 1);
    else if (childType == "BuildingInstallation")
      this->AddObject(childId, child, building, part, true, depth + 1);
  }
}

bool Converter::Convert(const Json::Value& root)
{
  if (!root.isObject() || root["type"] != "CityJSON")
  {
    this->City.Fatal =
      this->File + ": not a CityJSON document (no \"type\": \"CityJSON\" at the top)";
    return false;
  }
  this->City.Version = "CityJSON " + AsText(root["version"]);
  const Json::Value& rs = root["metadata"]["referenceSystem"];
  this->City.SrsName = rs.isString() ? rs.asString() : "";
  const Json::Value& transform = root["transform"];
  if (transform.isObject())
  {
    for (Json::ArrayIndex k = 0; k < 3; ++k)
    {
      const Json::Value& s = transform["scale"][k];
      const Json::Value& t = transform["translate"][k];
      if (!s.isNumeric() || !t.isNumeric())
      {
        this->City.Fatal =
          this->File + ": \"transform\" needs three numbers in \"scale\" and in \"translate\"";
        return false;
      }
      this->Scale[k] = s.asDouble();
      this->Translate[k] = t.asDouble();
    }
  }
  this->Vertices = &root["vertices"];
  this->Objects = &root["CityObjects"];
  const Json::Value& appearance = root["appearance"];
  if (appearance.isObject() && this->ReadTextures)
  {
    const Json::Value& textures = appearance["textures"];
    for (Json::ArrayIndex t = 0; textures.isArray() && t < textures.size(); ++t)
    {
      const Json::Value& image = textures[t]["image"];
      const std::string uri = image.isString() ? image.asString() : "";
      auto it = std::find(this->City.Images.begin(), this->City.Images.end(), uri);
      this->TextureImages.push_back(static_cast<int>(it - this->City.Images.begin()));
      if (it == this->City.Images.end())
        this->City.Images.push_back(uri);
    }
    this->TextureVertices = &appearance["vertices-texture"];
    if (!this->TextureVertices->isArray())
      this->TextureVertices = nullptr;
  }
  const Json::Value& templates = root["geometry-templates"];
  if (templates.isObject())
  {
    this->Templates = &templates["templates"];
    this->TemplateVertices = &templates["vertices-templates"];
  }
  if (!this->Vertices->isArray() || !this->Objects->isObject())
  {
    this->City.Fatal = this->File +
      ": a CityJSON document needs \"CityObjects\" (an object) and \"vertices\" (an array)";
    return false;
  }
  const std::vector<std::string> ids = this->Objects->getMemberNames();
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    const std::string& id = ids[i];
    if (this->Step && i % 64 == 0 && !this->Step(static_cast<double>(i) / ids.size()))
      return false;
    if (id.size() > this->MaximumIdLength)
    {
      this->City.Fatal = this->File + ": a CityObject id of " + std::to_string(id.size()) +
        " bytes (more than MaximumIdLength " + std::to_string(this->MaximumIdLength) + ")";
      return false;
    }
    const Json::Value& object = (*this->Objects)[id];
    if (!object.isObject() || object["type"] != "Building")
      continue;
    // A Building that is the child of another Building is part of that one.
    const Json::Value& parents = object["parents"];
    if (parents.isArray() && parents.size() > 0 && parents[0].isString() &&
      (*this->Objects)[parents[0].asString()]["type"] == "Building")
      continue;
    this->City.BuildingIds.push_back(id);
    this->AddObject(id, object, static_cast<int>(this->City.BuildingIds.size()) - 1, "", false, 0);
  }
  return true;
}
}

bool vtkCityJSONBuildingReader::ReadFile(urbanlens_io::ParsedCity& city)
{
  const std::string file = this->GetFileName();
  std::string text;
  if (!ReadAll(file, text, city.Fatal))
  {
    return false;
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
  {
    city.Fatal = file + ": file is empty";
    return false;
  }
  // jsoncpp parses the whole text in one call: the progress says when the
  // text is read (a tenth) and parsed (half), then per object converted.
  this->UpdateProgress(0.1);
  if (this->GetAbortExecute())
    return false;
  Json::CharReaderBuilder builder;
  std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
  Json::Value root;
  std::string errors;
  if (!reader->parse(text.data(), text.data() + text.size(), &root, &errors))
  {
    std::string first = errors.substr(0, errors.find('\n', errors.find('\n') + 1));
    std::replace(first.begin(), first.end(), '\n', ' ');
    city.Fatal = file + ": JSON error: " + first;
    return false;
  }
  text.clear();
  text.shrink_to_fit();
  this->UpdateProgress(0.5);
  if (this->GetAbortExecute())
    return false;
  Converter converter(file, city);
  converter.Step = [this](double fraction) {
    this->UpdateProgress(0.5 + 0.3 * fraction);
    return !this->GetAbortExecute();
  };
  converter.MaximumIdLength = static_cast<std::size_t>(this->GetMaximumIdLength());
  converter.ReadTextures = this->GetReadTextures();
  return converter.Convert(root);
}

bool vtkCityJSONBuildingReader::CanReadFile(const char* fileName)
{
  if (!fileName)
    return false;
  std::string name(fileName);
  for (char& c : name)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* ext : { ".json", ".cityjson", ".json.gz", ".cityjson.gz" })
  {
    const std::size_t n = std::strlen(ext);
    if (name.size() >= n && name.compare(name.size() - n, n, ext) == 0)
      return true;
  }
  gzFile in = gzopen(fileName, "rb");
  if (!in)
    return false;
  char head[256];
  const int got = gzread(in, head, sizeof(head));
  gzclose(in);
  for (int i = 0; i < got; ++i)
  {
    if (head[i] == ' ' || head[i] == '\t' || head[i] == '\r' || head[i] == '\n')
      continue;
    return head[i] == '{';
  }
  return false;
}

vtkCityModelReader* vtkCityJSONBuildingReader::NewReaderFor(const char* fileName)
{
  if (CanReadFile(fileName))
    return vtkCityJSONBuildingReader::New();
  return vtkCityGMLBuildingReader::New();
}

void vtkCityJSONBuildingReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Format: CityJSON 1.0/1.1/2.0, plain or gzip (settings as vtkCityModelReader)\n";
}
