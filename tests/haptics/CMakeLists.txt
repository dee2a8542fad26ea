pcavr_add_module_tests(haptics)
# The probe command end to end: the test runs the pcavr executable.
if(TARGET haptics_probe_command AND TARGET pcavr)
  add_dependencies(haptics_probe_command pcavr)
  target_compile_definitions(haptics_probe_command PRIVATE PCAVR_EXECUTABLE="$<TARGET_FILE:pcavr>")
endif()
