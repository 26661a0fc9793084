// SPDX-License-Identifier: BSD-3-Clause
// What the bench reads from the system rather than measures itself: the
// kernel's memory figures of a process (/proc), the machine's name, and a
// measurement run in a fresh process of this program.
#ifndef BenchProbes_h
#define BenchProbes_h

#include <string>
#include <vector>

namespace urbanlens
{
namespace bench
{
/** A figure of /proc/self/status in kB ("VmRSS:", "VmHWM:"); 0 if absent. */
long StatusKB(const char* key);

/** Resets this process's resident-set high-water mark (VmHWM) to its current resident set. */
void ResetPeakRss();

/** The CPU's model name (/proc/cpuinfo). */
std::string CpuName();

/** The program `self` is a link to (/proc/self/exe), for a shell that would resolve it to itself.
 */
std::string ProgramPath(const std::string& self);

struct ChildRun
{
  bool Ok = false;      // exited with 0
  std::string Out;      // its stdout
  double PeakRssMb = 0; // its peak resident set, from the kernel (wait4)
};

/**
 * Runs `program` with `argv` (argv[0] included) in a fresh process, its
 * stdout collected and its stderr left to ours; its peak memory is its own,
 * nothing of the bench's is counted.
 */
ChildRun RunChild(const std::string& program, const std::vector<std::string>& argv);
}
}

#endif
