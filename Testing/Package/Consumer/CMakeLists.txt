# SPDX-License-Identifier: BSD-3-Clause
# A project of its own that uses an installed UrbanLens, as a user's would
# (Testing/CMakeLists.txt configures, builds and runs it against the install
# tree). URBANLENS_EXTRA_COMPONENT asks for one more component: the test of
# a missing component sets it to one that does not exist, the test of the
# version file asks for URBANLENS_REQUEST_VERSION instead of 0.1.
cmake_minimum_required(VERSION 3.16)
project(UrbanLensConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)

if (NOT URBANLENS_REQUEST_VERSION)
  set(URBANLENS_REQUEST_VERSION 0.1)
endif ()
# Core for vtkUrbanLensPalette, IO for the reader; Rendering needs Facades.
find_package(UrbanLens ${URBANLENS_REQUEST_VERSION} REQUIRED COMPONENTS Core IO Rendering ${URBANLENS_EXTRA_COMPONENT})
foreach (_target IN ITEMS UrbanLens::Core UrbanLens::IO UrbanLens::Rendering)
  if (NOT TARGET ${_target})
    message(FATAL_ERROR "find_package(UrbanLens COMPONENTS Core IO Rendering) did not define ${_target}")
  endif ()
endforeach ()
# The third-party packages of those modules (and of Facades, which Rendering
# uses), found by UrbanLensConfig.cmake itself: this project asks for none.
foreach (_target IN ITEMS PROJ::proj OpenEXR::OpenEXR ZLIB::ZLIB PNG::PNG JPEG::JPEG CGAL::CGAL)
  if (NOT TARGET ${_target})
    message(FATAL_ERROR "find_package(UrbanLens) did not find the package of ${_target}")
  endif ()
endforeach ()
if (NOT GeographicLib_FOUND)
  message(FATAL_ERROR "find_package(UrbanLens) did not find GeographicLib")
endif ()
message(STATUS "UrbanLens ${UrbanLens_VERSION} from ${UrbanLens_DIR}")

add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE UrbanLens::Core UrbanLens::IO UrbanLens::Rendering)
target_compile_definitions(consumer PRIVATE URBANLENS_VERSION="${UrbanLens_VERSION}")
