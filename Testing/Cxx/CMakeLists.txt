add_executable(TestCommandLine TestCommandLine.cxx)
target_link_libraries(TestCommandLine PRIVATE JsonCpp::JsonCpp GTest::gtest_main)
target_compile_definitions(TestCommandLine PRIVATE
  URBANLENS_EXECUTABLE="$<TARGET_FILE:urbanlens>"
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEST_DATA_DIR="${URBANLENS_TEST_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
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
