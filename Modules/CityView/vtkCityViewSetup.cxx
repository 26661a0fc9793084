// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCityViewSetup.h"

#include "CityViewJson.h"
#include "UrbanLensJson.h"

#include "vtkBuildingQuery.h"
#include "vtkFocusStyleWeights.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include "vtk_jsoncpp.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include <unistd.h>

vtkStandardNewMacro(vtkCityViewSetup);

namespace
{
const char* const VersionKey = "urbanlens_city_setup";
const char* const CompositionNames[] = { "point", "building" };

// A malformed value: what Read reports, with the key it was under.
struct Bad
{
  std::string Key, Why;
};

bool Finite(const Json::Value& v)
{
  return v.isNumeric() && std::isfinite(v.asDouble());
}

void Numbers(const Json::Value& v, const std::string& key, std::size_t lo, std::size_t hi,
  std::vector<double>& out)
{
  out.clear();
  if (!v.isArray() || v.size() < lo || v.size() > hi)
    throw Bad{ key,
      "needs an array of " + std::to_string(lo) + (lo == hi ? "" : " or " + std::to_string(hi)) +
        " numbers" };
  for (const Json::Value& x : v)
  {
    if (!Finite(x))
      throw Bad{ key, "needs finite numbers" };
    out.push_back(x.asDouble());
  }
}

std::vector<std::string> Strings(const Json::Value& v, const std::string& key)
{
  if (!v.isArray())
    throw Bad{ key, "needs an array of strings" };
  std::vector<std::string> out;
  for (const Json::Value& x : v)
  {
    if (!x.isString() || x.asString().empty())
      throw Bad{ key, "needs an array of non-empty strings" };
    out.push_back(x.asString());
  }
  return out;
}

int Name(const Json::Value& v, const std::string& key, int count, const char* (*name)(int))
{
  std::string all;
  for (int i = 0; i < count; ++i)
  {
    if (v.isString() && v.asString() == name(i))
      return i;
    all += std::string(i ? (i + 1 == count ? " or " : ", ") : "") + name(i);
  }
  throw Bad{ key, "is " + all + (v.isString() ? ", not '" + v.asString() + "'" : "") };
}

void Keys(
  const Json::Value& object, const std::string& where, std::initializer_list<const char*> known)
{
  for (const std::string& k : object.getMemberNames())
  {
    bool ok = false;
    std::string list;
    for (const char* n : known)
    {
      ok = ok || k == n;
      list += (list.empty() ? "" : ", ") + std::string(n);
    }
    if (!ok)
      throw Bad{ where.empty() ? k : where + "." + k, "unknown key (known: " + list + ")" };
  }
}

void Vector3(const Json::Value& v, const std::string& key, double out[3])
{
  std::vector<double> n;
  Numbers(v, key, 3, 3, n);
  for (int k = 0; k < 3; ++k)
    out[k] = n[k];
}

// The checks on values that are well-typed, shared by Read and Check.
void CheckValues(const vtkCityViewSetup::Settings& s)
{
  for (std::size_t i = 0; i < s.FocusPoints.size(); ++i)
  {
    const auto& p = s.FocusPoints[i];
    if (p.size() < 2 || p.size() > 3)
      throw Bad{ "focus.points[" + std::to_string(i) + "]", "needs X,Y or X,Y,Z" };
    for (double x : p)
      if (!std::isfinite(x))
        throw Bad{ "focus.points[" + std::to_string(i) + "]", "needs finite numbers" };
  }
  for (std::size_t i = 0; i < s.FocusWhere.size(); ++i)
  {
    vtkNew<vtkBuildingQuery> q;
    std::string why;
    if (!q->SetQuery(s.FocusWhere[i], why))
      throw Bad{ "focus.where[" + std::to_string(i) + "]", why };
  }
  if (s.FocusIds.size() + s.FocusPoints.size() >
    static_cast<std::size_t>(vtkFocusStyleWeights::MaximumFocusPoints))
    throw Bad{ "focus",
      "at most " + std::to_string(vtkFocusStyleWeights::MaximumFocusPoints) + " foci" };
  if (s.Metric < vtkFocusStyleWeights::Euclidean3D || s.Metric > vtkFocusStyleWeights::BuildingRank)
    throw Bad{ "metric", "out of range" };
  const double* z = s.Zones;
  if (!(std::isfinite(z[2]) && z[0] >= 0 && z[0] < z[1] && z[1] < z[2]))
    throw Bad{ "zones", "needs D0,D1,D2 in metres with 0 <= D0 < D1 < D2" };
  for (int k = 0; k < 3; ++k)
    if (s.RankZones[k] < 1 || s.RankZones[k] > 1000000)
      throw Bad{ "rank_zones", "needs whole numbers of buildings from 1 to 1000000" };
  if (s.Composition < 0 || s.Composition > 1)
    throw Bad{ "composition", "out of range" };
  if (s.MultiFocus < vtkFocusStyleWeights::NearestFocus ||
    s.MultiFocus > vtkFocusStyleWeights::PaperWeights)
    throw Bad{ "multi_focus", "out of range" };
  const vtkCityViewSetup::Camera& c = s.View;
  if (c.Valid)
  {
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(c.Position[k]) || !std::isfinite(c.FocalPoint[k]) ||
        !std::isfinite(c.ViewUp[k]))
        throw Bad{ "camera", "needs finite numbers" };
    double d[3] = { c.FocalPoint[0] - c.Position[0], c.FocalPoint[1] - c.Position[1],
      c.FocalPoint[2] - c.Position[2] };
    double up[3] = { c.ViewUp[0], c.ViewUp[1], c.ViewUp[2] };
    if (vtkMath::Normalize(d) == 0.0)
      throw Bad{ "camera.focal_point", "is the camera's position" };
    if (vtkMath::Normalize(up) == 0.0 || std::abs(vtkMath::Dot(d, up)) > 1.0 - 1e-9)
      throw Bad{ "camera.view_up", "is zero or along the view direction" };
    if (!(c.ViewAngle > 0.0 && c.ViewAngle < 180.0))
      throw Bad{ "camera.view_angle", "needs degrees in (0, 180)" };
  }
}

