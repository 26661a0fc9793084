// SPDX-License-Identifier: BSD-3-Clause
#include "JsonWriter.h"

#include <utf8.h> // utfcpp

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>

std::string JsonWriter::Escape(const std::string& in)
{
  // JSON text is UTF-8: a byte that is not part of a well-formed sequence
  // (a file name from the command line may hold any) becomes U+FFFD, so the
  // document stays valid for every parser.
  std::string s;
  utf8::replace_invalid(in.begin(), in.end(), std::back_inserter(s));
  std::string r = "\"";
  for (unsigned char c : s)
  {
    switch (c)
    {
      case '"':
        r += "\\\"";
        break;
      case '\\':
        r += "\\\\";
        break;
      case '\n':
        r += "\\n";
        break;
      case '\t':
        r += "\\t";
        break;
      case '\r':
        r += "\\r";
        break;
      default:
        if (c < 0x20)
        {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          r += buf;
        }
        else
        {
          r += static_cast<char>(c);
        }
    }
  }
  return r + "\"";
}

void JsonWriter::Prefix(const char* key)
{
  if (!this->First.back())
  {
    this->Out << ",";
  }
  this->First.back() = false;
  if (key)
  {
    this->Out << Escape(key) << ":";
  }
}

JsonWriter& JsonWriter::BeginObject(const char* key)
{
  this->Prefix(key);
  this->Out << "{";
  this->First.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::EndObject()
{
  this->First.pop_back();
  this->Out << "}";
  return *this;
}

JsonWriter& JsonWriter::BeginArray(const char* key)
{
  this->Prefix(key);
  this->Out << "[";
  this->First.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::EndArray()
{
  this->First.pop_back();
  this->Out << "]";
  return *this;
}

JsonWriter& JsonWriter::Value(const char* key, const std::string& v)
{
  this->Prefix(key);
  this->Out << Escape(v);
  return *this;
}

JsonWriter& JsonWriter::Value(const char* key, double v)
{
  this->Prefix(key);
  if (!std::isfinite(v))
  {
    this->Out << "null";
  }
  else
  {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.17g", v);
    // Shorter form where it round-trips (keeps the output readable).
    for (int digits = 6; digits < 17; ++digits)
    {
      char shorter[32];
      std::snprintf(shorter, sizeof(shorter), "%.*g", digits, v);
      if (std::strtod(shorter, nullptr) == v)
      {
        std::snprintf(buf, sizeof(buf), "%s", shorter);
        break;
      }
    }
    this->Out << buf;
  }
  return *this;
}

JsonWriter& JsonWriter::Value(const char* key, long long v)
{
  this->Prefix(key);
  this->Out << v;
  return *this;
}

JsonWriter& JsonWriter::Value(const char* key, bool v)
{
  this->Prefix(key);
  this->Out << (v ? "true" : "false");
  return *this;
}

JsonWriter& JsonWriter::Array(const char* key, const double* v, int n)
{
  this->BeginArray(key);
  for (int i = 0; i < n; ++i)
  {
    this->Value(nullptr, v[i]);
  }
  return this->EndArray();
}
