// SPDX-License-Identifier: BSD-3-Clause
// How the CLI writes its outputs: the OS's own error on failure, and files
// that appear only when complete (written to a temporary, then renamed).
#ifndef OutputFiles_h
#define OutputFiles_h

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

class vtkGBufferEXRWriter;
class vtkImageData;
class vtkXMLWriter;
class vtkXMLWriterBase;

/**
 * Bytes written to `path` with the OS's own error on failure (VTK's writers
 * report every write failure as "Ran out of disk space"); messages name
 * `shown`, the file the user asked for, not the temporary.
 */
bool WriteBytes(const std::string& path, const std::string& shown, const unsigned char* data,
  std::size_t size, std::string& error);

/** The PNG of `image`, encoded in memory and written to `temporary`. */
bool WritePNG(
  vtkImageData* image, const std::string& temporary, const std::string& shown, std::string& error);

/**
 * Runs `picture` (the PNG or VTI of `image`) here while `exr` (its file
 * name and settings set, may be null) writes the G-buffers of `image` on a
 * thread of its own, from a shallow copy (the arrays are only read), and
 * returns when both are done: the PNG's one-thread zlib and the EXR's
 * compression overlap instead of following each other. Returns what
 * `picture` returned; the EXR writer's own errors stay its own
 * (GetLastError(), its error events, which arrive on that thread).
 * `exrMs`, where given, gets the EXR's own time (NaN without one).
 */
bool WritePictureBesideEXR(vtkImageData* image, vtkGBufferEXRWriter* exr,
  const std::function<bool()>& picture, double* exrMs = nullptr);

/** The PNG written beside `path` under a temporary name and renamed when complete. */
bool WritePNGAtomically(vtkImageData* image, const std::string& path, std::string& error);

/**
 * The XML file of `writer` (a single-file VTK XML writer, its input set),
 * made in memory and written to `temporary`; messages name `shown`.
 */
bool WriteVTKXML(
  vtkXMLWriter* writer, const std::string& temporary, const std::string& shown, std::string& error);

/**
 * `path` written by `writer` (its input set): a single-file format (.vtp,
 * .vti) beside `path` under a temporary name; a composite (.vtm, .vtpc: the
 * file plus the folder of pieces VTK puts beside it) in a temporary folder.
 * Either is moved in place only when complete.
 */
bool WriteVTKAtomically(vtkXMLWriterBase* writer, const std::string& path, std::string& error);

/** `text` written beside `path` under a temporary name and renamed when complete. */
bool WriteTextAtomically(const std::string& path, const std::string& text, std::string& error);

/** The lower-case last extension of `path` (".png"), empty when it has none. */
std::string LowerExtension(const std::string& path);

/**
 * `path` as the file system will see it: absolute, `.`/`..` and symbolic
 * links of its folder resolved (the file itself need not exist), so that two
 * spellings of one file compare equal.
 */
std::string ResolvedOutputPath(const std::string& path);

/** An output option and the path it was given (`--gbuffer`, `a.exr`). */
struct OutputOption
{
  std::string Option, Path;
};

/**
 * The command line's outputs checked before any input is read: each given
 * path names its own file (after ResolvedOutputPath), none is an existing
 * folder, and each file's
 * extension is one its option writes. `extensions[k]` lists the lower-case
 * extensions allowed for `outputs[k]` ("" for a name without one); an empty
 * list takes any. False with one line in `error` naming the option and path.
 */
bool CheckOutputs(const std::vector<OutputOption>& outputs,
  const std::vector<std::vector<std::string>>& extensions, std::string& error);

#endif
