# Runs the pcavr executable itself: exit codes, messages, outputs.
pcavr_add_test(app_cli SOURCES test_cli.cpp DEPS pcavr::core)
target_compile_definitions(app_cli PRIVATE PCAVR_EXE="$<TARGET_FILE:pcavr>")
add_dependencies(app_cli pcavr)
