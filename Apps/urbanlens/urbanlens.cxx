// urbanlens: the headless command-line front end of UrbanLens.
#include "CityLoader.h"
#include "Commands.h"

#include <iostream>
#include <string>
#include <vector>

namespace
{
const char* Help = R"(urbanlens - explore CityGML buildings

usage: urbanlens COMMAND [options]

commands:
  info FILE [--building ID] [--json] [--keep-going]
      CityGML version, CRS, local origin and, per building, surfaces by
      type, facade count, footprint area and height.

exit codes: 0 ok, 2 bad command line, 3 bad input file, 4 rendering/writing failed.
)";
}

int main(int argc, char* argv[])
{
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help")
  {
    std::cout << Help;
    return args.empty() ? ExitUsage : ExitOk;
  }
  InstallCliOutputWindow();
  const std::string command = args[0];
  args.erase(args.begin());
  if (command == "info")
  {
    return CommandInfo(args);
  }
  std::cerr << "urbanlens: error: unknown command '" << command << "' (try urbanlens --help)\n";
  return ExitUsage;
}
