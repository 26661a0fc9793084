// SPDX-License-Identifier: BSD-3-Clause
// The city view's JSON documents (landmark lists, focus setups) read one way:
// at most 16 MiB, no comments, a bounded nesting depth, and one error line
// naming the file.
#ifndef CityViewJson_h
#define CityViewJson_h

#include "vtk_jsoncpp.h"

#include <string>

namespace urbanlens
{
/**
 * `path` parsed into `root`. `kind` names the document in the messages
 * ("landmark" gives "PATH: cannot open landmark file"); `strict` also
 * refuses repeated keys and text after the document. False with `error`.
 */
bool ReadCityViewJson(const std::string& path, const std::string& kind, bool strict,
  Json::Value& root, std::string& error);

/**
 * `text` (a key or value of a document, a query) fit for a one-line error:
 * line breaks, tabs and other control bytes written as \n, \r, \t, \xHH,
 * so that a message stays one line and sends no terminal control codes.
 */
std::string OneLine(const std::string& text);
}

#endif
