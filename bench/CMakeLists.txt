add_executable(baseline_pi_agm baseline_pi_agm.cpp)
target_link_libraries(baseline_pi_agm PRIVATE MPFR::MPFR)
