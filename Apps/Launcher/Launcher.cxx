// SPDX-License-Identifier: BSD-3-Clause
// The launcher installed as bin/urbanlens (and bin/UrbanLens): it starts
// the program beside it (URBANLENS_PROGRAM, relative to this file's
// folder) in its own place (exec: same process, same PID, same arguments,
// standard streams and exit code), with glibc told to advise transparent
// huge pages for every big malloc block.
//
// Why: a fresh panorama touches hundreds of megabytes for the first time,
// most of it allocated by others (Mesa's llvmpipe render targets, VTK's
// arrays, OpenEXR's buffers), and each first touch of a 4 KiB page is a
// page fault, a costly one in a virtual machine. glibc's tunable
// glibc.malloc.hugetlb=1 makes malloc advise its big blocks (madvise
// MADV_HUGEPAGE), so they fault once per 2 MiB where the kernel's setting
// is "madvise" (Debian's default). glibc reads its tunables only when a
// process starts, hence a launcher, which links no VTK (only the C and C++
// runtimes) and costs about a millisecond, instead of the program starting
// itself again (its 114 shared libraries take some 70 ms to load).
//
// URBANLENS_HUGE_PAGES=0 leaves malloc as it is; a glibc.malloc.hugetlb
// already in GLIBC_TUNABLES is kept.
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

#ifndef URBANLENS_PROGRAM
#error "URBANLENS_PROGRAM: the program's path relative to the launcher's folder"
#endif
#ifndef URBANLENS_LAUNCHER_NAME
#error "URBANLENS_LAUNCHER_NAME: the name errors are reported under"
#endif

int main(int, char* argv[])
{
  char self[PATH_MAX];
  const ssize_t length = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (length <= 0)
  {
    std::fprintf(stderr, "%s: error: /proc/self/exe: cannot find this program's folder: %s\n",
      URBANLENS_LAUNCHER_NAME, std::strerror(errno));
    return 4;
  }
  self[length] = '\0';
  std::string program(self);
  program = program.substr(0, program.rfind('/') + 1) + URBANLENS_PROGRAM;

  const char* choice = std::getenv("URBANLENS_HUGE_PAGES");
  if (!(choice && std::strcmp(choice, "0") == 0))
  {
    const char* old = std::getenv("GLIBC_TUNABLES");
    std::string tunables = old ? old : "";
    if (tunables.find("glibc.malloc.hugetlb") == std::string::npos)
    {
      tunables += (tunables.empty() ? "" : ":");
      tunables += "glibc.malloc.hugetlb=1";
      setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
    }
  }
  execv(program.c_str(), argv);
  std::fprintf(stderr, "%s: error: %s: cannot start the program: %s\n", URBANLENS_LAUNCHER_NAME,
    program.c_str(), std::strerror(errno));
  return 4;
}
