# Google Benchmark programs: built, not run by ctest.
find_package(benchmark REQUIRED)
add_executable(bench_sensor_pipeline bench_sensor_pipeline.cpp)
target_link_libraries(bench_sensor_pipeline PRIVATE pcavr::sensor pcavr::cloud pcavr::sim benchmark::benchmark)
pcavr_warnings(bench_sensor_pipeline)
