# SPDX-License-Identifier: BSD-3-Clause
# The UrbanLens modules the plugin builds, by name: the rest of each
# module's dependencies among Modules/*/vtk.module (all scanned) come along
# by themselves, so a module split off one of these needs no change here.
set(_urbanlens_plugin_modules
  UrbanLens::Core
  UrbanLens::IO
  UrbanLens::Facades
  UrbanLens::Rendering
  UrbanLens::Thematic
  UrbanLens::CityView
  # The glue of the plugin's proxies (Filters/): the city reader as
  # partitions, the filters on it.
  UrbanLens::ParaViewFilters)
vtk_module_find_modules(_urbanlens_module_files "${CMAKE_CURRENT_SOURCE_DIR}/../../../Modules")
list(APPEND _urbanlens_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module")
paraview_add_plugin(UrbanLens
  VERSION "${PROJECT_VERSION}"
  MODULES ${_urbanlens_plugin_modules}
  MODULE_FILES ${_urbanlens_module_files}
  # The modules' tests run in the main project, against VTK 9.1.
  MODULE_ARGS TEST_DIRECTORY_NAME NONE
  # Help pages from the XML would need Qt's development packages.
  XML_DOCUMENTATION OFF
  SERVER_MANAGER_XML UrbanLensReaders.xml UrbanLensFilters.xml)
