// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSolarExposure.h"

#include "vtkCommand.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFacadeRasters.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkTable.h"
#include "vtkUrbanLensFileSet.h"

#include <json/json.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <sys/stat.h>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkSolarExposure);

struct vtkSolarExposure::Internals
{
  std::map<vtkIdType, vtkFacadeRasters::Raster> Absolute; // kWh/m² per cell
  bool Complete = false; // the last Compute() ran to its end (a piece may still be empty)
  // Written under temporary names, not yet moved. Two sets: under MPI every
  // rank commits its rasters, and only then rank 0 the index that names them.
  vtkNew<vtkUrbanLensFileSet> StagedRasters, StagedIndex;
};

vtkSolarExposure::vtkSolarExposure()
  : Latitude(std::numeric_limits<double>::quiet_NaN())
  , Longitude(std::numeric_limits<double>::quiet_NaN())
  , Rasters(vtkFacadeRasters::New())
  , Internal(new Internals)
{}

vtkSolarExposure::~vtkSolarExposure()
{
  this->DiscardStaged(); // staged but never committed: no temporaries left
  this->SetGeometry(nullptr);
  this->SetFacades(nullptr);
  this->Rasters->Delete();
  delete this->Internal;
}

void vtkSolarExposure::SetGeometry(vtkPolyData* g)
{
  vtkSetObjectBodyMacro(Geometry, vtkPolyData, g);
}

void vtkSolarExposure::SetFacades(vtkTable* f)
{
  vtkSetObjectBodyMacro(Facades, vtkTable, f);
}

namespace
{
double Rad(double d)
{
  return d * M_PI / 180.0;
}
double Deg(double r)
{
  return r * 180.0 / M_PI;
}

double JulianDay(int year, int month, int day, double hours)
{
  if (month <= 2)
  {
    year -= 1;
    month += 12;
  }
  const int a = year / 100, b = 2 - a + a / 4;
  return std::floor(365.25 * (year + 4716)) + std::floor(30.6001 * (month + 1)) + day + b - 1524.5 +
    hours / 24.0;
}
}

void vtkSolarExposure::SunPosition(double latitude, double longitude, int year, int month, int day,
  double utcHours, double& elevation, double& azimuth)
{
  const double T = (JulianDay(year, month, day, utcHours) - 2451545.0) / 36525.0;
  const double L0 = std::fmod(280.46646 + T * (36000.76983 + T * 0.0003032), 360.0);
  const double M = 357.52911 + T * (35999.05029 - 0.0001537 * T);
  const double e = 0.016708634 - T * (0.000042037 + 0.0000001267 * T);
  const double C = std::sin(Rad(M)) * (1.914602 - T * (0.004817 + 0.000014 * T)) +
    std::sin(Rad(2 * M)) * (0.019993 - 0.000101 * T) + std::sin(Rad(3 * M)) * 0.000289;
  const double omega = 125.04 - 1934.136 * T;
  const double lambda = L0 + C - 0.00569 - 0.00478 * std::sin(Rad(omega));
  const double eps0 =
    23.0 + (26.0 + (21.448 - T * (46.815 + T * (0.00059 - T * 0.001813))) / 60.0) / 60.0;
  const double eps = eps0 + 0.00256 * std::cos(Rad(omega));
  const double decl = std::asin(std::sin(Rad(eps)) * std::sin(Rad(lambda)));
  const double y = std::pow(std::tan(Rad(eps / 2)), 2);
  const double eot = 4.0 *
    Deg(y * std::sin(2 * Rad(L0)) - 2 * e * std::sin(Rad(M)) +
      4 * e * y * std::sin(Rad(M)) * std::cos(2 * Rad(L0)) - 0.5 * y * y * std::sin(4 * Rad(L0)) -
      1.25 * e * e * std::sin(2 * Rad(M)));
  const double trueSolarMinutes =
    std::fmod(utcHours * 60.0 + eot + 4.0 * longitude + 1440.0, 1440.0);
  const double hourAngle = Rad(trueSolarMinutes / 4.0 - 180.0);
  const double lat = Rad(latitude);
  const double cosZ =
    std::sin(lat) * std::sin(decl) + std::cos(lat) * std::cos(decl) * std::cos(hourAngle);
  const double zenith = std::acos(std::max(-1.0, std::min(1.0, cosZ)));
  elevation = 90.0 - Deg(zenith);
  // Azimuth clockwise from north.
  const double az = std::atan2(
    std::sin(hourAngle), std::cos(hourAngle) * std::sin(lat) - std::tan(decl) * std::cos(lat));
  azimuth = std::fmod(Deg(az) + 180.0 + 360.0, 360.0);
}

