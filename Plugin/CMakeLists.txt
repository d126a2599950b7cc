# One server-manager XML per proxy, all in this folder.
file(GLOB surfelkit_xmls CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.xml")
paraview_add_plugin(SurfelKit
  VERSION "${PROJECT_VERSION}"
  MODULES SurfelKit::Common SurfelKit::Filters SurfelKit::Readers SurfelKit::Writers
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Common/vtk.module"
    "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
    "${PROJECT_SOURCE_DIR}/Readers/vtk.module"
    "${PROJECT_SOURCE_DIR}/Writers/vtk.module"
  SERVER_MANAGER_XML ${surfelkit_xmls}
  SOURCES SurfelSplatDefaults.cxx
  XML_DOCUMENTATION OFF)
target_link_libraries(SurfelKit PRIVATE ParaView::RemotingServerManager ParaView::RemotingCore VTK::CommonCore)
