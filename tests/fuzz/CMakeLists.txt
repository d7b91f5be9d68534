# libFuzzer target for qwell check's input parser, built with clang apart from
# the main build so that only the parser is instrumented. The test suite
# configures, builds and runs it for a short bounded time (fuzz_smoke.sh).
cmake_minimum_required(VERSION 3.21)
project(qwell_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/../../cmake")
find_package(Boost 1.74 REQUIRED)
find_package(MPFI REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
add_executable(fuzz_check_input
  fuzz_check_input.cpp
  ${root}/src/qwell/check/check_input.cpp
  ${root}/src/qwell/check/check_text.cpp
  ${root}/src/qwell/tables/table_layout.cpp
  ${root}/src/qwell/model/call_syntax.cpp
  ${root}/src/qwell/precision/exact_decimal.cpp
  ${root}/src/qwell/precision/working_precision.cpp
)
target_include_directories(fuzz_check_input PRIVATE ${root}/src)
target_compile_options(fuzz_check_input PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_check_input PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_check_input PRIVATE Boost::headers MPFI::MPFI nlohmann_json::nlohmann_json)
# Boost.Multiprecision's MPFR/MPFI headers parsed once, not in each source (as in the main build).
target_precompile_headers(fuzz_check_input PRIVATE <boost/multiprecision/mpfi.hpp> <boost/multiprecision/mpfr.hpp>)
