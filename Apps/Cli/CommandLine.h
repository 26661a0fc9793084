// SPDX-License-Identifier: BSD-3-Clause
// How every command declares itself to CLI11, and the reader options they share.
#ifndef CommandLine_h
#define CommandLine_h

#include "Progress.h"

#include <CLI/CLI.hpp>

#include <string>

struct ReaderOptions;

/**
 * A sub-command of `cli` set up as all of urbanlens's are: a repeated option
 * takes its last value (as the hand-written parsers did), and arguments it
 * does not know are collected so that main() names the first one.
 * `description` is the one-line summary, `footer` the text after the options.
 */
CLI::App* NewCommand(CLI::App& cli, const std::string& name, const std::string& description,
  const std::string& footer = std::string());

/** Declares --lod and --crs on `command`; CheckReaderOptions() judges their values. */
void AddReaderOptions(CLI::App& command, ReaderOptions& options);

/**
 * Declares --max-size PIXELS (the panorama's longest side, a whole number
 * from 1 to 1 000 000, checked by CLI11) on `command`; returns the option so
 * that a command can add its relations (`needs`).
 */
CLI::Option* AddMaxSizeOption(CLI::App& command, int& pixels, const std::string& description);

/** Declares --progress MODE on `command` (auto, bar, json or none). */
void AddProgressOption(CLI::App& command, std::string& mode);

/**
 * The values of the reader options and of --progress checked (one error
 * line and false for a bad one), the Lod set and the progress mode returned.
 */
bool CheckReaderAndProgress(
  ReaderOptions& reader, const std::string& progressText, Progress::Mode& mode);

#endif
