# SurfelKitCore: every algorithm in plain C++17 (Eigen, nanoflann, no VTK).
# Static and position independent so that it links privately into the VTK modules.
file(GLOB_RECURSE surfelkit_core_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(SurfelKitCore STATIC ${surfelkit_core_sources})
set_target_properties(SurfelKitCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(SurfelKitCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<BUILD_INTERFACE:${NANOFLANN_INCLUDE_DIR}>")
target_link_libraries(SurfelKitCore PUBLIC Eigen3::Eigen)
find_package(Threads REQUIRED)
target_link_libraries(SurfelKitCore PUBLIC Threads::Threads)
target_compile_options(SurfelKitCore PRIVATE -Wall -Wextra)
