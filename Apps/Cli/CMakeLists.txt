# SPDX-License-Identifier: BSD-3-Clause
add_executable(urbanlens_program
  urbanlens.cxx
  CityLoader.cxx
  CommandInfo.cxx
  CommandPanorama.cxx
  PanoramaReport.cxx
  PanoramaOptions.cxx
  PanoramaJob.cxx
  CommandBench.cxx
  CommandSolar.cxx
  CommandCity.cxx
  CityViewOptions.cxx
  Display.cxx
  TempFiles.cxx
  OutputFiles.cxx
  CommandExport.cxx
  GLTFOutput.cxx
  CommandLine.cxx
  Progress.cxx
  Ranks.cxx)
configure_file(UrbanLensVersion.h.in "${CMAKE_CURRENT_BINARY_DIR}/UrbanLensVersion.h" @ONLY)
# CLI11 (Debian's libcli11-dev) parses the command line; header-only.
find_package(CLI11 CONFIG REQUIRED)
find_package(X11 REQUIRED)
# tinygltf (Debian's libtinygltf-dev) encodes `export -o OUT.glb|OUT.gltf`.
find_package(TinyGLTF CONFIG REQUIRED)
target_link_libraries(urbanlens_program PRIVATE UrbanLens::Core UrbanLens::Session UrbanLens::IO UrbanLens::Facades UrbanLens::Fixtures UrbanLens::Rendering UrbanLens::Thematic UrbanLens::CityView OpenEXR::OpenEXR
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::IOXML VTK::IOParallelXML VTK::IOCityGML VTK::ImagingCore
  VTK::RenderingOpenGL2 VTK::opengl VTK::glew X11::X11 CLI11::CLI11 TinyGLTF::TinyGLTF JsonCpp::JsonCpp)
target_include_directories(urbanlens_program PRIVATE "${CMAKE_SOURCE_DIR}/Apps" "${CMAKE_CURRENT_BINARY_DIR}")
# The bench (Apps/Bench) behind `urbanlens bench`; without it the command
# says that this build has none (CommandBench.cxx).
if (URBANLENS_BUILD_BENCHMARKS)
  target_compile_definitions(urbanlens_program PRIVATE URBANLENS_HAVE_BENCH)
  target_link_libraries(urbanlens_program PRIVATE urbanlens_bench)
endif ()
# City batches over MPI ranks (panorama --all under mpirun), optional: on
# where this VTK has ParallelMPI and MPI is found, else one process.
option(URBANLENS_ENABLE_MPI "Distribute panorama --all over MPI ranks through VTK's vtkMPIController" ON)
set(URBANLENS_HAVE_MPI OFF CACHE INTERNAL "urbanlens is built with MPI batches")
if (URBANLENS_ENABLE_MPI)
  find_package(MPI QUIET COMPONENTS C)
  if (MPI_C_FOUND AND TARGET VTK::ParallelMPI)
    target_compile_definitions(urbanlens_program PRIVATE URBANLENS_HAVE_MPI)
    target_link_libraries(urbanlens_program PRIVATE VTK::ParallelMPI VTK::ParallelCore)
    set(URBANLENS_HAVE_MPI ON CACHE INTERNAL "urbanlens is built with MPI batches")
  endif ()
endif ()
message(STATUS "urbanlens MPI batches: ${URBANLENS_HAVE_MPI}")
target_compile_definitions(urbanlens_program PRIVATE URBANLENS_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}/Data")
# bin/urbanlens is the launcher (huge pages for malloc), the program is in libexec.
urbanlens_add_launcher(urbanlens urbanlens_program)
