// SPDX-License-Identifier: BSD-3-Clause
// Glue shared by the CLI commands: read a CityGML file and extract its
// façades, collecting VTK's error and warning events as one-line messages.
#ifndef CityLoader_h
#define CityLoader_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class Progress;
class vtkCityModelReader;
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
  vtkSmartPointer<vtkCityModelReader> Reader;
  vtkSmartPointer<vtkFacadeExtractor> Extractor;
  MessageCollector Messages;
  Progress* ProgressOutput = nullptr; // where set, reading and extraction report to it
};

/**
 * Refuses what is not a regular file (a FIFO would block the reader forever,
 * a directory is no model) with one "urbanlens: error:" line; call it before
 * any reader opens `file`.
 */
bool CheckModelFile(const std::string& file);

/** A reader for `file` (CityJSON or CityGML by extension or content) with the options set, watched
 * by `messages`. */
vtkSmartPointer<vtkCityModelReader> OpenReader(
  const std::string& file, const ReaderOptions& options, MessageCollector& messages);

/**
 * Reads `file` (only `buildingId` when not empty) into city.Reader; false
 * as LoadCity, without the façade extraction (city.Extractor stays null).
 */
bool ReadCity(
  const std::string& file, const std::string& buildingId, bool keepGoing, LoadedCity& city);

/**
 * Reads `file` (only `buildingId` when not empty) and runs the façade
 * extraction. Returns false, with the messages in city.Messages, when the
 * file could not be read or had errors (unless keepGoing is set, in which
 * case the valid rest is used and only a fatal error fails).
 */
bool LoadCity(
  const std::string& file, const std::string& buildingId, bool keepGoing, LoadedCity& city);

/** Routes VTK's output window to one-line stderr messages. */
void InstallCliOutputWindow();

/** Prints the messages as "urbanlens: error: ..." lines on stderr. */
void PrintMessages(const MessageCollector& messages);

#endif
