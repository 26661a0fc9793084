// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the command-line front end. The input is an argument
// list (one argument per line, no NUL byte), parsed by the very commands the program
// registers (CLI11, every command's options); `info` and `export` then run
// as the program runs them, on two small models in the scratch folder (a
// CityGML file `a.gml`, a CityJSON file `b.json`). The rendering commands
// and the bench are parsed only: they need a display and seconds a run.
// Nothing is written outside the scratch folder: it is the working
// directory, and an argument holding '/' (a path elsewhere) is not run.
#include "../Cxx/HostileCorpus.h"
#include "FuzzCommon.h"

#include "CityLoader.h"
#include "Commands.h"
#include "Ranks.h"

#include <CLI/CLI.hpp>

#include <cstring>
#include <dirent.h>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace
{
const char* CityJSON = R"({"type": "CityJSON", "version": "1.1",
"transform": {"scale": [0.001, 0.001, 0.001], "translate": [390000, 5820000, 30]},
"CityObjects": {"B": {"type": "Building", "attributes": {"roofType": "flat"},
 "geometry": [{"type": "Solid", "lod": "2", "boundaries": [[
  [[0, 3, 2, 1]], [[4, 5, 6, 7]], [[0, 1, 5, 4]], [[1, 2, 6, 5]], [[2, 3, 7, 6]], [[3, 0, 4, 7]]]],
  "semantics": {"surfaces": [{"type": "GroundSurface"}, {"type": "RoofSurface"},
   {"type": "WallSurface"}], "values": [[0, 1, 2, 2, 2, 2]]}}]}},
"vertices": [[0, 0, 0], [10000, 0, 0], [10000, 8000, 0], [0, 8000, 0],
 [0, 0, 6000], [10000, 0, 6000], [10000, 8000, 6000], [0, 8000, 6000]]}
)";

std::set<std::string> Listing()
{
  std::set<std::string> names;
  if (DIR* d = ::opendir("."))
  {
    while (dirent* e = ::readdir(d))
      names.insert(e->d_name);
    ::closedir(d);
  }
  return names;
}

std::set<std::string> Seeds;
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  const std::string& folder = fuzz::Folder();
  hostile::Write(folder + "/a.gml", hostile::Boxes({ "A", "B" }));
  std::ofstream(folder + "/b.json") << CityJSON;
  if (::chdir(folder.c_str()) != 0)
    std::abort();
  InstallCliOutputWindow();
  Seeds = Listing();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  // A real argument cannot hold a NUL byte (argv's strings end at one);
  // with one the names the commands build are cut short where the C calls
  // read them (a .vtm named "\0..." took over 2 GB), which no user can do.
  if (std::memchr(data, 0, size))
    return 0;
  std::vector<std::string> args;
  std::string arg;
  for (std::size_t i = 0; i <= size; ++i)
  {
    if (i == size || data[i] == '\n')
    {
      args.push_back(arg);
      arg.clear();
    }
    else
      arg += static_cast<char>(data[i]);
  }
  if (args.size() > 64)
    return 0;
  bool outside = false;
  for (const std::string& a : args)
    outside = outside || a.find('/') != std::string::npos;

  CLI::App cli("urbanlens", "urbanlens");
  cli.require_subcommand(1);
  std::vector<Command> commands = { AddInfoCommand(cli), AddPanoramaCommand(cli),
    AddSolarCommand(cli), AddCityCommand(cli), AddExportCommand(cli), AddBenchCommand(cli),
    AddBenchReadCommand(cli) };
  std::vector<std::string> reversed(args.rbegin(), args.rend()); // CLI11 takes them last first
  try
  {
    cli.parse(reversed);
  }
  catch (const CLI::Error&)
  {
    return 0; // the program's one-line usage error
  }
  for (const Command& command : commands)
  {
    if (!command.App->parsed() || !command.App->remaining().empty() || outside)
      continue;
    const std::string name = command.App->get_name();
    if (name != "info" && name != "export")
      continue;
    int argc = 1;
    char program[] = "urbanlens";
    char* argvData[] = { program, nullptr };
    char** argv = argvData;
    Ranks ranks(&argc, &argv);
    command.Run(ranks);
  }
  // What a run wrote (export's files) goes, the models stay.
  for (const std::string& name : Listing())
    if (!Seeds.count(name))
      std::remove(name.c_str());
  return 0;
}
