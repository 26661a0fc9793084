// SPDX-License-Identifier: BSD-3-Clause
// The big-ring rows of `urbanlens bench` (issue 26): a real building with
// one wall ring grown to 10 k, 100 k and 1 M points, read, triangulated and
// cut into façades, to show how each stage grows with the ring; ear
// clipping, the way before, on the smallest ring; `info` end to end on the
// reported 200 000-point ring.
#ifndef BenchRings_h
#define BenchRings_h

#include "BenchRows.h"

#include <functional>
#include <string>

namespace urbanlens
{
namespace bench
{
/** Measures the rows into `scratch`; false (with a message printed) when the data is missing. */
bool BenchRings(const std::string& dataDir, const std::string& scratch, const std::string& self,
  int repeat, bool quick, const std::function<bool(const std::string&)>& wanted, RingBench& out);
}
}

#endif
