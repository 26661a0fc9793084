// SPDX-License-Identifier: BSD-3-Clause
// What the plugin's filters share: the city as the modules' algorithms take
// it (one polydata with BuildingIndex and the field array BuildingIds), from
// either the city reader's partitions or a module reader's polydata.
#ifndef UrbanLensCityInput_h
#define UrbanLensCityInput_h

#include "vtkSmartPointer.h"

#include <string>

class vtkAlgorithm;
class vtkDataObject;
class vtkInformation;
class vtkInformationVector;
class vtkPolyData;

namespace urbanlens_pv
{
/**
 * The city of `input`: a vtkPolyData as it is; a vtkPartitionedDataSetCollection
 * (vtkUrbanLensCityReader, vtkBuildingPartitioner) as its leaves appended in
 * building order, which is the reader's own cell and point order, with the
 * reader's field data. Null for anything else.
 */
vtkSmartPointer<vtkPolyData> CityPolyData(vtkDataObject* input);

/**
 * CityPolyData of `filter`'s input on port 0, connection 0; where it is none,
 * reports the one error every filter gives (through vtkErrorWithObjectMacro,
 * so it names `filter`) and returns null, for RequestData to return 0.
 */
vtkSmartPointer<vtkPolyData> CityInput(vtkAlgorithm* filter, vtkInformationVector** inputVector);

/**
 * The BuildingIndex of gml:id `id` in `city`'s BuildingIds; with `id` empty
 * the one building of a one-building city. -1 with `error` set (naming some
 * ids the city has) when there is none.
 */
int FindBuilding(vtkPolyData* city, const std::string& id, std::string& error);

/** The number of pieces the update request of `outInfo` asks for (1 without a request). */
int RequestedPieces(vtkInformation* outInfo);
}

#endif
