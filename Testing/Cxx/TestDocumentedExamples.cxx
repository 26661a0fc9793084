// SPDX-License-Identifier: BSD-3-Clause
// The documentation's shell examples and images, taken from the Markdown
// files themselves, so that the docs cannot drift from what runs.
//
// DocumentedExamples.*: every line of a ```sh block of README.md and
// Documentation/cli.md that runs ./build/bin/urbanlens (continuation lines
// joined) is run as typed, in order, with bash in a scratch folder holding
// `build` (a link to this build tree) and `Data` (a copy of the sample
// files): the project root as the docs assume it, without writing into the
// source tree. Each must exit 0, and each file it names with -o, --gbuffer,
// --markdown or a `>` redirection must exist and read back (PNG and VTK XML
// with VTK's readers, EXR by its magic number, JSON and Markdown by their
// content; a folder must hold such files), and `--json` on the terminal
// must print valid JSON. A line ending in the comment `# takes minutes` is
// listed and not run; a line under mpirun is not run where MPI is not
// built.
//
// DocumentedImages.*: every image of README.md and Documentation/*.md is
// drawn by the first command of a ```sh block after it (before the next
// image) that writes a PNG (-o or --screenshot); that command is run, after
// the commands between it and the image (what it needs, e.g. the solar
// rasters), and its PNG compared with the committed image: byte for byte for the command-line
// program, whose output the project promises to be the same bytes for the same input; with VTK's
// regression metric (vtkImageDifference, as vtkTesting) for the app's
// window screenshots, whose Qt widgets, fonts and text antialiasing are not
// the program's to fix.
#include "UrbanLensCli.h"

#include "vtkImageData.h"
#include "vtkImageDifference.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPartitionedDataSetCollectionReader.h"
#include "vtkXMLPolyDataReader.h"

#include <gtest/gtest.h>

#include <dirent.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using namespace urbanlens_test;

