// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensStyleWeightsFilter.h"

#include "UrbanLensCityInput.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkFloatArray.h"
#include "vtkFocusStyleWeights.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>

vtkStandardNewMacro(vtkUrbanLensStyleWeightsFilter);

vtkUrbanLensStyleWeightsFilter::vtkUrbanLensStyleWeightsFilter()
  : Weights(vtkFocusStyleWeights::New())
{}

vtkUrbanLensStyleWeightsFilter::~vtkUrbanLensStyleWeightsFilter()
{
  this->Weights->Delete();
}

void vtkUrbanLensStyleWeightsFilter::AddFocusBuilding(const char* id)
{
  if (id && *id)
    this->Weights->AddFocusBuilding(id);
}

void vtkUrbanLensStyleWeightsFilter::RemoveAllFocusBuildings()
{
  this->Weights->RemoveAllFocusBuildings();
}

void vtkUrbanLensStyleWeightsFilter::AddFocusPoint(double x, double y, double z)
{
  this->Weights->AddFocusPoint(x, y, z);
}

void vtkUrbanLensStyleWeightsFilter::RemoveAllFocusPoints()
{
  this->Weights->RemoveAllFocusPoints();
}

void vtkUrbanLensStyleWeightsFilter::AddLandmark(const char* id)
{
  if (id && *id)
    this->Weights->AddLandmark(id);
}

void vtkUrbanLensStyleWeightsFilter::RemoveAllLandmarks()
{
  this->Weights->RemoveAllLandmarks();
}

void vtkUrbanLensStyleWeightsFilter::SetMetric(int metric)
{
  this->Weights->SetMetric(metric);
}

int vtkUrbanLensStyleWeightsFilter::GetMetric()
{
  return this->Weights->GetMetric();
}

void vtkUrbanLensStyleWeightsFilter::SetZones(double d0, double d1, double d2)
{
  this->Weights->SetZones(d0, d1, d2);
}

void vtkUrbanLensStyleWeightsFilter::SetRankZones(int n0, int n1, int n2)
{
  this->Weights->SetRankZones(n0, n1, n2);
}

void vtkUrbanLensStyleWeightsFilter::SetComposition(int composition)
{
  this->Weights->SetComposition(composition);
}

void vtkUrbanLensStyleWeightsFilter::SetMultiFocus(int mode)
{
  this->Weights->SetMultiFocus(mode);
}

vtkMTimeType vtkUrbanLensStyleWeightsFilter::GetMTime()
{
  const vtkMTimeType weights = this->Weights->GetMTime();
  return std::max(this->Superclass::GetMTime(), weights > this->WeightsRunTime ? weights : 0);
}

int vtkUrbanLensStyleWeightsFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
  return 1;
}

int vtkUrbanLensStyleWeightsFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkSmartPointer<vtkPolyData> city = urbanlens_pv::CityInput(this, inputVector);
  if (!city)
    return 0;
  // Weighed where the city view weighs them: on the triangulated surface.
  vtkNew<vtkCityGMLTriangulator> triangles;
  triangles->SetInputData(city);
  triangles->Update();
  vtkFocusStyleWeights* weights = this->Weights;
  weights->ComputePointWeightsOn();
  weights->SetInputData(triangles->GetOutput());
  const bool ok = weights->UpdatePiece(0, 1, 0) != 0;
  weights->SetInputData(nullptr);
  this->WeightsRunTime = weights->GetMTime();
  if (!ok)
    return 0;
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->ShallowCopy(weights->GetOutput());
  auto* style = vtkFloatArray::SafeDownCast(output->GetPointData()->GetArray("StyleWeights"));
  if (!style || style->GetNumberOfComponents() != 3)
  {
    vtkErrorMacro(<< "vtkFocusStyleWeights gave no StyleWeights point array");
    return 0;
  }
  // One scalar array per style: what a colour map in ParaView takes.
  const char* names[3] = { "PhongWeight", "GoochWeight", "LineWeight" };
  const vtkIdType n = style->GetNumberOfTuples();
  for (int k = 0; k < 3; ++k)
  {
    vtkNew<vtkFloatArray> part;
    part->SetName(names[k]);
    part->SetNumberOfTuples(n);
    for (vtkIdType p = 0; p < n; ++p)
      part->SetValue(p, style->GetTypedComponent(p, k));
    output->GetPointData()->AddArray(part);
  }
  output->GetPointData()->SetActiveScalars("PhongWeight");
  return 1;
}

void vtkUrbanLensStyleWeightsFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Weights:\n";
  this->Weights->PrintSelf(os, indent.GetNextIndent());
}
