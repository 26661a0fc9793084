// SPDX-License-Identifier: BSD-3-Clause
// The reader's rows: vtkCityGMLBuildingReader against VTK's vtkCityGMLReader,
// each measurement in a fresh process of this program (`urbanlens
// bench-read`), so that first-use costs and the peak memory are the read's.
#ifndef BenchReader_h
#define BenchReader_h

#include "BenchRows.h"

#include <functional>
#include <string>
#include <vector>

namespace urbanlens
{
namespace bench
{
/**
 * The rows of ReaderFiles() that `wanted`, `repeat` fresh processes each,
 * and unless `quick` the >= 200 MB replicated file (BigFileRow), one cold
 * read each; `self` is this program.
 */
void BenchReaders(const std::string& dataDir, const std::string& self, int repeat, bool quick,
  const std::function<bool(const std::string&)>& wanted, std::vector<ReaderRow>& rows, int& bigRow);

}
}

#endif