double vtkSolarExposure::ClearSkyDNI(double elevation)
{
  if (elevation <= 0)
    return 0.0;
  const double z = 90.0 - elevation;
  const double am = 1.0 / (std::cos(Rad(z)) + 0.50572 * std::pow(96.07995 - z, -1.6364));
  return 1353.0 * std::pow(0.7, std::pow(am, 0.678));
}

bool vtkSolarExposure::Compute()
{
  this->Rasters->Clear();
  this->Internal->Absolute.clear();
  this->Internal->Complete = false;
  this->Maximum = 0;
  this->Normalisation = 0;
  this->RayCount = 0;
  this->AbortExecute = false;
  this->Aborted = false;
  if (!this->Geometry || !this->Facades)
  {
    this->ErrorMessage = "solar exposure needs the geometry and the façade table";
    return false;
  }
  double lat = this->Latitude, lon = this->Longitude;
  if (std::isnan(lat) || std::isnan(lon))
  {
    auto* llh =
      vtkDataArray::SafeDownCast(this->Geometry->GetFieldData()->GetArray("OriginLatLonHeight"));
    if (llh)
    {
      lat = llh->GetComponent(0, 0);
      lon = llh->GetComponent(0, 1);
    }
  }
  if (!std::isfinite(lat) || !std::isfinite(lon))
  {
    this->ErrorMessage =
      "solar exposure: the site's latitude/longitude are unknown (the CRS gives none; set them)";
    return false;
  }

  // Sun directions (east, north, up) with weights in hours x days.
  struct Sample
  {
    double Dir[3];
    double WattHours; // per m² normal to the sun
  };
  std::vector<Sample> sun;
  static const int days[12] = { 31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31 };
  const double step = this->TimeStepMinutes / 60.0;
  for (int month = 1; month <= 12; ++month)
  {
    for (double h = 0.5 * step; h < 24.0; h += step)
    {
      double el, az;
      SunPosition(lat, lon, this->Year, month, 21, h, el, az);
      const double dni = ClearSkyDNI(el);
      if (dni <= 0)
        continue;
      Sample s;
      s.Dir[0] = std::sin(Rad(az)) * std::cos(Rad(el));
      s.Dir[1] = std::cos(Rad(az)) * std::cos(Rad(el));
      s.Dir[2] = std::sin(Rad(el));
      s.WattHours = dni * step * days[month - 1];
      sun.push_back(s);
    }
  }

  vtkNew<vtkStaticCellLocator> locator;
  if (this->Shadows)
  {
    locator->SetDataSet(this->Geometry);
    locator->BuildLocator();
  }
  vtkNew<vtkGenericCell> cell;
  auto col = [this](const char* n) {
    return vtkDataArray::SafeDownCast(this->Facades->GetColumnByName(n));
  };
  vtkDataArray *bcol = col("BuildingIndex"), *centre = col("Centre"), *normal = col("Normal"),
               *right = col("Right"), *up = col("Up"), *width = col("Width"),
               *height = col("Height");
  if (!bcol || !centre || !normal || !right || !up || !width || !height)
  {
    this->ErrorMessage = "solar exposure: the façade table lacks columns of vtkFacadeExtractor";
    return false;
  }
  double bounds[6];
  this->Geometry->GetBounds(bounds);
  const double reach =
    2.0 * std::sqrt(vtkMath::Distance2BetweenPoints(bounds, bounds + 3) + 1.0) + 10.0;
  const vtkIdType rows = this->Facades->GetNumberOfRows();
  long long selected = 0; // façades of the selection, all pieces'
  // Nothing of an aborted run is kept.
  auto abort = [this]() {
    this->Internal->Absolute.clear();
    this->Maximum = 0;
    this->Aborted = true;
    this->ErrorMessage = "solar exposure: cancelled";
    return false;
  };
  for (vtkIdType r = 0; r < rows; ++r)
  {
    // ProgressEvent as vtkAlgorithm::UpdateProgress sends it: the fraction of façades done.
    double done = static_cast<double>(r) / rows;
    this->InvokeEvent(vtkCommand::ProgressEvent, &done);
    if (this->AbortExecute)
      return abort();
    if (this->BuildingIndex >= 0 && static_cast<int>(bcol->GetTuple1(r)) != this->BuildingIndex)
      continue;
    if (selected++ % this->NumberOfPieces != this->Piece)
      continue; // another piece's
    double c[3], n[3], ri[3], u[3];
    centre->GetTuple(r, c);
    normal->GetTuple(r, n);
    right->GetTuple(r, ri);
    up->GetTuple(r, u);
    const double w = width->GetTuple1(r), h = height->GetTuple1(r);
    vtkFacadeRasters::Raster raster;
    raster.Width = std::max(1, static_cast<int>(std::ceil(w / this->Resolution - 1e-9)));
    raster.Height = std::max(1, static_cast<int>(std::ceil(h / this->Resolution - 1e-9)));
    raster.Values.assign(static_cast<std::size_t>(raster.Width) * raster.Height, 0.0f);
    for (int j = 0; j < raster.Height; ++j)
    {
      // ProgressEvent after every raster row: the observer may abort here.
      double fraction = (r + static_cast<double>(j) / raster.Height) / rows;
      this->InvokeEvent(vtkCommand::ProgressEvent, &fraction);
      if (this->AbortExecute)
        return abort();
      for (int i = 0; i < raster.Width; ++i)
      {
        const double a = (i + 0.5) * w / raster.Width - 0.5 * w,
                     b = (j + 0.5) * h / raster.Height - 0.5 * h;
        double p[3];
        for (int k = 0; k < 3; ++k)
          p[k] = c[k] + a * ri[k] + b * u[k] + 0.05 * n[k]; // just off the wall
        double sum = 0;
        for (const Sample& s : sun)
        {
          const double cosine = n[0] * s.Dir[0] + n[1] * s.Dir[1] + n[2] * s.Dir[2];
          if (cosine <= 0)
            continue;
          if (this->Shadows)
          {
            const double q[3] = { p[0] + reach * s.Dir[0], p[1] + reach * s.Dir[1],
              p[2] + reach * s.Dir[2] };
            double t, x[3], pc[3];
            int sub;
            vtkIdType hit;
            ++this->RayCount;
            if (locator->IntersectWithLine(p, q, 1e-6, t, x, pc, sub, hit, cell))
              continue;
          }
          sum += s.WattHours * cosine;
        }
        raster.Values[static_cast<std::size_t>(j) * raster.Width + i] =
          static_cast<float>(sum / 1000.0);
        this->Maximum = std::max(this->Maximum, sum / 1000.0);
      }
    }
    this->Internal->Absolute[r] = raster;
  }
  double finished = 1.0;
  this->InvokeEvent(vtkCommand::ProgressEvent, &finished);
  if (selected == 0)
  {
    this->ErrorMessage = "solar exposure: no façades selected";
    return false;
  }
  this->SetNormalisation(this->Maximum);
  this->Internal->Complete = true;
  this->ErrorMessage.clear();
  return true;
}

