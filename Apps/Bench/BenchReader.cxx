// SPDX-License-Identifier: BSD-3-Clause
#include "BenchReader.h"

#include "Bench.h"
#include "BenchModels.h"
#include "BenchProbes.h"
#include "BenchmarkStatistics.h"
#include "Commands.h"

#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLReader.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cstdio>
#include <iostream>
#include <sstream>
#include <sys/stat.h>

namespace urbanlens
{
namespace bench
{
namespace
{
using Clock = urbanlens::BenchClock;
using urbanlens::Median;
using urbanlens::Ms;

ReadResult ReadInChild(
  const std::string& self, const std::string& which, const std::string& file, bool once = false)
{
  std::vector<std::string> argv = { self, "bench-read", which, file };
  if (once)
    argv.emplace_back("once");
  const ChildRun run = RunChild(self, argv);
  ReadResult r;
  r.Ok = run.Ok;
  std::istringstream in(run.Out);
  in >> r.Ms >> r.WarmMs >> r.PeakKB;
  return r;
}

bool ReadOnce(const std::string& which, const std::string& file)
{
  if (which == "urbanlens")
  {
    vtkNew<vtkCityGMLBuildingReader> r;
    r->SetFileName(file.c_str());
    r->Update();
    return r->GetOutput()->GetNumberOfCells() > 0;
  }
  vtkNew<vtkCityGMLReader> r;
  r->SetFileName(file.c_str());
  r->SetLOD(2);
  r->Update();
  return r->GetOutput()->GetNumberOfCells() > 0; // VTK's reader knows no CityGML 3.0
}
}

void BenchReaders(const std::string& dataDir, const std::string& self, int repeat, bool quick,
  const std::function<bool(const std::string&)>& wanted, std::vector<ReaderRow>& readers,
  int& bigReaderRow)
{
  const std::string data = dataDir + "/";
  for (const char* f : ReaderFiles())
  {
    if (!wanted(f))
      continue;
    std::cerr << "urbanlens bench: reading " << f << "\n";
    struct stat st;
    ::stat((data + f).c_str(), &st);
    ReaderRow r{ f, st.st_size / 1.0e6, {}, {} };
    std::vector<double> a, b, aw, bw;
    for (int i = 0; i < repeat; ++i)
    {
      r.Ours = ReadInChild(self, "urbanlens", data + f);
      r.Vtk = ReadInChild(self, "vtk", data + f);
      a.push_back(r.Ours.Ms);
      b.push_back(r.Vtk.Ms);
      aw.push_back(r.Ours.WarmMs);
      bw.push_back(r.Vtk.WarmMs);
    }
    r.Ours.Ms = Median(a);
    r.Vtk.Ms = Median(b);
    r.Ours.WarmMs = Median(aw);
    r.Vtk.WarmMs = Median(bw);
    readers.push_back(r);
  }

  // The big-file row: the Berlin district replicated (unique ids) to over
  // 200 MB in a temporary file; one cold read each, in fresh processes.
  if (!quick && wanted(BigFileRow))
  {
    const std::string big = BigReplicatedFile(data + "berlin_open_data_sample_data.citygml", 200e6);
    if (!big.empty())
    {
      std::cerr << "urbanlens bench: reading " << big << "\n";
      struct stat st;
      ::stat(big.c_str(), &st);
      ReaderRow r{ "berlin x" + std::to_string(static_cast<long long>(st.st_size / 932125)) +
          " (replicated, unique ids; cold reads)",
        st.st_size / 1.0e6, {}, {} };
      r.Ours = ReadInChild(self, "urbanlens", big, true);
      r.Vtk = ReadInChild(self, "vtk", big, true);
      readers.push_back(r);
      bigReaderRow = static_cast<int>(readers.size()) - 1;
      std::remove(big.c_str());
    }
  }
}

// Prints "cold_ms warm_ms peak_kB": the first read in this process, the
// median of 5 more ("once": none, the cold read again) and the growth of the
// resident set's high-water mark over the first read (reset before it).
int RunBenchRead(const std::vector<std::string>& args)
{
  if (args.size() < 2 || args.size() > 3 || (args[0] != "urbanlens" && args[0] != "vtk") ||
    (args.size() == 3 && args[2] != "once"))
    return ExitUsage;
  const bool once = args.size() == 3;
  ResetPeakRss();
  const long before = StatusKB("VmRSS:");
  auto t0 = Clock::now();
  if (!ReadOnce(args[0], args[1]))
    return ExitBadInput;
  const double cold = Ms(t0, Clock::now());
  const long peak = StatusKB("VmHWM:") - before;
  std::vector<double> warm;
  for (int i = 0; i < (once ? 0 : 5); ++i)
  {
    auto t1 = Clock::now();
    ReadOnce(args[0], args[1]);
    warm.push_back(Ms(t1, Clock::now()));
  }
  if (once)
    warm.push_back(cold);
  std::cout << cold << " " << Median(warm) << " " << peak << "\n";
  return ExitOk;
}
}
}
