// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens export FILE -o OUT.vtp|OUT.vtm|OUT.vtpc|OUT.glb|OUT.gltf [--building ID]
// [--keep-going]`: the reader's polygons with every array in VTK's own XML
// formats, or the triangulated city as glTF for viewers outside VTK.
#include "CityLoader.h"
#include "CommandLine.h"
#include "Commands.h"
#include "GLTFOutput.h"
#include "OutputFiles.h"
#include "Ranks.h"
#include "TempFiles.h"

#include "vtkAbstractArray.h"
#include "vtkBuildingPartitioner.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCompositeDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"
#include "vtkXMLMultiBlockDataWriter.h"
#include "vtkXMLPartitionedDataSetCollectionWriter.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include <iostream>

namespace
{
struct ExportOptions
{
  std::string File, Output, Building, ProgressMode;
  bool KeepGoing = false;
  ReaderOptions Reader;
};

// The collection as a multiblock with one polydata block per building,
// named by its gml:id: what ParaView's block selector and .vtm readers show.
vtkSmartPointer<vtkMultiBlockDataSet> BlocksOf(vtkPartitionedDataSetCollection* buildings)
{
  auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  blocks->SetNumberOfBlocks(buildings->GetNumberOfPartitionedDataSets());
  for (unsigned int b = 0; b < buildings->GetNumberOfPartitionedDataSets(); ++b)
  {
    blocks->SetBlock(b, buildings->GetPartition(b, 0));
    if (buildings->HasMetaData(b) && buildings->GetMetaData(b)->Has(vtkCompositeDataSet::NAME()))
      blocks->GetMetaData(b)->Set(
        vtkCompositeDataSet::NAME(), buildings->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()));
  }
  return blocks;
}

// glTF holds triangles: the reader's rings triangulated, holes respected.
int WriteGLTF(LoadedCity& city, const ExportOptions& options, Progress& progress)
{
  vtkNew<vtkCityGMLTriangulator> triangulator;
  city.Messages.Watch(triangulator);
  progress.Watch(triangulator, "triangulate");
  triangulator->SetInputConnection(city.Reader->GetOutputPort());
  triangulator->Update();
  PrintMessages(city.Messages);
  vtkPolyData* triangles = triangulator->GetOutput();
  std::string bytes, error;
  if (!EncodeGLTF(triangles, LowerExtension(options.Output) == ".glb", bytes, error))
  {
    std::cerr << "urbanlens: error: " << options.File << ": " << error << "\n";
    return ExitBadInput;
  }
  if (!WriteTextAtomically(options.Output, bytes, error))
  {
    std::cerr << "urbanlens: error: " << error << "\n";
    return ExitFailure;
  }
  progress.EndLine();
  std::cout << triangles->GetNumberOfPolys() << " triangles in "
            << city.Reader->GetOutput()
                 ->GetFieldData()
                 ->GetAbstractArray("BuildingIds")
                 ->GetNumberOfValues()
            << " buildings -> " << options.Output << "\n";
  return ExitOk;
}

