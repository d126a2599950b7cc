# Tests live here, beside (not inside) the VTK module folders: the module system would
# otherwise pick them up as module tests.
set(SURFELKIT_TEST_OUTPUT "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${SURFELKIT_TEST_OUTPUT}")
set(SURFELKIT_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(SURFELKIT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data")
# The launcher of every test that opens an X display (see the script for why); cached so
# that the examples' tests see it too.
set(SURFELKIT_X_LAUNCHER "${CMAKE_CURRENT_SOURCE_DIR}/run-retrying-x.sh" CACHE INTERNAL "")

# Unit tests on Core: one GoogleTest binary, each TEST a ctest entry.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB surfelkit_unit_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Unit/*.cpp")
add_executable(SurfelKitUnitTests ${surfelkit_unit_sources})
target_link_libraries(SurfelKitUnitTests PRIVATE SurfelKitCore GTest::gtest GTest::gtest_main)
target_compile_definitions(SurfelKitUnitTests PRIVATE
  "SURFELKIT_TEST_OUTPUT=\"${SURFELKIT_TEST_OUTPUT}\""
  "SURFELKIT_DATA_DIR=\"${SURFELKIT_DATA_DIR}\"")
gtest_discover_tests(SurfelKitUnitTests TEST_PREFIX "Unit." DISCOVERY_TIMEOUT 60)

# Failure injection: a binary of its own, since it replaces the global operator new and
# lowers process limits.
add_executable(SurfelKitFaultTests "${CMAKE_CURRENT_SOURCE_DIR}/Faults/TestWorkerFailures.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/Faults/TestFileLimits.cpp")
target_link_libraries(SurfelKitFaultTests PRIVATE SurfelKitCore GTest::gtest GTest::gtest_main ${CMAKE_DL_LIBS})
target_compile_definitions(SurfelKitFaultTests PRIVATE "SURFELKIT_TEST_OUTPUT=\"${SURFELKIT_TEST_OUTPUT}\"")
gtest_discover_tests(SurfelKitFaultTests TEST_PREFIX "Faults." DISCOVERY_TIMEOUT 60)

# VTK C++ pipeline and image-regression tests: one program per Cxx/Test*.cxx.
file(GLOB surfelkit_cxx_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Cxx/Test*.cxx")
foreach (test_source IN LISTS surfelkit_cxx_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(${test_name} "${test_source}")
  target_link_libraries(${test_name} PRIVATE
    SurfelKit::Filters SurfelKit::Readers SurfelKit::Writers
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonTransforms VTK::FiltersCore VTK::FiltersGeneral
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::TestingRendering)
  vtk_module_autoinit(TARGETS ${test_name} MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
  add_test(NAME "Cxx.${test_name}"
    COMMAND "${SURFELKIT_X_LAUNCHER}" $<TARGET_FILE:${test_name}> -T "${SURFELKIT_TEST_OUTPUT}" -V "${SURFELKIT_BASELINE_DIR}/${test_name}.png"
            -D "${SURFELKIT_DATA_DIR}")
  set_tests_properties("Cxx.${test_name}" PROPERTIES RESOURCE_LOCK x_display)
endforeach ()

# pvpython tests: every proxy through the loaded plugin.
find_program(SURFELKIT_PVPYTHON NAMES pvpython REQUIRED)
find_program(SURFELKIT_PVBATCH NAMES pvbatch REQUIRED)
file(GLOB surfelkit_python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_*.py")
foreach (test_script IN LISTS surfelkit_python_tests)
  get_filename_component(test_name "${test_script}" NAME_WE)
  # The same script through pvpython and through pvbatch (the batch executable loads
  # plugins the same way but has no client).
  foreach (runner IN ITEMS pvpython pvbatch)
    if (runner STREQUAL "pvpython")
      set(runner_program "${SURFELKIT_PVPYTHON}")
    else ()
      set(runner_program "${SURFELKIT_PVBATCH}")
    endif ()
    # Each runner writes its scratch files apart, so both may run at once.
    file(MAKE_DIRECTORY "${SURFELKIT_TEST_OUTPUT}/${runner}")
    add_test(NAME "Python.${runner}.${test_name}"
      COMMAND "${SURFELKIT_X_LAUNCHER}" "${runner_program}" --force-offscreen-rendering "${test_script}")
    set_tests_properties("Python.${runner}.${test_name}" PROPERTIES
      ENVIRONMENT "SURFELKIT_PLUGIN=$<TARGET_FILE:SurfelKit>;SURFELKIT_TEST_OUTPUT=${SURFELKIT_TEST_OUTPUT}/${runner};SURFELKIT_BASELINE_DIR=${SURFELKIT_BASELINE_DIR};SURFELKIT_DATA_DIR=${SURFELKIT_DATA_DIR};PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/Python"
      TIMEOUT 300
      # A script whose data is not there (surfelkit_testing.cgal_data) says so.
      SKIP_RETURN_CODE 77
      # Two OpenGL clients opening windows on one Xvfb at once can fail to connect
      # (and one alone now and then does: the launcher).
      RESOURCE_LOCK x_display)
  endforeach ()
endforeach ()

# Benchmarks print one JSON object each; they are programs, never pass/fail on speed.
# Their --quick runs are checked for valid JSON only, so that a benchmark that breaks or
# prints NaN does not go unnoticed (BenchRealMeshGeodesics needs CGAL's ground truth
# files first: scripts/bench-real-meshes.sh).
file(GLOB surfelkit_benchmarks CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Benchmarks/*.cpp")
foreach (bench_source IN LISTS surfelkit_benchmarks)
  get_filename_component(bench_name "${bench_source}" NAME_WE)
  add_executable(${bench_name} "${bench_source}")
  target_link_libraries(${bench_name} PRIVATE SurfelKitCore)
endforeach ()
find_program(SURFELKIT_PYTHON3 NAMES python3 REQUIRED)
foreach (bench_name IN ITEMS BenchGraphGeodesics BenchEnergyGeodesics BenchRetrieval BenchSphericalMapping BenchSurfelizer
    BenchPointSetTopology)
  # BenchSurfelizer and BenchPointSetTopology read CGAL's meshes: SURFELKIT_CGAL_DATA, or skipped.
  set(data_option "")
  if (bench_name MATCHES "^(BenchSurfelizer|BenchPointSetTopology)$")
    set(data_option "--cgal-data")
  endif ()
  add_test(NAME "Benchmark.${bench_name}.json"
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/check-benchmark-json.sh" ${data_option} $<TARGET_FILE:${bench_name}> --quick)
  set_tests_properties("Benchmark.${bench_name}.json" PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
    ENVIRONMENT "SURFELKIT_PYTHON3=${SURFELKIT_PYTHON3}")
endforeach ()

# Exact polyhedral geodesics on real meshes (ground truth for BenchRealMeshGeodesics),
# only when CGAL is there: it is GPL, header-only, and never part of the plugin, so a
# machine without libcgal-dev just skips this one program.
find_package(CGAL QUIET)
if (CGAL_FOUND)
  add_executable(ExactMeshGeodesics "${CMAKE_CURRENT_SOURCE_DIR}/Benchmarks/cgal/ExactMeshGeodesics.cpp")
  target_link_libraries(ExactMeshGeodesics PRIVATE CGAL::CGAL)
else ()
  message(STATUS "CGAL not found: ExactMeshGeodesics (real-mesh ground truth) is not built")
endif ()