struct Example
{
  std::string Doc;
  int Line = 0; // of the block's first line of the command
  std::string Command;
  bool Long = false;
};

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string Trim(const std::string& s)
{
  const std::size_t a = s.find_first_not_of(" \t");
  const std::size_t b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// Every command of the ```sh blocks, continuation lines joined; `line` of
// each the Markdown line it starts on.
std::vector<Example> ShellCommands(const std::string& doc)
{
  std::vector<Example> out;
  std::istringstream in(Slurp(std::string(URBANLENS_SOURCE_DIR) + "/" + doc));
  std::string line, pending;
  bool inSh = false;
  int number = 0, start = 0;
  while (std::getline(in, line))
  {
    ++number;
    const std::string t = Trim(line);
    if (!inSh)
    {
      inSh = t == "```sh";
      continue;
    }
    if (t == "```")
    {
      inSh = false;
      continue;
    }
    if (pending.empty())
      start = number;
    if (!t.empty() && t.back() == '\\')
    {
      pending += t.substr(0, t.size() - 1) + " ";
      continue;
    }
    Example e;
    e.Doc = doc;
    e.Line = start;
    e.Command = Trim(pending + t);
    e.Long = e.Command.find("# takes minutes") != std::string::npos;
    pending.clear();
    if (!e.Command.empty())
      out.push_back(e);
  }
  return out;
}

bool RunsCli(const Example& e)
{
  return std::regex_search(e.Command, std::regex("(^|\\s)\\./build/bin/urbanlens\\s"));
}

// The words of a command before its comment (the docs quote nothing).
std::vector<std::string> Words(const std::string& command)
{
  std::istringstream in(command.substr(0, command.find(" #")));
  return std::vector<std::string>(
    std::istream_iterator<std::string>(in), std::istream_iterator<std::string>());
}

struct Outputs
{
  std::vector<std::string> Files; // -o, --gbuffer, --markdown, --screenshot, > FILE
  bool JsonOnTerminal = false;
};

Outputs OutputsOf(const std::string& command)
{
  Outputs o;
  const std::vector<std::string> w = Words(command);
  bool redirected = false, json = false;
  for (std::size_t i = 0; i < w.size(); ++i)
  {
    const std::string& a = w[i];
    json = json || a == "--json";
    const bool named = a == "-o" || a == "--gbuffer" || a == "--markdown" || a == "--screenshot";
    if ((named || a == ">") && i + 1 < w.size())
    {
      o.Files.push_back(w[i + 1]);
      redirected = redirected || a == ">";
    }
    else if (a.size() > 1 && a[0] == '>' && a[1] != '&')
    {
      o.Files.push_back(a.substr(1));
      redirected = true;
    }
  }
  o.JsonOnTerminal = json && !redirected;
  return o;
}

bool IsDirectory(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::vector<std::string> FilesIn(const std::string& dir)
{
  std::vector<std::string> files;
  if (DIR* d = ::opendir(dir.c_str()))
  {
    while (dirent* entry = ::readdir(d))
    {
      const std::string name = entry->d_name;
      if (name != "." && name != ".." && !IsDirectory(dir + "/" + name))
        files.push_back(dir + "/" + name);
    }
    ::closedir(d);
  }
  return files;
}

bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool ValidJson(const std::string& text, std::string& why)
{
  Json::Value v;
  Json::CharReaderBuilder b;
  std::istringstream in(text);
  return Json::parseFromStream(b, in, &v, &why) && !v.isNull();
}

// Empty when `path` is a readable file of the kind its extension says, else
// what is wrong with it.
std::string CheckFile(const std::string& path)
{
  if (!Exists(path))
    return path + " was not written";
  std::string why;
  if (EndsWith(path, ".png"))
  {
    vtkNew<vtkPNGReader> r;
    if (!r->CanReadFile(path.c_str()))
      return path + " is not a PNG";
    r->SetFileName(path.c_str());
    r->Update();
    const int* d = r->GetOutput()->GetDimensions();
    return d[0] > 1 && d[1] > 1 ? "" : path + " decodes to no picture";
  }
  if (EndsWith(path, ".exr"))
  {
    const std::string head = Slurp(path).substr(0, 4);
    return head == std::string("\x76\x2f\x31\x01", 4) ? "" : path + " is not an OpenEXR file";
  }
  if (EndsWith(path, ".vti"))
  {
    vtkNew<vtkXMLImageDataReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    vtkImageData* image = r->GetOutput();
    return image->GetNumberOfPoints() > 1 && image->GetPointData()->GetArray("Color") &&
        image->GetPointData()->GetArray("WorldPosition")
      ? ""
      : path + " holds no panorama with Color and WorldPosition";
  }
  if (EndsWith(path, ".vtp"))
  {
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    return r->GetOutput()->GetNumberOfCells() > 0 ? "" : path + " holds no polygons";
  }
  if (EndsWith(path, ".vtm"))
  {
    vtkNew<vtkXMLMultiBlockDataReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    auto* mb = vtkMultiBlockDataSet::SafeDownCast(r->GetOutputDataObject(0));
    return mb && mb->GetNumberOfBlocks() > 0 ? "" : path + " holds no blocks";
  }
  if (EndsWith(path, ".vtpc"))
  {
    vtkNew<vtkXMLPartitionedDataSetCollectionReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    auto* c = vtkPartitionedDataSetCollection::SafeDownCast(r->GetOutputDataObject(0));
    return c && c->GetNumberOfPartitionedDataSets() > 0 ? "" : path + " holds no partitions";
  }
  if (EndsWith(path, ".json"))
    return ValidJson(Slurp(path), why) ? "" : path + " is not JSON: " + why;
  if (EndsWith(path, ".md"))
    return Slurp(path).find("\n|") != std::string::npos ? "" : path + " holds no Markdown table";
  return Slurp(path).empty() ? path + " is empty" : "";
}

// What is wrong with an output named `name` (file or folder), empty if nothing.
std::string CheckOutput(const std::string& root, const std::string& name)
{
  const std::string path = root + "/" + name;
  if (!IsDirectory(path))
    return EndsWith(name, "/") ? path + " is no folder" : CheckFile(path);
  const std::vector<std::string> files = FilesIn(path);
  if (files.empty())
    return path + " is an empty folder";
  for (const std::string& f : files)
  {
    const std::string problem = CheckFile(f);
    if (!problem.empty())
      return problem;
  }
  return std::string();
}

// The project root as the docs assume it: `build` is this build tree, `Data`
// a fresh copy of the samples (an example that wrote into Data/ would
// otherwise write into the source tree).
std::string Scratch(const std::string& name)
{
  const std::string root = std::string(URBANLENS_TEMP_DIR) + "/" + name;
  const std::string setup = "rm -rf '" + root + "' && mkdir -p '" + root + "' && ln -s '" +
    URBANLENS_BINARY_DIR + "' '" + root + "/build' && cp -r '" URBANLENS_SOURCE_DIR "/Data' '" +
    root + "/Data'";
  EXPECT_EQ(std::system(setup.c_str()), 0) << setup;
  return root;
}

Result RunIn(const std::string& root, const std::string& command)
{
  {
    std::ofstream script(root + "/example.sh");
    script << "set -e -o pipefail\n" << command << "\n";
  }
  const std::string cmd = "cd '" + root + "' && bash example.sh >example.out 2>example.err";
  const int status = std::system(cmd.c_str());
  Result r;
  r.Code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.Out = Slurp(root + "/example.out");
  r.Err = Slurp(root + "/example.err");
  return r;
}

void RemoveOutputs(const std::string& root, const Outputs& outputs)
{
  for (const std::string& f : outputs.Files)
  {
    const std::string rm = "rm -rf '" + root + "/" + f + "'";
    std::system(rm.c_str());
  }
}

// Runs every CLI example of `doc`; returns how many ran.
int RunExamplesOf(const std::string& doc, const std::string& scratchName)
{
  const std::string root = Scratch(scratchName);
  int ran = 0;
  for (const Example& e : ShellCommands(doc))
  {
    if (!RunsCli(e))
      continue;
    const std::string where = e.Doc + ":" + std::to_string(e.Line) + ": " + e.Command;
    if (e.Long)
    {
      std::cout << "not run (takes minutes): " << where << "\n";
      continue;
    }
#ifndef URBANLENS_TEST_MPI
    if (std::regex_search(e.Command, std::regex("(^|\\s)mpirun\\s")))
    {
      std::cout << "not run (no MPI in this build): " << where << "\n";
      continue;
    }
#endif
    const Outputs outputs = OutputsOf(e.Command);
    RemoveOutputs(root, outputs);
    const Result r = RunIn(root, e.Command);
    ++ran;
    std::cout << "exit " << r.Code << ": " << where << "\n";
    EXPECT_EQ(r.Code, 0) << where << "\n" << r.Err;
    if (r.Code != 0)
      continue;
    for (const std::string& f : outputs.Files)
    {
      const std::string problem = CheckOutput(root, f);
      EXPECT_TRUE(problem.empty()) << where << "\n" << problem;
    }
    std::string why;
    if (outputs.JsonOnTerminal)
      EXPECT_TRUE(ValidJson(r.Out, why)) << where << "\n--json printed no JSON: " << why << "\n"
                                         << r.Out.substr(0, 2000);
  }
  return ran;
}

struct Image
{
  std::string Doc, Path; // Path relative to the project root
  int Line = 0;
  Example Command;             // empty Command.Command when none was found
  std::vector<Example> Before; // the commands between the image and Command
  std::string Png;             // what Command writes
};

std::string Folder(const std::string& doc)
{
  const std::size_t slash = doc.rfind('/');
  return slash == std::string::npos ? std::string() : doc.substr(0, slash + 1);
}

std::vector<Image> ImagesOf(const std::string& doc)
{
  std::vector<Image> images;
  std::istringstream in(Slurp(std::string(URBANLENS_SOURCE_DIR) + "/" + doc));
  const std::regex image("!\\[[^\\]]*\\]\\(([^)]+\\.png)\\)");
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    std::smatch m;
    if (std::regex_search(line, m, image))
    {
      Image i;
      i.Doc = doc;
      i.Line = number;
      i.Path = Folder(doc) + m[1].str();
      images.push_back(i);
    }
  }
  // Each image's command: the first after it, before the next image, that
  // writes a PNG.
  const std::vector<Example> commands = ShellCommands(doc);
  for (std::size_t k = 0; k < images.size(); ++k)
  {
    Image& i = images[k];
    const int next = k + 1 < images.size() ? images[k + 1].Line : 1 << 30;
    for (const Example& e : commands)
    {
      if (e.Line <= i.Line || e.Line >= next || !i.Png.empty())
        continue;
      for (const std::string& f : OutputsOf(e.Command).Files)
        if (EndsWith(f, ".png") && i.Png.empty())
        {
          i.Command = e;
          i.Png = f;
        }
      if (i.Png.empty())
        i.Before.push_back(e);
    }
  }
  return images;
}

void CheckImagesOf(const std::string& doc)
{
  const std::vector<Image> images = ImagesOf(doc);
  const std::string root = Scratch("docs-images");
  for (const Image& i : images)
  {
    const std::string where = i.Doc + ":" + std::to_string(i.Line) + " (" + i.Path + ")";
    ASSERT_FALSE(i.Command.Command.empty()) << where << ": no command after the image writes a PNG";
    std::cout << where << " <- " << i.Command.Command << "\n";
    ASSERT_TRUE(RunsCli(i.Command) ||
      std::regex_search(i.Command.Command, std::regex("(^|\\s)\\./build/bin/UrbanLens\\s")))
      << where << ": its command runs neither urbanlens nor UrbanLens";
    // What the command needs first (e.g. the solar rasters it colours by).
    for (const Example& before : i.Before)
    {
      const Result b = RunIn(root, before.Command);
      ASSERT_EQ(b.Code, 0) << where << ": " << before.Command << "\n" << b.Err;
    }
    RemoveOutputs(root, OutputsOf(i.Command.Command));
    const Result r = RunIn(root, i.Command.Command);
    ASSERT_EQ(r.Code, 0) << where << "\n" << r.Err;
    const std::string drawn = root + "/" + i.Png;
    const std::string committed = std::string(URBANLENS_SOURCE_DIR) + "/" + i.Path;
    ASSERT_TRUE(Exists(committed)) << where << ": the image is not in the tree";
    if (RunsCli(i.Command))
    {
      EXPECT_TRUE(Slurp(drawn) == Slurp(committed))
        << where << ": " << drawn << " differs from the committed image";
      continue;
    }
    vtkNew<vtkPNGReader> a, b;
    a->SetFileName(drawn.c_str());
    b->SetFileName(committed.c_str());
    a->Update();
    b->Update();
    int da[3], db[3];
    a->GetOutput()->GetDimensions(da);
    b->GetOutput()->GetDimensions(db);
    ASSERT_TRUE(da[0] == db[0] && da[1] == db[1])
      << where << ": " << da[0] << " x " << da[1] << " drawn, " << db[0] << " x " << db[1]
      << " committed";
    vtkNew<vtkImageDifference> diff;
    diff->SetInputConnection(a->GetOutputPort());
    diff->SetImageConnection(b->GetOutputPort());
    diff->Update();
    // vtkTesting's default threshold for a regression image.
    EXPECT_LE(diff->GetThresholdedError(), 10.0)
      << where << ": " << drawn << " differs from the committed image";
  }
}
}

TEST(DocumentedExamples, ReadmeRunsAsWritten)
{
  // A floor, so that an extractor that finds nothing cannot pass.
  EXPECT_GE(RunExamplesOf("README.md", "docs-readme"), 12);
}

TEST(DocumentedExamples, CliReferenceRunsAsWritten)
{
  EXPECT_GE(RunExamplesOf("Documentation/cli.md", "docs-cli"), 1);
}

TEST(DocumentedImages, EachIsWhatTheCommandBesideItDraws)
{
  std::vector<std::string> docs = { "README.md" };
  DIR* d = ::opendir(URBANLENS_SOURCE_DIR "/Documentation");
  ASSERT_NE(d, nullptr);
  while (dirent* entry = ::readdir(d))
    if (EndsWith(entry->d_name, ".md"))
      docs.push_back(std::string("Documentation/") + entry->d_name);
  ::closedir(d);
  std::size_t images = 0;
  for (const std::string& doc : docs)
  {
    images += ImagesOf(doc).size();
    CheckImagesOf(doc);
  }
  // A floor, so that an extractor that finds no image cannot pass.
  EXPECT_GE(images, 4u);
}
