#include "vtkBookmarkStore.h"

#include "vtkObjectFactory.h"

#include <json/json.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

vtkStandardNewMacro(vtkBookmarkStore);

void vtkBookmarkStore::Set(const Bookmark& b)
{
  for (Bookmark& existing : this->Bookmarks)
  {
    if (existing.Name == b.Name)
    {
      existing = b;
      this->Modified();
      return;
    }
  }
  this->Bookmarks.push_back(b);
  this->Modified();
}

bool vtkBookmarkStore::Remove(const std::string& name)
{
  for (auto it = this->Bookmarks.begin(); it != this->Bookmarks.end(); ++it)
  {
    if (it->Name == name)
    {
      this->Bookmarks.erase(it);
      this->Modified();
      return true;
    }
  }
  return false;
}

const vtkBookmarkStore::Bookmark* vtkBookmarkStore::Find(const std::string& name) const
{
  for (const Bookmark& b : this->Bookmarks)
    if (b.Name == name)
      return &b;
  return nullptr;
}

namespace
{
template <std::size_t N>
Json::Value Array(const std::array<double, N>& a)
{
  Json::Value v(Json::arrayValue);
  for (double x : a)
    v.append(x);
  return v;
}

template <std::size_t N>
bool Read(const Json::Value& v, std::array<double, N>& a)
{
  if (!v.isArray() || v.size() != N)
    return false;
  for (Json::ArrayIndex i = 0; i < N; ++i)
  {
    if (!v[i].isNumeric())
      return false;
    a[i] = v[i].asDouble();
  }
  return true;
}
}

bool vtkBookmarkStore::Save(const std::string& file)
{
  Json::Value root;
  root["bookmarks"] = Json::Value(Json::arrayValue);
  for (const Bookmark& b : this->Bookmarks)
  {
    Json::Value v;
    v["name"] = b.Name;
    v["position"] = Array(b.Position);
    v["focal_point"] = Array(b.FocalPoint);
    v["view_up"] = Array(b.ViewUp);
    v["view_angle"] = b.ViewAngle;
    v["overview_zoom"] = b.OverviewZoom;
    v["overview_center"] = Array(b.OverviewCenter);
    root["bookmarks"].append(v);
  }
  Json::StreamWriterBuilder w;
  w["indentation"] = "  ";
  w["precision"] = 17;
  const std::string temporary = file + ".part" + std::to_string(::getpid());
  {
    std::ofstream out(temporary);
    out << Json::writeString(w, root) << "\n";
    if (!out)
    {
      this->ErrorMessage = file + ": cannot write bookmarks";
      std::remove(temporary.c_str());
      return false;
    }
  }
  if (std::rename(temporary.c_str(), file.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    this->ErrorMessage = file + ": cannot write bookmarks";
    return false;
  }
  this->ErrorMessage.clear();
  return true;
}

bool vtkBookmarkStore::Load(const std::string& file)
{
  std::ifstream in(file);
  if (!in)
  {
    this->ErrorMessage = file + ": cannot open bookmarks";
    return false;
  }
  Json::Value root;
  Json::CharReaderBuilder b;
  std::string errors;
  if (!Json::parseFromStream(b, in, &root, &errors) || !root["bookmarks"].isArray())
  {
    this->ErrorMessage = file + ": not a bookmark file (" + (errors.empty() ? "no \"bookmarks\" list" : errors) + ")";
    return false;
  }
  std::vector<Bookmark> loaded;
  for (const Json::Value& v : root["bookmarks"])
  {
    Bookmark bm;
    bm.Name = v["name"].asString();
    if (bm.Name.empty() || !Read(v["position"], bm.Position) || !Read(v["focal_point"], bm.FocalPoint) ||
      !Read(v["view_up"], bm.ViewUp) || !Read(v["overview_center"], bm.OverviewCenter))
    {
      this->ErrorMessage = file + ": bookmark " + std::to_string(loaded.size() + 1) + " is incomplete";
      return false;
    }
    bm.ViewAngle = v.get("view_angle", 30.0).asDouble();
    bm.OverviewZoom = v.get("overview_zoom", 1.0).asDouble();
    loaded.push_back(bm);
  }
  this->Bookmarks = loaded;
  this->ErrorMessage.clear();
  this->Modified();
  return true;
}

void vtkBookmarkStore::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Bookmarks: " << this->Bookmarks.size() << "\n";
  for (const Bookmark& b : this->Bookmarks)
    os << indent.GetNextIndent() << b.Name << "\n";
}
