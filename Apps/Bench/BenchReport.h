// SPDX-License-Identifier: BSD-3-Clause
// The bench's report: the Markdown tables (Documentation/benchmarks.md is
// one) and the same rows as JSON, each row's keys written in one place.
#ifndef BenchReport_h
#define BenchReport_h

#include "BenchRows.h"

#include <json/json.h>

#include <ostream>
#include <string>

namespace urbanlens
{
namespace bench
{
/** The whole Markdown document of a run: header, every table, the goals. */
std::string Markdown(const Results& results);

/** The city view's and the rings' sections of the document (BenchMarkdownCity.cxx). */
void CityMarkdown(std::ostream& md, const Results& results);
void RingMarkdown(std::ostream& md, const RingBench& rings);

/** Every row as one JSON object, in an array: city, weights, rings, panorama, batch. */
Json::Value JsonRows(const Results& results);

/** JsonRows() as compact text, one line and its newline. */
std::string JsonText(const Results& results);
}
}

#endif
