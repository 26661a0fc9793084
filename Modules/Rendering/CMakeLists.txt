vtk_module_add_module(UrbanLens::Rendering
  CLASSES vtkPanoramaPass vtkMCOPPanorama)
