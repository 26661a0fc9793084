// SPDX-License-Identifier: BSD-3-Clause
#include "BenchRings.h"

#include "BenchModels.h"
#include "BenchProbes.h"
#include "BenchmarkStatistics.h"
#include "UrbanLensDenseRing.h"

#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkFacadeExtractor.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace urbanlens
{
namespace bench
{
namespace
{
using Clock = urbanlens::BenchClock;
using urbanlens::Ms;

// One pass of the three stages, each filter fresh, as `info` and
// `panorama` run them.
void Stages(const std::string& file, vtkIdType large, RingBenchRow& row, double& read,
  double& triangulate, double& facades)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(file.c_str());
  auto t0 = Clock::now();
  reader->Update();
  auto t1 = Clock::now();
  vtkNew<vtkCityGMLTriangulator> triangulator;
  triangulator->SetInputData(reader->GetOutput());
  triangulator->SetLargePolygonPoints(large);
  triangulator->Update();
  auto t2 = Clock::now();
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputData(reader->GetOutput());
  extractor->SetLargePolygonPoints(large);
  extractor->Update();
  auto t3 = Clock::now();
  read = Ms(t0, t1);
  triangulate = Ms(t1, t2);
  facades = Ms(t2, t3);
  row.Triangles = triangulator->GetOutput()->GetNumberOfCells();
  row.Facades = extractor->GetFacadeTable()->GetNumberOfRows();
}
}

bool BenchRings(const std::string& dataDir, const std::string& scratch, const std::string& self,
  int repeat, bool quick, const std::function<bool(const std::string&)>& wanted, RingBench& out)
{
  if (!wanted(RingRow))
    return true;
  const std::string source = dataDir + "/CityGML_v2.gml";
  std::ifstream in(source, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in)
  {
    std::cerr << "urbanlens: error: cannot read " << source << "\n";
    return false;
  }
  const std::vector<long long> sizes = quick ? std::vector<long long>{ 10000, 100000 }
                                             : std::vector<long long>{ 10000, 100000, 1000000 };
  for (double bulge : { 0.0, 0.5 })
    for (long long points : sizes)
    {
      urbanlens_dense::Options options;
      options.Points = static_cast<std::size_t>(points);
      options.Bulge = bulge;
      const urbanlens_dense::Result dense = urbanlens_dense::Densify(text.str(), options);
      if (!dense.Error.empty())
      {
        std::cerr << "urbanlens: error: " << source << ": " << dense.Error << "\n";
        return false;
      }
      const std::string file = scratch + "/ring.gml";
      std::ofstream(file, std::ios::binary) << dense.Text;
      RingBenchRow row;
      row.Kind = bulge == 0 ? "on its edges" : "bent 0.5 m out of its plane";
      row.Points = points;
      row.Distinct = static_cast<long long>(dense.Distinct);
      std::cerr << "urbanlens bench: ring of " << points << " points, " << row.Kind << "\n";
      // Fewer repetitions where one takes seconds.
      const int runs = points >= 1000000 ? std::min(repeat, 3) : repeat;
      std::vector<double> read, tri, fac;
      double r, t, f;
      Stages(file, 1000, row, r, t, f); // warm-up
      for (int i = 0; i < runs; ++i)
      {
        Stages(file, 1000, row, r, t, f);
        read.push_back(r);
        tri.push_back(t);
        fac.push_back(f);
      }
      row.Read = urbanlens::Median(read);
      row.Triangulate = urbanlens::Median(tri);
      row.FacadesMs = urbanlens::Median(fac);
      row.Total = row.Read + row.Triangulate + row.FacadesMs;
      if (points == sizes.front())
      {
        // Ear clipping (quadratic) on the smallest ring only: at 100 k points
        // it takes minutes.
        RingBenchRow ears = row;
        Stages(file, VTK_ID_MAX, ears, r, t, f);
        row.EarTriangulate = t;
        row.EarFacades = f;
      }
      out.Rows.push_back(row);
    }
  // The reported case: `urbanlens info` of the bent 200 000-point ring, the
  // whole command in a fresh process.
  urbanlens_dense::Options reported;
  reported.Bulge = 0.5;
  const std::string file = scratch + "/ring200k.gml";
  std::ofstream(file, std::ios::binary) << urbanlens_dense::Densify(text.str(), reported).Text;
  // A shell's /proc/self/exe would be the shell: the program's own path.
  const std::string program = ProgramPath(self);
  std::vector<double> info;
  for (int i = 0; i < std::max(1, repeat / 3); ++i)
  {
    auto t0 = Clock::now();
    const std::string command = "'" + program + "' info '" + file + "' >/dev/null 2>&1";
    if (std::system(command.c_str()) != 0)
    {
      std::cerr << "urbanlens: error: info failed on the 200 000-point ring\n";
      return false;
    }
    info.push_back(Ms(t0, Clock::now()));
  }
  out.InfoMs = urbanlens::Median(info);
  std::remove(file.c_str());
  std::remove((scratch + "/ring.gml").c_str());
  return true;
}
}
}
