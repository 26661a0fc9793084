// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens bench`: the benchmark library behind the CLI's thin entry
// (Apps/Cli/CommandBench.cxx). Models (BenchModels.h) are measured by the
// runners (BenchPanorama.h, BenchReader.h, BenchCity.h, BenchRings.h), with
// figures from the system through the probes (BenchProbes.h), and reported
// as Markdown and JSON (BenchReport.h).
#ifndef Bench_h
#define Bench_h

#include "BenchRows.h" // Options

#include <string>
#include <vector>

namespace urbanlens
{
namespace bench
{
/**
 * Measures every row `options` asks for and prints the report (JSON or
 * Markdown) on stdout, the Markdown also into options.Markdown where named.
 * An --only that names no row is refused before any work. `self` is this
 * program (the reader and city rows run it in fresh processes). Returns the
 * exit code.
 */
int Run(const Options& options, const std::string& self);

/** `urbanlens bench-read urbanlens|vtk FILE [once]`: the reader rows' child process. */
int RunBenchRead(const std::vector<std::string>& args);
}
}

#endif
