// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSolarExposureWriter
 * @brief   Writes vtkSolarExposure's output as one EXR raster per façade and `index.json`.
 *
 * The input is vtkSolarExposure's output (a vtkPartitionedDataSetCollection:
 * one image per façade with `NormalisedIrradiation` and the field data
 * `FacadeRow`, `FacadeIndex`, `BuildingId`, `MeanIrradiation`; the
 * collection's `Normalisation`). Into DirectoryName go one OpenEXR file per
 * façade (`<BuildingId>_facade<FacadeIndex>.exr`, every character of the id
 * other than letters, digits, '-' and '_' as '_'; one float channel `Y`, the
 * normalised values, rows top down) and `index.json`, which
 * vtkFacadeRasterReader and vtkFacadeRasters::Load read back:
 * `description`, `normalisation_kwh_m2` and `rasters` (per façade
 * `building`, `facade`, `file`, `mean_kwh_m2`, `facade_row`, in façade-table
 * order).
 *
 * One set: every raster and the index are written to temporary names
 * first and moved into place only when all of them are complete, so a
 * failure (a full disk, a name taken by a folder) leaves the previous set,
 * never new rasters beside an old index. Write() does it all; for pieces
 * written by several processes (the ranks of an MPI run) the steps are
 * apart: StageRasters writes this piece's rasters to temporary names and
 * gives each one's index entry (a JSON object as text); StageIndex writes
 * the index of `entries` (every piece's) to a temporary name; a target
 * taken by a folder fails either before anything moves. CommitRasters and
 * CommitIndex move what was staged into place, the index last (it names the
 * rest); DiscardStaged removes it (as does the destructor). The steps read
 * the input as it is, without updating the pipeline: each rank has updated
 * its own piece.
 *
 * An input without `Normalisation` (no completed update: a failed or an
 * aborted one) is refused, so nothing partial is written. Failures are not
 * VTK errors (no ErrorEvent, nothing on the output window): false (Write:
 * 0, with an error code), and GetErrorMessage() says why in one line
 * naming the file.
 */
#ifndef vtkSolarExposureWriter_h
#define vtkSolarExposureWriter_h

#include "UrbanLensThematicModule.h"
#include "vtkWriter.h"

#include <string>
#include <vector>

class vtkPartitionedDataSetCollection;

class URBANLENSTHEMATIC_EXPORT vtkSolarExposureWriter : public vtkWriter
{
public:
  static vtkSolarExposureWriter* New();
  vtkTypeMacro(vtkSolarExposureWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The folder the rasters and index.json go to (made if absent). */
  vtkSetStringMacro(DirectoryName);
  vtkGetStringMacro(DirectoryName);
  ///@}

  ///@{
  /** The steps of Write(), for pieces written by several processes (see above). */
  bool StageRasters(std::vector<std::string>& entries);
  bool StageIndex(const std::vector<std::string>& entries);
  bool CommitRasters();
  bool CommitIndex();
  void DiscardStaged();
  ///@}

  /** Why the last Write() or one of its steps failed (one line). */
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkSolarExposureWriter();
  ~vtkSolarExposureWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkSolarExposureWriter(const vtkSolarExposureWriter&) = delete;
  void operator=(const vtkSolarExposureWriter&) = delete;

  bool Fail(const std::string& message);
  // The directory and the input of a completed update, else false after Fail.
  bool CheckInput(std::string& directory, vtkPartitionedDataSetCollection*& input);

  char* DirectoryName = nullptr;
  std::string ErrorMessage;
  struct Internals;
  Internals* Internal;
};

#endif
