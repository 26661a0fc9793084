vtk_module_add_module(UrbanLens::Interaction
  CLASSES vtkPanoramaNavigation vtkBookmarkStore vtkCameraHabits vtkViewObstruction vtkViewHistory)
vtk_module_link(UrbanLens::Interaction PRIVATE JsonCpp::JsonCpp)
