add_executable(baseline_pi_agm baseline_pi_agm.cpp)
target_link_libraries(baseline_pi_agm PRIVATE MPFR::MPFR)

find_package(benchmark REQUIRED)
add_executable(bench_eval bench_eval.cpp)
target_link_libraries(bench_eval PRIVATE qwell::qwell benchmark::benchmark)

add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE qwell::qwell benchmark::benchmark)
