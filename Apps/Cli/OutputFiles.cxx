// SPDX-License-Identifier: BSD-3-Clause
#include "OutputFiles.h"

#include "vtkCellData.h"
#include "vtkErrorCode.h"
#include "vtkGBufferEXRWriter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUrbanLensFileSet.h"
#include "vtkUrbanLensPNGWriter.h"
#include "vtkXMLWriter.h"
#include "vtkXMLWriterBase.h"
#include "vtksys/Directory.hxx"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fcntl.h>
#include <limits>
#include <pthread.h>
#include <system_error>
#include <thread>
#include <unistd.h>

bool WriteBytes(const std::string& path, const std::string& shown, const unsigned char* data,
  std::size_t size, std::string& error)
{
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
  {
    error = shown + ": cannot write: " + std::strerror(errno);
    return false;
  }
  std::size_t done = 0;
  while (done < size)
  {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
    {
      error = shown + ": cannot write: " + std::strerror(n < 0 ? errno : ENOSPC);
      ::close(fd);
      std::remove(path.c_str());
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
  {
    error = shown + ": cannot write: " + std::strerror(errno);
    std::remove(path.c_str());
    return false;
  }
  return true;
}

bool WritePNG(
  vtkImageData* image, const std::string& temporary, const std::string& shown, std::string& error)
{
  // Our encoder, not vtkPNGWriter: one row filter instead of libpng's five
  // tries per row, 4-5 times as fast for the same pixels (the bench's first PNG).
  vtkNew<vtkUrbanLensPNGWriter> writer;
  writer->SetInputData(image);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (!writer->GetLastError().empty() || !bytes || bytes->GetNumberOfValues() == 0)
  {
    error = shown + ": cannot encode PNG";
    return false;
  }
  return WriteBytes(temporary, shown, bytes->GetPointer(0),
    static_cast<std::size_t>(bytes->GetNumberOfValues()), error);
}

bool WritePictureBesideEXR(vtkImageData* image, vtkGBufferEXRWriter* exr,
  const std::function<bool()>& picture, double* exrMs)
{
  if (exrMs)
    *exrMs = std::numeric_limits<double>::quiet_NaN();
  if (!exr)
    return picture();
  // A copy of its own: the two writers' pipelines must not share one data
  // object's information, only its arrays. VTK creates an array's
  // information on first use (GetRange does, in the VTI writer), which
  // modifies the array: made here, the arrays are only read from now on.
  vtkNew<vtkImageData> input;
  input->ShallowCopy(image);
  for (vtkFieldData* fd : { static_cast<vtkFieldData*>(image->GetPointData()),
         static_cast<vtkFieldData*>(image->GetCellData()), image->GetFieldData() })
    for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
      if (vtkAbstractArray* a = fd->GetAbstractArray(i))
        a->GetInformation();
  exr->SetInputData(input);
  auto writeExr = [exr, exrMs] {
    const auto t0 = std::chrono::steady_clock::now();
    exr->Write();
    if (exrMs)
      *exrMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
  // Signals that remove the temporaries (TempFiles) wait until both files
  // are done: the handler runs on this thread, and a temporary the other
  // one made after its sweep would stay behind.
  sigset_t block, previous;
  sigemptyset(&block);
  for (int s : { SIGINT, SIGTERM, SIGHUP, SIGQUIT })
    sigaddset(&block, s);
  pthread_sigmask(SIG_BLOCK, &block, &previous);
  std::exception_ptr failure;
  std::thread worker;
  try
  {
    worker = std::thread([&writeExr, &failure] {
      try
      {
        writeExr();
      }
      catch (...)
      {
        failure = std::current_exception();
      }
    });
  }
  catch (const std::system_error&)
  {
    // No thread to be had (a process limit): one after the other.
  }
  bool ok = false;
  try
  {
    ok = picture();
  }
  catch (...)
  {
    if (worker.joinable())
      worker.join();
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
    throw;
  }
  if (worker.joinable())
    worker.join();
  else
    writeExr();
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  exr->SetInputData(nullptr);
  if (failure)
    std::rethrow_exception(failure);
  return ok;
}

bool WriteTextAtomically(const std::string& path, const std::string& text, std::string& error)
{
  auto write = [&](const std::string& temporary, std::string& message) {
    return WriteBytes(
      temporary, path, reinterpret_cast<const unsigned char*>(text.data()), text.size(), message);
  };
  return vtkUrbanLensFileSet::WriteFile(path, LowerExtension(path), write, error);
}

bool WritePNGAtomically(vtkImageData* image, const std::string& path, std::string& error)
{
  auto write = [&](const std::string& temporary, std::string& message) {
    return WritePNG(image, temporary, path, message);
  };
  return vtkUrbanLensFileSet::WriteFile(path, ".png", write, error);
}

bool WriteVTKXML(
  vtkXMLWriter* writer, const std::string& temporary, const std::string& shown, std::string& error)
{
  writer->WriteToOutputStringOn();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0)
  {
    error = shown + ": cannot encode ." + writer->GetDefaultFileExtension() + " (" +
      vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()) + ")";
    return false;
  }
  const std::string bytes = writer->GetOutputString();
  writer->WriteToOutputStringOff();
  return WriteBytes(
    temporary, shown, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), error);
}

