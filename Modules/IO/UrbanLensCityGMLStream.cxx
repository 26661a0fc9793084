// SPDX-License-Identifier: BSD-3-Clause
// The CityGML parser's input: zlib (plain or gzip, streaming), expat, the
// limits against crafted files, progress, error lines with their place, and
// the buildings kept while streaming.
#include "UrbanLensCityGMLParser.h"

#include "UrbanLensCitySelection.h"

#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <future>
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
namespace
{
// Line breaks as expat counts them: LF, CR LF and a lone CR are one each.
// `previous` carries the last byte across blocks.
long LineBreaks(const char* begin, const char* end, char& previous)
{
  long n = 0;
  for (const char* p = begin; p < end; ++p)
  {
    n += *p == '\n' ? (previous == '\r' ? 0 : 1) : (*p == '\r' ? 1 : 0);
    previous = *p;
  }
  return n;
}
}

unsigned long CityGMLParser::SourceLine()
{
  if (!this->LineShiftKnown)
  {
    this->LineShiftKnown = true;
    if (this->RangeBegin > 0)
    {
      // Lines before the part in the file, less those of the prefix fed instead.
      long before = 0;
      char previous = 0;
      if (FILE* f = std::fopen(this->FileName.c_str(), "rb"))
      {
        std::vector<char> block(1 << 18);
        std::size_t left = this->RangeBegin;
        while (left > 0)
        {
          const std::size_t got = std::fread(block.data(), 1, std::min(left, block.size()), f);
          if (got == 0)
            break;
          before += LineBreaks(block.data(), block.data() + got, previous);
          left -= got;
        }
        std::fclose(f);
      }
      previous = 0;
      this->LineShift = before -
        LineBreaks(this->Prefix.data(), this->Prefix.data() + this->Prefix.size(), previous);
    }
  }
  return static_cast<unsigned long>(
    static_cast<long>(XML_GetCurrentLineNumber(this->X)) + this->LineShift);
}

