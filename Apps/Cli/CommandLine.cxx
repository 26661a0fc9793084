// SPDX-License-Identifier: BSD-3-Clause
#include "CommandLine.h"

#include "CityLoader.h"

#include <iostream>

CLI::App* NewCommand(
  CLI::App& cli, const std::string& name, const std::string& description, const std::string& footer)
{
  CLI::App* command = cli.add_subcommand(name, description);
  command->allow_extras();
  command->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  if (!footer.empty())
    command->footer(footer);
  return command;
}

void AddReaderOptions(CLI::App& command, ReaderOptions& options)
{
  command
    .add_option("--lod", options.LodText, "read this LoD (default: the highest each building has)")
    ->type_name("0-4");
  command
    .add_option("--crs", options.Crs,
      "use this CRS instead of the file's srsName (any EPSG code, URN or name such as CH1903)")
    ->type_name("EPSG:N");
}

CLI::Option* AddMaxSizeOption(CLI::App& command, int& pixels, const std::string& description)
{
  // Beyond a million pixels a side no panorama fits in memory, tiled or not.
  return command.add_option("--max-size", pixels, description)
    ->type_name("PIXELS")
    ->check(CLI::Range(1, 1000000));
}

void AddProgressOption(CLI::App& command, std::string& mode)
{
  command
    .add_option("--progress", mode,
      "auto (default: a bar with count and ETA when stderr is a terminal), bar, none, or json: one "
      "JSON "
      "object a line on stderr {stage, fraction, done, total, item, elapsed_s, eta_s}")
    ->type_name("MODE");
}

bool CheckReaderAndProgress(
  ReaderOptions& reader, const std::string& progressText, Progress::Mode& mode)
{
  if (!CheckReaderOptions(reader))
    return false;
  if (Progress::ParseMode(progressText, mode))
    return true;
  std::cerr << "urbanlens: error: --progress is auto, bar, json or none, not '" << progressText
            << "'\n";
  return false;
}
