# Google Benchmark programs (built, not run by ctest). Each executable is self-contained.
find_package(benchmark REQUIRED)

# bench_haptics: spatial index build and the full haptic tick on Kinect-sized clouds, for the
# pcavr, pcl_kdtree and pcl_octree back-ends.
add_executable(bench_haptics bench_haptics.cpp)
target_include_directories(bench_haptics PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_haptics PRIVATE pcavr::haptics benchmark::benchmark)
pcavr_warnings(bench_haptics)
