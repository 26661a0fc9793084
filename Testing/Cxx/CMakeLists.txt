# SPDX-License-Identifier: BSD-3-Clause
# The tests that run a rendering command (panorama, solar + panorama, city,
# bench): found by running `env -u DISPLAY URBANLENS_NO_XVFB=1 ctest -LE
# rendering`, where each of them fails. A new test of such a command goes
# into these lists.
set(_cli_rendering_tests
  "PanoramaCli.*:*/PanoramaCli.*:SolarCli.*:BenchCli.*:ProgressCli.*"
  "ReaderCli.DegreesThatAreMetresNeitherCrashNorMisplace")
set(_hostile_rendering_tests
  "HostileRaster.ThreeDImageIsRefusedNotWrittenPastItsBuffer:HostileRaster.ThreePageTIFFIsRefusedAsAVolume"
  "HostileRaster.PNGBombIsRefusedFromItsHeader:HostileRaster.SpecialFiles*"
  "HostileImage.TruncatedAndHugeTexturesAreWarningsAndThePanoramaIsWritten"
  "HostileBatch.CollidingIdsGetUniqueNamesAndAWarning:HostileBatch.FailingGBufferLeavesThePreviousSetAndNoTemporary"
  "HostileBatch.FailedWriteMidBatchStillPrintsOneValidDocument:HostileBatch.JsonStaysUtf8WhateverBytesTheCommandLineHolds"
  "HostileBatch.KilledBatchKeepsItsReportAndRemovesTemporaries:*/HostileIndex.*"
  "BigFile.PanoramaOfOneBuildingShowsTheNeighboursReadingAllShows")
string(REPLACE ";" ":" _cli_rendering_tests "${_cli_rendering_tests}")
string(REPLACE ";" ":" _hostile_rendering_tests "${_hostile_rendering_tests}")

urbanlens_add_test(TestCommandLine TIMEOUT 300 RENDERING_TESTS "${_cli_rendering_tests}"
  LIBRARIES UrbanLens::IO UrbanLens::Core JsonCpp::JsonCpp
  DEFINITIONS URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>" URBANLENS_PROGRAM="$<TARGET_FILE:urbanlens_program>"
    URBANLENS_PROJECT_VERSION="${PROJECT_VERSION}"
  DEPENDS urbanlens)
if (URBANLENS_BUILD_BENCHMARKS)
  target_compile_definitions(TestCommandLine PRIVATE URBANLENS_HAVE_BENCH)
endif ()

urbanlens_add_test(TestCityCommand RENDERING TIMEOUT 300
  LIBRARIES JsonCpp::JsonCpp VTK::IOImage
  DEFINITIONS URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>" URBANLENS_MAKE_CITY="$<TARGET_FILE:MakeCity>"
  DEPENDS urbanlens MakeCity)

# Hostile input (issue 16): generated corpus, CLI and module level.
urbanlens_add_test(TestHostileInput TIMEOUT 300 RENDERING_TESTS "${_hostile_rendering_tests}"
  LIBRARIES UrbanLens::Thematic UrbanLens::Interaction UrbanLens::Facades UrbanLens::IO UrbanLens::Core
    VTK::IOImage ZLIB::ZLIB JsonCpp::JsonCpp
  INCLUDES "${CMAKE_SOURCE_DIR}/Modules/Facades"
  DEFINITIONS URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>"
  DEPENDS urbanlens)

# Export formats (issue 15): the CLI's files read back by VTK's own readers.
urbanlens_add_test(TestExportCommand RENDERING TIMEOUT 300
  LIBRARIES UrbanLens::IO UrbanLens::Facades UrbanLens::Rendering UrbanLens::CityView UrbanLens::Core VTK::IOXML VTK::IOParallelXML
    VTK::IOImage VTK::IOGeometry JsonCpp::JsonCpp
  DEFINITIONS URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>"
  DEPENDS urbanlens)

# City batches on MPI (issue 15): two ranks under mpirun, where MPI is built in.
if (URBANLENS_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  urbanlens_add_test(TestMpiBatch RENDERING TIMEOUT 600
    LIBRARIES JsonCpp::JsonCpp
    DEFINITIONS URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>" URBANLENS_MPIEXEC="${MPIEXEC_EXECUTABLE}"
    DEPENDS urbanlens)
endif ()

# The documentation's shell examples and images, extracted from the Markdown
# files at run time (issue 28): README.md's and cli.md's urbanlens lines run
# as typed in a scratch project root, each documented image redrawn by the
# command printed after it.
set(_documented_definitions URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>"
  URBANLENS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" URBANLENS_BINARY_DIR="${CMAKE_BINARY_DIR}")
if (URBANLENS_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  list(APPEND _documented_definitions URBANLENS_TEST_MPI)
endif ()
urbanlens_add_test(TestDocumentedExamples RENDERING WINDOWS TIMEOUT 900
  LIBRARIES VTK::IOImage VTK::IOXML VTK::ImagingCore JsonCpp::JsonCpp
  DEFINITIONS ${_documented_definitions}
  DEPENDS urbanlens UrbanLens)

# A real building with one wall ring grown to N points (issue 26): for
# profiling the stages by hand; the bench and the tests use its header.
add_executable(MakeDenseRing MakeDenseRing.cxx)
target_include_directories(MakeDenseRing PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")