std::string LowerExtension(const std::string& path)
{
  return vtksys::SystemTools::LowerCase(
    vtksys::SystemTools::GetFilenameLastExtension(vtksys::SystemTools::GetFilenameName(path)));
}

namespace
{
// Moves every entry of `from` into `to`, replacing what is there under the
// same name (an older export's folder of pieces included).
bool MoveEntries(
  const std::string& from, const std::string& to, const std::string& shown, std::string& error)
{
  vtksys::Directory entries;
  if (!entries.Load(from))
  {
    error = shown + ": cannot write: " + std::strerror(errno);
    return false;
  }
  for (unsigned long k = 0; k < entries.GetNumberOfFiles(); ++k)
  {
    const std::string name = entries.GetFile(k);
    if (name == "." || name == "..")
      continue;
    const std::string target = to + "/" + name;
    if (vtksys::SystemTools::FileIsDirectory(target))
      vtksys::SystemTools::RemoveADirectory(target);
    if (std::rename((from + "/" + name).c_str(), target.c_str()) != 0)
    {
      error = shown + ": cannot write: " + std::strerror(errno);
      return false;
    }
  }
  return true;
}
}

bool WriteVTKAtomically(vtkXMLWriterBase* writer, const std::string& path, std::string& error)
{
  if (auto* single = vtkXMLWriter::SafeDownCast(writer))
  {
    if (single->IsA("vtkXMLCompositeDataWriter") == 0)
    {
      auto write = [&](const std::string& temporary, std::string& message) {
        return WriteVTKXML(single, temporary, path, message);
      };
      return vtkUrbanLensFileSet::WriteFile(path, LowerExtension(path), write, error);
    }
  }
  // A composite writes a file and a folder of pieces named after it: both
  // are made in a temporary folder beside `path`, then moved.
  std::string folder = vtksys::SystemTools::GetFilenamePath(path);
  if (folder.empty())
    folder = ".";
  const std::string name = vtksys::SystemTools::GetFilenameName(path);
  const std::string temporary = folder + "/" + name + vtkUrbanLensFileSet::GetTemporaryMarker();
  if (!vtksys::SystemTools::MakeDirectory(temporary))
  {
    error = path + ": cannot write: " + std::strerror(errno);
    return false;
  }
  writer->SetFileName((temporary + "/" + name).c_str());
  const bool written = writer->Write() == 1 && writer->GetErrorCode() == 0;
  if (!written)
    error = path + ": cannot write (" +
      vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()) + ")";
  const bool moved = written && MoveEntries(temporary, folder, path, error);
  vtksys::SystemTools::RemoveADirectory(temporary);
  return moved;
}

std::string ResolvedOutputPath(const std::string& path)
{
  const std::string full = vtksys::SystemTools::CollapseFullPath(path);
  if (vtksys::SystemTools::FileExists(full))
    return vtksys::SystemTools::GetRealPath(full);
  // Not there yet: its folder resolved, the name kept as given.
  const std::string folder = vtksys::SystemTools::GetFilenamePath(full);
  const std::string name = vtksys::SystemTools::GetFilenameName(full);
  if (!folder.empty() && vtksys::SystemTools::FileIsDirectory(folder))
    return vtksys::SystemTools::GetRealPath(folder) + "/" + name;
  return full;
}

bool CheckOutputs(const std::vector<OutputOption>& outputs,
  const std::vector<std::vector<std::string>>& extensions, std::string& error)
{
  for (std::size_t a = 0; a < outputs.size(); ++a)
  {
    if (outputs[a].Path.empty())
      continue;
    for (std::size_t b = 0; b < a; ++b)
      if (!outputs[b].Path.empty() &&
        ResolvedOutputPath(outputs[a].Path) == ResolvedOutputPath(outputs[b].Path))
      {
        // One would overwrite the other: the user would keep one of two files.
        error = outputs[b].Option + " and " + outputs[a].Option + " both name '" + outputs[a].Path +
          "'; give each output a file of its own";
        return false;
      }
  }
  for (std::size_t k = 0; k < outputs.size(); ++k)
  {
    const OutputOption& o = outputs[k];
    if (o.Path.empty())
      continue;
    const std::vector<std::string>& allowed = extensions[k];
    std::string names;
    for (const std::string& e : allowed)
      if (!e.empty())
        names += (names.empty() ? "" : " or ") + std::string("OUT") + e;
    if (o.Path.back() == '/' || vtksys::SystemTools::FileIsDirectory(o.Path))
    {
      error = o.Path + ": is a folder; " + o.Option + " names a file (give " + names + ")";
      return false;
    }
    const std::string extension = LowerExtension(o.Path);
    if (allowed.empty() || std::find(allowed.begin(), allowed.end(), extension) != allowed.end())
      continue;
    error = o.Path + ": " +
      (extension.empty() ? std::string("no file extension")
                         : "unknown output format '" + extension + "'") +
      " for " + o.Option + " (give " + names + ")";
    return false;
  }
  return true;
}