void vtkSolarExposure::SetNormalisation(double maximum)
{
  this->Normalisation = maximum;
  for (auto& kv : this->Internal->Absolute)
  {
    vtkFacadeRasters::Raster normalised = kv.second;
    for (float& v : normalised.Values)
      v = maximum > 0 ? static_cast<float>(v / maximum) : 0.0f;
    this->Rasters->SetRaster(kv.first, normalised);
  }
  this->Modified();
}

double vtkSolarExposure::GetCellValue(vtkIdType facadeRow, int i, int j) const
{
  auto it = this->Internal->Absolute.find(facadeRow);
  return it == this->Internal->Absolute.end() ? std::nan("") : it->second.At(i, j);
}

double vtkSolarExposure::GetFacadeMean(vtkIdType facadeRow) const
{
  auto it = this->Internal->Absolute.find(facadeRow);
  if (it == this->Internal->Absolute.end())
    return std::nan("");
  double s = 0;
  for (float v : it->second.Values)
    s += v;
  return s / static_cast<double>(it->second.Values.size());
}

bool vtkSolarExposure::Write(const std::string& directory)
{
  std::vector<std::string> entries;
  if (!this->StageRasters(directory, entries) || !this->StageIndex(directory, entries))
  {
    this->DiscardStaged();
    return false;
  }
  return this->CommitRasters() && this->CommitIndex();
}