void FromJson(const Json::Value& root, vtkCityViewSetup::Settings& s)
{
  if (!root.isObject())
    throw Bad{ "(top)", "needs a JSON object" };
  Keys(root, "",
    { VersionKey, "focus", "landmarks", "metric", "zones", "rank_zones", "composition",
      "multi_focus", "importance_lod", "camera" });
  if (root.isMember(VersionKey) &&
    !(root[VersionKey].isIntegral() && root[VersionKey].asLargestInt() == 1))
    throw Bad{ VersionKey, "is 1 (the only version)" };
  if (root.isMember("focus"))
  {
    const Json::Value& f = root["focus"];
    if (!f.isObject())
      throw Bad{ "focus", "needs an object with ids, points, where" };
    Keys(f, "focus", { "ids", "points", "where" });
    if (f.isMember("ids"))
      s.FocusIds = Strings(f["ids"], "focus.ids");
    if (f.isMember("points"))
    {
      if (!f["points"].isArray())
        throw Bad{ "focus.points", "needs an array of [X, Y] or [X, Y, Z]" };
      s.FocusPoints.clear();
      for (Json::ArrayIndex i = 0; i < f["points"].size(); ++i)
      {
        std::vector<double> p;
        Numbers(f["points"][i], "focus.points[" + std::to_string(i) + "]", 2, 3, p);
        s.FocusPoints.push_back(p);
      }
    }
    if (f.isMember("where"))
      s.FocusWhere = Strings(f["where"], "focus.where");
  }
  if (root.isMember("landmarks"))
    s.Landmarks = Strings(root["landmarks"], "landmarks");
  if (root.isMember("metric"))
    s.Metric = Name(root["metric"], "metric", 4, &vtkFocusStyleWeights::GetMetricName);
  if (root.isMember("zones"))
    Vector3(root["zones"], "zones", s.Zones);
  if (root.isMember("rank_zones"))
  {
    double n[3];
    Vector3(root["rank_zones"], "rank_zones", n);
    for (int k = 0; k < 3; ++k)
    {
      if (n[k] != std::floor(n[k]) || n[k] < 1 || n[k] > 1000000)
        throw Bad{ "rank_zones", "needs whole numbers of buildings from 1 to 1000000" };
      s.RankZones[k] = static_cast<int>(n[k]);
    }
  }
  if (root.isMember("composition"))
    s.Composition = Name(root["composition"], "composition", 2,
      [](int i) -> const char* { return CompositionNames[i]; });
  if (root.isMember("multi_focus"))
    s.MultiFocus =
      Name(root["multi_focus"], "multi_focus", 3, &vtkFocusStyleWeights::GetMultiFocusName);
  if (root.isMember("importance_lod"))
  {
    if (!root["importance_lod"].isBool())
      throw Bad{ "importance_lod", "needs true or false" };
    s.ImportanceLOD = root["importance_lod"].asBool();
  }
  if (root.isMember("camera"))
  {
    const Json::Value& c = root["camera"];
    if (!c.isObject())
      throw Bad{ "camera", "needs an object with position, focal_point, view_up, view_angle" };
    Keys(c, "camera", { "position", "focal_point", "view_up", "view_angle" });
    for (const char* k : { "position", "focal_point", "view_up" })
      if (!c.isMember(k))
        throw Bad{ std::string("camera.") + k, "missing" };
    Vector3(c["position"], "camera.position", s.View.Position);
    Vector3(c["focal_point"], "camera.focal_point", s.View.FocalPoint);
    Vector3(c["view_up"], "camera.view_up", s.View.ViewUp);
    if (c.isMember("view_angle"))
    {
      if (!Finite(c["view_angle"]))
        throw Bad{ "camera.view_angle", "needs a number of degrees" };
      s.View.ViewAngle = c["view_angle"].asDouble();
    }
    s.View.Valid = true;
  }
  CheckValues(s);
}

Json::Value Array(const double* v, int n)
{
  Json::Value a(Json::arrayValue);
  for (int k = 0; k < n; ++k)
    a.append(v[k]);
  return a;
}
}

