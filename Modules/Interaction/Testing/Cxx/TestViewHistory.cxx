// SPDX-License-Identifier: BSD-3-Clause
// vtkViewHistory: browser semantics on poses told apart by their x.
#include "vtkViewHistory.h"

#include "vtkNew.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace
{
vtkViewHistory::Pose At(double x)
{
  vtkViewHistory::Pose p;
  p.Position = { { x, -10, 2 } };
  p.FocalPoint = { { x, 0, 2 } };
  return p;
}
}

TEST(ViewHistory, BackForwardAndANewStepDropsTheForwardEntries)
{
  vtkNew<vtkViewHistory> h;
  vtkViewHistory::Pose p = At(-1);
  EXPECT_FALSE(h->CanGoBack());
  EXPECT_FALSE(h->Back(p));
  EXPECT_EQ(p.Position[0], -1) << "untouched at the end";
  for (double x : { 0.0, 1.0, 2.0 })
    EXPECT_TRUE(h->Push(At(x)));
  EXPECT_FALSE(h->Push(At(2.0 + 1e-4))) << "the same view again is no step";
  vtkViewHistory::Pose tilted = At(2.0);
  tilted.ViewUp = { { 0, 0.3, 1 } }; // not orthogonal to the view: the same picture
  EXPECT_FALSE(h->Push(tilted)) << "a view-up along the view direction changes nothing";
  EXPECT_EQ(h->GetNumberOfEntries(), 3);
  ASSERT_TRUE(h->Back(p));
  EXPECT_EQ(p.Position[0], 1);
  ASSERT_TRUE(h->Back(p));
  EXPECT_EQ(p.Position[0], 0);
  EXPECT_FALSE(h->Back(p));
  EXPECT_TRUE(h->CanGoForward());
  ASSERT_TRUE(h->Forward(p));
  EXPECT_EQ(p.Position[0], 1);
  // A new navigation from the middle: 2 is gone, 5 is the end.
  EXPECT_TRUE(h->Push(At(5)));
  EXPECT_FALSE(h->CanGoForward());
  EXPECT_EQ(h->GetNumberOfEntries(), 3);
  ASSERT_TRUE(h->Back(p));
  EXPECT_EQ(p.Position[0], 1);
  ASSERT_TRUE(h->Forward(p));
  EXPECT_EQ(p.Position[0], 5);
  EXPECT_FALSE(h->Forward(p));
  h->Clear();
  EXPECT_EQ(h->GetCurrentIndex(), -1);
  EXPECT_FALSE(h->CanGoBack());
}

TEST(ViewHistory, OldestEntriesGoFirstAndSettingsArePrinted)
{
  vtkNew<vtkViewHistory> h;
  h->SetMaximumSize(1);
  EXPECT_EQ(h->GetMaximumSize(), 2) << "clamped: one entry has no back";
  h->SetMaximumSize(3);
  for (int x = 0; x < 10; ++x)
    h->Push(At(x));
  EXPECT_EQ(h->GetNumberOfEntries(), 3);
  vtkViewHistory::Pose p;
  ASSERT_TRUE(h->Back(p));
  ASSERT_TRUE(h->Back(p));
  EXPECT_EQ(p.Position[0], 7);
  EXPECT_FALSE(h->Back(p));
  h->SetTolerance(0.5);
  std::ostringstream os;
  h->Print(os);
  for (const char* s :
    { "MaximumSize: 3", "Tolerance: 0.5", "NumberOfEntries: 3", "CurrentIndex: 0" })
    EXPECT_NE(os.str().find(s), std::string::npos) << s;
}
