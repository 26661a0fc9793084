# SPDX-License-Identifier: BSD-3-Clause
# Glue only: every algorithm is a class of Modules/, wrapped here so that
# ParaView's proxies see one input (the city reader's partitions) and
# plain settings.
vtk_module_add_module(UrbanLens::ParaViewFilters
  CLASSES vtkUrbanLensCityReader vtkUrbanLensFacadeFilter vtkUrbanLensPanoramaFilter
    vtkUrbanLensSolarFilter vtkUrbanLensRasterIndexFilter vtkUrbanLensStyleWeightsFilter
  SOURCES UrbanLensCityInput.cxx
  PRIVATE_HEADERS UrbanLensCityInput.h)
