vtk_module_add_module(SurfelKit::Common
  NOWRAP_CLASSES vtkSurfelKitConversion)
# Public: the conversion header hands out Core views.
vtk_module_link(SurfelKit::Common PUBLIC SurfelKitCore)
