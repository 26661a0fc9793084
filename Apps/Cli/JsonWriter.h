// SPDX-License-Identifier: BSD-3-Clause
// A minimal streaming JSON writer for the CLI's --json output: keys in the
// order written, numbers with enough digits to round-trip, NaN as null.
#ifndef JsonWriter_h
#define JsonWriter_h

#include <ostream>
#include <string>
#include <vector>

class JsonWriter
{
public:
  explicit JsonWriter(std::ostream& os)
    : Out(os)
  {}
  JsonWriter& BeginObject(const char* key = nullptr);
  JsonWriter& EndObject();
  JsonWriter& BeginArray(const char* key = nullptr);
  JsonWriter& EndArray();
  JsonWriter& Value(const char* key, const std::string& v);
  JsonWriter& Value(const char* key, const char* v) { return this->Value(key, std::string(v)); }
  JsonWriter& Value(const char* key, double v);
  JsonWriter& Value(const char* key, int v) { return this->Value(key, static_cast<long long>(v)); }
  JsonWriter& Value(const char* key, long long v);
  JsonWriter& Value(const char* key, bool v);
  JsonWriter& Array(const char* key, const double* v, int n);
  void Finish() { this->Out << "\n"; }

  static std::string Escape(const std::string& s);

private:
  void Prefix(const char* key);
  std::ostream& Out;
  std::vector<bool> First{ true };
};

#endif
