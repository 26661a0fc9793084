#include "JsonWriter.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
// Length of the well-formed UTF-8 sequence at s[i] (RFC 3629: no overlong
// forms, no surrogates, nothing above U+10FFFF), or 0.
std::size_t Utf8Length(const std::string& s, std::size_t i)
{
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char c = b(0);
  std::size_t n = c < 0x80 ? 1 : (c >= 0xc2 && c <= 0xdf) ? 2 : (c >= 0xe0 && c <= 0xef) ? 3 : (c >= 0xf0 && c <= 0xf4) ? 4 : 0;
  if (n == 0 || i + n > s.size())
    return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((b(k) & 0xc0) != 0x80)
      return 0;
  if ((c == 0xe0 && b(1) < 0xa0) || (c == 0xed && b(1) > 0x9f) || (c == 0xf0 && b(1) < 0x90) ||
    (c == 0xf4 && b(1) > 0x8f))
    return 0;
  return n;
}
}

std::string JsonWriter::Escape(const std::string& in)
{
  // JSON text is UTF-8: a byte that is not part of a well-formed sequence
  // (a file name from the command line may hold any) becomes U+FFFD, so the
  // document stays valid for every parser.
  std::string s;
  for (std::size_t i = 0; i < in.size();)
  {
    const std::size_t n = Utf8Length(in, i);
    if (n == 0)
    {
      s += "\xef\xbf\xbd";
      ++i;
    }
    else
    {
      s.append(in, i, n);
      i += n;
    }
  }
  std::string r = "\"";
  for (unsigned char c : s)
  {
    switch (c)
    {
      case '"': r += "\\\""; break;
      case '\\': r += "\\\\"; break;
      case '\n': r += "\\n"; break;
      case '\t': r += "\\t"; break;
      case '\r': r += "\\r"; break;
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
