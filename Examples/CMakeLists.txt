add_subdirectory(Cxx)
if (SURFELKIT_BUILD_TESTING)
  # Every example runs as a test too; the folder converter needs a folder (below).
  file(GLOB surfelkit_python_examples CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Python/*.py")
  # The collection workflow has subcommands and its own tests below.
  list(REMOVE_ITEM surfelkit_python_examples "${CMAKE_CURRENT_SOURCE_DIR}/Python/gdm_collection.py")
  list(REMOVE_ITEM surfelkit_python_examples "${CMAKE_CURRENT_SOURCE_DIR}/Python/surfelize_folder.py")
  foreach (example IN LISTS surfelkit_python_examples)
    get_filename_component(example_name "${example}" NAME_WE)
    add_test(NAME "Example.${example_name}"
      COMMAND "${SURFELKIT_X_LAUNCHER}" "${SURFELKIT_PVPYTHON}" --force-offscreen-rendering "${example}"
              --plugin "$<TARGET_FILE:SurfelKit>" --output "${CMAKE_BINARY_DIR}/Testing/Temporary/${example_name}.png")
    set_tests_properties("Example.${example_name}" PROPERTIES TIMEOUT 300 RESOURCE_LOCK x_display)
    # An example with a baseline picture is an image regression test too: its output is
    # compared as VTK's C++ image tests compare theirs.
    set(baseline "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline/${example_name}.png")
    if (EXISTS "${baseline}")
      set_tests_properties("Example.${example_name}" PROPERTIES FIXTURES_SETUP "picture_${example_name}")
      add_test(NAME "Example.${example_name}.image"
        COMMAND "${SURFELKIT_PVPYTHON}" "${PROJECT_SOURCE_DIR}/Testing/Python/compare_image.py"
                "${CMAKE_BINARY_DIR}/Testing/Temporary/${example_name}.png" "${baseline}")
      set_tests_properties("Example.${example_name}.image" PROPERTIES TIMEOUT 120
        FIXTURES_REQUIRED "picture_${example_name}")
    endif ()
  endforeach ()

  # surfelize_folder.py on a folder of three small meshes in three formats: the OFF
  # tetrahedron of Testing/Data, a cube as an ASCII STL triangle soup and a pyramid with
  # vertex colours as ASCII PLY (both written here).
  set(folder "${CMAKE_BINARY_DIR}/Testing/Temporary/surfelize_folder")
  file(REMOVE_RECURSE "${folder}/in")
  file(MAKE_DIRECTORY "${folder}/in")
  configure_file("${PROJECT_SOURCE_DIR}/Testing/Data/tetrahedron.off" "${folder}/in/tetrahedron.off" COPYONLY)
  set(stl "solid cube\n")
  foreach (facet IN ITEMS
      "0 0 -1|0 0 0|0 1 0|1 1 0" "0 0 -1|0 0 0|1 1 0|1 0 0" "0 0 1|0 0 1|1 0 1|1 1 1" "0 0 1|0 0 1|1 1 1|0 1 1"
      "0 -1 0|0 0 0|1 0 0|1 0 1" "0 -1 0|0 0 0|1 0 1|0 0 1" "0 1 0|0 1 0|0 1 1|1 1 1" "0 1 0|0 1 0|1 1 1|1 1 0"
      "-1 0 0|0 0 0|0 0 1|0 1 1" "-1 0 0|0 0 0|0 1 1|0 1 0" "1 0 0|1 0 0|1 1 0|1 1 1" "1 0 0|1 0 0|1 1 1|1 0 1")
    string(REPLACE "|" ";" parts "${facet}")
    list(GET parts 0 n)
    list(GET parts 1 a)
    list(GET parts 2 b)
    list(GET parts 3 c)
    string(APPEND stl " facet normal ${n}\n  outer loop\n   vertex ${a}\n   vertex ${b}\n   vertex ${c}\n  endloop\n endfacet\n")
  endforeach ()
  string(APPEND stl "endsolid cube\n")
  file(WRITE "${folder}/in/cube.stl" "${stl}")
  file(WRITE "${folder}/in/pyramid.ply" "ply\nformat ascii 1.0\nelement vertex 5\n"
    "property float x\nproperty float y\nproperty float z\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
    "element face 5\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 255 255 0\n0.5 0.5 1 255 255 255\n"
    "4 0 3 2 1\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n")
  add_test(NAME Example.surfelize_folder
    COMMAND "${SURFELKIT_X_LAUNCHER}" "${SURFELKIT_PVPYTHON}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/Python/surfelize_folder.py" "${folder}/in" "${folder}/out"
            --plugin "$<TARGET_FILE:SurfelKit>" --spacing 0.01)
  set_tests_properties(Example.surfelize_folder PROPERTIES TIMEOUT 300 RESOURCE_LOCK x_display
    FIXTURES_SETUP surfelize_folder_out)
  # What it wrote, read back and checked against the three meshes.
  add_test(NAME Example.surfelize_folder.check
    COMMAND "${SURFELKIT_X_LAUNCHER}" "${SURFELKIT_PVPYTHON}" --force-offscreen-rendering
            "${PROJECT_SOURCE_DIR}/Testing/Python/check_surfelize_folder.py" "${folder}/out")
  set_tests_properties(Example.surfelize_folder.check PROPERTIES TIMEOUT 300 RESOURCE_LOCK x_display
    FIXTURES_REQUIRED surfelize_folder_out
    ENVIRONMENT "SURFELKIT_PLUGIN=$<TARGET_FILE:SurfelKit>;SURFELKIT_DATA_DIR=${PROJECT_SOURCE_DIR}/Testing/Data;PYTHONPATH=${PROJECT_SOURCE_DIR}/Testing/Python")
endif ()

if (SURFELKIT_BUILD_TESTING)
  # gdm_collection.py end to end on a small generated collection (6 bent-shape classes x 4
  # poses of 3,000 surfels, M = 64, B = 8): build the database, query it with a pose that
  # is not in it, evaluate it against the classification; then the same build on 2 MPI
  # ranks must give byte-identical descriptor files.
  set(gdm_work "${CMAKE_BINARY_DIR}/Testing/Temporary/gdm_collection")
  set(gdm_script "${CMAKE_CURRENT_SOURCE_DIR}/Python/gdm_collection.py")
  set(gdm_build_options --plugin "$<TARGET_FILE:SurfelKit>" --models "${gdm_work}/models"
    --reference-count 64 --bin-count 8)
  add_test(NAME Example.gdm_collection.data
    COMMAND ${CMAKE_COMMAND} -E rm -rf "${gdm_work}")
  add_test(NAME Example.gdm_collection.models
    COMMAND BenchRetrieval --write-collection "${gdm_work}/models" --surfels 3000)
  add_test(NAME Example.gdm_collection.queries
    COMMAND BenchRetrieval --write-collection "${gdm_work}/queries" --surfels 2500 --poses 5)
  add_test(NAME Example.gdm_collection.build
    COMMAND "${SURFELKIT_PVPYTHON}" "${gdm_script}" build ${gdm_build_options} --database "${gdm_work}/database")
  add_test(NAME Example.gdm_collection.query
    COMMAND "${SURFELKIT_PVPYTHON}" "${gdm_script}" query --plugin "$<TARGET_FILE:SurfelKit>"
            --database "${gdm_work}/database" --model "${gdm_work}/queries/spider-4.ply" --expect-first spider)
  add_test(NAME Example.gdm_collection.evaluate
    COMMAND "${SURFELKIT_PVPYTHON}" "${gdm_script}" evaluate --plugin "$<TARGET_FILE:SurfelKit>"
            --database "${gdm_work}/database" --classification "${gdm_work}/models/classes.cla"
            --image "${gdm_work}/distance_matrix.png" --require-nn 1.0 --require-rp 0.9)
  set_tests_properties(Example.gdm_collection.data PROPERTIES FIXTURES_SETUP gdm_clean)
  set_tests_properties(Example.gdm_collection.models Example.gdm_collection.queries PROPERTIES
    FIXTURES_REQUIRED gdm_clean FIXTURES_SETUP gdm_models)
  set_tests_properties(Example.gdm_collection.build PROPERTIES
    FIXTURES_REQUIRED gdm_models FIXTURES_SETUP gdm_database TIMEOUT 300)
  set_tests_properties(Example.gdm_collection.query Example.gdm_collection.evaluate PROPERTIES
    FIXTURES_REQUIRED "gdm_models;gdm_database" TIMEOUT 300)
  find_program(SURFELKIT_MPIEXEC NAMES mpiexec)
  if (SURFELKIT_MPIEXEC)
    # Root needs --allow-run-as-root; --oversubscribe lets 2 ranks start on machines
    # that report fewer slots.
    add_test(NAME Example.gdm_collection.mpi_build
      COMMAND "${SURFELKIT_MPIEXEC}" --allow-run-as-root --oversubscribe -n 2 "${SURFELKIT_PVBATCH}" --symmetric
              "${gdm_script}" build ${gdm_build_options} --database "${gdm_work}/database-mpi")
    add_test(NAME Example.gdm_collection.mpi_identical
      COMMAND "${SURFELKIT_PVPYTHON}" "${gdm_script}" compare "${gdm_work}/database" "${gdm_work}/database-mpi")
    set_tests_properties(Example.gdm_collection.mpi_build PROPERTIES
      FIXTURES_REQUIRED gdm_models FIXTURES_SETUP gdm_database_mpi TIMEOUT 300)
    set_tests_properties(Example.gdm_collection.mpi_identical PROPERTIES
      FIXTURES_REQUIRED "gdm_database;gdm_database_mpi")
  else ()
    message(STATUS "mpiexec not found: the 2-rank descriptor database test is not registered")
  endif ()
endif ()
