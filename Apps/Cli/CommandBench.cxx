// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens bench [--quick] [--json] [--markdown FILE] [--repeat N] [--only TEXT] [--ours-only]`
//
// The thin entry of the bench, which lives in its own library (Apps/Bench,
// built with URBANLENS_BUILD_BENCHMARKS): its options, and the command
// itself. A build without the bench keeps the command's name, so that
// `urbanlens bench` says what is missing instead of "unknown command".
#include "CommandLine.h"
#include "Commands.h"
#include "OutputFiles.h"

#include <iostream>
#include <memory>

#ifdef URBANLENS_HAVE_BENCH
#include "Bench.h"

Command AddBenchCommand(CLI::App& cli)
{
  auto options = std::make_shared<urbanlens::bench::Options>();
  CLI::App* app = NewCommand(cli, "bench", "benchmarks of the panorama, its scaling and the reader",
    "Panorama stages (the paper's Table 1) against stock VTK (one render per\n"
    "facade) and a single-camera render; scaling with cameras and pixels; the\n"
    "reader against VTK's vtkCityGMLReader. Data from the source tree's Data/\n"
    "(or $URBANLENS_DATA). See Documentation/benchmarks.md.");
  app->add_flag("--quick", options->Quick, "one size per model");
  app->add_option("--repeat", options->Repeat, "repetitions per measurement (default 9)")
    ->type_name("N")
    ->check(CLI::Range(1, 1000));
  app->add_option("--only", options->Only, "only the rows whose model or file name contains TEXT")
    ->type_name("TEXT");
  app->add_flag("--ours-only", options->OursOnly, "leave out the stock VTK comparisons");
  app->add_flag("--json", options->Json, "the tables as JSON on stdout");
  app
    ->add_option("--markdown", options->Markdown,
      "the tables as Markdown, written only where named (Documentation/benchmarks.md is "
      "regenerated whole by scripts/bench.sh)")
    ->type_name("FILE.md");
  return { app,
    [options](const Ranks&) {
      // Refused before the minutes of measuring, not when writing them.
      if (std::string error;
          !CheckOutputs({ { "--markdown", options->Markdown } }, { { ".md" } }, error))
      {
        std::cerr << "urbanlens: error: " << error << "\n";
        return static_cast<int>(ExitUsage);
      }
      return urbanlens::bench::Run(*options, "/proc/self/exe");
    },
    true };
}

Command AddBenchReadCommand(CLI::App& cli)
{
  // Internal: one reader measurement in a fresh process (bench runs it).
  auto args = std::make_shared<std::vector<std::string>>();
  CLI::App* app = NewCommand(cli, "bench-read", "");
  app->group(""); // hidden from the help
  app->add_option("ARGS", *args, "urbanlens|vtk FILE [once]")->expected(-1);
  return { app, [args](const Ranks&) { return urbanlens::bench::RunBenchRead(*args); }, false };
}

#else

namespace
{
const char* const NoBench = "this build has no bench (configured with "
                            "URBANLENS_BUILD_BENCHMARKS=OFF)";

// Answers once parsed, whatever follows the command's name (main() would
// name an unknown option first): a usage error, exit 2; --help still helps.
Command NoBenchCommand(CLI::App& cli, const std::string& name, const std::string& description)
{
  CLI::App* app = NewCommand(cli, name, description,
    "This urbanlens was built without the bench: configure with\n"
    "-DURBANLENS_BUILD_BENCHMARKS=ON (the default) to have it.");
  app->callback([name] { throw CLI::ValidationError(name, NoBench); });
  return { app,
    [name](const Ranks&) {
      std::cerr << "urbanlens: error: " << name << ": " << NoBench << "\n";
      return static_cast<int>(ExitUsage);
    },
    false };
}
}

Command AddBenchCommand(CLI::App& cli)
{
  return NoBenchCommand(cli, "bench", "not in this build (URBANLENS_BUILD_BENCHMARKS=OFF)");
}

Command AddBenchReadCommand(CLI::App& cli)
{
  Command command = NoBenchCommand(cli, "bench-read", "");
  command.App->group(""); // hidden from the help, as in a build with the bench
  return command;
}

#endif
