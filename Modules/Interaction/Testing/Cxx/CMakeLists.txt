# SPDX-License-Identifier: BSD-3-Clause
add_executable(TestPanoramaNavigation TestPanoramaNavigation.cxx)
target_link_libraries(TestPanoramaNavigation PRIVATE
  UrbanLens::Interaction UrbanLens::Rendering UrbanLens::Facades UrbanLens::IO VTK::RenderingCore GTest::gtest_main)
target_compile_definitions(TestPanoramaNavigation PRIVATE
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
urbanlens_gtest(TestPanoramaNavigation RENDERING)

# Geometry only: no display.
add_executable(TestViewObstruction TestViewObstruction.cxx)
target_link_libraries(TestViewObstruction PRIVATE
  UrbanLens::Interaction UrbanLens::Facades UrbanLens::IO VTK::RenderingCore GTest::gtest_main)
target_compile_definitions(TestViewObstruction PRIVATE URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}")
urbanlens_gtest(TestViewObstruction)

add_executable(TestViewHistory TestViewHistory.cxx)
target_link_libraries(TestViewHistory PRIVATE UrbanLens::Interaction GTest::gtest_main)
urbanlens_gtest(TestViewHistory)

# Geometry only: no display.
add_executable(TestMeasurementSnap TestMeasurementSnap.cxx)
target_link_libraries(TestMeasurementSnap PRIVATE UrbanLens::Interaction VTK::RenderingCore GTest::gtest_main)
urbanlens_gtest(TestMeasurementSnap)

add_executable(TestCameraHabits TestCameraHabits.cxx)
target_link_libraries(TestCameraHabits PRIVATE UrbanLens::Interaction VTK::RenderingCore GTest::gtest_main)
urbanlens_gtest(TestCameraHabits)
