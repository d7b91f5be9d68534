cmake_minimum_required(VERSION 3.21)
project(qwell VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Certified analytics of a particle escaping a truncated quartic well")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(QWELL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(QWELL_BUILD_BENCH "Build the benchmarks" ON)
# The atlas over MPI ranks (`mpirun -n R qwell atlas ...`); off by default, so the
# default build and the installed package never need MPI.
option(QWELL_MPI "Distribute the atlas over MPI ranks (OpenMPI's C API)" OFF)

# 1.81: Boost.Multiprecision's default precision is thread-local (PrecisionScope).
find_package(Boost 1.81 REQUIRED CONFIG)
find_package(GMP REQUIRED)
find_package(MPFR REQUIRED)
find_package(MPFI REQUIRED)
find_package(GiNaC REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# -Wno-restrict: GCC 12 reports false positives inside std::string at -O2/-O3
# (GCC bug 105329).
set(QWELL_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wno-restrict)

# ---- the library: the mathematics ----
add_library(qwell
  src/qwell/io/output_file.cpp
  src/qwell/precision/working_precision.cpp
  src/qwell/precision/interval_ops.cpp
  src/qwell/precision/interval_matrix2.cpp
  src/qwell/precision/exact_decimal.cpp
  src/qwell/precision/decimal_output.cpp
  src/qwell/precision/certify.cpp
  src/qwell/precision/certified_root.cpp
  src/qwell/elliptic/agm.cpp
  src/qwell/elliptic/theta3.cpp
  src/qwell/elliptic/complete_k.cpp
  src/qwell/elliptic/boost_estimates.cpp
  src/qwell/elliptic/complex_interval.cpp
  src/qwell/elliptic/nome.cpp
  src/qwell/elliptic/nome_series.cpp
  src/qwell/model/action_angle.cpp
  src/qwell/model/quadrature_estimates.cpp
  src/qwell/model/mechanisms.cpp
  src/qwell/model/special_points.cpp
  src/qwell/model/constants.cpp
  src/qwell/model/well_parameters.cpp
  src/qwell/model/fourier_coefficients.cpp
  src/qwell/model/resonance_manifold.cpp
  src/qwell/model/maximal_energy.cpp
  src/qwell/model/maximal_energy_first_pass.cpp
  src/qwell/model/envelope.cpp
  src/qwell/model/frequency_response.cpp
  src/qwell/model/call_syntax.cpp
  src/qwell/model/function_catalogue.cpp
  src/qwell/dynamics/free_orbit.cpp
  src/qwell/dynamics/taylor_integrator.cpp
  src/qwell/dynamics/reference_run.cpp
  src/qwell/dynamics/slow_flow.cpp
  src/qwell/dynamics/odeint_peers.cpp
  src/qwell/dynamics/interval_taylor.cpp
  src/qwell/dynamics/lohner_enclosure.cpp
  src/qwell/dynamics/certified_escape.cpp
  src/qwell/dynamics/validated_step.cpp
  src/qwell/dynamics/trajectory_maxima.cpp
  src/qwell/dynamics/averaged_energy.cpp
  src/qwell/atlas/chunk_distribution.cpp
  src/qwell/atlas/atlas_grid.cpp
  src/qwell/atlas/atlas_layers.cpp
  src/qwell/atlas/atlas_manifest.cpp
  src/qwell/atlas/atlas_assembly.cpp
  src/qwell/atlas/chunk_store.cpp
  src/qwell/atlas/phase_ensemble.cpp
  src/qwell/atlas/escape_set_lines.cpp
  src/qwell/atlas/box_counting.cpp
  src/qwell/tables/table_layout.cpp
  src/qwell/tables/csv.cpp
  src/qwell/tables/reference_tables.cpp
  src/qwell/check/check_input.cpp
  src/qwell/check/check_rows.cpp
  src/qwell/check/check_tolerance.cpp
  src/qwell/check/check_text.cpp
  src/qwell/check/ulp_summary.cpp
  src/qwell/check/trajectory_input.cpp
  src/qwell/check/trajectory_check.cpp
  src/qwell/figures/figure_support.cpp
  src/qwell/figures/figure_catalogue.cpp
  src/qwell/figures/action_angle_figures.cpp
  src/qwell/figures/saddle_energy_figure.cpp
  src/qwell/figures/phase_portraits.cpp
  src/qwell/figures/maximal_energy_map.cpp
  src/qwell/figures/escape_envelope_figure.cpp
  src/qwell/figures/frequency_response_figure.cpp
  src/qwell/figures/simulation_figures.cpp
  src/qwell/figures/atlas_figure.cpp
)
add_library(qwell::qwell ALIAS qwell)
target_include_directories(qwell PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:include>)
target_compile_features(qwell PUBLIC cxx_std_20)
target_link_libraries(qwell PUBLIC Boost::headers MPFI::MPFI MPFR::MPFR GMP::GMP PRIVATE nlohmann_json::nlohmann_json)
# Threads for `qwell constants --threads` (ConstantEngine::precompute) and the
# atlas's chunk queue: only those files are compiled with OpenMP.
find_package(OpenMP REQUIRED)
set_source_files_properties(src/qwell/model/constants.cpp src/qwell/atlas/chunk_distribution.cpp
  PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
target_link_libraries(qwell PRIVATE $<LINK_ONLY:OpenMP::OpenMP_CXX>)
if(QWELL_MPI)
  # The C API, found through the CXX component (the project enables only C++).
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(qwell PRIVATE src/qwell/atlas/mpi_session.cpp src/qwell/atlas/mpi_manager_worker.cpp)
  set_source_files_properties(src/qwell/atlas/mpi_manager_worker.cpp PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
  set_source_files_properties(src/qwell/atlas/chunk_distribution.cpp PROPERTIES COMPILE_DEFINITIONS QWELL_WITH_MPI)
  target_link_libraries(qwell PRIVATE $<LINK_ONLY:MPI::MPI_CXX>)
endif()
target_compile_options(qwell PRIVATE ${QWELL_WARNINGS})
set_target_properties(qwell PROPERTIES EXPORT_NAME qwell POSITION_INDEPENDENT_CODE ON)

# ---- the claims catalogue and the checker ----
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/verify/claims.json QWELL_CLAIMS_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS verify/claims.json)
configure_file(verify/claims_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/claims_data.cpp @ONLY)
# The catalogue reader (no GiNaC): qwell check and qwell tables use only this.
add_library(qwell_catalogue verify/catalogue.cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/claims_data.cpp)
add_library(qwell::catalogue ALIAS qwell_catalogue)
target_include_directories(qwell_catalogue PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/verify>)
target_link_libraries(qwell_catalogue PUBLIC qwell::qwell PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(qwell_catalogue PRIVATE ${QWELL_WARNINGS})

# The committed reference runs of Sec. 7, compiled in so that verify reads no files.
file(GLOB QWELL_SIMULATION_TABLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tables/simulation/*.csv)
set(QWELL_SIMULATION_ENTRIES "")
foreach(table ${QWELL_SIMULATION_TABLES})
  get_filename_component(table_name ${table} NAME)
  file(READ ${table} table_content)
  string(APPEND QWELL_SIMULATION_ENTRIES "    {\"${table_name}\", R\"qwelltable(${table_content})qwelltable\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${table})
endforeach()
configure_file(verify/simulation_tables_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/simulation_tables_data.cpp @ONLY)
# The histories are longer than the 64 KiB literal ISO C++ guarantees; GCC has no such limit.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/generated/simulation_tables_data.cpp PROPERTIES
  COMPILE_OPTIONS -Wno-overlength-strings)
# The committed certified verdicts (tables/certified/*.json, *_summary.csv; issue 13), compiled in the same way.
file(GLOB QWELL_CERTIFIED_TABLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tables/certified/*.json
     ${CMAKE_CURRENT_SOURCE_DIR}/tables/certified/*_summary.csv)
set(QWELL_CERTIFIED_ENTRIES "")
foreach(table ${QWELL_CERTIFIED_TABLES})
  get_filename_component(table_name ${table} NAME)
  file(READ ${table} table_content)
  string(APPEND QWELL_CERTIFIED_ENTRIES "    {\"${table_name}\", R\"qwelltable(${table_content})qwelltable\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${table})
endforeach()
configure_file(verify/certified_tables_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/certified_tables_data.cpp @ONLY)
add_library(qwell_verify
  verify/check_support.cpp
  verify/checker.cpp
  verify/independent_routes.cpp
  verify/mutations.cpp
  verify/printed_numbers.cpp
  verify/report.cpp
  verify/simulation_claims.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/simulation_tables_data.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/certified_tables_data.cpp
  verify/derivations/model_equations.cpp
  verify/derivations/action_angle.cpp
  verify/derivations/saddle_mechanism.cpp
  verify/derivations/maximum_mechanisms.cpp
  verify/derivations/coexistence.cpp
  verify/derivations/envelope.cpp
  verify/derivations/appendix_a.cpp
  verify/derivations/stationary_points.cpp
  verify/derivations/root_statements.cpp
  verify/derivations/citations.cpp
  verify/derivations/monotonicity.cpp
  verify/derivations/figure_regions.cpp
  verify/derivations/response_curves.cpp
  verify/derivations/abstract_conclusion.cpp
)
add_library(qwell::verify ALIAS qwell_verify)
target_include_directories(qwell_verify PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/verify>)
target_link_libraries(qwell_verify PUBLIC qwell::qwell qwell::catalogue GiNaC::GiNaC PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(qwell_verify PRIVATE ${QWELL_WARNINGS})

# ---- the command line ----
add_executable(qwell_cli
  src/cli/main.cpp
  src/cli/common.cpp
  src/cli/staged_folder.cpp
  src/cli/constants_command.cpp
  src/cli/eval_command.cpp
  src/cli/tables_command.cpp
  src/cli/verify_command.cpp
  src/cli/check_command.cpp
  src/cli/check_trajectory_command.cpp
  src/cli/tolerance_options.cpp
  src/cli/plot_command.cpp
  src/cli/escape_command.cpp
  src/cli/escape_scan_command.cpp
  src/cli/response_command.cpp
  src/cli/simulate_command.cpp
  src/cli/atlas_command.cpp
)
target_link_libraries(qwell_cli PRIVATE qwell::qwell qwell::catalogue qwell::verify CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
target_compile_options(qwell_cli PRIVATE ${QWELL_WARNINGS})
set_target_properties(qwell_cli PROPERTIES OUTPUT_NAME qwell)
# One version for `qwell --version` and the atlas manifest: the project's.
target_compile_definitions(qwell_cli PRIVATE QWELL_VERSION="${PROJECT_VERSION}")

# ---- install and export ----
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS qwell EXPORT qwellTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS qwell_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/qwell DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(EXPORT qwellTargets NAMESPACE qwell:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/qwell)
set(QWELL_CONFIG_MPI "")
if(QWELL_MPI)
  set(QWELL_CONFIG_MPI "find_dependency(MPI COMPONENTS CXX)")
endif()
configure_package_config_file(cmake/qwellConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/qwellConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/qwell)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/qwellConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/qwellConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/qwellConfigVersion.cmake
  cmake/FindQwellPkg.cmake cmake/FindGMP.cmake cmake/FindMPFR.cmake cmake/FindMPFI.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/qwell)

if(QWELL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(QWELL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The Python module `import qwell` (python/): on by default, built when the
# Python headers, numpy and pybind11 are found (scripts/install-deps.sh installs them).
option(QWELL_PYTHON "Build the Python module (import qwell, into build/python)" ON)
if(QWELL_PYTHON)
  add_subdirectory(python)
endif()
