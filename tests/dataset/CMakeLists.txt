pcavr_add_module_tests(dataset DEPS pcavr::sensor pcavr::sim)
# The dataset CLI test runs the pcavr executable and the Python reader.
target_compile_definitions(dataset_cli PRIVATE PCAVR_EXE="$<TARGET_FILE:pcavr>" PCAVR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(dataset_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(dataset_cli pcavr)
# The deflate filter's test inflates with zlib itself.
find_package(ZLIB REQUIRED)
target_link_libraries(dataset_h5_deflate PRIVATE ZLIB::ZLIB)
