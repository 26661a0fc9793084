// SPDX-License-Identifier: BSD-3-Clause
// Readable, stable names for value-parameterised tests over data files.
#ifndef UrbanLensTestNames_h
#define UrbanLensTestNames_h

#include <cctype>
#include <string>

/** "CityGML_v2.gml" -> "CityGML_v2": the name up to its first dot, letters and digits kept. */
inline std::string TestNameOfFile(std::string name)
{
  name = name.substr(0, name.find('.'));
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)))
      c = '_';
  return name;
}

#endif