bool vtkCityViewSetup::Check(const Settings& s, std::string& error)
{
  try
  {
    CheckValues(s);
  }
  catch (const Bad& bad)
  {
    error = "key '" + urbanlens::OneLine(bad.Key) + "': " + urbanlens::OneLine(bad.Why);
    return false;
  }
  return true;
}

bool vtkCityViewSetup::Read(const std::string& path, std::string& error)
{
  Json::Value root;
  if (!urbanlens::ReadCityViewJson(path, "setup", true, root, error))
    return false;
  Settings values;
  try
  {
    FromJson(root, values);
  }
  catch (const Bad& bad)
  {
    // Keys and values come from the file: any byte may be in them.
    error = path + ": key '" + urbanlens::OneLine(bad.Key) + "': " + urbanlens::OneLine(bad.Why);
    return false;
  }
  this->Values = values;
  this->Modified();
  return true;
}

bool vtkCityViewSetup::Write(const std::string& path, std::string& error) const
{
  const Settings& s = this->Values;
  Json::Value root(Json::objectValue);
  root[VersionKey] = 1;
  Json::Value& f = root["focus"];
  f["ids"] = Json::Value(Json::arrayValue);
  for (const std::string& id : s.FocusIds)
    f["ids"].append(urbanlens::json::Text(id));
  f["points"] = Json::Value(Json::arrayValue);
  for (const auto& p : s.FocusPoints)
    f["points"].append(Array(p.data(), static_cast<int>(p.size())));
  f["where"] = Json::Value(Json::arrayValue);
  for (const std::string& q : s.FocusWhere)
    f["where"].append(urbanlens::json::Text(q));
  root["landmarks"] = Json::Value(Json::arrayValue);
  for (const std::string& id : s.Landmarks)
    root["landmarks"].append(urbanlens::json::Text(id));
  root["metric"] = vtkFocusStyleWeights::GetMetricName(s.Metric);
  root["zones"] = Array(s.Zones, 3);
  root["rank_zones"] = Json::Value(Json::arrayValue);
  for (int n : s.RankZones)
    root["rank_zones"].append(n);
  root["composition"] = CompositionNames[s.Composition == 1 ? 1 : 0];
  root["multi_focus"] = vtkFocusStyleWeights::GetMultiFocusName(s.MultiFocus);
  root["importance_lod"] = s.ImportanceLOD;
  if (s.View.Valid)
  {
    Json::Value& c = root["camera"];
    c["position"] = Array(s.View.Position, 3);
    c["focal_point"] = Array(s.View.FocalPoint, 3);
    c["view_up"] = Array(s.View.ViewUp, 3);
    c["view_angle"] = s.View.ViewAngle;
  }
  // Every digit a double needs: the same camera, the same picture.
  const std::string text = urbanlens::json::Indented(root);

  // A reader of `path` never sees half a setup.
  const std::string temporary = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out)
    {
      std::remove(temporary.c_str());
      error = path + ": cannot write the setup";
      return false;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    error = path + ": cannot write the setup";
    return false;
  }
  return true;
}

void vtkCityViewSetup::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const Settings& s = this->Values;
  auto list = [&](const char* name, const std::vector<std::string>& v) {
    os << indent << name << ":";
    for (const std::string& x : v)
      os << " " << x;
    os << "\n";
  };
  list("FocusIds", s.FocusIds);
  os << indent << "FocusPoints:";
  for (const auto& p : s.FocusPoints)
  {
    os << " (";
    for (std::size_t k = 0; k < p.size(); ++k)
      os << (k ? ", " : "") << p[k];
    os << ")";
  }
  os << "\n";
  list("FocusWhere", s.FocusWhere);
  list("Landmarks", s.Landmarks);
  os << indent << "Metric: " << vtkFocusStyleWeights::GetMetricName(s.Metric) << "\n";
  os << indent << "Zones: " << s.Zones[0] << ", " << s.Zones[1] << ", " << s.Zones[2] << "\n";
  os << indent << "RankZones: " << s.RankZones[0] << ", " << s.RankZones[1] << ", "
     << s.RankZones[2] << "\n";
  os << indent << "Composition: " << CompositionNames[s.Composition == 1 ? 1 : 0] << "\n";
  os << indent << "MultiFocus: " << vtkFocusStyleWeights::GetMultiFocusName(s.MultiFocus) << "\n";
  os << indent << "ImportanceLOD: " << (s.ImportanceLOD ? "on" : "off") << "\n";
  os << indent << "Camera: " << (s.View.Valid ? "" : "(none: the view chooses) ") << "position "
     << s.View.Position[0] << ", " << s.View.Position[1] << ", " << s.View.Position[2]
     << "; focal point " << s.View.FocalPoint[0] << ", " << s.View.FocalPoint[1] << ", "
     << s.View.FocalPoint[2] << "; view up " << s.View.ViewUp[0] << ", " << s.View.ViewUp[1] << ", "
     << s.View.ViewUp[2] << "; view angle " << s.View.ViewAngle << "\n";
}
