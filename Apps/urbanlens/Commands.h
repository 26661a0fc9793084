// The CLI's sub-commands; each returns the process exit code.
#ifndef Commands_h
#define Commands_h

#include <string>
#include <vector>

int CommandInfo(const std::vector<std::string>& args);
int CommandPanorama(const std::vector<std::string>& args);
int CommandBench(const std::vector<std::string>& args, const std::string& self);
int CommandBenchRead(const std::vector<std::string>& args);
int CommandSolar(const std::vector<std::string>& args);
int CommandCity(const std::vector<std::string>& args);

// Exit codes shared by all commands.
enum ExitCode
{
  ExitOk = 0,
  ExitUsage = 2,     // bad command line
  ExitBadInput = 3,  // the input file could not be read or had errors
  ExitFailure = 4    // rendering or writing failed
};

#endif
