// SPDX-License-Identifier: BSD-3-Clause
// vtkUrbanLensOutputWindow: what no observer catches becomes one line
// "PROGRAM: KIND: MESSAGE" on stderr, with nothing of VTK's header (source
// position, object address) and no logger colour codes.
#include "vtkUrbanLensOutputWindow.h"

#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkOutputWindow.h"

#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>

namespace
{
// What std::cerr receives while `emit` runs.
template<typename F>
std::string CerrOf(F emit)
{
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  emit();
  std::cerr.rdbuf(old);
  return captured.str();
}
}

TEST(UrbanLensOutputWindow, InstalledItPrintsOneCleanLinePerMessage)
{
  vtkUrbanLensOutputWindow::Install("prog");
  ASSERT_TRUE(vtkUrbanLensOutputWindow::SafeDownCast(vtkOutputWindow::GetInstance()));
  vtkNew<vtkObject> object; // no observer: its messages go to the output window
  EXPECT_EQ(CerrOf([&]() { vtkErrorWithObjectMacro(object, << "a.gml:3: no walls"); }),
    "prog: error: a.gml:3: no walls\n");
  EXPECT_EQ(CerrOf([&]() { vtkWarningWithObjectMacro(object, << "a.gml: 2 rings unclosed"); }),
    "prog: warning: a.gml: 2 rings unclosed\n");
  EXPECT_EQ(CerrOf([]() { vtkGenericWarningMacro(<< "generic"); }), "prog: warning: generic\n");
  EXPECT_EQ(CerrOf([]() { vtkOutputWindowDisplayText("plain text\nsecond line"); }),
    "prog: vtk: plain text\n");
  // The executive's dump after an algorithm's error repeats that error.
  EXPECT_EQ(CerrOf([&]() {
    vtkErrorWithObjectMacro(object, << "Algorithm vtkX(0x1) returned failure for request: ...");
  }),
    "");
}

TEST(UrbanLensOutputWindow, LineForTakesVtksHeaderOff)
{
  EXPECT_EQ(vtkUrbanLensOutputWindow::LineFor("UrbanLens", "warning",
              "Warning: In /src/x.cxx, line 12\nvtkX (0x55aa): f.gml: odd\n\n"),
    "UrbanLens: warning: f.gml: odd");
  EXPECT_EQ(vtkUrbanLensOutputWindow::LineFor("UrbanLens", "error", nullptr), "");
}

TEST(UrbanLensOutputWindow, PrintSelfNamesTheProgram)
{
  vtkNew<vtkUrbanLensOutputWindow> window;
  window->SetProgramName("UrbanLens");
  std::ostringstream os;
  window->Print(os);
  EXPECT_NE(os.str().find("ProgramName: UrbanLens"), std::string::npos);
}
