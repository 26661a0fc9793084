// SPDX-License-Identifier: BSD-3-Clause
// vtkUrbanLensFileSet: staged files appear only on Commit(), all together;
// a failure mid-set, a discard or a destruction without commit leaves no
// temporary and no new file; temporaries are named "<target>.part<pid>...",
// the scheme the CLI's signal handler removes.
#include "vtkUrbanLensFileSet.h"

#include "vtkNew.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace
{
// A fresh, empty folder for one test.
std::string Folder(const std::string& name)
{
  const std::string dir =
    std::string(URBANLENS_TEMP_DIR) + "/fileset_" + std::to_string(::getpid()) + "_" + name;
  std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
  return dir;
}

// The folder's entries, "." and ".." left out.
std::vector<std::string> Entries(const std::string& dir)
{
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str()))
  {
    while (dirent* e = ::readdir(d))
      if (std::string(e->d_name) != "." && std::string(e->d_name) != "..")
        names.push_back(e->d_name);
    ::closedir(d);
  }
  return names;
}

std::string Slurp(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool Exists(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

void Put(const std::string& file, const std::string& text)
{
  std::ofstream(file, std::ios::binary) << text;
}

// Stages three files a.txt, b.png, c.exr in `dir` and writes their temporaries.
void StageThree(vtkUrbanLensFileSet* set, const std::string& dir)
{
  ASSERT_TRUE(set->StageText(dir + "/a.txt", "A")) << set->GetErrorMessage();
  const std::string b = set->Stage(dir + "/b.png", ".png");
  ASSERT_FALSE(b.empty()) << set->GetErrorMessage();
  Put(b, "B");
  const std::string c = set->Stage(dir + "/c.exr");
  ASSERT_FALSE(c.empty()) << set->GetErrorMessage();
  Put(c, "C");
}
}

TEST(UrbanLensFileSet, TemporariesAreNamedPartPidBesideTheTarget)
{
  const std::string marker = ".part" + std::to_string(::getpid());
  EXPECT_EQ(vtkUrbanLensFileSet::GetTemporaryMarker(), marker);
  vtkNew<vtkUrbanLensFileSet> set;
  EXPECT_EQ(set->Stage("/x/y.png", ".png"), "/x/y.png" + marker + ".png");
  EXPECT_EQ(set->Stage("/x/index.json"), "/x/index.json" + marker);
  EXPECT_EQ(set->GetNumberOfStaged(), 2);
  std::ostringstream printed;
  set->Print(printed);
  EXPECT_NE(printed.str().find("/x/y.png" + marker + ".png -> /x/y.png"), std::string::npos)
    << printed.str();
  EXPECT_NE(printed.str().find("NumberOfStaged: 2"), std::string::npos) << printed.str();
}

TEST(UrbanLensFileSet, ASetOfThreeAppearsOnlyOnCommit)
{
  const std::string dir = Folder("three");
  vtkNew<vtkUrbanLensFileSet> set;
  StageThree(set, dir);
  // Before the commit: only temporaries, none of the targets.
  for (const char* name : { "a.txt", "b.png", "c.exr" })
    EXPECT_FALSE(Exists(dir + "/" + name)) << name;
  EXPECT_EQ(Entries(dir).size(), 3u);
  ASSERT_TRUE(set->Commit()) << set->GetErrorMessage();
  EXPECT_EQ(set->GetNumberOfMoved(), 3);
  EXPECT_EQ(set->GetNumberOfStaged(), 0);
  EXPECT_EQ(Slurp(dir + "/a.txt"), "A");
  EXPECT_EQ(Slurp(dir + "/b.png"), "B");
  EXPECT_EQ(Slurp(dir + "/c.exr"), "C");
  EXPECT_EQ(Entries(dir).size(), 3u); // no temporary left
}

TEST(UrbanLensFileSet, AFolderAsTargetIsRefusedWhenStaged)
{
  const std::string dir = Folder("refused");
  ASSERT_EQ(::mkdir((dir + "/c.exr").c_str(), 0755), 0);
  {
    vtkNew<vtkUrbanLensFileSet> set;
    ASSERT_TRUE(set->StageText(dir + "/a.txt", "A"));
    ASSERT_FALSE(set->Stage(dir + "/b.png").empty());
    Put(dir + "/b.png" + vtkUrbanLensFileSet::GetTemporaryMarker(), "B");
    EXPECT_TRUE(set->Stage(dir + "/c.exr").empty());
    EXPECT_EQ(set->GetErrorMessage(), dir + "/c.exr: cannot write: Is a directory");
    EXPECT_EQ(set->GetNumberOfStaged(), 2); // the caller decides: here it gives up
  }
  // The set was dropped uncommitted: only the folder that was there.
  EXPECT_EQ(Entries(dir), std::vector<std::string>{ "c.exr" });
}

TEST(UrbanLensFileSet, AFailureMidCommitLeavesNoTemporaryAndNoNewFile)
{
  const std::string dir = Folder("midset");
  Put(dir + "/a.txt", "old A");
  vtkNew<vtkUrbanLensFileSet> set;
  StageThree(set, dir);
  // The 3rd name taken by a non-empty folder after staging: no file can replace it.
  ASSERT_EQ(::mkdir((dir + "/c.exr").c_str(), 0755), 0);
  Put(dir + "/c.exr/keep", "");
  EXPECT_FALSE(set->Commit());
  EXPECT_EQ(set->GetErrorMessage(), dir + "/c.exr: cannot write: Is a directory");
  EXPECT_EQ(set->GetNumberOfMoved(), 0);
  EXPECT_EQ(set->GetNumberOfStaged(), 0);
  for (const std::string& e : Entries(dir))
    EXPECT_EQ(e.find(".part"), std::string::npos) << "left behind: " << e;
  EXPECT_EQ(Slurp(dir + "/a.txt"), "old A");
  EXPECT_FALSE(Exists(dir + "/b.png"));
  EXPECT_TRUE(Exists(dir + "/c.exr/keep"));
}

TEST(UrbanLensFileSet, AFailingRenameRemovesWhatHasNotMoved)
{
  const std::string dir = Folder("rename");
  vtkNew<vtkUrbanLensFileSet> set;
  StageThree(set, dir);
  // The 2nd's temporary gone (as if another process took it): its rename fails.
  ASSERT_EQ(
    std::remove((dir + "/b.png" + vtkUrbanLensFileSet::GetTemporaryMarker() + ".png").c_str()), 0);
  EXPECT_FALSE(set->Commit());
  EXPECT_EQ(set->GetErrorMessage(), dir + "/b.png: cannot write: No such file or directory");
  EXPECT_EQ(set->GetNumberOfMoved(), 1);
  EXPECT_EQ(set->GetNumberOfStaged(), 0);
  EXPECT_EQ(
    Entries(dir), std::vector<std::string>{ "a.txt" }); // moved first; the 3rd's temporary removed
}

TEST(UrbanLensFileSet, AFailedWriteOfTheThirdLeavesNothing)
{
  // The 3rd file cannot be written: its folder is missing (and, where the
  // test is not root, read-only); the caller drops the set.
  const std::string dir = Folder("unwritable"), locked = dir + "/locked";
  ASSERT_EQ(::mkdir(locked.c_str(), 0555), 0);
  std::vector<std::string> places{ dir + "/missing/c.txt" };
  if (::geteuid() != 0) // root writes into read-only folders
    places.push_back(locked + "/c.txt");
  for (const std::string& c : places)
  {
    {
      vtkNew<vtkUrbanLensFileSet> set;
      ASSERT_TRUE(set->StageText(dir + "/a.txt", "A"));
      ASSERT_TRUE(set->StageText(dir + "/b.txt", "B"));
      EXPECT_FALSE(set->StageText(c, "C"));
      EXPECT_EQ(set->GetErrorMessage().rfind(c + ": cannot write: ", 0), 0u)
        << set->GetErrorMessage();
      EXPECT_EQ(set->GetNumberOfStaged(), 2);
    }
    EXPECT_EQ(Entries(dir), std::vector<std::string>{ "locked" }) << c;
    EXPECT_TRUE(Entries(locked).empty()) << c;
  }
  ::chmod(locked.c_str(), 0755);
}

TEST(UrbanLensFileSet, DestructionWithoutCommitLeavesNothing)
{
  const std::string dir = Folder("dropped");
  Put(dir + "/b.png", "old B");
  {
    vtkNew<vtkUrbanLensFileSet> set;
    StageThree(set, dir);
    EXPECT_EQ(Entries(dir).size(), 4u);
  }
  EXPECT_EQ(Entries(dir), std::vector<std::string>{ "b.png" });
  EXPECT_EQ(Slurp(dir + "/b.png"), "old B");
}

TEST(UrbanLensFileSet, SingleFilesAreWrittenWholeOrNotAtAll)
{
  const std::string dir = Folder("single");
  std::string error;
  ASSERT_TRUE(vtkUrbanLensFileSet::WriteText(dir + "/t.json", "{}", error)) << error;
  EXPECT_EQ(Slurp(dir + "/t.json"), "{}");
  Put(dir + "/w.bin", "old");
  // A writer that fails after writing part of the file: the old one stays.
  EXPECT_FALSE(vtkUrbanLensFileSet::WriteFile(
    dir + "/w.bin", ".bin",
    [&](const std::string& temporary, std::string& e) {
      EXPECT_EQ(temporary, dir + "/w.bin" + vtkUrbanLensFileSet::GetTemporaryMarker() + ".bin");
      Put(temporary, "half");
      e = "disk full";
      return false;
    },
    error));
  EXPECT_EQ(error, "disk full");
  EXPECT_EQ(Slurp(dir + "/w.bin"), "old");
  // One that throws (as OpenEXR does): its message, then the exception's.
  EXPECT_FALSE(vtkUrbanLensFileSet::WriteFile(
    dir + "/w.bin", "",
    [&](const std::string& temporary, std::string& e) -> bool {
      e = dir + "/w.bin: cannot write OpenEXR: ";
      Put(temporary, "half");
      throw std::runtime_error("no space");
    },
    error));
  EXPECT_EQ(error, dir + "/w.bin: cannot write OpenEXR: no space");
  EXPECT_EQ(Slurp(dir + "/w.bin"), "old");
  ASSERT_EQ(::mkdir((dir + "/d").c_str(), 0755), 0);
  EXPECT_FALSE(vtkUrbanLensFileSet::WriteText(dir + "/d", "x", error));
  EXPECT_EQ(error, dir + "/d: cannot write: Is a directory");
  EXPECT_EQ(Entries(dir).size(), 3u);
}
