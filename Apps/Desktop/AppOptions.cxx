// SPDX-License-Identifier: BSD-3-Clause
#include "AppOptions.h"

#include "vtkNew.h"
#include "vtkUrbanLensCRS.h"

#include <algorithm>
#include <iterator>
#include <utility>

const char* AppUsage =
  "usage: UrbanLens [FILE] [--building ID] [--lod 0-4] [--crs EPSG:N] [--screenshot OUT.png]\n"
  "                 [--bookmarks FILE] [--fps-benchmark [--append-markdown FILE]]\n"
  "       UrbanLens FILE --city [--focus ID ...] [--screenshot OUT.png]\n"
  "       UrbanLens --help\n"
  "FILE is CityGML (.gml, .xml, .citygml, each also gzip-compressed as .gz) or CityJSON (.json).\n";

namespace
{
// QApplication removes these from argv itself; they must not be errors here.
bool IsQtOption(const std::string& a, bool& takesValue)
{
  static const char* withValue[] = { "-platform", "-platformpluginpath", "-platformtheme",
    "-plugin", "-display", "-style", "-stylesheet", "-geometry", "-qwindowgeometry",
    "-qwindowtitle", "-qwindowicon", "-session" };
  static const char* alone[] = { "-reverse", "-widgetcount", "-nograb", "-dograb", "-sync" };
  takesValue =
    std::any_of(std::begin(withValue), std::end(withValue), [&](const char* o) { return a == o; });
  return takesValue ||
    std::any_of(std::begin(alone), std::end(alone), [&](const char* o) { return a == o; });
}
}

bool ParseAppOptions(const std::vector<std::string>& args, AppOptions& o, std::string& error)
{
  auto value = [&](std::size_t& i, std::string& into) {
    if (i + 1 >= args.size())
    {
      error = args[i] + " needs a value";
      return false;
    }
    into = args[++i];
    return true;
  };
  for (std::size_t i = 1; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    std::string v;
    bool qtValue = false;
    // The options that take one string as it is.
    const std::pair<const char*, std::string*> plain[] = { { "--building", &o.Building },
      { "--screenshot", &o.Screenshot }, { "--bookmarks", &o.Bookmarks },
      { "--append-markdown", &o.FpsMarkdown } };
    const auto* option = std::find_if(std::begin(plain), std::end(plain),
      [&](const std::pair<const char*, std::string*>& p) { return a == p.first; });
    if (option != std::end(plain))
    {
      if (!value(i, *option->second))
        return false;
    }
    else if (a == "--help" || a == "-h")
      o.Help = true;
    else if (a == "--focus")
    {
      if (!value(i, v))
        return false;
      o.Focus.push_back(v);
    }
    else if (a == "--lod")
    {
      if (!value(i, v))
        return false;
      if (v.size() != 1 || v[0] < '0' || v[0] > '4')
      {
        error = "--lod must be 0, 1, 2, 3 or 4, not '" + v + "'";
        return false;
      }
      o.Lod = v[0] - '0';
    }
    else if (a == "--crs")
    {
      if (!value(i, v))
        return false;
      vtkNew<vtkUrbanLensCRS> crs;
      if (!crs->SetSrsName(v))
      {
        error =
          "--crs '" + v + "' is not a CRS PROJ knows (give EPSG:N, a URN or a name such as CH1903)";
        return false;
      }
      o.Crs = v;
    }
    else if (a == "--city")
      o.City = true;
    else if (a == "--fps-benchmark")
      o.Fps = true;
    else if (IsQtOption(a, qtValue))
      i += qtValue ? 1 : 0;
    else if (!a.empty() && a[0] != '-' && o.File.empty())
      o.File = a;
    else
    {
      error = "unexpected argument '" + a + "'";
      return false;
    }
  }
  if (!o.Focus.empty() && !o.City)
  {
    error = "--focus needs --city";
    return false;
  }
  return true;
}
