// SPDX-License-Identifier: BSD-3-Clause
#include "AppCells.h"

#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkGeometryFilter.h"
#include "vtkIntArray.h"
#include "vtkStringArray.h"
#include "vtkThreshold.h"
#include "vtkUrbanLensMessages.h"

#include <chrono>

double AppCells::NowMs()
{
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

vtkSmartPointer<vtkPolyData> AppCells::CellsWith(
  vtkPolyData* all, const char* name, int value, bool invert)
{
  vtkNew<vtkThreshold> t;
  t->SetInputData(all);
  t->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, name);
  t->SetLowerThreshold(value - 0.5);
  t->SetUpperThreshold(value + 0.5);
  t->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
  t->SetInvert(invert);
  vtkNew<vtkGeometryFilter> g;
  g->SetInputConnection(t->GetOutputPort());
  g->Update();
  return g->GetOutput();
}

vtkSmartPointer<vtkPolyData> AppCells::SurfacesWhere(
  vtkPolyData* model, int building, const std::function<bool(const std::string&)>& keep)
{
  auto* surface = vtkStringArray::SafeDownCast(model->GetCellData()->GetAbstractArray("SurfaceId"));
  vtkDataArray* buildings = model->GetCellData()->GetArray("BuildingIndex");
  vtkNew<vtkPolyData> marked;
  marked->ShallowCopy(model);
  vtkNew<vtkIntArray> mask;
  mask->SetName("Kept");
  mask->SetNumberOfValues(model->GetNumberOfCells());
  for (vtkIdType c = 0; c < model->GetNumberOfCells(); ++c)
    mask->SetValue(c,
      surface && buildings && static_cast<int>(buildings->GetTuple1(c)) == building &&
        keep(surface->GetValue(c)));
  marked->GetCellData()->AddArray(mask);
  return CellsWith(marked, "Kept", 1, false);
}

AlgorithmError::AlgorithmError(vtkAlgorithm* algorithm)
{
  this->OnError->SetClientData(&this->Message);
  this->OnError->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
    auto* text = static_cast<std::string*>(client);
    if (text->empty() && data)
      *text = vtkUrbanLensMessages::MessageOf(static_cast<const char*>(data));
  });
  algorithm->AddObserver(vtkCommand::ErrorEvent, this->OnError);
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Quiet);
}
