// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCitySession
 * @brief   One open city model: the file read once, its buildings indexed, façades and camera rigs
 * made when first asked for and kept.
 *
 * The one path from a file to what the CLI's commands and the app show.
 * Open() refuses what is not a regular file (a FIFO would block the reader
 * forever), chooses the reader by the file's extension or content (CityJSON
 * or CityGML, NewReader()), hands it the settings (LOD, SrsNameOverride,
 * BuildingId with NeighbourhoodRadius, ReadTextures, CellIdArrays) and reads. It fails when nothing
 * could be read, or when the reader reported an error and KeepGoing is off.
 *
 * Messages: every error and warning of the reader, of the façade extractor
 * and of the rigs (and the session's own, such as a refused file) is kept,
 * one line each as vtkUrbanLensMessages::MessageOf() gives it, in
 * GetErrorMessages() and GetWarningMessages(), and passed on: as this
 * object's ErrorEvent or WarningEvent where it has observers for them (the
 * call data the part's text), else to VTK's output window while
 * vtkObject's global warning display is on, as the part would have done by
 * itself. The parts' ProgressEvents come out as this object's ProgressEvent
 * (call data a double 0..1), GetProgressText() naming the stage: "read",
 * "facades" or "rig".
 *
 * Per building, by index (0 to GetNumberOfBuildings() - 1, the reader's
 * BuildingIds, also the rows of the extractor's building table;
 * FindBuilding() for an id): GetFacades() runs
 * vtkFacadeExtractor over the whole file once, when first asked for;
 * GetBuildingFacades(i) is building i's rows of its façade table and
 * GetCameraRig(i) the vtkMCOPCameraRig of its panorama, with the settings
 * of GetCameraRigSettings(). Each is made on its first request and the same
 * object is returned after, without running anything again unless a rig
 * setting changed (then that rig runs once more). Open() starts over.
 */
#ifndef vtkCitySession_h
#define vtkCitySession_h

#include "UrbanLensSessionModule.h"
#include "vtkCityModelReader.h" // vtkCitySessionReader
#include "vtkObject.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkFacadeExtractor;
class vtkMCOPCameraRig;
class vtkTable;

/** The reader type the session holds and gives out: the readers' common base. */
using vtkCitySessionReader = vtkCityModelReader;

class URBANLENSSESSION_EXPORT vtkCitySession : public vtkObject
{
public:
  static vtkCitySession* New();
  vtkTypeMacro(vtkCitySession, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The CityGML (.gml, .xml, .citygml, gzip too) or CityJSON (.json) file Open() reads. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Level of detail read: 0 to 4, or vtkCityGMLBuildingReader::HighestLOD
   * (-1, the default), each building's highest, or AllLODs (-2), every LoD.
   */
  vtkSetClampMacro(LOD, int, vtkCitySessionReader::AllLODs, 4);
  vtkGetMacro(LOD, int);
  ///@}

  ///@{
  /**
   * A CRS instead of the file's srsName (EPSG:N, a URN or a name PROJ
   * knows); empty or null (the default) keeps the file's. One the reader
   * does not understand is warned about and the coordinates used as they are.
   */
  vtkSetStringMacro(SrsNameOverride);
  vtkGetStringMacro(SrsNameOverride);
  ///@}

  ///@{
  /**
   * Read only this building (a gml:id of a Building or BuildingPart) and,
   * with NeighbourhoodRadius >= 0, the buildings within that many metres of
   * it (what its panorama's cameras can see). Empty or null (the default):
   * every building. An id the file lacks is the reader's error.
   */
  vtkSetStringMacro(BuildingId);
  vtkGetStringMacro(BuildingId);
  vtkSetMacro(NeighbourhoodRadius, double);
  vtkGetMacro(NeighbourhoodRadius, double);
  ///@}

  ///@{
  /**
   * Read the appearance (texture images' names, coordinates) as the
   * reader's ReadTextures (default on, as the reader's).
   */
  vtkSetMacro(ReadTextures, bool);
  vtkGetMacro(ReadTextures, bool);
  vtkBooleanMacro(ReadTextures, bool);
  ///@}

  ///@{
  /** The reader's CellIdArrays (default on, as the reader's). */
  vtkSetMacro(CellIdArrays, bool);
  vtkGetMacro(CellIdArrays, bool);
  vtkBooleanMacro(CellIdArrays, bool);
  ///@}

  ///@{
  /**
   * Go on with the valid rest of a file with errors (default off: an error
   * of the reader fails Open(), one of the façade extraction GetFacades()).
   * Without anything read, Open() fails either way.
   */
  vtkSetMacro(KeepGoing, bool);
  vtkGetMacro(KeepGoing, bool);
  vtkBooleanMacro(KeepGoing, bool);
  ///@}

  /**
   * The settings every building's camera rig gets: MaximumSize, Layout,
   * TargetAspect, RowGap, GeneralizeTolerance, NearDistance and FarDistance
   * (its input and BuildingIndex are not used). Changed here, they reach a
   * rig the next time GetCameraRig() gives it out.
   */
  vtkMCOPCameraRig* GetCameraRigSettings();

  /**
   * Reads FileName with the settings above, after dropping what the last
   * file made. False, with the reason in GetErrorMessages(), when the file
   * was refused, nothing could be read or (KeepGoing off) the reader
   * reported an error.
   */
  bool Open();

  /** The reader, as Open() left it; null before Open() or when the file was refused unread. */
  vtkCitySessionReader* GetReader();

  /**
   * A new reader for `fileName`, chosen by its extension or content:
   * CityJSON's, else CityGML's. The only place a session makes one.
   */
  VTK_NEWINSTANCE static vtkCitySessionReader* NewReader(const char* fileName);

  ///@{
  /** Every error and warning since Open() began, in order (see the class description). */
  const std::vector<std::string>& GetErrorMessages() const { return this->Errors; }
  const std::vector<std::string>& GetWarningMessages() const { return this->Warnings; }
  ///@}

  /** The stage whose ProgressEvent is being passed on: "read", "facades" or "rig". */
  vtkGetStringMacro(ProgressText);

  ///@{
  /**
   * Cancel() asks the Open(), GetFacades() or GetCameraRig() running now to
   * stop: the part at work aborts at its next progress report
   * (vtkAlgorithm::AbortExecute; the CityGML reader reports every 256 KiB
   * parsed). Safe from another thread or from an observer of this object's
   * ProgressEvent. Each of those calls starts with the request cleared, so
   * a caller cancelling from another thread asks again at each ProgressEvent.
   * A cancelled Open() returns false with no error message and
   * GetCancelled() true; a cancelled GetFacades() returns null (and runs
   * again on the next call), a cancelled GetCameraRig() null.
   */
  void Cancel();
  bool GetCancelled() const;
  ///@}

  ///@{
  /**
   * The buildings read, in the reader's order (file order for CityGML; id
   * order for CityJSON, whose parser sorts the objects); FindBuilding gives
   * the index of the first building with that gml:id, -1 where there is
   * none (an index built on the first call). None before a successful Open().
   */
  vtkIdType GetNumberOfBuildings();
  std::string GetBuildingId(vtkIdType index);
  vtkIdType FindBuilding(const std::string& id);
  ///@}

  /**
   * The façade extraction of the whole file, run on the first call. Null
   * before a successful Open(), and when the extraction reported an error
   * with KeepGoing off.
   */
  vtkFacadeExtractor* GetFacades();

  /** Building `index`'s rows of the façade table, in footprint order; null where GetFacades() or
   * the index is. */
  vtkTable* GetBuildingFacades(vtkIdType index);

  /**
   * Building `index`'s camera rig, updated; null where GetFacades() is, for
   * an index out of range and for a building without façades.
   */
  vtkMCOPCameraRig* GetCameraRig(vtkIdType index);

protected:
  vtkCitySession();
  ~vtkCitySession() override;

private:
  vtkCitySession(const vtkCitySession&) = delete;
  void operator=(const vtkCitySession&) = delete;

  // Observes a part: its messages and progress become the session's.
  void Watch(vtkObject* part);
  // Cancel(): the request cleared before a part runs, and whether it aborted after.
  void Begin();
  bool Aborted(vtkAlgorithm* part);
  void Report(unsigned long event, const char* text);
  static void Relay(vtkObject* part, unsigned long event, void* self, void* callData);

  char* FileName = nullptr;
  int LOD = vtkCitySessionReader::HighestLOD;
  char* SrsNameOverride = nullptr;
  char* BuildingId = nullptr;
  double NeighbourhoodRadius = -1.0;
  bool KeepGoing = false;
  bool ReadTextures = true;
  bool CellIdArrays = true;
  std::vector<std::string> Errors, Warnings;
  char* ProgressText = nullptr;
  vtkSetStringMacro(ProgressText);
  struct Internals; // what Open() made and what was made of it since
  Internals* Internal;
};

#endif
