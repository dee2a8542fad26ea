pcavr_module(core
  SOURCES config.cpp csv.cpp files.cpp heap_reuse.cpp interrupt.cpp json.cpp tool_path.cpp worker_pool.cpp yaml.cpp
  DEPS Eigen3::Eigen yaml-cpp)
target_compile_definitions(pcavr_core PRIVATE PCAVR_SOURCE_ROOT="${PCAVR_SOURCE_ROOT}")
# The version is public: outputs record it.
target_compile_definitions(pcavr_core PUBLIC PCAVR_VERSION="${PROJECT_VERSION}")
