// SPDX-License-Identifier: BSD-3-Clause
#include "UrbanLensJson.h"

#include "vtk_jsoncpp.h"

#include <utf8.h> // utfcpp

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>

namespace
{
std::string Write(const Json::Value& v, const char* indentation)
{
  Json::StreamWriterBuilder b;
  b["indentation"] = indentation;
  b["precision"] = 17;  // every double round-trips
  b["emitUTF8"] = true; // ids and names stay readable; Text made them valid UTF-8
  b["commentStyle"] = "None";
  return Json::writeString(b, v);
}
}

namespace urbanlens
{
namespace json
{
Json::Value Number(double v)
{
  if (!std::isfinite(v))
  {
    return Json::Value(Json::nullValue);
  }
  // The shortest form that round-trips decides integer or not: the same
  // digits a reader sees, so 1e+06 (shortest at 6 digits) stays a real.
  char shortest[32];
  std::snprintf(shortest, sizeof(shortest), "%.17g", v);
  for (int digits = 6; digits < 17; ++digits)
  {
    char shorter[32];
    std::snprintf(shorter, sizeof(shorter), "%.*g", digits, v);
    if (std::strtod(shorter, nullptr) == v)
    {
      std::memcpy(shortest, shorter, sizeof(shorter));
      break;
    }
  }
  if (std::strpbrk(shortest, ".eE") == nullptr)
  {
    return Json::Value(static_cast<Json::Int64>(v)); // under 1e17: fits
  }
  return Json::Value(v);
}

Json::Value Numbers(const double* v, int n)
{
  Json::Value a(Json::arrayValue);
  for (int i = 0; i < n; ++i)
  {
    a.append(Number(v[i]));
  }
  return a;
}

Json::Value Text(const std::string& s)
{
  std::string valid;
  utf8::replace_invalid(s.begin(), s.end(), std::back_inserter(valid));
  return Json::Value(valid);
}

std::string Compact(const Json::Value& v)
{
  return Write(v, "");
}

std::string Indented(const Json::Value& v)
{
  return Write(v, "  ") + "\n";
}
}
}
