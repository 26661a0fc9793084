// SPDX-License-Identifier: BSD-3-Clause
#include "CityViewJson.h"

#include <exception>
#include <fstream>
#include <memory>
#include <sstream>

namespace urbanlens
{
bool ReadCityViewJson(const std::string& path, const std::string& kind, bool strict,
  Json::Value& root, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = path + ": cannot open " + kind + " file";
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  const std::string& s = text.str();
  if (s.size() > (16u << 20))
  {
    error = path + ": " + kind + " file larger than 16 MiB";
    return false;
  }
  Json::CharReaderBuilder builder;
  builder["collectComments"] = false;
  builder["stackLimit"] = 64;
  if (strict)
  {
    builder["rejectDupKeys"] = true;
    builder["failIfExtra"] = true;
  }
  std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
  std::string parseError;
  bool parsed = false;
  try
  {
    parsed = reader->parse(s.data(), s.data() + s.size(), &root, &parseError);
  }
  catch (const std::exception& e)
  {
    // jsoncpp throws past its stack limit instead of returning false.
    parseError = e.what();
  }
  if (!parsed)
  {
    error = path + ": not valid JSON (" + parseError.substr(0, parseError.find('\n')) + ")";
    return false;
  }
  return true;
}

std::string OneLine(const std::string& text)
{
  std::string out;
  out.reserve(text.size());
  for (const char c : text)
  {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f)
      out += c;
    else if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += "\\t";
    else
    {
      static const char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  return out;
}
}
