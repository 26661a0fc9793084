// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCityGMLBuildingReader.h"

#include "UrbanLensCityGMLParser.h"
#include "UrbanLensCitySelection.h"
#include "vtkObjectFactory.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>

vtkStandardNewMacro(vtkCityGMLBuildingReader);

using urbanlens_io::CityGMLParser;
using urbanlens_io::ParsedCity;
using urbanlens_io::Polygon;

bool vtkCityGMLBuildingReader::ReadFile(ParsedCity& city)
{
  // Parsing is most of the time (the first 80 % of the progress; two passes
  // share it), building the polygons the last fifth.
  const std::vector<std::string>& asked = this->GetBuildingIds();
  auto configured = [this, &asked](CityGMLParser& parser, double from, double span) {
    parser.Progress = [this, from, span](
                        double fraction) { this->UpdateProgress(from + span * fraction); };
    parser.Cancelled = [this]() { return this->GetAbortExecute() != 0; };
    parser.Wanted.insert(asked.begin(), asked.end());
    parser.MaximumTagLength = static_cast<std::size_t>(this->GetMaximumTagLength());
    parser.MaximumIdLength = static_cast<std::size_t>(this->GetMaximumIdLength());
  };
  this->ParsedInHalves = false;
  const double radius = this->GetNeighbourhoodRadius();
  const bool twoPasses = radius >= 0 && !asked.empty();
  if (!twoPasses && this->ParallelBytes > 0 &&
    vtksys::SystemTools::FileLength(this->GetFileName()) >=
      static_cast<unsigned long>(this->ParallelBytes))
  {
    // A big file in two halves, one a core: the parse is most of the read.
    CityGMLParser first(this->GetFileName(), this->GetReadTextures());
    CityGMLParser second(this->GetFileName(), this->GetReadTextures());
    configured(first, 0.0, 0.8);
    configured(second, 0.0, 0.8);
    switch (urbanlens_io::ParseInTwo(first, second))
    {
      case urbanlens_io::TwoHalves::Parsed:
        city = std::move(static_cast<ParsedCity&>(first));
        this->ParsedInHalves = true;
        return true;
      case urbanlens_io::TwoHalves::Cancelled:
        return false;
      case urbanlens_io::TwoHalves::Failed:   // read again whole: its messages name the
      case urbanlens_io::TwoHalves::NotSplit: // file's problem as one pass finds it
        break;
    }
  }
  CityGMLParser parser(this->GetFileName(), this->GetReadTextures());
  configured(parser, 0.0, twoPasses ? 0.4 : 0.8);
  bool ok = parser.Parse();
  if (ok && twoPasses && !parser.Polygons.empty())
  {
    // Second pass: the asked buildings' box is known only now. Streaming
    // twice costs time; holding every building of a huge file costs memory.
    const char* srsOverride = this->GetSrsNameOverride();
    double region[4];
    urbanlens_io::NeighbourhoodOf(
      parser.Polygons, [](const Polygon&) { return true; },
      urbanlens_io::NeighbourhoodGrowth(
        srsOverride && *srsOverride ? srsOverride : parser.SrsName, radius),
      region);
    CityGMLParser second(this->GetFileName(), this->GetReadTextures());
    configured(second, 0.4, 0.4);
    second.HasRegion = true;
    std::copy(region, region + 4, second.Region);
    ok = second.Parse();
    city = std::move(static_cast<ParsedCity&>(second));
    return ok;
  }
  city = std::move(static_cast<ParsedCity&>(parser));
  return ok;
}

void vtkCityGMLBuildingReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Format: CityGML 1.0/2.0/3.0, plain or gzip (settings as vtkCityModelReader)\n";
  os << indent << "ParallelBytes: " << this->ParallelBytes
     << (this->ParallelBytes > 0 ? "" : " (never)") << "\n";
  os << indent << "ParsedInHalves (last read): " << this->ParsedInHalves << "\n";
}
