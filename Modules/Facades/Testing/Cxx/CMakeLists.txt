# SPDX-License-Identifier: BSD-3-Clause
add_executable(TestFacadeExtractor TestFacadeExtractor.cxx)
target_link_libraries(TestFacadeExtractor PRIVATE
  UrbanLens::Facades UrbanLens::IO GTest::gtest_main)
target_compile_definitions(TestFacadeExtractor PRIVATE
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEST_DATA_DIR="${URBANLENS_TEST_DATA_DIR}")
urbanlens_gtest(TestFacadeExtractor)
target_include_directories(TestFacadeExtractor PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")

add_executable(TestMCOPCameraTable TestMCOPCameraTable.cxx)
target_link_libraries(TestMCOPCameraTable PRIVATE
  UrbanLens::Facades UrbanLens::IO GTest::gtest_main)
target_compile_definitions(TestMCOPCameraTable PRIVATE URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}")
urbanlens_gtest(TestMCOPCameraTable)

add_executable(TestMCOPCameraRig TestMCOPCameraRig.cxx)
target_link_libraries(TestMCOPCameraRig PRIVATE
  UrbanLens::Facades UrbanLens::IO GTest::gtest_main)
target_compile_definitions(TestMCOPCameraRig PRIVATE URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}")
urbanlens_gtest(TestMCOPCameraRig)

# One wall ring grown to 200 000 points (issue 26).
add_executable(TestLargeRings TestLargeRings.cxx)
target_link_libraries(TestLargeRings PRIVATE UrbanLens::Facades UrbanLens::IO GTest::gtest_main)
target_compile_definitions(TestLargeRings PRIVATE
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
target_include_directories(TestLargeRings PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Include")
urbanlens_gtest(TestLargeRings)
