add_executable(TestCommandLine TestCommandLine.cxx)
target_link_libraries(TestCommandLine PRIVATE JsonCpp::JsonCpp GTest::gtest_main)
target_compile_definitions(TestCommandLine PRIVATE
  URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>"
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEST_DATA_DIR="${URBANLENS_TEST_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary"
  URBANLENS_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(TestCommandLine urbanlens)
gtest_discover_tests(TestCommandLine DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 300)
target_include_directories(TestCommandLine PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")

add_executable(TestCityCommand TestCityCommand.cxx)
target_link_libraries(TestCityCommand PRIVATE JsonCpp::JsonCpp VTK::IOImage GTest::gtest_main)
target_compile_definitions(TestCityCommand PRIVATE
  URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>"
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
add_dependencies(TestCityCommand urbanlens)
target_include_directories(TestCityCommand PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")
gtest_discover_tests(TestCityCommand DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 300 LABELS "cli;rendering;cityview")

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
gtest_discover_tests(TestHostileInput DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 300)

# Export formats (issue 15): the CLI's files read back by VTK's own readers.
add_executable(TestExportCommand TestExportCommand.cxx)
target_link_libraries(TestExportCommand PRIVATE
  UrbanLens::IO VTK::IOXML VTK::IOParallelXML VTK::IOImage JsonCpp::JsonCpp GTest::gtest_main)
target_compile_definitions(TestExportCommand PRIVATE
  URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>"
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
add_dependencies(TestExportCommand urbanlens)
target_include_directories(TestExportCommand PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")
gtest_discover_tests(TestExportCommand DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 300 LABELS "cli")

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
  gtest_discover_tests(TestMpiBatch DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 600 LABELS "cli;mpi")
endif ()
