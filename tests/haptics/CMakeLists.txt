# test_engine_kinect.cpp renders the work cell through the synthetic Kinect (sensor, sim).
pcavr_add_module_tests(haptics DEPS pcavr::sensor pcavr::sim)
# The probe command end to end: the test runs the pcavr executable.
if(TARGET haptics_probe_command AND TARGET pcavr)
  add_dependencies(haptics_probe_command pcavr)
  target_compile_definitions(haptics_probe_command PRIVATE PCAVR_EXECUTABLE="$<TARGET_FILE:pcavr>")
endif()
