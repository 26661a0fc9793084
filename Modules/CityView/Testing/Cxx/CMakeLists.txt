# SPDX-License-Identifier: BSD-3-Clause
# Weights, ranks, crease lines and style geometry: no display.
add_executable(TestFocusStyleWeights TestFocusStyleWeights.cxx)
target_link_libraries(TestFocusStyleWeights PRIVATE
  UrbanLens::CityView UrbanLens::Facades UrbanLens::IO VTK::FiltersSources GTest::gtest_main)
target_include_directories(TestFocusStyleWeights PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../..")
target_compile_definitions(TestFocusStyleWeights PRIVATE URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}")
urbanlens_gtest(TestFocusStyleWeights)

# The pass: GPU weights against the CPU and a ray cast, regression images.
add_executable(TestMultiStylePass TestMultiStylePass.cxx)
target_link_libraries(TestMultiStylePass PRIVATE
  UrbanLens::CityView UrbanLens::Facades UrbanLens::IO VTK::TestingRendering VTK::RenderingOpenGL2
  VTK::FiltersSources VTK::FiltersCore VTK::IOImage GTest::gtest_main)
target_include_directories(TestMultiStylePass PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../..")
target_compile_definitions(TestMultiStylePass PRIVATE
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
urbanlens_gtest(TestMultiStylePass RENDERING)

# Semantic foci against the files' text; the setup document.
add_executable(TestCityViewSetup TestCityViewSetup.cxx)
target_link_libraries(TestCityViewSetup PRIVATE UrbanLens::CityView UrbanLens::IO GTest::gtest_main)
target_compile_definitions(TestCityViewSetup PRIVATE
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
urbanlens_gtest(TestCityViewSetup)
