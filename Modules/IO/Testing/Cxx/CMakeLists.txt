# SPDX-License-Identifier: BSD-3-Clause
# PROJ itself is the oracle for the reader's latitude/longitude.
find_package(PROJ CONFIG REQUIRED)
find_package(GeographicLib QUIET)
add_executable(TestCityGMLBuildingReader TestCityGMLBuildingReader.cxx)
target_link_libraries(TestCityGMLBuildingReader PRIVATE
  UrbanLens::IO VTK::IOCityGML VTK::FiltersCore citygml::citygml GTest::gtest_main PROJ::proj
  ${GeographicLib_LIBRARIES})
target_compile_definitions(TestCityGMLBuildingReader PRIVATE
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEST_DATA_DIR="${URBANLENS_TEST_DATA_DIR}")
urbanlens_gtest(TestCityGMLBuildingReader)
target_include_directories(TestCityGMLBuildingReader PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")

add_executable(TestCityJSONBuildingReader TestCityJSONBuildingReader.cxx)
target_link_libraries(TestCityJSONBuildingReader PRIVATE UrbanLens::IO GTest::gtest_main PROJ::proj)
target_compile_definitions(TestCityJSONBuildingReader PRIVATE
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEST_DATA_DIR="${URBANLENS_TEST_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
urbanlens_gtest(TestCityJSONBuildingReader)
target_include_directories(TestCityJSONBuildingReader PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")

add_executable(TestUrbanLensMessages TestUrbanLensMessages.cxx)
target_link_libraries(TestUrbanLensMessages PRIVATE UrbanLens::IO GTest::gtest_main)
urbanlens_gtest(TestUrbanLensMessages)
add_executable(TestUrbanLensHugePages TestUrbanLensHugePages.cxx)
target_link_libraries(TestUrbanLensHugePages PRIVATE UrbanLens::IO GTest::gtest_main)
target_include_directories(TestUrbanLensHugePages PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")
urbanlens_gtest(TestUrbanLensHugePages)

add_executable(TestCityObjectTree TestCityObjectTree.cxx)
target_link_libraries(TestCityObjectTree PRIVATE UrbanLens::IO GTest::gtest_main)
target_compile_definitions(TestCityObjectTree PRIVATE URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}")
urbanlens_gtest(TestCityObjectTree)

add_executable(TestUrbanLensFileSet TestUrbanLensFileSet.cxx)
target_link_libraries(TestUrbanLensFileSet PRIVATE UrbanLens::IO GTest::gtest_main)
target_compile_definitions(TestUrbanLensFileSet PRIVATE URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
urbanlens_gtest(TestUrbanLensFileSet)

add_executable(TestUrbanLensPNGWriter TestUrbanLensPNGWriter.cxx)
target_link_libraries(TestUrbanLensPNGWriter PRIVATE UrbanLens::IO VTK::IOImage GTest::gtest_main)
target_compile_definitions(TestUrbanLensPNGWriter PRIVATE URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
urbanlens_gtest(TestUrbanLensPNGWriter)

add_executable(TestUrbanLensOutputWindow TestUrbanLensOutputWindow.cxx)
target_link_libraries(TestUrbanLensOutputWindow PRIVATE UrbanLens::IO GTest::gtest_main)
urbanlens_gtest(TestUrbanLensOutputWindow)

add_executable(TestMeasurementWriter TestMeasurementWriter.cxx)
target_link_libraries(TestMeasurementWriter PRIVATE UrbanLens::IO VTK::jsoncpp GTest::gtest_main)
target_compile_definitions(TestMeasurementWriter PRIVATE URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
urbanlens_gtest(TestMeasurementWriter)
