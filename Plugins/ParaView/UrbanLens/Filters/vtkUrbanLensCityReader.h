// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensCityReader
 * @brief   A CityGML or CityJSON file as one partition per building, for ParaView.
 *
 * Reads FileName through a vtkCitySession, the CLI's and the app's path
 * from a file to a city (vtkCityGMLBuildingReader or
 * vtkCityJSONBuildingReader by extension or content; anything but a regular
 * file refused), and splits it with vtkBuildingPartitioner: a vtkPartitionedDataSetCollection
 * with one vtkPartitionedDataSet per building, in the file's building order,
 * each named by the building's gml:id (vtkCompositeDataSet::NAME()) and
 * holding one vtkPolyData with the building's polygons and every array of
 * the reader (SurfaceType, BuildingId, BuildingIndex, ...). A data assembly
 * names one node per building (the gml:id made a valid node name), so
 * ParaView's block inspector, Extract Block and block selections work by
 * building. The collection's field data and every piece's are the
 * reader's: CRS, Origin, OriginLatLonHeight, BuildingIds, attributes.
 *
 * Pieces: an update request for piece p of n (one per pvserver rank) keeps
 * the buildings b with b % n == p, as the CLI's MPI batch deals them; the
 * others stay in the collection as empty partitioned data sets, so every
 * rank has the same structure and the names.
 *
 * Errors of the reader are reported as this reader's; any error fails the
 * update unless KeepGoing is on (the CLI's --keep-going), in which case the
 * valid rest is kept. A file that gives no polygon fails regardless.
 */
#ifndef vtkUrbanLensCityReader_h
#define vtkUrbanLensCityReader_h

#include "UrbanLensParaViewFiltersModule.h"
#include "vtkPartitionedDataSetCollectionAlgorithm.h"

class URBANLENSPARAVIEWFILTERS_EXPORT vtkUrbanLensCityReader
  : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkUrbanLensCityReader* New();
  vtkTypeMacro(vtkUrbanLensCityReader, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The CityGML (.gml, .xml, .citygml, .gz) or CityJSON (.json) file. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** LoD read, 0 to 4, or -1 (default): the highest each building has. */
  vtkSetClampMacro(LOD, int, -1, 4);
  vtkGetMacro(LOD, int);
  ///@}

  ///@{
  /** A CRS replacing the file's srsName (e.g. EPSG:25833); empty (default): the file's. */
  vtkSetStringMacro(SrsNameOverride);
  vtkGetStringMacro(SrsNameOverride);
  ///@}

  ///@{
  /** Read texture coordinates and texture file names (default on). */
  vtkSetMacro(ReadTextures, bool);
  vtkGetMacro(ReadTextures, bool);
  vtkBooleanMacro(ReadTextures, bool);
  ///@}

  ///@{
  /** Keep what could be read when the file has errors (default off: an error fails). */
  vtkSetMacro(KeepGoing, bool);
  vtkGetMacro(KeepGoing, bool);
  vtkBooleanMacro(KeepGoing, bool);
  ///@}

protected:
  vtkUrbanLensCityReader();
  ~vtkUrbanLensCityReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkUrbanLensCityReader(const vtkUrbanLensCityReader&) = delete;
  void operator=(const vtkUrbanLensCityReader&) = delete;

  char* FileName = nullptr;
  int LOD = -1;
  char* SrsNameOverride = nullptr;
  bool ReadTextures = true;
  bool KeepGoing = false;
};

#endif
