// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSolarExposure.h"

#include "FacadeColumns.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFacadeRasters.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkLongLongArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkTimeStamp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkSolarExposure);

struct vtkSolarExposure::Internals
{
  // One computed façade: kWh/m² per cell (vtkSolarExposureWriter names its
  // file from the output image's field data).
  struct Facade
  {
    vtkFacadeRasters::Raster Absolute;
    vtkSmartPointer<vtkFloatArray> Normalised; // the output's array, renormalised in place
  };
  std::map<vtkIdType, Facade> Facades;           // by façade-table row
  vtkSmartPointer<vtkDoubleArray> Normalisation; // the output's, set again with the rasters
  // Newer than any output once a run was aborted: the pipeline then runs it again.
  vtkTimeStamp AbortedTime;
};

vtkSolarExposure::vtkSolarExposure()
  : Latitude(std::numeric_limits<double>::quiet_NaN())
  , Longitude(std::numeric_limits<double>::quiet_NaN())
  , Rasters(vtkFacadeRasters::New())
  , Internal(new Internals)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

vtkSolarExposure::~vtkSolarExposure()
{
  this->Rasters->Delete();
  delete this->Internal;
}

void vtkSolarExposure::SetInputData(vtkDataObject* geometry)
{
  this->SetInputDataObject(0, geometry);
}

void vtkSolarExposure::SetInputData(int port, vtkDataObject* input)
{
  this->SetInputDataObject(port, input);
}

void vtkSolarExposure::SetFacadesConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkSolarExposure::SetFacadesData(vtkTable* facades)
{
  this->SetInputDataObject(1, facades);
}

int vtkSolarExposure::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

int vtkSolarExposure::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPartitionedDataSetCollection");
  return 1;
}

int vtkSolarExposure::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Any piece of any number: the façades are dealt out in RequestData.
  outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkSolarExposure::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every piece needs all of both inputs: the shadows of every building
  // fall on its façades, and the round robin counts the whole table.
  for (int port = 0; port < 2; ++port)
    for (int c = 0; c < inputVector[port]->GetNumberOfInformationObjects(); ++c)
    {
      vtkInformation* in = inputVector[port]->GetInformationObject(c);
      in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
      in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
      in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    }
  return 1;
}

