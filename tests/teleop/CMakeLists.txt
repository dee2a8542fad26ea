pcavr_add_module_tests(teleop)
target_compile_definitions(teleop_cli PRIVATE PCAVR_EXE="$<TARGET_FILE:pcavr>")
add_dependencies(teleop_cli pcavr)

# Every shipped scenario is a regression test: `pcavr check` holds it to its expect: block.
file(GLOB pcavr_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/scenarios/*.yaml)
foreach(f IN LISTS pcavr_scenarios)
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME scenario.${name} COMMAND pcavr check ${f} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.${name} PROPERTIES TIMEOUT 600)
endforeach()
