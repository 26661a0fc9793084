// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBookmarkStore.h"

#include "UrbanLensJson.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkUrbanLensFileSet.h"

#include "vtk_jsoncpp.h"
#include <utf8.h> // utfcpp

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

vtkStandardNewMacro(vtkBookmarkStore);

namespace
{
// A bookmark file is a few KB; anything near this is not one.
constexpr long long MaximumFileBytes = 16LL * 1024 * 1024;
}

void vtkBookmarkStore::Set(const Bookmark& b)
{
  this->Removed.erase(b.Name);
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
      this->Removed.insert(name);
      this->Modified();
      return true;
    }
  }
  return false;
}

bool vtkBookmarkStore::Rename(const std::string& from, const std::string& to)
{
  if (to.empty() || this->Find(to))
    return false;
  for (Bookmark& b : this->Bookmarks)
    if (b.Name == from)
    {
      b.Name = to;
      this->Removed.insert(from);
      this->Removed.erase(to);
      this->Modified();
      return true;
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
template<std::size_t N>
Json::Value Array(const std::array<double, N>& a)
{
  Json::Value v(Json::arrayValue);
  for (double x : a)
    v.append(x);
  return v;
}

// An optional finite number; absent gives `fallback`.
bool ReadNumber(const Json::Value& object, const char* name, double fallback, double& value)
{
  if (!object.isMember(name))
  {
    value = fallback;
    return true;
  }
  const Json::Value& v = object[name];
  if (!v.isNumeric() || !std::isfinite(v.asDouble()))
    return false;
  value = v.asDouble();
  return true;
}

template<std::size_t N>
bool Read(const Json::Value& v, std::array<double, N>& a)
{
  if (!v.isArray() || v.size() != N)
    return false;
  for (Json::ArrayIndex i = 0; i < N; ++i)
  {
    if (!v[i].isNumeric() || !std::isfinite(v[i].asDouble()))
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
    v["name"] = urbanlens::json::Text(b.Name);
    if (!b.Building.empty())
      v["building"] = urbanlens::json::Text(b.Building);
    v["position"] = Array(b.Position);
    v["focal_point"] = Array(b.FocalPoint);
    v["view_up"] = Array(b.ViewUp);
    v["view_angle"] = b.ViewAngle;
    v["overview_zoom"] = b.OverviewZoom;
    v["overview_center"] = Array(b.OverviewCenter);
    root["bookmarks"].append(v);
  }
  return vtkUrbanLensFileSet::WriteText(file, urbanlens::json::Indented(root), this->ErrorMessage);
}

bool vtkBookmarkStore::SaveMerged(const std::string& file)
{
  vtkNew<vtkBookmarkStore> merged;
  struct stat st;
  if (::stat(file.c_str(), &st) == 0 && !merged->Load(file))
  {
    this->ErrorMessage = merged->GetErrorMessage() + "; not overwritten";
    return false;
  }
  for (const std::string& name : this->Removed)
    merged->Remove(name);
  for (const Bookmark& b : this->Bookmarks)
    merged->Set(b);
  const bool ok = merged->Save(file);
  this->ErrorMessage = merged->GetErrorMessage();
  return ok;
}

void vtkBookmarkStore::Clear()
{
  this->Bookmarks.clear();
  this->Removed.clear();
  this->Modified();
}

bool vtkBookmarkStore::Load(const std::string& file)
{
  // Opened without blocking and checked by type: a FIFO would block, a
  // directory "opens" as an empty stream.
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  struct stat st;
  if (fd < 0 || ::fstat(fd, &st) != 0)
  {
    this->ErrorMessage = file + ": cannot open bookmarks: " + std::strerror(errno);
    if (fd >= 0)
      ::close(fd);
    return false;
  }
  ::close(fd);
  if (!S_ISREG(st.st_mode))
  {
    this->ErrorMessage = file + ": cannot open bookmarks: not a regular file";
    return false;
  }
  if (st.st_size > MaximumFileBytes)
  {
    this->ErrorMessage =
      file + ": bookmark file larger than " + std::to_string(MaximumFileBytes) + " bytes";
    return false;
  }
  std::ifstream in(file);
  if (!in)
  {
    this->ErrorMessage = file + ": cannot open bookmarks: " + std::strerror(errno);
    return false;
  }
  Json::Value root;
  Json::CharReaderBuilder b;
  b["stackLimit"] = 64; // bookmarks are three levels deep
  std::string errors;
  bool parsed = false;
  try
  {
    parsed = Json::parseFromStream(b, in, &root, &errors);
  }
  catch (const std::exception& e) // jsoncpp throws past its stack limit
  {
    errors = e.what();
  }
  if (!parsed || !root.isObject() || !root.isMember("bookmarks") || !root["bookmarks"].isArray())
  {
    this->ErrorMessage = file + ": not a bookmark file (" +
      (errors.empty() ? "no \"bookmarks\" list" : errors.substr(0, errors.find('\n'))) + ")";
    return false;
  }
  std::vector<Bookmark> loaded;
  for (const Json::Value& v : root["bookmarks"])
  {
    Bookmark bm;
    const std::string which = file + ": bookmark " + std::to_string(loaded.size() + 1);
    if (!v.isObject() || !v.isMember("name") || !v["name"].isString() ||
      v["name"].asString().empty() || !Read(v["position"], bm.Position) ||
      !Read(v["focal_point"], bm.FocalPoint) || !Read(v["view_up"], bm.ViewUp) ||
      !Read(v["overview_center"], bm.OverviewCenter))
    {
      this->ErrorMessage = which + " is incomplete";
      return false;
    }
    bm.Name = v["name"].asString();
    if (v.isMember("building"))
    {
      if (!v["building"].isString())
      {
        this->ErrorMessage = which + " has a building that is not a string";
        return false;
      }
      bm.Building = v["building"].asString();
    }
    // JSON text is UTF-8; a name that is not would not survive Save().
    if (!utf8::is_valid(bm.Name.begin(), bm.Name.end()))
    {
      this->ErrorMessage = which + " has a name that is not UTF-8";
      return false;
    }
    if (!ReadNumber(v, "view_angle", 30.0, bm.ViewAngle) || bm.ViewAngle <= 0 ||
      bm.ViewAngle >= 180 || !ReadNumber(v, "overview_zoom", 1.0, bm.OverviewZoom) ||
      bm.OverviewZoom <= 0)
    {
      this->ErrorMessage = which + " has a view angle outside (0, 180) or a zoom <= 0";
      return false;
    }
    loaded.push_back(bm);
  }
  this->Bookmarks = loaded;
  this->Removed.clear();
  this->ErrorMessage.clear();
  this->Modified();
  return true;
}

void vtkBookmarkStore::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Bookmarks: " << this->Bookmarks.size() << "\n";
  for (const Bookmark& b : this->Bookmarks)
    os << indent.GetNextIndent() << b.Name << (b.Building.empty() ? "" : " (" + b.Building + ")")
       << "\n";
  os << indent << "Removed (left out of the file on saving): " << this->Removed.size() << "\n";
  for (const std::string& name : this->Removed)
    os << indent.GetNextIndent() << name << "\n";
}
