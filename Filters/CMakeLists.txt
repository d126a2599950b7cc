# Every vtk*.h/.cxx pair in this folder is one wrapped class of the module.
file(GLOB surfelkit_headers RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/vtk*.h")
string(REPLACE ".h" "" surfelkit_classes "${surfelkit_headers}")
vtk_module_add_module(SurfelKit::Filters CLASSES ${surfelkit_classes})
vtk_module_link(SurfelKit::Filters PRIVATE SurfelKitCore)
