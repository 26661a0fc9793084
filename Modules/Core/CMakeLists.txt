# SPDX-License-Identifier: BSD-3-Clause
# Not IO: what the other modules share (Rendering, Thematic, Interaction and
# CityView need these and no reader).
vtk_module_add_module(UrbanLens::Core
  CLASSES vtkUrbanLensMessages vtkUrbanLensOutputWindow vtkUrbanLensFileSet vtkUrbanLensHugePages
          vtkUrbanLensImageReader vtkUrbanLensPalette
  # The one way every module and command writes JSON (jsoncpp, full precision).
  SOURCES UrbanLensJson.cxx
  HEADERS UrbanLensJson.h)
# libpng and libjpeg directly: VTK 9.1's readers crash (PNG) or leak (JPEG)
# on broken files (vtkUrbanLensImageReader).
vtk_module_find_package(PACKAGE PNG)
vtk_module_find_package(PACKAGE JPEG)
vtk_module_link(UrbanLens::Core PRIVATE PNG::PNG JPEG::JPEG)
