// SPDX-License-Identifier: BSD-3-Clause
// The app's command line (QCommandLineParser), parsed before any
// QApplication exists: `--help` and argument errors must work where no
// display can be opened.
#ifndef AppOptions_h
#define AppOptions_h

#include <string>
#include <vector>

struct AppOptions
{
  std::string File;
  std::string Building;
  std::string Screenshot;
  std::string Bookmarks;
  std::string FpsMarkdown;
  std::vector<std::string> Focus;
  int Lod = -1;    ///< -1: each building's highest LoD (the CLI's default)
  std::string Crs; ///< overrides the file's srsName when not empty
  bool City = false;
  bool Fps = false;
  bool Help = false;
};

/** The text printed by --help (and after an argument error): the usage lines and every option. */
std::string AppHelp();

/**
 * Parses argv (argv[0] is the program; Qt's own options such as
 * `-platform NAME` are accepted and left for QApplication). False with a
 * one-line reason in `error` on an unknown argument, a missing value, a
 * second file, an invalid --lod/--crs, or --focus without --city.
 */
bool ParseAppOptions(const std::vector<std::string>& args, AppOptions& options, std::string& error);

#endif
