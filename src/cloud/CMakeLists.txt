# Point clouds: the shared cloud type, PCD I/O, filters, registration, segmentation, spatial index.
# Every .cpp in this folder belongs to the module.
file(GLOB pcavr_cloud_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pcavr_module(cloud SOURCES ${pcavr_cloud_sources} DEPS pcavr::core)
# PCL and OpenCV are private: their headers stay inside this module's .cpp files.
target_include_directories(pcavr_cloud SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(pcavr_cloud PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(pcavr_cloud PRIVATE pcl_common pcl_io pcl_kdtree pcl_octree pcl_search pcl_filters ${OpenCV_LIBS})
# The 5x5x5 median's row kernel, built once per instruction-set level and picked at run time
# (exact operations only: every build gives the same bits). -Wno-psabi: GCC's note on wide
# vector arguments, which never cross these files.
set_source_files_properties(median_kernel_baseline.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(median_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi;-mavx2")
  set_source_files_properties(median_kernel_avx512.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi;-mavx512f")
  # The index build's per-point passes, 8 and 16 points a step (the same bits as the baseline;
  # GCC's warnings on its own AVX-512 intrinsics' undefined registers silenced).
  set_source_files_properties(index_pass_avx2.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi;-mavx2;-ffp-contract=off")
  set_source_files_properties(index_pass_avx512.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi;-mavx512f;-ffp-contract=off;$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized;-Wno-uninitialized>")
endif()
