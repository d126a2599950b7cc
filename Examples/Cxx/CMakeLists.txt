# A plain VTK C++ program using the SurfelKit modules, without ParaView.
add_executable(SurfelKitGeodesicsExample GeodesicsExample.cxx)
target_link_libraries(SurfelKitGeodesicsExample PRIVATE
  SurfelKit::Filters SurfelKit::Writers VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
if (SURFELKIT_BUILD_TESTING)
  add_test(NAME Example.Cxx.GeodesicsExample
    COMMAND SurfelKitGeodesicsExample "${CMAKE_BINARY_DIR}/Testing/Temporary/example_sphere.ply")
endif ()
