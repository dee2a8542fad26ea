# Haptic constraints: point-set implicit surface, regional constraint (proxy), LAFF guidance,
# robot-centred potential force field, device output. Depends on core and cloud (spatial index).
file(GLOB pcavr_haptics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pcavr_module(haptics SOURCES ${pcavr_haptics_sources} DEPS pcavr::core pcavr::cloud)
# The implicit-surface kernel is built once per instruction-set level and picked at run time.
# No FMA contraction keeps every build's sums bit-identical; -Wno-psabi silences GCC's note that
# 64-byte vectors pass differently with and without AVX-512 (they never cross these files).
set(kernel_flags -ffp-contract=off -Wno-psabi)
set_source_files_properties(kernel_baseline.cpp PROPERTIES COMPILE_OPTIONS "${kernel_flags}")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "${kernel_flags};-mavx2")
  # (GCC 12 warns falsely about _mm512_sqrt_ps's undefined source operand.)
  set_source_files_properties(kernel_avx512.cpp PROPERTIES COMPILE_OPTIONS "${kernel_flags};-mavx512f;-Wno-maybe-uninitialized")
endif()
