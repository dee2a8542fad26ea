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

# pcavr_add_module_tests(MODULE [DEPS ...]): one test executable per test_*.cpp in the calling
# folder, named <module>_<file>, linked with pcavr::<module> and DEPS.
function(pcavr_add_module_tests module)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
  foreach(src IN LISTS sources)
    get_filename_component(stem ${src} NAME_WE)
    string(REGEX REPLACE "^test_" "" stem ${stem})
    pcavr_add_test(${module}_${stem} SOURCES ${src} DEPS pcavr::${module} ${ARG_DEPS})
  endforeach()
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
