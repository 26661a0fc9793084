// SPDX-License-Identifier: BSD-3-Clause
#include "AppOptions.h"

#include "vtkNew.h"
#include "vtkUrbanLensCRS.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QStringList>

#include <algorithm>
#include <sstream>

namespace
{
const char* const Usage =
  "usage: UrbanLens [FILE] [--building ID] [--lod 0-4] [--crs EPSG:N] [--screenshot OUT.png]\n"
  "                 [--bookmarks FILE] [--fps-benchmark [--append-markdown FILE]]\n"
  "       UrbanLens FILE --city [--focus ID ...] [--screenshot OUT.png]\n"
  "                 [--fps-benchmark [--append-markdown FILE]]\n"
  "       UrbanLens --help\n"
  "FILE is CityGML (.gml, .xml, .citygml, each also gzip-compressed as .gz) or CityJSON (.json).\n";

// The app's options, in the order --help lists them.
struct Options
{
  QCommandLineOption Building{ "building",
    "The building shown first, by its gml:id (default: the first one with walls).", "ID" };
  QCommandLineOption Lod{ "lod", "Level of detail read, 0 to 4 (default: each building's highest).",
    "0-4" };
  QCommandLineOption Crs{ "crs",
    "CRS of the coordinates, overriding the file's srsName (EPSG:N, a URN or a name).", "EPSG:N" };
  QCommandLineOption Screenshot{ "screenshot",
    "Saves the window as OUT.png once the file is shown, then quits (exit status 3: the file did "
    "not open, 4: the image was not written).",
    "OUT.png" };
  QCommandLineOption Bookmarks{ "bookmarks",
    "Bookmarks read after opening (and written back after --screenshot).", "FILE" };
  QCommandLineOption Fps{ "fps-benchmark",
    "Measures the frame rate of both views and prints a Markdown table, then quits (with --city: "
    "the open, the first frame and the orbit of the city view at 1920x1080)." };
  QCommandLineOption Markdown{ "append-markdown",
    "With --fps-benchmark: the table is also appended to FILE.", "FILE" };
  QCommandLineOption City{ "city", "Opens FILE in the city view (every building) instead." };
  QCommandLineOption Focus{ "focus",
    "With --city: the building(s) in focus, by gml:id (repeatable).", "ID" };
  QCommandLineOption Help{ QStringList{ "h", "help" }, "Prints this text." };

  std::vector<QCommandLineOption*> All()
  {
    return { &this->Building, &this->Lod, &this->Crs, &this->Screenshot, &this->Bookmarks,
      &this->Fps, &this->Markdown, &this->City, &this->Focus, &this->Help };
  }
};

// QApplication's own options, removed from argv by it: accepted here, not listed.
std::vector<QCommandLineOption> QtOptions()
{
  std::vector<QCommandLineOption> qt;
  for (const char* name :
    { "platform", "platformpluginpath", "platformtheme", "plugin", "display", "style", "stylesheet",
      "geometry", "qwindowgeometry", "qwindowtitle", "qwindowicon", "session" })
    qt.emplace_back(name, "Qt", "value");
  for (const char* name : { "reverse", "widgetcount", "nograb", "dograb", "sync" })
    qt.emplace_back(name, "Qt");
  for (auto& o : qt)
    o.setFlags(QCommandLineOption::HiddenFromHelp);
  return qt;
}

// The argument as given for an option name the parser did not know.
QString AsGiven(const QStringList& args, const QString& name)
{
  for (int i = 1; i < args.size(); ++i)
  {
    QString a = args[i];
    const int equals = a.indexOf('=');
    QString bare = equals < 0 ? a : a.left(equals);
    while (bare.startsWith('-'))
      bare.remove(0, 1);
    if (a.startsWith('-') && bare == name)
      return a;
  }
  return "--" + name;
}
}

std::string AppHelp()
{
  Options o;
  std::ostringstream text;
  text << Usage << "options:\n";
  for (const QCommandLineOption* option : o.All())
  {
    QStringList names;
    for (const QString& n : option->names())
      names << (n.size() == 1 ? "-" : "--") + n;
    QString left = names.join(", ");
    if (!option->valueName().isEmpty())
      left += " " + option->valueName();
    text << "  " << left.leftJustified(26).toStdString() << " "
         << option->description().toStdString() << "\n";
  }
  return text.str();
}

bool ParseAppOptions(const std::vector<std::string>& args, AppOptions& out, std::string& error)
{
  QStringList arguments;
  for (const std::string& a : args)
    arguments << QString::fromLocal8Bit(a.c_str());
  if (arguments.isEmpty())
    arguments << "UrbanLens";
  Options o;
  QCommandLineParser parser;
  // Qt's options are single-dash words (-platform offscreen).
  parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
  for (QCommandLineOption* option : o.All())
    parser.addOption(*option);
  for (const QCommandLineOption& option : QtOptions())
    parser.addOption(option);
  parser.addPositionalArgument("FILE", "The city model.", "[FILE]");
  if (!parser.parse(arguments))
  {
    const QString text = parser.errorText();
    const QString missing = "Missing value after '";
    if (!parser.unknownOptionNames().isEmpty())
      error = "unexpected argument '" +
        AsGiven(arguments, parser.unknownOptionNames().front()).toStdString() + "'";
    else if (text.startsWith(missing))
      error = text.mid(missing.size()).section('\'', 0, 0).toStdString() + " needs a value";
    else
      error = text.toStdString();
    return false;
  }
  const QStringList files = parser.positionalArguments();
  if (files.size() > 1)
  {
    error = "unexpected argument '" + files[1].toStdString() + "'";
    return false;
  }
  if (!files.isEmpty())
    out.File = files.front().toLocal8Bit().constData();
  out.Help = parser.isSet(o.Help);
  out.City = parser.isSet(o.City);
  out.Fps = parser.isSet(o.Fps);
  if (parser.isSet(o.Building))
    out.Building = parser.value(o.Building).toStdString();
  if (parser.isSet(o.Screenshot))
    out.Screenshot = parser.value(o.Screenshot).toLocal8Bit().constData();
  if (parser.isSet(o.Bookmarks))
    out.Bookmarks = parser.value(o.Bookmarks).toLocal8Bit().constData();
  if (parser.isSet(o.Markdown))
    out.FpsMarkdown = parser.value(o.Markdown).toLocal8Bit().constData();
  for (const QString& f : parser.values(o.Focus))
    out.Focus.push_back(f.toStdString());
  if (parser.isSet(o.Lod))
  {
    const std::string v = parser.value(o.Lod).toStdString();
    if (v.size() != 1 || v[0] < '0' || v[0] > '4')
    {
      error = "--lod must be 0, 1, 2, 3 or 4, not '" + v + "'";
      return false;
    }
    out.Lod = v[0] - '0';
  }
  if (parser.isSet(o.Crs))
  {
    const std::string v = parser.value(o.Crs).toStdString();
    vtkNew<vtkUrbanLensCRS> crs;
    if (!crs->SetSrsName(v))
    {
      error =
        "--crs '" + v + "' is not a CRS PROJ knows (give EPSG:N, a URN or a name such as CH1903)";
      return false;
    }
    out.Crs = v;
  }
  if (!out.Focus.empty() && !out.City)
  {
    error = "--focus needs --city";
    return false;
  }
  if (out.City && out.Fps && out.File.empty())
  {
    error = "--city --fps-benchmark needs a FILE";
    return false;
  }
  return true;
}
