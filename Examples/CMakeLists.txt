add_subdirectory(Cxx)
if (SURFELKIT_BUILD_TESTING)
  # Every example runs as a test too.
  file(GLOB surfelkit_python_examples CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Python/*.py")
  foreach (example IN LISTS surfelkit_python_examples)
    get_filename_component(example_name "${example}" NAME_WE)
    add_test(NAME "Example.${example_name}"
      COMMAND "${SURFELKIT_PVPYTHON}" --force-offscreen-rendering "${example}"
              --plugin "$<TARGET_FILE:SurfelKit>" --output "${CMAKE_BINARY_DIR}/Testing/Temporary/${example_name}.png")
    set_tests_properties("Example.${example_name}" PROPERTIES TIMEOUT 300 RESOURCE_LOCK x_display)
  endforeach ()
endif ()
