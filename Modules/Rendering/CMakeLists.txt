vtk_module_add_module(UrbanLens::Rendering
  CLASSES vtkPanoramaPass vtkMCOPPanorama
  SOURCES PanoramaGeometry.cxx
  PRIVATE_HEADERS PanoramaGeometry.h)
