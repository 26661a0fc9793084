// SPDX-License-Identifier: BSD-3-Clause
// urbanlens: the headless command-line front end of UrbanLens.
#include "CityLoader.h"
#include "CommandLine.h"
#include "Commands.h"
#include "Display.h"
#include "Ranks.h"
#include "UrbanLensVersion.h"
#include "vtkUrbanLensHugePages.h"

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace
{
const char* Footer = R"(reader options (info, panorama, solar, city, export):
  --lod 0-4      read this LoD (default: the highest each building has)
  --crs EPSG:N   use this CRS instead of the file's srsName (any EPSG code,
                 URN or name such as CH1903)
  FILE may be CityGML (.gml, .xml, .citygml, also .gz) or CityJSON (.json).

urbanlens COMMAND --help describes a command and all its options.
exit codes: 0 ok, 2 bad command line, 3 bad input file, 4 rendering/writing failed.
)";
}

int main(int argc, char* argv[])
{
  // Before the parse: MPI may take its own arguments out of argv.
  Ranks ranks(&argc, &argv);
  CLI::App cli("urbanlens - explore CityGML buildings", "urbanlens");
  // The version, and whether big malloc blocks get huge pages (the
  // launcher's doing, see Apps/Launcher): it changes every first frame's time.
  cli.set_version_flag("--version", [] {
    const std::string kernel = vtkUrbanLensHugePages::KernelSetting();
    return std::string("urbanlens ") + URBANLENS_VERSION +
      "\nmemory: huge pages for large allocations: " +
      (vtkUrbanLensHugePages::MallocGivesHugePages() ? "on" : "off") +
      " (kernel: " + (kernel.empty() ? "none" : kernel) + ")";
  });
  cli.footer(Footer);
  cli.require_subcommand(1);
  std::vector<Command> commands = { AddInfoCommand(cli), AddPanoramaCommand(cli),
    AddSolarCommand(cli), AddCityCommand(cli), AddExportCommand(cli), AddBenchCommand(cli),
    AddBenchReadCommand(cli) };

  const std::string first = argc > 1 ? argv[1] : "";
  if (argc < 2 || first == "help")
  {
    std::cout << cli.help();
    return argc < 2 ? ExitUsage : ExitOk;
  }
  bool known = first[0] == '-';
  for (const Command& command : commands)
    known = known || command.App->get_name() == first;
  if (!known)
  {
    std::cerr << "urbanlens: error: unknown command '" << first << "' (try urbanlens --help)\n";
    return ExitUsage;
  }
  try
  {
    cli.parse(argc, argv);
  }
  catch (const CLI::CallForHelp&)
  {
    std::cout << cli.help();
    return ExitOk;
  }
  catch (const CLI::CallForAllHelp&)
  {
    std::cout << cli.help("", CLI::AppFormatMode::All);
    return ExitOk;
  }
  catch (const CLI::CallForVersion& version)
  {
    std::cout << version.what() << "\n";
    return ExitOk;
  }
  catch (const CLI::ParseError& error)
  {
    std::cerr << "urbanlens: error: " << error.what() << " (try urbanlens "
              << (cli.get_subcommands().empty() ? "" : cli.get_subcommands()[0]->get_name() + " ")
              << "--help)\n";
    return ExitUsage;
  }
  for (const Command& command : commands)
  {
    if (!command.App->parsed())
      continue;
    const std::vector<std::string> extra = command.App->remaining();
    if (!extra.empty())
    {
      std::cerr << "urbanlens: error: unexpected argument '" << extra[0] << "' (try urbanlens "
                << command.App->get_name() << " --help)\n";
      return ExitUsage;
    }
    InstallCliOutputWindow();
    // A rank cannot restart itself under xvfb-run: each needs its display.
    if (ranks.Size() > 1)
      ::setenv("URBANLENS_NO_XVFB", "1", 1);
    if (command.NeedsDisplay && !EnsureDisplay(argc, argv))
      return ExitFailure;
    return command.Run(ranks);
  }
  return ExitUsage; // require_subcommand(1) leaves no other way here
}
