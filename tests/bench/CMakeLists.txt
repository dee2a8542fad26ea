find_package(benchmark REQUIRED)

# Estimator update cost (issue 5): BM_EstimatorUpdate/<method>, BM_BslsUpdate/<N>.
add_executable(bench_estimation bench_estimation.cpp)
target_link_libraries(bench_estimation PRIVATE pcavr::estimation benchmark::benchmark)
pcavr_warnings(bench_estimation)
