// SPDX-License-Identifier: BSD-3-Clause
#include "BenchProbes.h"

#include <cstdlib>
#include <cstring>
#include <fstream>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace urbanlens
{
namespace bench
{
long StatusKB(const char* key)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0)
      return std::atol(line.c_str() + std::strlen(key));
  return 0;
}

void ResetPeakRss()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5"; // see proc(5): resets VmHWM to the current resident set
}

std::string CpuName()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0)
      return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

std::string ProgramPath(const std::string& self)
{
  char exe[4096];
  const ssize_t len = ::readlink(self.c_str(), exe, sizeof(exe) - 1);
  return len > 0 ? std::string(exe, static_cast<std::size_t>(len)) : self;
}

ChildRun RunChild(const std::string& program, const std::vector<std::string>& argv)
{
  ChildRun run;
  int fd[2];
  if (::pipe(fd) != 0)
    return run;
  // Built before the fork: the child only execs.
  std::vector<char*> args;
  for (const std::string& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0)
  {
    ::dup2(fd[1], 1);
    ::close(fd[0]);
    ::close(fd[1]);
    ::execv(program.c_str(), args.data());
    ::_exit(127);
  }
  ::close(fd[1]);
  char buf[4096];
  ssize_t n;
  while (pid > 0 && (n = ::read(fd[0], buf, sizeof(buf))) > 0)
    run.Out.append(buf, static_cast<std::size_t>(n));
  ::close(fd[0]);
  int status = 0;
  struct rusage usage;
  run.Ok = pid > 0 && ::wait4(pid, &status, 0, &usage) == pid && WIFEXITED(status) &&
    WEXITSTATUS(status) == 0;
  if (pid > 0)
    run.PeakRssMb = usage.ru_maxrss * 1024.0 / 1e6; // KiB on Linux; MB as the files'
  return run;
}
}
}
