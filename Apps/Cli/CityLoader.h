// SPDX-License-Identifier: BSD-3-Clause
// The CLI's side of a vtkCitySession: the command line's reader options, the
// session's progress on the bar and its messages as "urbanlens:" lines. The
// file itself is opened, read and turned into façades by the session.
#ifndef CityLoader_h
#define CityLoader_h

#include "vtkCitySession.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class Progress;
class vtkFacadeExtractor;
class vtkObject;

// Turns a VTK object's ErrorEvent/WarningEvent into messages kept here
// instead of VTK's multi-line output window text.
class MessageCollector
{
public:
  void Watch(vtkObject* object);
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

// Reader settings every command takes: `--lod 0..4` (default: the highest
// LoD of each building) and `--crs EPSG:N` (overrides the file's srsName),
// as given (LodText, Crs) until CheckReaderOptions() sets Lod.
struct ReaderOptions
{
  int Lod = -1;
  std::string LodText;
  std::string Crs;
};

/** Checks the values given, sets Lod; false after printing an error line (a bad value). */
bool CheckReaderOptions(ReaderOptions& options);

struct LoadedCity
{
  ReaderOptions Options;
  // With a building id: also read the buildings this near it (metres; < 0: none).
  double NeighbourhoodRadius = -1.0;
  // The reader's per-cell id strings (vtkCityModelReader::CellIdArrays).
  bool CellIdArrays = true;
  Progress* ProgressOutput = nullptr; // where set, reading and extraction report to it
  vtkSmartPointer<vtkCitySession> Session;
  vtkCitySessionReader* Reader = nullptr;  // the session's, once it read the file
  vtkFacadeExtractor* Extractor = nullptr; // the session's, once LoadCity extracted the façades
  // The session's messages, and those of whatever the command watches after.
  MessageCollector Messages;
};

/**
 * Reads `file` (only `buildingId` when not empty) through city.Session,
 * set up from city.Options. Returns false, with the messages in
 * city.Messages, when the file was refused (not a regular file: a FIFO
 * would block the reader forever; city.Reader stays null), could not be
 * read or had errors (unless keepGoing is set, in which case the valid rest
 * is used and only a fatal error fails).
 */
bool ReadCity(
  const std::string& file, const std::string& buildingId, bool keepGoing, LoadedCity& city);

/** ReadCity, then the session's façade extraction (city.Extractor); false as ReadCity, or after
 * an error of the extraction without keepGoing. */
bool LoadCity(
  const std::string& file, const std::string& buildingId, bool keepGoing, LoadedCity& city);

/** Routes VTK's output window to one-line stderr messages. */
void InstallCliOutputWindow();

/** Prints the messages as "urbanlens: error: ..." lines on stderr. */
void PrintMessages(const MessageCollector& messages);

#endif
