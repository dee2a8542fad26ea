pcavr_module(core
  SOURCES config.cpp csv.cpp files.cpp json.cpp yaml.cpp
  DEPS Eigen3::Eigen yaml-cpp)
target_compile_definitions(pcavr_core PRIVATE PCAVR_SOURCE_ROOT="${PCAVR_SOURCE_ROOT}")
