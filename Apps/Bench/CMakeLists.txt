# SPDX-License-Identifier: BSD-3-Clause
# The bench behind `urbanlens bench` (URBANLENS_BUILD_BENCHMARKS): models,
# runners, probes and report, a static library linked into the CLI program
# only. It measures the CLI's own loading and file writing (Apps/Cli's
# CityLoader and OutputFiles, which that program provides), and generates
# models with the tests' generators (Testing/Include, Testing/Tools).
add_library(urbanlens_bench STATIC
  Bench.cxx
  BenchModels.cxx
  BenchPanorama.cxx
  BenchReader.cxx
  BenchCity.cxx
  BenchRings.cxx
  BenchProbes.cxx
  BenchMarkdown.cxx
  BenchMarkdownCity.cxx
  BenchJson.cxx)
target_include_directories(urbanlens_bench
  PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
  PRIVATE "${CMAKE_SOURCE_DIR}/Apps" "${CMAKE_SOURCE_DIR}/Apps/Cli" "${CMAKE_SOURCE_DIR}/Testing/Include")
target_link_libraries(urbanlens_bench PRIVATE
  UrbanLens::Core UrbanLens::Session UrbanLens::IO UrbanLens::Facades UrbanLens::Rendering UrbanLens::CityView
  UrbanLens::Fixtures OpenEXR::OpenEXR
  JsonCpp::JsonCpp VTK::CommonCore VTK::CommonDataModel VTK::IOCityGML VTK::IOImage
  VTK::ImagingCore VTK::RenderingOpenGL2 VTK::opengl VTK::glew)
target_compile_definitions(urbanlens_bench PRIVATE URBANLENS_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}/Data")
