cmake_minimum_required(VERSION 3.16)
# C is needed: ParaView's config probes MPI and HDF5 with the C compiler.
project(SurfelKit VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
# A static plugin cannot be loaded by ParaView: build everything shared.
set(BUILD_SHARED_LIBS ON)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

find_package(ParaView 5.11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)

option(SURFELKIT_BUILD_TESTING "Build the SurfelKit tests and benchmarks" ON)

# Layer 1: the algorithms, plain C++ without VTK.
add_subdirectory(Filters/Core)

# Layers 2 and 3: the VTK modules, built through the ParaView plugin.
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS surfelkit_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-plugins"
  PLUGINS ${surfelkit_plugins}
  AUTOLOAD ${surfelkit_plugins})

if (SURFELKIT_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
add_subdirectory(Examples)
