// SPDX-License-Identifier: BSD-3-Clause
// The pipeline the panorama tests render through: reader -> façades ->
// camera rig of one building -> panorama filter, on a file of Data/.
#ifndef PanoramaTestPipeline_h
#define PanoramaTestPipeline_h

#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkFacadeExtractor.h"
#include "vtkMCOPCameraRig.h"
#include "vtkMCOPPanorama.h"

#include "vtkNew.h"
#include "vtkTable.h"

#include <string>

struct PanoramaTestPipeline
{
  vtkNew<vtkCityGMLBuildingReader> Reader;
  vtkNew<vtkFacadeExtractor> Extractor;
  vtkNew<vtkCityGMLTriangulator> Triangulator;
  vtkNew<vtkMCOPCameraRig> Rig;
  vtkNew<vtkMCOPPanorama> Panorama;

  /** `id` empty or unknown: the file's first building. */
  PanoramaTestPipeline(const char* file, const char* id, int maxSize)
  {
    this->Reader->SetFileName((std::string(URBANLENS_DATA_DIR) + "/" + file).c_str());
    this->Extractor->SetInputConnection(this->Reader->GetOutputPort());
    this->Extractor->Update();
    vtkTable* buildings = this->Extractor->GetBuildingTable();
    int index = 0;
    for (vtkIdType b = 0; b < buildings->GetNumberOfRows(); ++b)
      if (buildings->GetValueByName(b, "BuildingId").ToString() == id)
        index = static_cast<int>(b);
    this->Rig->SetInputConnection(this->Extractor->GetOutputPort(1));
    this->Rig->SetBuildingIndex(index);
    this->Rig->SetMaximumSize(maxSize);
    this->Triangulator->SetInputConnection(this->Reader->GetOutputPort());
    this->Panorama->SetInputConnection(0, this->Triangulator->GetOutputPort());
    this->Panorama->SetCameraRigConnection(this->Rig->GetOutputPort());
  }
};

#endif
