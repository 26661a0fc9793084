// SPDX-License-Identifier: BSD-3-Clause
// vtkUrbanLensMessages::MessageOf: what a user is shown of VTK's error and
// warning texts, against texts as vtkErrorMacro / vtkWarningMacro make them
// and as a writer of this module sends them.
#include "vtkUrbanLensMessages.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkGBufferEXRWriter.h"
#include "vtkImageData.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

#include <string>

TEST(Messages, TheHeaderAndTrailingSpaceGo)
{
  EXPECT_EQ(vtkUrbanLensMessages::MessageOf(
              "ERROR: In /src/vtkX.cxx, line 12\nvtkX (0x55d5c8): a.gml: line 3: bad\n\n"),
    "a.gml: line 3: bad");
  EXPECT_EQ(vtkUrbanLensMessages::MessageOf(
              "Warning: In /src/vtkX.cxx, line 7\nvtkX (0x1): 2 polygon(s) left out \n"),
    "2 polygon(s) left out");
}

TEST(Messages, AMessageKeepsItsOwnParentheses)
{
  // Only the object's "CLASS (ADDRESS): " ends the header.
  EXPECT_EQ(vtkUrbanLensMessages::MessageOf(
              "ERROR: In f.cxx, line 1\nvtkX (0x2): wall (id w1): no ring (outer): skipped"),
    "wall (id w1): no ring (outer): skipped");
}

TEST(Messages, TextWithoutAHeaderStaysAsItIs)
{
  EXPECT_EQ(vtkUrbanLensMessages::MessageOf("plain (text): kept\n"), "plain (text): kept");
  EXPECT_EQ(vtkUrbanLensMessages::MessageOf("ERROR without a second line (x): y"),
    "ERROR without a second line (x): y");
  EXPECT_EQ(vtkUrbanLensMessages::MessageOf(nullptr), "");
  EXPECT_EQ(vtkUrbanLensMessages::MessageOf(""), "");
}

TEST(Messages, ARealErrorEventComesBackAsItsMessage)
{
  // vtkErrorMacro's own text: a writer of this module without a file name.
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 2, 1);
  vtkNew<vtkGBufferEXRWriter> writer;
  writer->SetInputData(image);
  std::string raw, seen;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(&raw);
  callback->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
    *static_cast<std::string*>(client) = static_cast<const char*>(data);
  });
  writer->AddObserver(vtkCommand::ErrorEvent, callback);
  writer->Write();
  ASSERT_NE(raw.find("vtkGBufferEXRWriter ("), std::string::npos) << raw;
  EXPECT_EQ(vtkUrbanLensMessages::MessageOf(raw.c_str()), "no FileName set") << raw;
}
