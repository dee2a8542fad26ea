cmake_minimum_required(VERSION 3.25)
# C is enabled as well as C++: VTK's CMake config (pulled in by PCL) needs MPI::MPI_C.
project(pcavr VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PCAVR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PCAVR_BUILD_BENCHMARKS "Build the Google Benchmark programs in tests/bench" ON)
option(PCAVR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PCAVR_FUZZ "Build only the libFuzzer targets of tests/fuzz (clang; scripts/fuzz)" OFF)
if(PCAVR_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PCAVR_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()

find_program(PCAVR_CCACHE ccache)
if(PCAVR_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PCAVR_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${PCAVR_CCACHE})
endif()

if(PCAVR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian 12 packages only (scripts/setup installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco videoio photo)
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree octree search filters)

# Where the shipped models, scenes and configs live, compiled in so that the binary finds them
# from any working directory.
set(PCAVR_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

# Warnings for our own code only (third-party headers are included as SYSTEM).
function(pcavr_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

# One library per module: pcavr_module(NAME SOURCES... DEPS ...) defines pcavr_NAME and pcavr::NAME.
function(pcavr_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(pcavr_${name} STATIC ${ARG_SOURCES})
  add_library(pcavr::${name} ALIAS pcavr_${name})
  target_include_directories(pcavr_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(pcavr_${name} PUBLIC ${ARG_DEPS})
  pcavr_warnings(pcavr_${name})
endfunction()

# The fuzz build compiles the parsers it exercises itself: nothing else of the project.
if(PCAVR_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(src)

if(PCAVR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
