pcavr_add_module_tests(sensor DEPS pcavr::cloud pcavr::sim)
# The capture test runs the pcavr executable.
if(TARGET sensor_capture AND TARGET pcavr)
  add_dependencies(sensor_capture pcavr)
  target_compile_definitions(sensor_capture PRIVATE PCAVR_EXE="$<TARGET_FILE:pcavr>")
endif()