int vtkSolarExposure::ComputePipelineMTime(vtkInformation* request,
  vtkInformationVector** inInfoVec, vtkInformationVector* outInfoVec, int requestFromOutputPort,
  vtkMTimeType* mtime)
{
  if (!this->Superclass::ComputePipelineMTime(
        request, inInfoVec, outInfoVec, requestFromOutputPort, mtime))
    return 0;
  // An aborted run left an empty output the executive takes as up to date;
  // the abort was for that run only.
  if (this->Aborted && mtime)
  {
    this->Internal->AbortedTime.Modified();
    *mtime = std::max(*mtime, this->Internal->AbortedTime.GetMTime());
  }
  return 1;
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

int vtkSolarExposure::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* geometry = vtkPolyData::GetData(inputVector[0]);
  vtkTable* facades = vtkTable::GetData(inputVector[1]);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPartitionedDataSetCollection* output = vtkPartitionedDataSetCollection::GetData(outInfo);
  output->Initialize();
  this->Rasters->Clear();
  this->Internal->Facades.clear();
  this->Internal->Normalisation = nullptr;
  this->Maximum = 0;
  this->Normalisation = 0;
  this->RayCount = 0;
  this->Aborted = false;
  // The request's piece, as distributed filters read it; alone: all of it.
  const int piece = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    ? std::max(0, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()))
    : 0;
  const int pieces = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? std::max(1, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
    : 1;
  this->Piece = piece;
  this->NumberOfPieces = pieces;
  if (!geometry || !facades)
  {
    vtkErrorMacro(<< "solar exposure needs the geometry and the façade table");
    return 0;
  }
  double lat = this->Latitude, lon = this->Longitude;
  if (std::isnan(lat) || std::isnan(lon))
  {
    auto* llh =
      vtkDataArray::SafeDownCast(geometry->GetFieldData()->GetArray("OriginLatLonHeight"));
    if (llh)
    {
      lat = llh->GetComponent(0, 0);
      lon = llh->GetComponent(0, 1);
    }
  }
  if (!std::isfinite(lat) || !std::isfinite(lon))
  {
    vtkErrorMacro(<< "solar exposure: the site's latitude/longitude are unknown (the CRS gives "
                     "none; set them)");
    return 0;
  }

  // Sun directions (east, north, up) with weights in hours x days.
  struct Sample
  {
    double Dir[3];
    double WattHours; // per m² normal to the sun
  };
  std::vector<Sample> sun;
  constexpr int days[12] = { 31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31 };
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
    locator->SetDataSet(geometry);
    locator->BuildLocator();
  }
  vtkNew<vtkGenericCell> cell;
  const urbanlens::FacadeColumns table(facades);
  vtkDataArray* bcol = vtkDataArray::SafeDownCast(facades->GetColumnByName("BuildingIndex"));
  if (!bcol || !table.HasRectangle() || !table.Normal || !facades->GetColumnByName("FacadeIndex") ||
    !facades->GetColumnByName("BuildingId"))
  {
    vtkErrorMacro(<< "solar exposure: the façade table lacks columns of vtkFacadeExtractor");
    return 0;
  }
  double bounds[6];
  geometry->GetBounds(bounds);
  const double reach =
    2.0 * std::sqrt(vtkMath::Distance2BetweenPoints(bounds, bounds + 3) + 1.0) + 10.0;
  const vtkIdType rows = facades->GetNumberOfRows();
  long long selected = 0; // façades of the selection, all pieces'
  // Nothing of an aborted run is kept; stopping is the caller's wish, no error.
  auto abort = [this]() {
    this->Internal->Facades.clear();
    this->Maximum = 0;
    this->Aborted = true;
    return 1;
  };
  for (vtkIdType r = 0; r < rows; ++r)
  {
    // Checked before reporting too: the executive's first ProgressEvent
    // (0) may already have asked for the abort.
    if (this->GetAbortExecute())
      return abort();
    this->UpdateProgress(static_cast<double>(r) / rows);
    if (this->GetAbortExecute())
      return abort();
    if (this->BuildingIndex >= 0 && static_cast<int>(bcol->GetTuple1(r)) != this->BuildingIndex)
      continue;
    if (selected++ % pieces != piece)
      continue; // another piece's
    double c[3], n[3], ri[3], u[3];
    // From the centre, not the corner: the cell centres as they always were.
    table.Centre->GetTuple(r, c);
    table.Normal->GetTuple(r, n);
    table.Right->GetTuple(r, ri);
    table.Up->GetTuple(r, u);
    const double w = table.Width->GetTuple1(r), h = table.Height->GetTuple1(r);
    vtkFacadeRasters::Raster raster;
    raster.Width = std::max(1, static_cast<int>(std::ceil(w / this->Resolution - 1e-9)));
    raster.Height = std::max(1, static_cast<int>(std::ceil(h / this->Resolution - 1e-9)));
    raster.Values.assign(static_cast<std::size_t>(raster.Width) * raster.Height, 0.0f);
    for (int j = 0; j < raster.Height; ++j)
    {
      // ProgressEvent after every raster row: the observer may abort here.
      this->UpdateProgress((r + static_cast<double>(j) / raster.Height) / rows);
      if (this->GetAbortExecute())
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
    Internals::Facade& facade = this->Internal->Facades[r];
    facade.Absolute = std::move(raster);
  }
  if (selected == 0)
  {
    vtkErrorMacro(<< "solar exposure: no façades selected");
    return 0;
  }

  // The output: one image on each computed façade.
  for (auto& kv : this->Internal->Facades)
  {
    const vtkIdType r = kv.first;
    Internals::Facade& facade = kv.second;
    const vtkFacadeRasters::Raster& raster = facade.Absolute;
    vtkImageData* image =
      vtkFacadeRasters::AddFacadeImage(output, facades, r, raster.Width, raster.Height);
    const vtkIdType cells = static_cast<vtkIdType>(raster.Values.size());
    vtkNew<vtkFloatArray> absolute;
    absolute->SetName("Irradiation");
    absolute->SetNumberOfValues(cells);
    std::copy(raster.Values.begin(), raster.Values.end(), absolute->GetPointer(0));
    image->GetCellData()->SetScalars(absolute);
    facade.Normalised = vtkSmartPointer<vtkFloatArray>::New();
    facade.Normalised->SetName("NormalisedIrradiation");
    facade.Normalised->SetNumberOfValues(cells);
    image->GetCellData()->AddArray(facade.Normalised);
    vtkNew<vtkDoubleArray> mean;
    mean->SetName("MeanIrradiation");
    mean->InsertNextValue(this->GetFacadeMean(r));
    image->GetFieldData()->AddArray(mean);
  }
  auto scalar = [output](vtkDataArray* a, const char* name, double value) {
    a->SetName(name);
    a->SetNumberOfTuples(1);
    a->SetTuple1(0, value);
    output->GetFieldData()->AddArray(a);
  };
  vtkNew<vtkDoubleArray> maximum, normalisation;
  vtkNew<vtkLongLongArray> rays;
  vtkNew<vtkIntArray> pieceArray, piecesArray;
  scalar(maximum, "Maximum", this->Maximum);
  scalar(normalisation, "Normalisation", this->Maximum);
  this->Internal->Normalisation = normalisation;
  scalar(rays, "RayCount", static_cast<double>(this->RayCount));
  scalar(pieceArray, "Piece", piece);
  scalar(piecesArray, "NumberOfPieces", pieces);
  this->SetNormalisation(this->Maximum);
  return 1;
}

