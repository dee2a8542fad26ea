find_package(GTest REQUIRED)

# pcavr_add_test(NAME SOURCES... DEPS ...): one GoogleTest executable, each TEST registered with
# CTest by gtest_discover_tests. Tests run from the source root so relative paths to models/,
# scenes/ and config/ resolve.
include(GoogleTest)
function(pcavr_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  pcavr_warnings(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB pcavr_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS pcavr_test_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    if(dir MATCHES "/bench$" AND NOT PCAVR_BUILD_BENCHMARKS)
      continue()
    endif()
    add_subdirectory(${dir})
  endif()
endforeach()
