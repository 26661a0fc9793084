// SPDX-License-Identifier: BSD-3-Clause
// The big-ring rows of `urbanlens bench` (issue 26): a real building with
// one wall ring grown to 10 k, 100 k and 1 M points, read, triangulated and
// cut into façades, to show how each stage grows with the ring; ear
// clipping, the way before, on the smallest ring; `info` end to end on the
// reported 200 000-point ring.
#ifndef BenchRings_h
#define BenchRings_h

#include <functional>
#include <ostream>
#include <string>
#include <vector>

class JsonWriter;

struct RingBenchRow
{
  std::string Kind; // "on its edges" or "bent"
  long long Points = 0, Distinct = 0, Triangles = 0, Facades = 0;
  double Read = 0, Triangulate = 0, FacadesMs = 0, Total = 0;
  // Ear clipping instead (measured on the smallest rings only; NaN else).
  double EarTriangulate = -1, EarFacades = -1;
};

struct RingBench
{
  std::vector<RingBenchRow> Rows;
  double InfoMs = -1; // `urbanlens info` of the 200 000-point ring, a fresh process
};

/** Measures the rows into `scratch`; false (with a message printed) when the data is missing. */
bool BenchRings(const std::string& dataDir, const std::string& scratch, const std::string& self,
  int repeat, bool quick, const std::function<bool(const std::string&)>& wanted, RingBench& out);

void RingBenchMarkdown(std::ostream& md, const RingBench& bench);
void RingBenchJson(JsonWriter& w, const RingBench& bench);

#endif
