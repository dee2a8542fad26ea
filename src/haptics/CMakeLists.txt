# Haptic constraints: point-set implicit surface, regional constraint (proxy), LAFF guidance,
# robot-centred potential force field, device output. Depends on core and cloud (spatial index).
file(GLOB pcavr_haptics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pcavr_module(haptics SOURCES ${pcavr_haptics_sources} DEPS pcavr::core pcavr::cloud)
# OpenMP SIMD pragmas only (no runtime, no threads): vectorised sums in implicit_surface.cpp.
target_compile_options(pcavr_haptics PRIVATE -fopenmp-simd)