bool vtkSolarExposure::StageRasters(const std::string& directory, std::vector<std::string>& entries)
{
  if (!this->Internal->Complete)
  {
    // Before a Compute(), or after a failed or aborted one: no partial set.
    this->ErrorMessage = directory + ": no solar exposure to write (no completed Compute())";
    return false;
  }
  ::mkdir(directory.c_str(), 0755);
  // One set: every raster and the index are written to temporary names
  // first, and moved into place only when all of them are complete, so a
  // failure (a full disk, a name taken by a folder) leaves the previous
  // set, never new rasters beside an old index.
  vtkUrbanLensFileSet* staged = this->Internal->StagedRasters;
  auto fail = [&](const std::string& message) {
    this->DiscardStaged();
    this->ErrorMessage = message;
    return false;
  };
  Json::StreamWriterBuilder compact;
  compact["indentation"] = "";
  for (const auto& kv : this->Internal->Absolute)
  {
    const vtkIdType r = kv.first;
    const std::string building = this->Facades->GetValueByName(r, "BuildingId").ToString();
    const int facade = this->Facades->GetValueByName(r, "FacadeIndex").ToInt();
    std::string safe;
    for (char ch : building)
      safe += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' ? ch : '_';
    const std::string name = safe + "_facade" + std::to_string(facade) + ".exr";
    const std::string target = directory + "/" + name, temporary = staged->Stage(target, ".exr");
    // A target taken by a folder cannot be replaced: found before anything moves.
    if (temporary.empty())
      return fail(staged->GetErrorMessage());
    std::string error;
    if (!vtkFacadeRasters::WriteRaster(temporary, *this->Rasters->GetRasterOfFacade(r), error))
      return fail(target + error.substr(temporary.size()));
    Json::Value e;
    e["building"] = building;
    e["facade"] = facade;
    e["file"] = name;
    e["mean_kwh_m2"] = this->GetFacadeMean(r);
    e["facade_row"] = static_cast<Json::Int64>(r); // the index's order, whichever piece wrote it
    entries.push_back(Json::writeString(compact, e));
  }
  return true;
}

bool vtkSolarExposure::StageIndex(
  const std::string& directory, const std::vector<std::string>& entries)
{
  Json::Value root;
  root["description"] = "annual direct solar irradiation, normalised by normalisation_kwh_m2";
  root["normalisation_kwh_m2"] = this->Normalisation;
  root["rasters"] = Json::Value(Json::arrayValue);
  Json::CharReaderBuilder reader;
  std::vector<Json::Value> parsed;
  for (const std::string& text : entries)
  {
    Json::Value e;
    std::string errors;
    std::istringstream in(text);
    if (!Json::parseFromStream(reader, in, &e, &errors))
    {
      this->DiscardStaged();
      this->ErrorMessage = directory + "/index.json: a raster entry is not JSON: " + errors;
      return false;
    }
    parsed.push_back(e);
  }
  // In façade-table order, as one process writes them.
  std::stable_sort(parsed.begin(), parsed.end(), [](const Json::Value& a, const Json::Value& b) {
    return a["facade_row"].asInt64() < b["facade_row"].asInt64();
  });
  for (const Json::Value& e : parsed)
    root["rasters"].append(e);
  Json::StreamWriterBuilder w;
  w["indentation"] = "  ";
  // A folder as index.json is refused here, before anything moves.
  vtkUrbanLensFileSet* staged = this->Internal->StagedIndex;
  if (!staged->StageText(directory + "/index.json", Json::writeString(w, root) + "\n"))
  {
    this->DiscardStaged();
    this->ErrorMessage = staged->GetErrorMessage();
    return false;
  }
  return true;
}

bool vtkSolarExposure::CommitRasters()
{
  if (this->Internal->StagedRasters->Commit())
    return true;
  this->DiscardStaged();
  this->ErrorMessage = this->Internal->StagedRasters->GetErrorMessage();
  return false;
}

bool vtkSolarExposure::CommitIndex()
{
  if (this->Internal->StagedIndex->Commit())
    return true;
  this->ErrorMessage = this->Internal->StagedIndex->GetErrorMessage();
  return false;
}

void vtkSolarExposure::DiscardStaged()
{
  this->Internal->StagedRasters->Discard();
  this->Internal->StagedIndex->Discard();
}

void vtkSolarExposure::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BuildingIndex: " << this->BuildingIndex << "\n";
  os << indent << "Resolution: " << this->Resolution << " m\n";
  os << indent << "TimeStepMinutes: " << this->TimeStepMinutes << "\n";
  os << indent << "Year: " << this->Year << "\n";
  os << indent << "Shadows: " << (this->Shadows ? "On" : "Off") << "\n";
  os << indent << "AbortExecute: " << (this->AbortExecute ? "On" : "Off") << "\n";
  os << indent << "Aborted (last run): " << (this->Aborted ? "yes" : "no") << "\n";
  os << indent << "Latitude: " << this->Latitude << "\n";
  os << indent << "Longitude: " << this->Longitude << "\n";
  os << indent << "Piece: " << this->Piece << " of " << this->NumberOfPieces << "\n";
  os << indent << "Maximum (last run): " << this->Maximum << " kWh/m2\n";
  os << indent << "Normalisation: " << this->Normalisation << " kWh/m2\n";
}
