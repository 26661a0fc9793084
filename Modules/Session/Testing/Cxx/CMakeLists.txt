# SPDX-License-Identifier: BSD-3-Clause
# Files only: no display.
add_executable(TestCitySession TestCitySession.cxx)
target_link_libraries(TestCitySession PRIVATE
  UrbanLens::Session UrbanLens::Facades UrbanLens::IO GTest::gtest_main)
target_compile_definitions(TestCitySession PRIVATE
  URBANLENS_DATA_DIR="${URBANLENS_DATA_DIR}"
  URBANLENS_TEST_DATA_DIR="${URBANLENS_TEST_DATA_DIR}"
  URBANLENS_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
urbanlens_gtest(TestCitySession)
