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

add_executable(TestCommandLine TestCommandLine.cxx)
target_link_libraries(TestCommandLine PRIVATE UrbanLens::IO JsonCpp::JsonCpp GTest::gtest_main)
target_compile_definitions(TestCommandLine PRIVATE
  URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>"
  URBANLENS_PROGRAM="$<TARGET_FILE:urbanlens_program>"
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEST_DATA_DIR="${URBANLENS_TEST_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary"
  URBANLENS_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(TestCommandLine urbanlens)
if (URBANLENS_BUILD_BENCHMARKS)
  target_compile_definitions(TestCommandLine PRIVATE URBANLENS_HAVE_BENCH)
endif ()
urbanlens_gtest(TestCommandLine TIMEOUT 300 RENDERING_TESTS "${_cli_rendering_tests}")
target_include_directories(TestCommandLine PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")

add_executable(TestCityCommand TestCityCommand.cxx)
target_link_libraries(TestCityCommand PRIVATE JsonCpp::JsonCpp VTK::IOImage GTest::gtest_main)
target_compile_definitions(TestCityCommand PRIVATE
  URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>"
  URBANLENS_MAKE_CITY="$<TARGET_FILE:MakeCity>"
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
add_dependencies(TestCityCommand urbanlens MakeCity)
target_include_directories(TestCityCommand PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")
urbanlens_gtest(TestCityCommand RENDERING TIMEOUT 300)

# Hostile input (issue 16): generated corpus, CLI and module level.
add_executable(TestHostileInput TestHostileInput.cxx)
target_link_libraries(TestHostileInput PRIVATE
  UrbanLens::Thematic UrbanLens::Interaction UrbanLens::Facades UrbanLens::IO VTK::IOImage ZLIB::ZLIB JsonCpp::JsonCpp GTest::gtest_main)
target_include_directories(TestHostileInput PRIVATE "${CMAKE_SOURCE_DIR}/Modules/Facades")
target_compile_definitions(TestHostileInput PRIVATE
  URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>"
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
add_dependencies(TestHostileInput urbanlens)
urbanlens_gtest(TestHostileInput TIMEOUT 300 RENDERING_TESTS "${_hostile_rendering_tests}")

# Export formats (issue 15): the CLI's files read back by VTK's own readers.
add_executable(TestExportCommand TestExportCommand.cxx)
target_link_libraries(TestExportCommand PRIVATE
  UrbanLens::IO UrbanLens::Facades UrbanLens::Rendering VTK::IOXML VTK::IOParallelXML VTK::IOImage VTK::IOGeometry
  JsonCpp::JsonCpp GTest::gtest_main)
target_compile_definitions(TestExportCommand PRIVATE
  URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>"
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
add_dependencies(TestExportCommand urbanlens)
target_include_directories(TestExportCommand PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")
urbanlens_gtest(TestExportCommand RENDERING TIMEOUT 300)

# City batches on MPI (issue 15): two ranks under mpirun, where MPI is built in.
if (URBANLENS_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  add_executable(TestMpiBatch TestMpiBatch.cxx)
  target_link_libraries(TestMpiBatch PRIVATE JsonCpp::JsonCpp GTest::gtest_main)
  target_compile_definitions(TestMpiBatch PRIVATE
    URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>"
    URBANLENS_MPIEXEC="${MPIEXEC_EXECUTABLE}"
    URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
    URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
  add_dependencies(TestMpiBatch urbanlens)
  target_include_directories(TestMpiBatch PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")
  urbanlens_gtest(TestMpiBatch RENDERING TIMEOUT 600)
endif ()

# The documentation's shell examples and images, extracted from the Markdown
# files at run time (issue 28): README.md's and cli.md's urbanlens lines run
# as typed in a scratch project root, each documented image redrawn by the
# command printed after it.
add_executable(TestDocumentedExamples TestDocumentedExamples.cxx)
target_link_libraries(TestDocumentedExamples PRIVATE
  VTK::IOImage VTK::IOXML VTK::ImagingCore JsonCpp::JsonCpp GTest::gtest_main)
target_compile_definitions(TestDocumentedExamples PRIVATE
  URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>"
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  URBANLENS_BINARY_DIR="${CMAKE_BINARY_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
if (URBANLENS_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(TestDocumentedExamples PRIVATE URBANLENS_TEST_MPI)
endif ()
add_dependencies(TestDocumentedExamples urbanlens UrbanLens)
target_include_directories(TestDocumentedExamples PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")
urbanlens_gtest(TestDocumentedExamples RENDERING WINDOWS TIMEOUT 900)

# A real building with one wall ring grown to N points (issue 26): for
# profiling the stages by hand; the bench and the tests use its header.
add_executable(MakeDenseRing MakeDenseRing.cxx)
target_include_directories(MakeDenseRing PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")
