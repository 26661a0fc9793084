// SPDX-License-Identifier: BSD-3-Clause
// Shared by the libFuzzer targets: inputs go through a file (the classes
// under test read files), VTK's messages are silenced (errors are expected
// and would only slow the run), and nothing is left behind.
#ifndef FuzzCommon_h
#define FuzzCommon_h

#include "vtkObject.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace fuzz
{
/** A folder of this process's own under TMPDIR (or /tmp), made once. */
inline const std::string& Folder()
{
  static const std::string folder = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string dir =
      std::string(tmp && *tmp ? tmp : "/tmp") + "/urbanlens-fuzz-" + std::to_string(::getpid());
    std::system(("mkdir -p '" + dir + "'").c_str());
    vtkObject::GlobalWarningDisplayOff();
    return dir;
  }();
  return folder;
}

/** Writes the input to Folder()/name and returns the path. */
inline std::string WriteInput(const std::string& name, const std::uint8_t* data, std::size_t size)
{
  const std::string path = Folder() + "/" + name;
  if (FILE* f = std::fopen(path.c_str(), "wb"))
  {
    if (size)
      std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}
}

#endif
