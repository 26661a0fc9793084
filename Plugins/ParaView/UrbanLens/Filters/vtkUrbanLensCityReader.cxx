// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensCityReader.h"

#include "vtkBuildingPartitioner.h"
#include "vtkCallbackCommand.h"
#include "vtkCityJSONBuildingReader.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataAssembly.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <string>
#include <vector>

vtkStandardNewMacro(vtkUrbanLensCityReader);

namespace
{
struct Messages
{
  std::vector<std::string> Errors, Warnings;
};

void Collect(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* messages = static_cast<Messages*>(clientData);
  std::string text = callData ? static_cast<const char*>(callData) : "";
  // VTK's "Warning: In FILE, line N\nCLASS (ADDRESS): TEXT\n\n": TEXT alone,
  // as this reader's own message says where it comes from.
  const std::size_t line = text.find('\n');
  const std::size_t start = line == std::string::npos ? line : text.find("): ", line);
  if (start != std::string::npos)
    text = text.substr(start + 3);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    text.pop_back();
  (event == vtkCommand::ErrorEvent ? messages->Errors : messages->Warnings).push_back(text);
}
}

vtkUrbanLensCityReader::vtkUrbanLensCityReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkUrbanLensCityReader::~vtkUrbanLensCityReader()
{
  this->SetFileName(nullptr);
  this->SetSrsNameOverride(nullptr);
}

int vtkUrbanLensCityReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Pieces are buildings: any number of ranks can share a file.
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkUrbanLensCityReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  auto* output = vtkPartitionedDataSetCollection::GetData(outInfo);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "no FileName set");
    return 0;
  }
  const int piece = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
    : 0;
  const int pieces = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? std::max(1, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
    : 1;

  vtkSmartPointer<vtkCityModelReader> reader;
  reader.TakeReference(vtkCityJSONBuildingReader::NewReaderFor(this->FileName));
  reader->SetFileName(this->FileName);
  reader->SetLOD(this->LOD);
  if (this->SrsNameOverride && *this->SrsNameOverride)
    reader->SetSrsNameOverride(this->SrsNameOverride);
  reader->SetReadTextures(this->ReadTextures);
  // The reader's messages become this reader's, the error count decides.
  Messages messages;
  vtkNew<vtkCallbackCommand> collect;
  collect->SetCallback(&Collect);
  collect->SetClientData(&messages);
  reader->AddObserver(vtkCommand::ErrorEvent, collect);
  reader->AddObserver(vtkCommand::WarningEvent, collect);
  reader->Update();
  for (const std::string& warning : messages.Warnings)
    vtkWarningMacro(<< warning);
  for (const std::string& error : messages.Errors)
    vtkErrorMacro(<< error);
  vtkPolyData* city = reader->GetOutput();
  if (city->GetNumberOfCells() == 0 && !messages.Errors.empty())
    return 0;
  if (!messages.Errors.empty() && !this->KeepGoing)
  {
    vtkErrorMacro(<< this->FileName << ": " << messages.Errors.size()
                  << " errors; turn KeepGoing on to use what could be read");
    return 0;
  }

  vtkNew<vtkBuildingPartitioner> partitioner;
  partitioner->SetInputDataObject(0, city);
  partitioner->Update();
  vtkPartitionedDataSetCollection* all = partitioner->GetOutput();
  const unsigned int buildings = all->GetNumberOfPartitionedDataSets();
  output->SetNumberOfPartitionedDataSets(buildings);
  vtkNew<vtkDataAssembly> assembly;
  assembly->SetRootNodeName("City");
  for (unsigned int b = 0; b < buildings; ++b)
  {
    // Another rank's building: present, named, without partitions.
    if (static_cast<int>(b % static_cast<unsigned int>(pieces)) == piece)
      output->SetPartitionedDataSet(b, all->GetPartitionedDataSet(b));
    else
      output->SetPartitionedDataSet(b, vtkNew<vtkPartitionedDataSet>());
    if (all->HasMetaData(b) && all->GetMetaData(b)->Has(vtkCompositeDataSet::NAME()))
    {
      const char* name = all->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
      output->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), name);
      const int node = assembly->AddNode(vtkDataAssembly::MakeValidNodeName(name).c_str());
      assembly->AddDataSetIndex(node, b);
    }
  }
  output->SetDataAssembly(assembly);
  output->GetFieldData()->ShallowCopy(city->GetFieldData());
  return 1;
}

void vtkUrbanLensCityReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "LOD: " << this->LOD << "\n";
  os << indent << "SrsNameOverride: " << (this->SrsNameOverride ? this->SrsNameOverride : "")
     << "\n";
  os << indent << "ReadTextures: " << this->ReadTextures << "\n";
  os << indent << "KeepGoing: " << this->KeepGoing << "\n";
}
