#include "CityLoader.h"

#include "vtkCallbackCommand.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCommand.h"
#include "vtkFacadeExtractor.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <iostream>

namespace
{
void Collect(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* self = static_cast<MessageCollector*>(clientData);
  std::string text = callData ? static_cast<const char*>(callData) : "";
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  (event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings).push_back(text);
}
}

void MessageCollector::Watch(vtkObject* object)
{
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(&Collect);
  cb->SetClientData(this);
  object->AddObserver(vtkCommand::ErrorEvent, cb);
  object->AddObserver(vtkCommand::WarningEvent, cb);
}

bool LoadCity(const std::string& file, const std::string& buildingId, bool keepGoing, LoadedCity& city)
{
  city.Reader = vtkSmartPointer<vtkCityGMLBuildingReader>::New();
  city.Extractor = vtkSmartPointer<vtkFacadeExtractor>::New();
  city.Messages.Watch(city.Reader);
  city.Messages.Watch(city.Extractor);
  city.Reader->SetFileName(file.c_str());
  if (!buildingId.empty())
  {
    city.Reader->AddBuildingId(buildingId);
  }
  city.Reader->Update();
  // A fatal reader error leaves no output; any error fails unless keepGoing.
  const bool fatal = city.Reader->GetOutput()->GetNumberOfCells() == 0 && !city.Messages.Errors.empty();
  if (fatal || (!keepGoing && !city.Messages.Errors.empty()))
  {
    return false;
  }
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