void CityGMLParser::Error(const std::string& element, const std::string& what)
{
  std::ostringstream s;
  s << this->FileName << ":" << this->SourceLine() << ": <" << element << "> " << what;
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
      s << this->FileName << ":" << this->SourceLine() << ": <" << name << "> has a gml:id of "
        << std::strlen(atts[i + 1]) << " bytes (more than MaximumIdLength " << this->MaximumIdLength
        << ")";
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
  // A part: its prefix first, then its bytes from RangeBegin.
  const std::size_t rangeEnd = this->RangeEnd;
  const double partSize =
    (rangeEnd == std::string::npos ? fileSize : static_cast<double>(rangeEnd)) -
    static_cast<double>(this->RangeBegin);
  auto xmlError = [this](std::size_t bytes) {
    std::ostringstream s;
    if (bytes == 0)
    {
      s << this->FileName << ": file is empty";
    }
    else
    {
      s << this->FileName << ":" << this->SourceLine() << ":" << XML_GetCurrentColumnNumber(this->X)
        << ": XML error: " << XML_ErrorString(XML_GetErrorCode(this->X))
        << (XML_GetErrorCode(this->X) == XML_ERROR_NO_ELEMENTS ? " (file truncated?)" : "");
    }
    this->Fatal = s.str();
  };
  if (!this->Prefix.empty() &&
    XML_Parse(this->X, this->Prefix.data(), static_cast<int>(this->Prefix.size()), false) ==
      XML_STATUS_ERROR)
  {
    xmlError(this->Prefix.size());
    ok = false;
  }
  if (ok && this->RangeBegin > 0)
  {
    // gzdirect first: on a stream not yet looked at, gzseek would read and
    // drop every byte before the offset; once zlib knows the file is plain
    // it seeks.
    if (!gzdirect(in) || gzseek(in, static_cast<z_off_t>(this->RangeBegin), SEEK_SET) < 0)
    {
      this->Fatal = this->FileName + ": cannot seek to byte " + std::to_string(this->RangeBegin);
      ok = false;
    }
    total = this->RangeBegin;
  }
  while (ok)
  {
    const std::size_t want =
      rangeEnd == std::string::npos ? buffer.size() : std::min(buffer.size(), rangeEnd - total);
    const int got = want == 0 ? 0 : gzread(in, buffer.data(), static_cast<unsigned>(want));
    if (got < 0 || (got < static_cast<int>(want) && !gzeof(in)))
    {
      this->Fatal = this->FileName + ": cannot read " + (gzdirect(in) ? "file" : "gzip data") +
        " after " + std::to_string(total) + " bytes: " + GzMessage(in);
      ok = false;
      break;
    }
    total += static_cast<std::size_t>(got);
    const bool last =
      got < static_cast<int>(want) || (rangeEnd != std::string::npos && total >= rangeEnd);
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
    const bool final = last && this->Suffix.empty();
    if (XML_Parse(this->X, buffer.data(), got, final) == XML_STATUS_ERROR ||
      (last && !final &&
        XML_Parse(this->X, this->Suffix.data(), static_cast<int>(this->Suffix.size()), true) ==
          XML_STATUS_ERROR))
    {
      if (this->Fatal.empty())
        xmlError(total);
      ok = false;
    }
    if (this->Progress && partSize > 0)
      this->Progress(std::min(1.0,
        static_cast<double>(gzoffset(in) - static_cast<z_off_t>(this->RangeBegin)) /
          partSize)); // compressed bytes for .gz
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
namespace
{
// The root element's start tag: where it ends (one past its '>') and its
// name; false where it is not in the first `head` bytes or a DOCTYPE with
// an internal subset comes first (its entities would be lost to a half).
bool FindRootTag(const std::string& head, std::size_t& end, std::string& name)
{
  std::size_t p = 0;
  while ((p = head.find('<', p)) != std::string::npos)
  {
    if (head.compare(p, 2, "<?") == 0)
    {
      p = head.find("?>", p);
      if (p == std::string::npos)
        return false;
      continue;
    }
    if (head.compare(p, 4, "<!--") == 0)
    {
      p = head.find("-->", p);
      if (p == std::string::npos)
        return false;
      continue;
    }
    if (head.compare(p, 2, "<!") == 0)
    {
      const std::size_t close = head.find('>', p);
      if (close == std::string::npos || head.find('[', p) < close)
        return false;
      p = close;
      continue;
    }
    std::size_t q = p + 1;
    while (q < head.size() && !std::isspace(static_cast<unsigned char>(head[q])) &&
      head[q] != '>' && head[q] != '/')
      ++q;
    name = head.substr(p + 1, q - p - 1);
    char quote = 0;
    for (; q < head.size(); ++q)
    {
      const char c = head[q];
      if (quote)
        quote = c == quote ? 0 : quote;
      else if (c == '"' || c == '\'')
        quote = c;
      else if (c == '>')
      {
        end = q + 1;
        return !name.empty() && head[q - 1] != '/';
      }
    }
    return false;
  }
  return false;
}

// The first start tag of a cityObjectMember (any prefix) at or after `from`
// in the file; npos where none is found within a few MiB. A member is only
// ever a child of the root, so its start is between two buildings.
std::size_t FindMemberStart(FILE* f, std::size_t from)
{
  static const std::string member = "cityObjectMember";
  std::string window(1 << 20, '\0');
  for (int k = 0; k < 8; ++k)
  {
    const std::size_t at = from + static_cast<std::size_t>(k) * (window.size() - 256);
    if (std::fseek(f, static_cast<long>(at), SEEK_SET) != 0)
      return std::string::npos;
    const std::size_t got = std::fread(&window[0], 1, window.size(), f);
    for (std::size_t p = window.find(member); p != std::string::npos && p + member.size() < got;
         p = window.find(member, p + 1))
    {
      const char after = window[p + member.size()];
      if (after != '>' && !std::isspace(static_cast<unsigned char>(after)))
        continue;
      std::size_t b = p;
      while (b > 0 &&
        (std::isalnum(static_cast<unsigned char>(window[b - 1])) || window[b - 1] == '_' ||
          window[b - 1] == '-' || window[b - 1] == '.' || window[b - 1] == ':'))
        --b;
      if (b > 0 && window[b - 1] == '<' && (b == p || window[p - 1] == ':'))
        return at + b - 1;
    }
    if (got < window.size())
      return std::string::npos;
  }
  return std::string::npos;
}
}

TwoHalves ParseInTwo(CityGMLParser& first, CityGMLParser& second)
{
  FILE* f = std::fopen(first.FileName.c_str(), "rb");
  if (!f)
    return TwoHalves::NotSplit;
  std::string head(1 << 16, '\0');
  head.resize(std::fread(&head[0], 1, head.size(), f));
  std::size_t rootEnd = 0;
  std::string root;
  struct stat st;
  const bool gzip = head.size() >= 2 && static_cast<unsigned char>(head[0]) == 0x1f &&
    static_cast<unsigned char>(head[1]) == 0x8b;
  std::size_t split = std::string::npos;
  if (!gzip && ::stat(first.FileName.c_str(), &st) == 0 && FindRootTag(head, rootEnd, root))
    split =
      FindMemberStart(f, std::max<std::size_t>(rootEnd, static_cast<std::size_t>(st.st_size) / 2));
  std::fclose(f);
  if (split == std::string::npos)
    return TwoHalves::NotSplit;
  const double firstBytes = static_cast<double>(split);
  const double secondBytes = static_cast<double>(st.st_size) - firstBytes;

  first.RangeEnd = split;
  first.Suffix = "</" + root + ">";
  second.Prefix = head.substr(0, rootEnd);
  second.RangeBegin = split;
  // Progress and cancelling stay on this thread: the other half only
  // publishes its share and looks at a flag.
  std::atomic<double> firstShare(0.0), secondShare(0.0);
  // `cancel`: the caller's; `stop`: a half failed, the other need not go on.
  std::atomic<bool> cancel(false), stop(false);
  const std::function<void(double)> report = first.Progress;
  const std::function<bool()> cancelled = first.Cancelled;
  auto combined = [&]() {
    if (report)
      report((firstShare * firstBytes + secondShare * secondBytes) / (firstBytes + secondBytes));
  };
  second.Progress = [&](double share) { secondShare = share; };
  second.Cancelled = [&]() { return cancel || stop; };
  first.Progress = [&](double share) {
    firstShare = share;
    combined();
  };
  first.Cancelled = [&]() {
    if (cancelled && cancelled())
      cancel = true;
    return cancel || stop;
  };
  std::future<bool> other = std::async(std::launch::async, [&]() {
    const bool ok = second.Parse();
    if (!ok)
      stop = true;
    return ok;
  });
  const bool firstOk = first.Parse();
  if (!firstOk)
    stop = true;
  while (other.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready)
  {
    combined();
    if (cancelled && cancelled())
      cancel = true;
  }
  const bool secondOk = other.get();
  first.Progress = report;
  first.Cancelled = cancelled;
  second.Progress = nullptr;
  second.Cancelled = nullptr;
  if (cancel)
    return TwoHalves::Cancelled;
  // A building without a gml:id is named by its place in the file
  // ("building_N"), which the second half does not know.
  if (!firstOk || !secondOk || second.DefaultedBuildingIds > 0)
    return TwoHalves::Failed;
  AppendCity(first, std::move(second));
  return TwoHalves::Parsed;
}
}
