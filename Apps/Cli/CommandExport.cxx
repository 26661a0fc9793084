// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens export FILE -o OUT.vtp|OUT.vtm|OUT.vtpc|OUT.glb|OUT.gltf [--building ID]
// [--keep-going] [--focus ID ...]`: the reader's polygons with every array in
// VTK's own XML formats, or the triangulated city as glTF for viewers outside
// VTK, coloured as the panorama or, with the city command's focus options,
// as the city view shades it.
#include "CityLoader.h"
#include "CityViewOptions.h"
#include "CommandLine.h"
#include "Commands.h"
#include "GLTFOutput.h"
#include "OutputFiles.h"
#include "Ranks.h"
#include "TempFiles.h"

#include "vtkAbstractArray.h"
#include "vtkActor.h"
#include "vtkBuildingPartitioner.h"
#include "vtkCamera.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCityView.h"
#include "vtkCompositeDataSet.h"
#include "vtkFieldData.h"
#include "vtkFocusStyleWeights.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiStylePass.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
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
  CityViewOptions View;
  CityViewFocus Focus; // View judged, once the city is read resolved
};

// The city view of `triangles` as `urbanlens city` would frame it without
// --view: its style weights, its camera and the world direction of its key
// light (the brightest light vtkCityView installs; vtkMultiStylePass gives
// Gooch's shading that light), and the pass's colours. `weights` keeps the
// StyleWeights alive.
void CityViewShading(vtkAlgorithmOutput* triangles, const ExportOptions& options,
  const double origin[3], vtkFocusStyleWeights* weights, GLTFCityViewColours& colours)
{
  options.Focus.Configure(weights);
  weights->ComputePointWeightsOn();
  weights->SetInputConnection(triangles);
  weights->Update();
  colours.Weights = weights->GetOutput()->GetPointData()->GetArray("StyleWeights");

  vtkNew<vtkCityView> view;
  view->SetInputConnection(triangles);
  view->SetMaximumTextures(0); // only the lights and camera are wanted: no photo read
  options.Focus.Configure(view->GetWeights());
  // A window of the city command's size, never drawn: the camera's fit needs its aspect.
  vtkNew<vtkRenderWindow> window;
  window->SetSize(1280, 960);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  view->Install(renderer);
  PlaceCityViewCamera(view, renderer, options.Focus, weights->GetFocusPoints(), origin, {});
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->GetPosition(colours.Eye);
  vtkMultiStylePass::GetTowardsKeyLight(renderer, colours.Light);
  if (vtkMath::Normalize(colours.Light) <= 0.0)
  {
    colours.Light[0] = colours.Light[1] = 0.0; // a light at its focal point: from above
    colours.Light[2] = 1.0;
  }
  vtkMultiStylePass* pass = view->GetPass();
  pass->GetCoolColor(colours.Cool);
  pass->GetWarmColor(colours.Warm);
  pass->GetPaperColor(colours.Paper);
  colours.Alpha = pass->GetGoochAlpha();
  colours.Beta = pass->GetGoochBeta();
  colours.Diffuse = view->GetBuildingActor()->GetProperty()->GetDiffuse();
  view->Uninstall(renderer);
}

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
int WriteGLTF(LoadedCity& city, ExportOptions& options, Progress& progress)
{
  vtkNew<vtkCityGMLTriangulator> triangulator;
  city.Messages.Watch(triangulator);
  progress.Watch(triangulator, "triangulate");
  triangulator->SetInputConnection(city.Reader->GetOutputPort());
  triangulator->Update();
  PrintMessages(city.Messages);
  vtkPolyData* triangles = triangulator->GetOutput();
  std::string bytes, error;
  const bool binary = LowerExtension(options.Output) == ".glb";
  bool encoded;
  if (options.View.Given())
  {
    if (int code = ResolveCityViewFocus(
          options.File, triangles, city.Reader->GetLocalOrigin(), options.Focus))
      return code;
    vtkNew<vtkFocusStyleWeights> weights;
    city.Messages.Watch(weights);
    GLTFCityViewColours colours;
    const std::size_t before = city.Messages.Errors.size();
    CityViewShading(
      triangulator->GetOutputPort(), options, city.Reader->GetLocalOrigin(), weights, colours);
    if (city.Messages.Errors.size() > before)
    {
      PrintMessages(city.Messages);
      return ExitUsage;
    }
    encoded = EncodeGLTF(weights->GetOutput(), colours, binary, bytes, error);
  }
  else
    encoded = EncodeGLTF(triangles, binary, bytes, error);
  if (!encoded)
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
  if (options.View.Given())
  {
    if (!gltf)
    {
      std::cerr << "urbanlens: error: " << options.Output
                << ": the city view's options (--focus, --zones, ...) colour glTF only (give "
                   "OUT.glb or OUT.gltf)\n";
      return ExitUsage;
    }
    if (int code = ParseCityViewOptions(options.View, options.Focus))
      return code;
    if (int code = CheckCityViewFoci(options.Focus))
      return code;
    if (int code = ReadCityViewLandmarks(options.View, options.File, options.Focus))
      return code;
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
    "triangles coloured by surface type as in the panorama, y up. With the\n"
    "city command's focus options (--focus, --focus-point, --focus-where,\n"
    "--setup, --landmark(s), --metric, --zones, --rank-zones, --composition,\n"
    "--multi-focus) the glTF's vertices are coloured as the city view shades\n"
    "them, seen from its default camera: Phong's base colour near the focus,\n"
    "Gooch's tones around it, the paper colour far away (no crease lines).\n"
    "See Documentation/cli.md.");
  app->add_option("FILE", options->File, "CityGML or CityJSON model")->required();
  app->add_option("-o,--output", options->Output, "OUT.vtp, OUT.vtm, OUT.vtpc, OUT.glb or OUT.gltf")
    ->required();
  app->add_option("--building", options->Building, "only this building (gml:id)")->type_name("ID");
  app->add_flag("--keep-going", options->KeepGoing, "export the valid rest of a file with errors");
  AddProgressOption(*app, options->ProgressMode);
  AddReaderOptions(*app, options->Reader);
  AddCityViewOptions(*app, options->View);
  return { app, [options](const Ranks&) { return RunExport(*options); }, false };
}
