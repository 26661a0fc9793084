#include "OutputFiles.h"

#include "TempFiles.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkUnsignedCharArray.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

bool WriteBytes(const std::string& path, const std::string& shown, const unsigned char* data, std::size_t size,
  std::string& error)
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

bool WritePNG(vtkImageData* image, const std::string& temporary, const std::string& shown, std::string& error)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (writer->GetErrorCode() != 0 || !bytes || bytes->GetNumberOfValues() == 0)
  {
    error = shown + ": cannot encode PNG";
    return false;
  }
  return WriteBytes(temporary, shown, bytes->GetPointer(0), static_cast<std::size_t>(bytes->GetNumberOfValues()), error);
}

bool WritePNGAtomically(vtkImageData* image, const std::string& path, std::string& error)
{
  const std::string temporary = path + TemporarySuffix() + ".png";
  if (!WritePNG(image, temporary, path, error))
    return false;
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    error = path + ": cannot write: " + std::strerror(errno);
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}
