// SPDX-License-Identifier: BSD-3-Clause
// The CLI's sub-commands. Each command's file declares its own options on a
// CLI11 sub-command (one Add* function per command) and runs it once parsed.
#ifndef Commands_h
#define Commands_h

#include <functional>
#include <string>

namespace CLI
{
class App;
}
class Ranks;

// A parsed command: what runs it (on every MPI rank of the run, most
// commands doing all the work on each), returning the process exit code.
struct Command
{
  CLI::App* App = nullptr;
  std::function<int(const Ranks&)> Run;
  bool NeedsDisplay = false; // renders: an X display is made sure of first
};

Command AddInfoCommand(CLI::App& cli);
Command AddPanoramaCommand(CLI::App& cli);
Command AddSolarCommand(CLI::App& cli);
Command AddCityCommand(CLI::App& cli);
Command AddExportCommand(CLI::App& cli);
Command AddBenchCommand(CLI::App& cli);
Command AddBenchReadCommand(CLI::App& cli);

// Exit codes shared by all commands.
enum ExitCode
{
  ExitOk = 0,
  ExitUsage = 2,    // bad command line
  ExitBadInput = 3, // the input file could not be read or had errors
  ExitFailure = 4   // rendering or writing failed
};

#endif
