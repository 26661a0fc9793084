// SPDX-License-Identifier: BSD-3-Clause
#include "TempFiles.h"

#include "vtkUrbanLensFileSet.h"

#include <atomic>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace
{
constexpr int MaxDirectories = 8;
int Directories[MaxDirectories];
std::atomic<int> Count{ 0 };
char Marker[32]; // ".part<pid>", built before any handler is installed

struct LinuxDirent64
{
  unsigned long long Inode;
  long long Offset;
  unsigned short Length;
  unsigned char Type;
  char Name[1];
};

void Remove(int fd)
{
  alignas(8) char buffer[8192];
  ::lseek(fd, 0, SEEK_SET);
  for (;;)
  {
    const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof(buffer));
    if (n <= 0)
      return;
    for (long at = 0; at < n;)
    {
      auto* e = reinterpret_cast<LinuxDirent64*>(buffer + at);
      // ".part123" must not match another process's ".part1234".
      const char* m = std::strstr(e->Name, Marker);
      if (m && (m[std::strlen(Marker)] == '\0' || m[std::strlen(Marker)] == '.'))
        ::unlinkat(fd, e->Name, 0);
      at += e->Length;
    }
  }
}

void OnSignal(int signal)
{
  const int n = Count.load();
  for (int i = 0; i < n; ++i)
    Remove(Directories[i]);
  std::signal(signal, SIG_DFL);
  ::raise(signal);
}
}

void RemoveTemporariesOnSignal(const std::string& directory)
{
  if (Count.load() >= MaxDirectories)
    return;
  const int fd =
    ::open(directory.empty() ? "." : directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0)
    return;
  if (Count.load() == 0)
  {
    std::strncpy(Marker, vtkUrbanLensFileSet::GetTemporaryMarker().c_str(), sizeof(Marker) - 1);
    struct sigaction action;
    std::memset(&action, 0, sizeof(action));
    action.sa_handler = OnSignal;
    sigemptyset(&action.sa_mask);
    for (int s : { SIGINT, SIGTERM, SIGHUP, SIGQUIT })
      ::sigaction(s, &action, nullptr);
  }
  Directories[Count.load()] = fd;
  Count.fetch_add(1);
}