void vtkSolarExposure::SetNormalisation(double maximum)
{
  // The results only: the analysis is not modified, so it does not run again.
  this->Normalisation = maximum;
  // The rasters anew, not added again: this runs after every update and
  // again when the ranks agree on one scale.
  this->Rasters->Clear();
  for (auto& kv : this->Internal->Facades)
  {
    vtkFacadeRasters::Raster normalised = kv.second.Absolute;
    for (float& v : normalised.Values)
      v = maximum > 0 ? static_cast<float>(v / maximum) : 0.0f;
    if (vtkFloatArray* out = kv.second.Normalised)
    {
      std::copy(normalised.Values.begin(), normalised.Values.end(), out->GetPointer(0));
      out->Modified();
    }
    this->Rasters->SetRaster(kv.first, normalised);
  }
  if (vtkDoubleArray* n = this->Internal->Normalisation)
  {
    n->SetValue(0, maximum);
    n->Modified();
  }
}

double vtkSolarExposure::GetCellValue(vtkIdType facadeRow, int i, int j) const
{
  auto it = this->Internal->Facades.find(facadeRow);
  return it == this->Internal->Facades.end() ? std::nan("") : it->second.Absolute.At(i, j);
}

double vtkSolarExposure::GetFacadeMean(vtkIdType facadeRow) const
{
  auto it = this->Internal->Facades.find(facadeRow);
  if (it == this->Internal->Facades.end())
    return std::nan("");
  double s = 0;
  for (float v : it->second.Absolute.Values)
    s += v;
  return s / static_cast<double>(it->second.Absolute.Values.size());
}

void vtkSolarExposure::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BuildingIndex: " << this->BuildingIndex << "\n";
  os << indent << "Resolution: " << this->Resolution << " m\n";
  os << indent << "TimeStepMinutes: " << this->TimeStepMinutes << "\n";
  os << indent << "Year: " << this->Year << "\n";
  os << indent << "Shadows: " << (this->Shadows ? "On" : "Off") << "\n";
  os << indent << "Latitude: " << this->Latitude << "\n";
  os << indent << "Longitude: " << this->Longitude << "\n";
  os << indent << "Aborted (last run): " << (this->Aborted ? "yes" : "no") << "\n";
  os << indent << "Piece (last run): " << this->Piece << " of " << this->NumberOfPieces << "\n";
  os << indent << "Maximum (last run): " << this->Maximum << " kWh/m2\n";
  os << indent << "Normalisation: " << this->Normalisation << " kWh/m2\n";
  os << indent << "RayCount (last run): " << this->RayCount << "\n";
}
