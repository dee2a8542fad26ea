# Synthetic Kinect: offscreen OSMesa rendering through MuJoCo, the Kinect v1 noise model, ground
# truth from the simulation. Uses the cloud module's plain image and cloud types (headers only).
file(GLOB pcavr_sensor_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pcavr_module(sensor SOURCES ${pcavr_sensor_sources} DEPS pcavr::core pcavr::sim pcavr::cloud mujoco::mujoco PkgConfig::OSMESA)
target_link_libraries(pcavr_sensor PRIVATE ${OpenCV_LIBS})
# The quantiser's and the pixel pass's AVX-512 builds: no contraction into FMAs (the same bits as the SSE2 path); GCC
# 12's AVX-512 headers warn about their own undefined vectors.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(kinect_quantise_avx512.cpp kinect_pixel_pass_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-ffp-contract=off;$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")
endif()
