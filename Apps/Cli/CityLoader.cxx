// SPDX-License-Identifier: BSD-3-Clause
#include "CityLoader.h"

#include "Progress.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkUrbanLensCRS.h"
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

// The session's progress, under the name of the stage reporting ("read", "facades", ...).
void OnSessionProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* session = static_cast<vtkCitySession*>(caller);
  if (callData && session->GetProgressText())
    static_cast<Progress*>(clientData)
      ->Fraction(session->GetProgressText(), *static_cast<double*>(callData));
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

bool ReadCity(
  const std::string& file, const std::string& buildingId, bool keepGoing, LoadedCity& city)
{
  city.Session = vtkSmartPointer<vtkCitySession>::New();
  vtkCitySession* session = city.Session;
  city.Messages.Watch(session);
  if (city.ProgressOutput)
  {
    vtkNew<vtkCallbackCommand> progress;
    progress->SetCallback(&OnSessionProgress);
    progress->SetClientData(city.ProgressOutput);
    session->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  session->SetFileName(file.c_str());
  session->SetLOD(city.Options.Lod);
  session->SetSrsNameOverride(city.Options.Crs.c_str());
  session->SetBuildingId(buildingId.c_str());
  session->SetNeighbourhoodRadius(city.NeighbourhoodRadius);
  session->SetCellIdArrays(city.CellIdArrays);
  session->SetKeepGoing(keepGoing);
  const bool read = session->Open();
  city.Reader = session->GetReader();
  return read;
}

bool LoadCity(
  const std::string& file, const std::string& buildingId, bool keepGoing, LoadedCity& city)
{
  if (!ReadCity(file, buildingId, keepGoing, city))
    return false;
  city.Extractor = city.Session->GetFacades();
  // The bar showed the loading; what a command does next it reports itself
  // (the session's rigs, made per building later, would interleave theirs).
  city.Session->RemoveObservers(vtkCommand::ProgressEvent);
  return city.Extractor != nullptr;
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
