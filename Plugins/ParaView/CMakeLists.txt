# SPDX-License-Identifier: BSD-3-Clause
# The UrbanLens plugin for ParaView (issue 25), a project of its own: it is
# built against ParaView's VTK (Debian 12: ParaView 5.11 on VTK 9.2), which
# cannot be installed beside the VTK 9.1 the rest of UrbanLens builds on
# (scripts/paraview.sh builds it in a second Debian root). The modules are
# compiled from the same sources as for the CLI.
cmake_minimum_required(VERSION 3.16)
project(UrbanLensParaView VERSION 0.1.0 LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(BUILD_SHARED_LIBS ON)
# Only what a server-side plugin needs: all of ParaView would ask for Qt's
# development packages as well.
find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager VTKExtensionsCore)
# The VTK modules the UrbanLens modules use beyond those (the panorama and
# the city view render), from ParaView's own VTK.
find_package(VTK REQUIRED COMPONENTS
  CommonMath FiltersCore FiltersGeneral FiltersSources IOImage
  RenderingCore RenderingOpenGL2 RenderingFreeType opengl glew expat jsoncpp)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# What the modules link, found here as the top-level CMakeLists.txt does.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(CGAL REQUIRED)
# The modules link the system's jsoncpp as VTK 9.1 names it; ParaView's VTK
# carries a copy of its own under other names (vtkjsoncpp).
find_package(jsoncpp CONFIG REQUIRED)
if (NOT TARGET JsonCpp::JsonCpp)
  add_library(JsonCpp::JsonCpp INTERFACE IMPORTED)
  set_target_properties(JsonCpp::JsonCpp PROPERTIES INTERFACE_LINK_LIBRARIES jsoncpp_lib)
endif ()
find_package(OpenEXR 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
# The modules' tests belong to the main project.
set(URBANLENS_BUILD_TESTING OFF)
set(BUILD_TESTING OFF)

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/UrbanLens/paraview.plugin"
  PROVIDES_PLUGINS  plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS ${plugins}
  AUTOLOAD ${plugins})
