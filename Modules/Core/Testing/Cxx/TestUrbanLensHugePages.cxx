// SPDX-License-Identifier: BSD-3-Clause
// vtkUrbanLensHugePages: the memory it gives VTK arrays is theirs, usable
// and freed with them; and where the kernel's transparent huge pages are
// on for advised memory, the kernel's own account (/proc/self/smaps) shows
// huge pages in it once touched.
#include "vtkUrbanLensHugePages.h"

#include "UrbanLensSanitizers.h"

#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkSOADataArrayTemplate.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

TEST(HugePages, BigArraysGetAlignedMemoryTheyOwn)
{
  vtkNew<vtkFloatArray> a;
  a->SetNumberOfComponents(3);
  const vtkIdType tuples = 3 << 20; // 36 MB
  ASSERT_TRUE(vtkUrbanLensHugePages::AllocateTuples(a, tuples));
  EXPECT_EQ(a->GetNumberOfTuples(), tuples);
  EXPECT_EQ(a->GetNumberOfComponents(), 3);
  EXPECT_EQ(
    reinterpret_cast<std::uintptr_t>(a->GetPointer(0)) % vtkUrbanLensHugePages::PageSize, 0u);
  for (vtkIdType i = 0; i < tuples; ++i)
    a->SetTypedTuple(i, std::vector<float>{ float(i), 1, 2 }.data());
  EXPECT_EQ(a->GetComponent(tuples - 1, 0), float(tuples - 1));
  // Resizing keeps the values (VTK reallocates the memory it was given).
  a->Resize(tuples + 10);
  EXPECT_EQ(a->GetComponent(tuples - 1, 0), float(tuples - 1));
}

TEST(HugePages, SmallArraysAndEveryPlainType)
{
  vtkNew<vtkUnsignedCharArray> small;
  small->SetNumberOfComponents(4);
  ASSERT_TRUE(vtkUrbanLensHugePages::AllocateTuples(small, 10));
  EXPECT_EQ(small->GetNumberOfValues(), 40);
  std::memset(small->GetPointer(0), 7, 40);
  vtkNew<vtkIntArray> ids;
  ASSERT_TRUE(vtkUrbanLensHugePages::AllocateTuples(ids, 1 << 20));
  ids->SetValue((1 << 20) - 1, -1);
  EXPECT_EQ(ids->GetValue((1 << 20) - 1), -1);
  vtkNew<vtkIntArray> none;
  EXPECT_TRUE(vtkUrbanLensHugePages::AllocateTuples(none, 0));
  EXPECT_EQ(none->GetNumberOfTuples(), 0);
}

TEST(HugePages, ArraysThatDoNotOwnPlainMemoryAreLeftAsTheyWere)
{
  vtkNew<vtkSOADataArrayTemplate<float>> soa;
  soa->SetNumberOfComponents(3);
  soa->SetNumberOfTuples(5);
  EXPECT_FALSE(vtkUrbanLensHugePages::AllocateTuples(soa, 1 << 20));
  EXPECT_EQ(soa->GetNumberOfTuples(), 5);
  EXPECT_FALSE(vtkUrbanLensHugePages::AllocateTuples(nullptr, 10));
  vtkNew<vtkFloatArray> a;
  EXPECT_FALSE(vtkUrbanLensHugePages::AllocateTuples(a, -1));
}

TEST(HugePages, TheKernelBacksTouchedMemoryWithHugePages)
{
  const std::string thp = vtkUrbanLensHugePages::KernelSetting();
  if (thp != "madvise" && thp != "always")
    GTEST_SKIP() << "transparent huge pages are '" << thp << "' here: no huge page to see";
  constexpr std::size_t bytes = 64 << 20;
  char* p = static_cast<char*>(vtkUrbanLensHugePages::Allocate(bytes));
  ASSERT_NE(p, nullptr);
  // Advised: the kernel may give it huge pages (its setting, certain) ...
  EXPECT_TRUE(vtkUrbanLensHugePages::HugePagesAllowedAt(p));
  std::memset(p, 1, bytes);
  const long kb = vtkUrbanLensHugePages::HugeKilobytesAt(p);
  std::free(p);
  // ... and does (what it got): it may fall short of huge pages when memory
  // is fragmented, but not of every one of 32.
  EXPECT_GT(kb, 0) << "no huge page in the advised 64 MB block";
}

// Plain malloc gets huge pages only where the kernel gives them to all, or
// glibc was told to advise (the launchers' glibc.malloc.hugetlb=1): this
// test runs without the launcher, so a "madvise" kernel gives none.
TEST(HugePages, MallocGetsHugePagesOnlyWhereAdvised)
{
  const std::string thp = vtkUrbanLensHugePages::KernelSetting();
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const bool told = tunables && std::strstr(tunables, "glibc.malloc.hugetlb=1");
#if URBANLENS_UNDER_ASAN
  // The sanitizer's allocator maps its own memory: glibc's tunable is not its.
  const bool expected = thp == "always";
#else
  const bool expected = thp == "always" || (thp == "madvise" && told);
#endif
  EXPECT_EQ(vtkUrbanLensHugePages::MallocGivesHugePages(), expected) << "kernel: " << thp;
  // The account itself: an address in no mapping has none.
  EXPECT_EQ(vtkUrbanLensHugePages::HugeKilobytesAt(nullptr), -1);
}
