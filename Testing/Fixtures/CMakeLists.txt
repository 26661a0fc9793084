# SPDX-License-Identifier: BSD-3-Clause
# Test and benchmark fixtures (buildings made in code): a static library the
# tests and the bench link, not a production module, neither installed nor
# wrapped.
add_library(UrbanLensFixtures STATIC vtkBuildingPolygonBuilder.cxx)
add_library(UrbanLens::Fixtures ALIAS UrbanLensFixtures)
set_target_properties(UrbanLensFixtures PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(UrbanLensFixtures PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(UrbanLensFixtures PUBLIC VTK::CommonCore VTK::CommonDataModel)