int RunExport(ExportOptions& options)
{
  Progress::Mode progressMode;
  if (!CheckReaderAndProgress(options.Reader, options.ProgressMode, progressMode))
    return ExitUsage;
  Progress progress(progressMode);
  const std::string format = LowerExtension(options.Output);
  const bool gltf = format == ".glb" || format == ".gltf";
  if (format != ".vtp" && format != ".vtm" && format != ".vtpc" && !gltf)
  {
    std::cerr << "urbanlens: error: " << options.Output << ": unknown output format '" << format
              << "' (give OUT.vtp, OUT.vtm, OUT.vtpc, OUT.glb or OUT.gltf)\n";
    return ExitUsage;
  }
  LoadedCity city;
  city.Options = options.Reader;
  city.ProgressOutput = &progress;
  if (!ReadCity(options.File, options.Building, options.KeepGoing, city))
  {
    PrintMessages(city.Messages);
    return ExitBadInput;
  }
  PrintMessages(city.Messages); // the warnings of a successful read
  vtkPolyData* polygons = city.Reader->GetOutput();
  if (polygons->GetNumberOfCells() == 0)
  {
    std::cerr << "urbanlens: error: " << options.File << ": "
              << (options.Building.empty() ? "has no building polygons"
                                           : "no building '" + options.Building + "'")
              << "\n";
    return ExitBadInput;
  }
  std::string folder = vtksys::SystemTools::GetFilenamePath(options.Output);
  RemoveTemporariesOnSignal(folder.empty() ? "." : folder);
  if (gltf)
    return WriteGLTF(city, options, progress);

  vtkSmartPointer<vtkXMLWriterBase> writer;
  vtkNew<vtkBuildingPartitioner> partitioner;
  city.Messages.Watch(partitioner);
  progress.Watch(partitioner, "partition");
  if (format == ".vtp")
  {
    auto single = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    single->SetInputData(polygons);
    writer = single;
  }
  else
  {
    partitioner->SetInputConnection(city.Reader->GetOutputPort());
    partitioner->Update();
    if (format == ".vtm")
    {
      auto blocks = vtkSmartPointer<vtkXMLMultiBlockDataWriter>::New();
      blocks->SetInputData(BlocksOf(partitioner->GetOutput()));
      writer = blocks;
    }
    else
    {
      auto collection = vtkSmartPointer<vtkXMLPartitionedDataSetCollectionWriter>::New();
      collection->SetInputData(partitioner->GetOutput());
      writer = collection;
    }
  }
  // Inline binary, not VTK's default appended section: ParaView 5.11 on
  // Debian 12 fails to parse appended data (Documentation/cli.md, "export").
  writer->SetDataModeToBinary();
  city.Messages.Watch(writer);
  std::string error;
  if (!WriteVTKAtomically(writer, options.Output, error))
  {
    std::cerr << "urbanlens: error: " << error << "\n";
    return ExitFailure;
  }
  progress.EndLine();
  std::cout << polygons->GetNumberOfCells() << " polygons";
  if (format != ".vtp")
    std::cout << " in " << partitioner->GetOutput()->GetNumberOfPartitionedDataSets()
              << " buildings";
  std::cout << " -> " << options.Output << "\n";
  return ExitOk;
}
}

Command AddExportCommand(CLI::App& cli)
{
  auto options = std::make_shared<ExportOptions>();
  CLI::App* app = NewCommand(cli, "export", "the model's polygons with all their arrays as VTK XML",
    "The reader's output (every point, cell and field array: surface types and\n"
    "ids, building ids and indices, LoD, texture coordinates, georeference,\n"
    "attributes) for ParaView or any VTK reader: OUT.vtp one polydata, OUT.vtm\n"
    "a multiblock with one block per building (named by gml:id), OUT.vtpc a\n"
    "partitioned dataset collection, one partitioned dataset per building.\n"
    ".vtm and .vtpc put their pieces in a folder named after OUT beside it.\n"
    "OUT.glb (binary) or OUT.gltf (JSON, data inline): glTF 2.0 for f3d,\n"
    "Blender or a browser, one node per building named by its gml:id, its\n"
    "triangles coloured by surface type as in the panorama, y up.");
  app->add_option("FILE", options->File, "CityGML or CityJSON model")->required();
  app->add_option("-o,--output", options->Output, "OUT.vtp, OUT.vtm, OUT.vtpc, OUT.glb or OUT.gltf")
    ->required();
  app->add_option("--building", options->Building, "only this building (gml:id)")->type_name("ID");
  app->add_flag("--keep-going", options->KeepGoing, "export the valid rest of a file with errors");
  AddProgressOption(*app, options->ProgressMode);
  AddReaderOptions(*app, options->Reader);
  return { app, [options](const Ranks&) { return RunExport(*options); }, false };
}
