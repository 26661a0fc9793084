# SPDX-License-Identifier: BSD-3-Clause
vtk_module_add_module(UrbanLens::Facades
  CLASSES vtkFacadeExtractor vtkMCOPCameraRig vtkCityGMLTriangulator
  SOURCES FootprintPolygons.cxx PolygonTriangulation.cxx vtkMCOPCameraTable.cxx MCOPLayout.cxx FootprintGeneralization.cxx
  HEADERS vtkMCOPCameraTable.h
  PRIVATE_HEADERS FacadePieces.h FootprintPolygons.h PolygonTriangulation.h NamedArrays.h MCOPLayout.h FootprintGeneralization.h)
vtk_module_link(UrbanLens::Facades PRIVATE CGAL::CGAL)
