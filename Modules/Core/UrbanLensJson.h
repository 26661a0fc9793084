// SPDX-License-Identifier: BSD-3-Clause
// The one way UrbanLens writes JSON: every document (the CLI's reports and
// progress lines, GeoJSON, bookmarks, city-view setups, raster indexes) is a
// Json::Value (jsoncpp) written by Compact or Indented, its numbers and
// strings made by Number and Text so that every writer formats them alike.
#ifndef UrbanLensJson_h
#define UrbanLensJson_h

#include "UrbanLensCoreModule.h"
// VTK's own spelling of jsoncpp: the system's under VTK 9.1, ParaView's
// copy (whose names are mangled) when the modules build for the plugin;
// every module includes it so, so that one Json::Value crosses them.
#include "vtk_jsoncpp.h"

#include <string>

namespace urbanlens
{
namespace json
{
/**
 * A double as a JSON number with every digit it needs to round-trip. NaN and
 * the infinities, which JSON has not, are null; a value whose shortest
 * round-trip form (6 to 17 digits) has neither a fraction nor an exponent is
 * an integer, so that a count or a whole metre held in a double reads back
 * as an integer, as the CLI has always written it.
 */
URBANLENSCORE_EXPORT Json::Value Number(double v);

/** `n` doubles as an array of Number. */
URBANLENSCORE_EXPORT Json::Value Numbers(const double* v, int n);

/**
 * A string as JSON text, which is UTF-8: a byte that is not part of a
 * well-formed sequence (a file name from the command line may hold any)
 * becomes U+FFFD, so that the document stays valid for every parser.
 */
URBANLENSCORE_EXPORT Json::Value Text(const std::string& s);

/** One line, without a newline: --json reports and one-object-a-line streams. */
URBANLENSCORE_EXPORT std::string Compact(const Json::Value& v);

/** Indented by two spaces, ending with a newline: files people read and edit. */
URBANLENSCORE_EXPORT std::string Indented(const Json::Value& v);
}
}

#endif
