// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensCityReader.h"

#include "vtkBuildingPartitioner.h"
#include "vtkCallbackCommand.h"
#include "vtkCitySession.h"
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

vtkStandardNewMacro(vtkUrbanLensCityReader);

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

  // The one path from a file to a city the CLI and the app take: the
  // session chooses the reader, hands it the settings and keeps its
  // messages as one line each (VTK's "CLASS (ADDRESS):" header dropped).
  vtkNew<vtkCitySession> session;
  session->SetFileName(this->FileName);
  session->SetLOD(this->LOD);
  session->SetSrsNameOverride(this->SrsNameOverride);
  session->SetReadTextures(this->ReadTextures);
  // Judged below, so that an error without KeepGoing says how to go on.
  session->KeepGoingOn();
  // Observed, the messages stay with the session instead of going to the
  // output window; they come out as this reader's below.
  vtkNew<vtkCallbackCommand> keep;
  session->AddObserver(vtkCommand::ErrorEvent, keep);
  session->AddObserver(vtkCommand::WarningEvent, keep);
  const bool read = session->Open();
  for (const std::string& warning : session->GetWarningMessages())
    vtkWarningMacro(<< warning);
  for (const std::string& error : session->GetErrorMessages())
    vtkErrorMacro(<< error);
  if (!read || !session->GetReader())
    return 0;
  vtkPolyData* city = session->GetReader()->GetOutput();
  if (!session->GetErrorMessages().empty() && !this->KeepGoing)
  {
    vtkErrorMacro(<< this->FileName << ": " << session->GetErrorMessages().size()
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
