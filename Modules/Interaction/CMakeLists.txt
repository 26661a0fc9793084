# SPDX-License-Identifier: BSD-3-Clause
vtk_module_add_module(UrbanLens::Interaction
  CLASSES vtkPanoramaNavigation vtkBookmarkStore vtkCameraHabits vtkViewObstruction vtkViewHistory vtkMeasurementSnap vtkLabelOcclusion)
