# SPDX-License-Identifier: BSD-3-Clause
set(_urbanlens_modules "${CMAKE_CURRENT_SOURCE_DIR}/../../../Modules")
paraview_add_plugin(UrbanLens
  VERSION "${PROJECT_VERSION}"
  MODULES UrbanLens::Core UrbanLens::IO
  MODULE_FILES "${_urbanlens_modules}/Core/vtk.module" "${_urbanlens_modules}/IO/vtk.module"
  # The modules' tests run in the main project, against VTK 9.1.
  MODULE_ARGS TEST_DIRECTORY_NAME NONE
  # Help pages from the XML would need Qt's development packages.
  XML_DOCUMENTATION OFF
  SERVER_MANAGER_XML UrbanLensReaders.xml)
