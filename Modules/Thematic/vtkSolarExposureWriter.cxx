// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSolarExposureWriter.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFacadeRasters.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkStringArray.h"
#include "vtkUrbanLensFileSet.h"

#include "vtk_jsoncpp.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <sys/stat.h>

vtkStandardNewMacro(vtkSolarExposureWriter);

struct vtkSolarExposureWriter::Internals
{
  // Written under temporary names, not yet moved. Two sets: under MPI every
  // rank commits its rasters, and only then rank 0 the index that names them.
  vtkNew<vtkUrbanLensFileSet> StagedRasters, StagedIndex;
};

vtkSolarExposureWriter::vtkSolarExposureWriter()
  : Internal(new Internals)
{}

vtkSolarExposureWriter::~vtkSolarExposureWriter()
{
  this->DiscardStaged(); // staged but never committed: no temporaries left
  this->SetDirectoryName(nullptr);
  delete this->Internal;
}

int vtkSolarExposureWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
  return 1;
}

bool vtkSolarExposureWriter::Fail(const std::string& message)
{
  this->DiscardStaged();
  this->ErrorMessage = message;
  this->SetErrorCode(vtkErrorCode::UserError);
  return false;
}

void vtkSolarExposureWriter::WriteData()
{
  std::vector<std::string> entries;
  if (this->StageRasters(entries) && this->StageIndex(entries) && this->CommitRasters())
    this->CommitIndex();
}

bool vtkSolarExposureWriter::CheckInput(
  std::string& directory, vtkPartitionedDataSetCollection*& input)
{
  directory = this->DirectoryName ? this->DirectoryName : "";
  input = vtkPartitionedDataSetCollection::SafeDownCast(this->GetInputDataObject(0, 0));
  vtkDataArray* normalisation = input
    ? vtkDataArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("Normalisation"))
    : nullptr;
  if (directory.empty())
    return this->Fail("solar exposure: no directory to write to");
  // Before an update, or after a failed or aborted one: no partial set.
  if (!normalisation || normalisation->GetNumberOfTuples() != 1)
    return this->Fail(directory + ": no solar exposure to write (no completed update)");
  return true;
}

bool vtkSolarExposureWriter::StageRasters(std::vector<std::string>& entries)
{
  std::string directory;
  vtkPartitionedDataSetCollection* input = nullptr;
  if (!this->CheckInput(directory, input))
    return false;
  ::mkdir(directory.c_str(), 0755);
  vtkUrbanLensFileSet* staged = this->Internal->StagedRasters;
  Json::StreamWriterBuilder compact;
  compact["indentation"] = "";
  for (unsigned int p = 0; p < input->GetNumberOfPartitionedDataSets(); ++p)
  {
    vtkPartitionedDataSet* partitioned = input->GetPartitionedDataSet(p);
    auto* image = vtkImageData::SafeDownCast(partitioned ? partitioned->GetPartition(0) : nullptr);
    vtkFieldData* fd = image ? image->GetFieldData() : nullptr;
    vtkDataArray* row = fd ? fd->GetArray("FacadeRow") : nullptr;
    vtkDataArray* facadeIndex = fd ? fd->GetArray("FacadeIndex") : nullptr;
    vtkDataArray* mean = fd ? fd->GetArray("MeanIrradiation") : nullptr;
    auto* id = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingId")) : nullptr;
    auto* values = image
      ? vtkFloatArray::SafeDownCast(image->GetCellData()->GetAbstractArray("NormalisedIrradiation"))
      : nullptr;
    if (!row || !facadeIndex || !mean || !id || id->GetNumberOfValues() < 1 || !values)
      return this->Fail(directory + ": partition " + std::to_string(p) +
        " is not a façade raster of vtkSolarExposure");
    int dims[3];
    image->GetDimensions(dims);
    vtkFacadeRasters::Raster raster;
    raster.Width = dims[0] - 1;
    raster.Height = dims[1] - 1;
    if (raster.Width < 1 || raster.Height < 1 ||
      values->GetNumberOfValues() != static_cast<vtkIdType>(raster.Width) * raster.Height)
      return this->Fail(
        directory + ": partition " + std::to_string(p) + " has no raster of its image's cells");
    raster.Values.assign(
      values->GetPointer(0), values->GetPointer(0) + values->GetNumberOfValues());
    const std::string building = id->GetValue(0);
    const int facade = static_cast<int>(facadeIndex->GetTuple1(0));
    std::string safe;
    for (char ch : building)
      safe += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' ? ch : '_';
    const std::string name = safe + "_facade" + std::to_string(facade) + ".exr";
    const std::string target = directory + "/" + name, temporary = staged->Stage(target, ".exr");
    // A target taken by a folder cannot be replaced: found before anything moves.
    if (temporary.empty())
      return this->Fail(staged->GetErrorMessage());
    std::string error;
    if (!vtkFacadeRasters::WriteRaster(temporary, raster, error))
      return this->Fail(staged->NameTargets(error));
    Json::Value e;
    e["building"] = building;
    e["facade"] = facade;
    e["file"] = name;
    e["mean_kwh_m2"] = mean->GetTuple1(0);
    // The index's order, whichever piece wrote it.
    e["facade_row"] = static_cast<Json::Int64>(row->GetTuple1(0));
    entries.push_back(Json::writeString(compact, e));
  }
  return true;
}

bool vtkSolarExposureWriter::StageIndex(const std::vector<std::string>& entries)
{
  std::string directory;
  vtkPartitionedDataSetCollection* input = nullptr;
  if (!this->CheckInput(directory, input))
    return false;
  vtkDataArray* normalisation =
    vtkDataArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("Normalisation"));
  Json::Value root;
  root["description"] = "annual direct solar irradiation, normalised by normalisation_kwh_m2";
  root["normalisation_kwh_m2"] = normalisation->GetTuple1(0);
  root["rasters"] = Json::Value(Json::arrayValue);
  Json::CharReaderBuilder reader;
  std::vector<Json::Value> parsed;
  for (const std::string& text : entries)
  {
    Json::Value e;
    std::string errors;
    std::istringstream in(text);
    if (!Json::parseFromStream(reader, in, &e, &errors))
      return this->Fail(directory + "/index.json: a raster entry is not JSON: " + errors);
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
    return this->Fail(staged->GetErrorMessage());
  return true;
}

bool vtkSolarExposureWriter::CommitRasters()
{
  if (this->Internal->StagedRasters->Commit())
    return true;
  return this->Fail(this->Internal->StagedRasters->GetErrorMessage());
}

bool vtkSolarExposureWriter::CommitIndex()
{
  if (this->Internal->StagedIndex->Commit())
    return true;
  // The rasters are in place already: nothing to discard but the index.
  this->ErrorMessage = this->Internal->StagedIndex->GetErrorMessage();
  this->SetErrorCode(vtkErrorCode::UserError);
  return false;
}

void vtkSolarExposureWriter::DiscardStaged()
{
  this->Internal->StagedRasters->Discard();
  this->Internal->StagedIndex->Discard();
}

void vtkSolarExposureWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DirectoryName: " << (this->DirectoryName ? this->DirectoryName : "(none)")
     << "\n";
}
