// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCityModelReader.h"

#include "UrbanLensCityOutput.h"
#include "UrbanLensCitySelection.h"
#include "UrbanLensCitySurfaces.h"
#include "UrbanLensCoordinateChecks.h"
#include "UrbanLensParsedCity.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUrbanLensCRS.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

using urbanlens_io::ParsedCity;
using urbanlens_io::Polygon;
using urbanlens_io::Ring;

namespace
{
// Pick the automatic origin: bounding-box centre, whole metres (or, for
// lat/lon, the centre itself) so that it prints and round-trips cleanly.
void AutomaticOriginOf(const std::vector<Polygon>& polys, bool geographic, double origin[3])
{
  double lo[3] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  for (const Polygon& p : polys)
  {
    for (const Ring& r : p.Rings)
    {
      for (std::size_t i = 0; i < r.Coords.size(); i += 3)
      {
        for (int k = 0; k < 3; ++k)
        {
          lo[k] = std::min(lo[k], r.Coords[i + k]);
          hi[k] = std::max(hi[k], r.Coords[i + k]);
        }
      }
    }
  }
  if (polys.empty())
  {
    origin[0] = origin[1] = origin[2] = 0.0;
    return;
  }
  for (int k = 0; k < 2; ++k)
  {
    origin[k] = 0.5 * (lo[k] + hi[k]);
    if (!geographic)
    {
      origin[k] = std::round(origin[k]);
    }
  }
  origin[2] = std::floor(lo[2]);
}
}

vtkCityModelReader::vtkCityModelReader()
  : CRS(vtkUrbanLensCRS::New())
{
  this->SetNumberOfInputPorts(0);
}

vtkCityModelReader::~vtkCityModelReader()
{
  this->SetFileName(nullptr);
  this->SetSrsNameOverride(nullptr);
  this->CRS->Delete();
}

void vtkCityModelReader::AddBuildingId(const std::string& id)
{
  this->BuildingIds.push_back(id);
  this->Modified();
}

void vtkCityModelReader::RemoveAllBuildingIds()
{
  if (!this->BuildingIds.empty())
  {
    this->BuildingIds.clear();
    this->Modified();
  }
}

void vtkCityModelReader::ReportError(const std::string& message)
{
  this->Errors.push_back(message);
  vtkErrorMacro(<< message);
}

void vtkCityModelReader::ReportWarnings(std::vector<std::string>& warnings)
{
  for (const std::string& w : warnings)
    vtkWarningMacro(<< w);
  warnings.clear();
}

// Resets the results, reads the file, reports the parser's messages, sets
// the version and the CRS (srsName: the name used). False (after an error) when nothing was read.
bool vtkCityModelReader::Parse(ParsedCity& city, std::string& srsName)
{
  this->Errors.clear();
  this->SkippedPolygons = 0;
  this->UnclosedRings = this->SelfIntersectingRings = this->ImplausibleBuildings = 0;
  this->DuplicateSurfaceIds = 0;
  this->Version.clear();
  this->CRS->SetSrsName("");
  this->UpdateProgress(0.0);
  if (!this->FileName || !*this->FileName)
  {
    this->ReportError("no FileName set");
    return false;
  }
  bool parsed = false;
  try
  {
    parsed = this->ReadFile(city);
  }
  catch (const std::exception& e)
  {
    city.Fatal = std::string(this->FileName) + ": " + e.what();
  }
  if (this->GetAbortExecute())
    return false; // cancelled (AbortExecute): nothing read, and no error
  for (const std::string& e : city.Errors)
  {
    this->ReportError(e);
  }
  this->ReportWarnings(city.Warnings);
  this->SkippedPolygons = city.Skipped;
  if (!parsed || !city.Fatal.empty())
  {
    this->ReportError(
      city.Fatal.empty() ? std::string(this->FileName) + ": could not be read" : city.Fatal);
    return false;
  }
  this->Version = city.Version.empty() ? "unknown" : city.Version;
  const bool overridden = this->SrsNameOverride && *this->SrsNameOverride;
  srsName = overridden ? std::string(this->SrsNameOverride) : city.SrsName;
  if (!this->CRS->SetSrsName(srsName))
  {
    vtkWarningMacro(<< this->FileName << ": coordinate reference system '" << srsName << "'"
                    << (overridden ? " (given instead of the file's)" : "")
                    << " not understood; coordinates are used as they are");
  }
  return true;
}

