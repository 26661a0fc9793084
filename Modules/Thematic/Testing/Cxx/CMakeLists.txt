# SPDX-License-Identifier: BSD-3-Clause
add_executable(TestThematic TestThematic.cxx)
target_link_libraries(TestThematic PRIVATE
  UrbanLens::Thematic UrbanLens::Rendering UrbanLens::Facades UrbanLens::IO VTK::RenderingCore VTK::IOImage OpenEXR::OpenEXR GTest::gtest_main)
target_compile_definitions(TestThematic PRIVATE
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEST_DATA_DIR="${URBANLENS_TEST_DATA_DIR}"
  URBANLENS_COLORMAP_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../../data/ColorMaps.txt"
  URBANLENS_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
urbanlens_gtest(TestThematic RENDERING)

add_executable(TestFacadeAtlas TestFacadeAtlas.cxx)
target_link_libraries(TestFacadeAtlas PRIVATE
  UrbanLens::Thematic UrbanLens::Facades UrbanLens::IO GTest::gtest_main)
target_compile_definitions(TestFacadeAtlas PRIVATE URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}")
urbanlens_gtest(TestFacadeAtlas)
