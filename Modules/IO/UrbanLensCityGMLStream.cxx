// SPDX-License-Identifier: BSD-3-Clause
// The CityGML parser's input: zlib (plain or gzip, streaming), expat, the
// limits against crafted files, progress, error lines with their place, and
// the buildings kept while streaming.
#include "UrbanLensCityGMLParser.h"

#include "UrbanLensCitySelection.h"

#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <sstream>

namespace
{
// zlib's message without the file name it prefixes.
std::string GzMessage(gzFile in)
{
  int code = 0;
  const char* what = gzerror(in, &code);
  std::string m = what && *what ? what : "read error";
  const std::size_t colon = m.rfind(": ");
  return colon == std::string::npos ? m : m.substr(colon + 2);
}
}

namespace urbanlens_io
{
void CityGMLParser::Error(const std::string& element, const std::string& what)
{
  std::ostringstream s;
  s << this->FileName << ":" << XML_GetCurrentLineNumber(this->X) << ": <" << element << "> "
    << what;
  this->Errors.push_back(s.str());
}

bool CityGMLParser::IsWanted(const Polygon& p) const
{
  return this->Wanted.empty() || this->Wanted.count(this->BuildingIds[p.Building]) ||
    this->Wanted.count(p.PartId);
}

// At the end of a building: the polygons not asked for stay only when their
// box meets the region, so memory holds the asked buildings and their
// neighbourhood, never the whole file.
void CityGMLParser::DropUnwantedOutsideRegion()
{
  const auto first =
    this->Polygons.begin() + static_cast<std::ptrdiff_t>(this->BuildingFirstPolygon);
  double box[4];
  EmptyBox(box);
  bool any = false;
  for (auto it = first; it != this->Polygons.end(); ++it)
  {
    if (!this->IsWanted(*it))
    {
      any = true;
      GrowBox(*it, box);
    }
  }
  if (any && !BoxesMeet(box, this->Region))
  {
    this->Polygons.erase(std::remove_if(first, this->Polygons.end(),
                           [this](const Polygon& p) { return !this->IsWanted(p); }),
      this->Polygons.end());
  }
}

// expat (before 2.6) re-scans an unfinished token from its start each time
// more data arrives, so one huge tag costs time quadratic in its length (a
// 100 MB gml:id took a minute and 1.8 GB). No real start tag comes near the
// limit; refusing it before expat sees it keeps the cost linear.
bool CityGMLParser::TagLengthWithinLimit(const char* data, std::size_t n, std::size_t total)
{
  const char* p = data;
  const char* end = data + n;
  while (p < end)
  {
    if (!this->InTag)
    {
      p = static_cast<const char*>(std::memchr(p, '<', static_cast<std::size_t>(end - p)));
      if (!p)
        return true;
      this->InTag = true;
      this->TagLength = 0;
      this->TagStart = total - n + static_cast<std::size_t>(p - data);
      ++p;
    }
    const char* close =
      static_cast<const char*>(std::memchr(p, '>', static_cast<std::size_t>(end - p)));
    this->TagLength += static_cast<std::size_t>((close ? close : end) - p);
    if (this->TagLength > this->MaximumTagLength)
    {
      this->Fatal = this->FileName + ": the tag at byte " + std::to_string(this->TagStart) +
        " is longer than " + std::to_string(this->MaximumTagLength) +
        " bytes (MaximumTagLength); not a CityGML file a producer writes";
      return false;
    }
    if (!close)
      return true;
    this->InTag = false;
    p = close + 1;
  }
  return true;
}

// Ids become names of output files and keys everywhere; one that is
// absurdly long is refused with the element it belongs to.
bool CityGMLParser::IdLengthWithinLimit(const char* name, const char** atts)
{
  for (int i = 0; atts[i]; i += 2)
  {
    if (std::strcmp(LocalName(atts[i]), "id") == 0 &&
      std::strlen(atts[i + 1]) > this->MaximumIdLength)
    {
      std::ostringstream s;
      s << this->FileName << ":" << XML_GetCurrentLineNumber(this->X) << ": <" << name
        << "> has a gml:id of " << std::strlen(atts[i + 1]) << " bytes (more than MaximumIdLength "
        << this->MaximumIdLength << ")";
      this->Fatal = s.str();
      XML_StopParser(this->X, XML_FALSE);
      return false;
    }
  }
  return true;
}

bool CityGMLParser::Parse()
{
  // zlib reads gzip-compressed files (.gml.gz) and plain ones alike, streaming.
  gzFile in = gzopen(this->FileName.c_str(), "rb");
  if (!in)
  {
    this->Fatal = this->FileName + ": cannot open file";
    return false;
  }
  gzbuffer(in, 1 << 18);
  this->X = XML_ParserCreate(nullptr);
  XML_SetUserData(this->X, this);
  XML_SetElementHandler(this->X, &CityGMLParser::StartCallback, &CityGMLParser::EndCallback);
  XML_SetCharacterDataHandler(this->X, &CityGMLParser::TextCallback);

  std::vector<char> buffer(1 << 18);
  bool ok = true;
  std::size_t total = 0;
  struct stat st;
  const double fileSize =
    ::stat(this->FileName.c_str(), &st) == 0 ? static_cast<double>(st.st_size) : 0.0;
  while (ok)
  {
    const int got = gzread(in, buffer.data(), static_cast<unsigned>(buffer.size()));
    if (got < 0 || (got < static_cast<int>(buffer.size()) && !gzeof(in)))
    {
      this->Fatal = this->FileName + ": cannot read " + (gzdirect(in) ? "file" : "gzip data") +
        " after " + std::to_string(total) + " bytes: " + GzMessage(in);
      ok = false;
      break;
    }
    total += static_cast<std::size_t>(got);
    const bool last = got < static_cast<int>(buffer.size());
    if (last && !gzdirect(in))
    {
      // A gzip stream cut short reads as end of file with an error state.
      int code = 0;
      const char* what = gzerror(in, &code);
      if (code != Z_OK && code != Z_STREAM_END)
      {
        this->Fatal = this->FileName + ": gzip data is truncated or corrupt after " +
          std::to_string(total) + " bytes: " + GzMessage(in);
        ok = false;
        break;
      }
    }
    if (!this->TagLengthWithinLimit(buffer.data(), static_cast<std::size_t>(got), total))
    {
      ok = false;
      break;
    }
    if (XML_Parse(this->X, buffer.data(), got, last) == XML_STATUS_ERROR)
    {
      if (this->Fatal.empty())
      {
        std::ostringstream s;
        if (total == 0)
        {
          s << this->FileName << ": file is empty";
        }
        else
        {
          s << this->FileName << ":" << XML_GetCurrentLineNumber(this->X) << ":"
            << XML_GetCurrentColumnNumber(this->X)
            << ": XML error: " << XML_ErrorString(XML_GetErrorCode(this->X))
            << (XML_GetErrorCode(this->X) == XML_ERROR_NO_ELEMENTS ? " (file truncated?)" : "");
        }
        this->Fatal = s.str();
      }
      ok = false;
    }
    if (this->Progress && fileSize > 0)
      this->Progress(
        std::min(1.0, static_cast<double>(gzoffset(in)) / fileSize)); // compressed bytes for .gz
    if (this->Cancelled && this->Cancelled())
    {
      ok = false; // the reader knows it was cancelled and reports no error
      break;
    }
    if (last)
    {
      break;
    }
  }
  gzclose(in);
  XML_ParserFree(this->X);
  this->X = nullptr;
  return ok && this->Fatal.empty();
}
}