// Chooses the local origin (LocalOrigin) and moves every ring into the local
// metric frame, in double precision (float32 only on output): the
// classification needs metric normals. CRS units (US survey feet, ...)
// become metres; geographic coordinates east-north-up metres.
void vtkCityModelReader::ToLocalFrame(
  ParsedCity& city, bool geographic, double unit[3], double originLatLonHeight[3])
{
  std::vector<Polygon>& polys = city.Polygons;
  double* origin = this->LocalOrigin;
  if (this->OriginMode == UserOrigin)
  {
    std::copy(this->Origin, this->Origin + 3, origin);
  }
  else
  {
    AutomaticOriginOf(polys, geographic, origin);
  }
  std::fill(originLatLonHeight, originLatLonHeight + 3, std::nan(""));
  if (!polys.empty() || this->OriginMode == UserOrigin)
  {
    if (!this->CRS->ToGeographic(origin, originLatLonHeight))
    {
      std::fill(originLatLonHeight, originLatLonHeight + 3, std::nan(""));
    }
  }
  GeographicLib::LocalCartesian enu;
  if (geographic)
  {
    enu.Reset(origin[0], origin[1], origin[2]);
  }
  unit[0] = unit[1] = geographic ? 1.0 : this->CRS->GetUnitFactor();
  unit[2] = geographic ? 1.0 : this->CRS->GetVerticalUnitFactor();
  // Every point on its own (LocalCartesian::Forward is const): in parallel.
  vtkSMPTools::For(0, static_cast<vtkIdType>(polys.size()), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType pi = begin; pi < end; ++pi)
    {
      for (Ring& r : polys[pi].Rings)
      {
        for (std::size_t i = 0; i < r.Coords.size(); i += 3)
        {
          double* c = &r.Coords[i];
          if (geographic)
          {
            enu.Forward(c[0], c[1], c[2], c[0], c[1], c[2]);
          }
          else
          {
            for (int k = 0; k < 3; ++k)
            {
              c[k] = (c[k] - origin[k]) * unit[k];
            }
          }
        }
      }
    }
  });
}

int vtkCityModelReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  ParsedCity city;
  std::string error;
  std::vector<std::string> warnings;
  std::string srsName; // SrsNameOverride or the file's
  // The stages after parsing report their share of the last fifth and stop
  // when cancelled (AbortExecute, checked at each stage and by the parsers
  // per block or building); a cancelled read leaves an empty output and no error.
  auto going = [this, output](double fraction) {
    this->UpdateProgress(fraction);
    if (this->GetAbortExecute())
      output->Initialize();
    return !this->GetAbortExecute();
  };
  if (!this->Parse(city, srsName))
    return this->GetAbortExecute() ? 1 : 0;
  if (!going(0.8))
    return 1;
  if (!urbanlens_io::SelectBuildings(
        city, this->BuildingIds, this->NeighbourhoodRadius, srsName, this->FileName, error))
  {
    this->ReportError(error);
    return 0;
  }
  urbanlens_io::ResolveSurfaceReferences(city);
  urbanlens_io::DropRepeatedPolygons(city.Polygons);
  const std::size_t units =
    urbanlens_io::SelectLevelOfDetail(city, this->LOD, this->FileName, warnings);
  this->ReportWarnings(warnings);
  if (!going(0.83))
    return 1;

  // Plausibility of the coordinates for the declared CRS: axis order, degrees
  // that are not degrees, absurd values. What cannot be placed is reported
  // and left out; nothing non-finite or absurd goes further.
  const std::size_t buildingsBefore = urbanlens_io::CountBuildings(city.Polygons);
  const bool geographic = urbanlens_io::CheckCoordinates(
    city.Polygons, city.BuildingIds, this->CRS, this->FileName, warnings);
  this->ReportWarnings(warnings);
  if (city.Polygons.empty() && !city.BuildingIds.empty() && units > 0)
  {
    // Buildings with geometry, none of it usable: nothing to work on.
    this->ReportError(std::string(this->FileName) + ": none of its " +
      std::to_string(city.BuildingIds.size()) + " buildings has usable " +
      (this->LOD < 0 ? std::string("") : "LoD" + std::to_string(this->LOD) + " ") + "geometry");
    return 0;
  }
  if (city.Polygons.empty())
    vtkWarningMacro(<< this->FileName
                    << (this->LOD < 0
                           ? std::string(": no building polygons found (in any LoD)")
                           : ": no LOD" + std::to_string(this->LOD) + " building polygons found"));

  if (!going(0.86))
    return 1;
  urbanlens_io::OutputFrame frame;
  this->ToLocalFrame(city, geographic, frame.Unit, frame.OriginLatLonHeight);
  urbanlens_io::DropImplausibleLocal(city.Polygons, city.BuildingIds, warnings, this->FileName);
  this->ImplausibleBuildings =
    static_cast<int>(buildingsBefore - urbanlens_io::CountBuildings(city.Polygons));
  urbanlens_io::CountRingDefects(city.Polygons, city.BuildingIds, this->FileName, warnings,
    this->UnclosedRings, this->SelfIntersectingRings);
  this->ReportWarnings(warnings);
  if (city.Polygons.empty() && units > 0)
  {
    this->ReportError(
      std::string(this->FileName) + ": no building with usable coordinates remains");
    return 0;
  }
  if (!going(0.9))
    return 1;
  urbanlens_io::ClassifyUnthematicPolygons(city.Polygons);
  this->DuplicateSurfaceIds = urbanlens_io::AssignSurfaceIds(city);
  if (this->DuplicateSurfaceIds > 0)
    vtkWarningMacro(
      << this->FileName << ": " << this->DuplicateSurfaceIds
      << " thematic surfaces repeat the gml:id of an earlier one (invalid GML); each is "
         "kept as its own surface (SurfaceId gets a '~N' suffix, SurfaceGmlId keeps the id "
         "as written)");

  if (!going(0.93))
    return 1;
  frame.FileName = this->FileName;
  frame.Version = this->Version;
  frame.SrsName = srsName;
  frame.CRS = this->CRS;
  std::copy(this->LocalOrigin, this->LocalOrigin + 3, frame.Origin);
  frame.Geographic = geographic;
  frame.CellIdArrays = this->CellIdArrays;
  std::vector<std::string> errors;
  urbanlens_io::WriteOutput(city, frame, output, errors);
  for (const std::string& e : errors)
    this->ReportError(e);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCityModelReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "LOD: "
     << (this->LOD == AllLODs ? std::string("all")
            : this->LOD < 0   ? std::string("highest per building")
                              : std::to_string(this->LOD))
     << "\n";
  os << indent << "BuildingIds:";
  for (const std::string& id : this->BuildingIds)
  {
    os << " " << id;
  }
  os << (this->BuildingIds.empty() ? " (all)\n" : "\n");
  os << indent << "SrsNameOverride: " << (this->SrsNameOverride ? this->SrsNameOverride : "(none)")
     << "\n";
  os << indent << "OriginMode: " << (this->OriginMode == UserOrigin ? "User" : "Automatic") << "\n";
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2]
     << "\n";
  os << indent << "ReadTextures: " << (this->ReadTextures ? "On" : "Off") << "\n";
  os << indent << "CellIdArrays: " << (this->CellIdArrays ? "On" : "Off") << "\n";
  os << indent << "NeighbourhoodRadius: " << this->NeighbourhoodRadius
     << (this->NeighbourhoodRadius < 0 ? " (asked buildings only)" : " m") << "\n";
  os << indent << "MaximumTagLength: " << this->MaximumTagLength << "\n";
  os << indent << "MaximumIdLength: " << this->MaximumIdLength << "\n";
  os << indent << "LocalOrigin (last update): " << this->LocalOrigin[0] << " "
     << this->LocalOrigin[1] << " " << this->LocalOrigin[2] << "\n";
  os << indent << "CityGMLVersion (last update): " << this->Version << "\n";
  os << indent << "CRS:\n";
  this->CRS->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Errors (last update): " << this->Errors.size() << "\n";
  os << indent << "SkippedPolygons (last update): " << this->SkippedPolygons << "\n";
  os << indent << "UnclosedRings (last update): " << this->UnclosedRings << "\n";
  os << indent << "SelfIntersectingRings (last update): " << this->SelfIntersectingRings << "\n";
  os << indent << "ImplausibleBuildings (last update): " << this->ImplausibleBuildings << "\n";
  os << indent << "DuplicateSurfaceIds (last update): " << this->DuplicateSurfaceIds << "\n";
}
