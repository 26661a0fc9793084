// SPDX-License-Identifier: BSD-3-Clause
#include "CityLoader.h"

#include "Progress.h"

#include "vtkCallbackCommand.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityJSONBuildingReader.h"
#include "vtkCommand.h"
#include "vtkFacadeExtractor.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUrbanLensCRS.h"
#include "vtkUrbanLensImageReader.h"
#include "vtkUrbanLensMessages.h"
#include "vtkUrbanLensOutputWindow.h"

#include <iostream>

namespace
{
void Collect(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* self = static_cast<MessageCollector*>(clientData);
  // The message alone, which already names the input file.
  const std::string text = vtkUrbanLensMessages::MessageOf(static_cast<const char*>(callData));
  (event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings).push_back(text);
}
}

void InstallCliOutputWindow()
{
  // One implementation for the CLI and the app (UrbanLens::IO).
  vtkUrbanLensOutputWindow::Install("urbanlens");
}

void MessageCollector::Watch(vtkObject* object)
{
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(&Collect);
  cb->SetClientData(this);
  object->AddObserver(vtkCommand::ErrorEvent, cb);
  object->AddObserver(vtkCommand::WarningEvent, cb);
}

bool CheckReaderOptions(ReaderOptions& options)
{
  if (!options.LodText.empty())
  {
    const std::string& v = options.LodText;
    if (v.size() != 1 || v[0] < '0' || v[0] > '4')
    {
      std::cerr << "urbanlens: error: --lod must be 0, 1, 2, 3 or 4, not '" << v << "'\n";
      return false;
    }
    options.Lod = v[0] - '0';
  }
  vtkNew<vtkUrbanLensCRS> crs;
  if (!options.Crs.empty() && !crs->SetSrsName(options.Crs))
  {
    std::cerr << "urbanlens: error: --crs '" << options.Crs
              << "' is not a CRS PROJ knows (give EPSG:N, a URN or a name such as CH1903)\n";
    return false;
  }
  return true;
}

bool CheckModelFile(const std::string& file)
{
  std::string notRegular;
  if (vtkUrbanLensImageReader::CheckRegularFile(file, notRegular))
    return true;
  std::cerr << "urbanlens: error: " << notRegular << "\n";
  return false;
}

vtkSmartPointer<vtkCityModelReader> OpenReader(
  const std::string& file, const ReaderOptions& options, MessageCollector& messages)
{
  // CityJSON or CityGML, by the file's extension or content.
  vtkSmartPointer<vtkCityModelReader> reader;
  reader.TakeReference(vtkCityJSONBuildingReader::NewReaderFor(file.c_str()));
  messages.Watch(reader);
  reader->SetFileName(file.c_str());
  reader->SetLOD(options.Lod);
  if (!options.Crs.empty())
    reader->SetSrsNameOverride(options.Crs.c_str());
  return reader;
}

bool ReadCity(
  const std::string& file, const std::string& buildingId, bool keepGoing, LoadedCity& city)
{
  city.Reader = OpenReader(file, city.Options, city.Messages);
  if (!buildingId.empty())
  {
    city.Reader->AddBuildingId(buildingId);
    city.Reader->SetNeighbourhoodRadius(city.NeighbourhoodRadius);
  }
  if (city.ProgressOutput)
    city.ProgressOutput->Watch(city.Reader, "read");
  city.Reader->Update();
  // A fatal reader error leaves no output; any error fails unless keepGoing.
  const bool fatal =
    city.Reader->GetOutput()->GetNumberOfCells() == 0 && !city.Messages.Errors.empty();
  return !fatal && (keepGoing || city.Messages.Errors.empty());
}

bool LoadCity(
  const std::string& file, const std::string& buildingId, bool keepGoing, LoadedCity& city)
{
  if (!ReadCity(file, buildingId, keepGoing, city))
  {
    return false;
  }
  city.Extractor = vtkSmartPointer<vtkFacadeExtractor>::New();
  city.Messages.Watch(city.Extractor);
  if (city.ProgressOutput)
    city.ProgressOutput->Watch(city.Extractor, "facades");
  city.Extractor->SetInputConnection(city.Reader->GetOutputPort());
  city.Extractor->Update();
  return city.Messages.Errors.empty() || keepGoing;
}

void PrintMessages(const MessageCollector& messages)
{
  for (const std::string& w : messages.Warnings)
  {
    std::cerr << "urbanlens: warning: " << w << "\n";
  }
  for (const std::string& e : messages.Errors)
  {
    std::cerr << "urbanlens: error: " << e << "\n";
  }
}
