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

# ---- the library: one target per layer ----
# The layering is the link graph: a layer links the layers below it, and its headers
# are reachable only through its own include root, build/layers/<target>, in which
# qwell/<folder> is a link to src/qwell/<folder>. So a file sees the headers of its own
# layer and of the layers it links, and an include of a higher layer's header does not
# compile (tests/CMakeLists.txt: layer_probe_*; includes are "qwell/<folder>/...",
# never relative: layer_includes_are_rooted).
#
#   io                                 (no qwell dependency)
#   precision -> elliptic -> model -> dynamics -> tables_check (tables, check)
#   tables_check -> figures;  tables_check + io -> atlas -> atlas_threads | atlas_mpi
#   tables_check -> catalogue -> verify (verify/);  all of them -> the command (src/cli)
include(GNUInstallDirs)
set_property(GLOBAL PROPERTY QWELL_LAYER_TARGETS "")
function(qwell_layer target)
  cmake_parse_arguments(PARSE_ARGV 1 layer "" "" "FOLDERS;SOURCES;LINKS")
  set(root ${PROJECT_BINARY_DIR}/layers/${target})
  file(MAKE_DIRECTORY ${root}/qwell)
  foreach(folder ${layer_FOLDERS})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/qwell/${folder} ${root}/qwell/${folder} SYMBOLIC)
  endforeach()
  add_library(${target} ${layer_SOURCES})
  string(REGEX REPLACE "^qwell_" "" name ${target})
  add_library(qwell::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${root}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${layer_LINKS})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE ${QWELL_WARNINGS})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  set_property(GLOBAL APPEND PROPERTY QWELL_LAYER_TARGETS ${target})
endfunction()

# Threads for `qwell constants --threads` (ConstantEngine::precompute) and the
# atlas's chunk queue: only those files are compiled with OpenMP.
find_package(OpenMP REQUIRED)
set_source_files_properties(src/qwell/model/constants.cpp src/qwell/atlas/chunk_distribution.cpp
  PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")

qwell_layer(qwell_io FOLDERS io SOURCES
  src/qwell/io/output_file.cpp
)
# The commands' one parallel map (OpenMP; results in input order whatever the thread count).
qwell_layer(qwell_parallel FOLDERS parallel SOURCES
  src/qwell/parallel/parallel_map.cpp
)
set_source_files_properties(src/qwell/parallel/parallel_map.cpp PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
target_link_libraries(qwell_parallel PRIVATE $<LINK_ONLY:OpenMP::OpenMP_CXX>)
qwell_layer(qwell_precision FOLDERS precision LINKS Boost::headers MPFI::MPFI MPFR::MPFR GMP::GMP SOURCES
  src/qwell/precision/working_precision.cpp
  src/qwell/precision/interval_ops.cpp
  src/qwell/precision/interval_matrix2.cpp
  src/qwell/precision/interval_cauchy_sums.cpp
  src/qwell/precision/exact_decimal.cpp
  src/qwell/precision/decimal_output.cpp
  src/qwell/precision/certify.cpp
  src/qwell/precision/certified_root.cpp
)
qwell_layer(qwell_elliptic FOLDERS elliptic LINKS qwell::precision SOURCES
  src/qwell/elliptic/agm.cpp
  src/qwell/elliptic/theta3.cpp
  src/qwell/elliptic/complete_k.cpp
  src/qwell/elliptic/boost_estimates.cpp
  src/qwell/elliptic/complex_interval.cpp
  src/qwell/elliptic/nome.cpp
  src/qwell/elliptic/nome_series.cpp
)
qwell_layer(qwell_model FOLDERS model LINKS qwell::elliptic SOURCES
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
  src/qwell/model/free_orbit.cpp
)
target_link_libraries(qwell_model PRIVATE $<LINK_ONLY:OpenMP::OpenMP_CXX>)
qwell_layer(qwell_dynamics FOLDERS dynamics LINKS qwell::model SOURCES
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
  src/qwell/dynamics/escape_analysis.cpp
  src/qwell/dynamics/escape_report.cpp
)
qwell_layer(qwell_tables_check FOLDERS tables check LINKS qwell::dynamics SOURCES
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
  src/qwell/tables/escape_report_text.cpp
  src/qwell/tables/escape_report_json.cpp
)
target_link_libraries(qwell_tables_check PRIVATE nlohmann_json::nlohmann_json)
qwell_layer(qwell_figures FOLDERS figures LINKS qwell::tables_check SOURCES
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
qwell_layer(qwell_atlas FOLDERS atlas LINKS qwell::tables_check qwell::io SOURCES
  src/qwell/atlas/chunk_distribution.cpp
  src/qwell/atlas/atlas_grid.cpp
  src/qwell/atlas/atlas_layers.cpp
  src/qwell/atlas/atlas_manifest.cpp
  src/qwell/atlas/atlas_assembly.cpp
  src/qwell/atlas/chunk_store.cpp
  src/qwell/atlas/phase_ensemble.cpp
  src/qwell/atlas/escape_set_lines.cpp
  src/qwell/atlas/box_counting.cpp
)
target_link_libraries(qwell_atlas PRIVATE $<LINK_ONLY:OpenMP::OpenMP_CXX> nlohmann_json::nlohmann_json)
# The figures' and the atlas's own code (gnuplot text, sample grids, manifests, chunk queues) at -O1,
# as the command's: what they draw and map is computed by the -O3 model and dynamics layers.
foreach(glue qwell_figures qwell_atlas)
  target_compile_options(${glue} PRIVATE $<$<CONFIG:Release>:-O1>)
endforeach()
# The atlas's distribution entry points (chunk_distribution.hpp), one backend per executable:
# threads here (in qwell::qwell); MPI ranks in qwell_atlas_mpi (-DQWELL_MPI=ON, below).
qwell_layer(qwell_atlas_threads LINKS qwell::atlas SOURCES
  src/qwell/atlas/chunk_distribution_threads.cpp
)

# ---- precompiled Boost.Multiprecision headers ----
# <boost/multiprecision/mpfi.hpp> and <mpfr.hpp> (precision/types.hpp, which nearly every
# source includes) are ~180k lines: parsing them was ~5 s of CPU in each of ~140 sources,
# over half of a cold build. They are precompiled once per set of flags GCC requires to
# match (-fPIC: the layers and the Python module; -fPIC -fopenmp: the model and the atlas;
# none: the verify library, the tests and the benchmarks; -fopenmp: the command's objects)
# and reused (REUSE_FROM). Only these
# external headers are precompiled: a source still includes what it uses, and the
# layering (which qwell headers a source sees) is unchanged.
option(QWELL_PRECOMPILE_HEADERS "Precompile the Boost.Multiprecision headers" ON)
set(QWELL_PCH_HEADERS <boost/multiprecision/mpfi.hpp> <boost/multiprecision/mpfr.hpp>)
# qwell_pch(target host [EXTRA header...]): target precompiles the headers (and any EXTRA
# ones) itself (host = target) or reuses host's.
function(qwell_pch target host)
  if(NOT QWELL_PRECOMPILE_HEADERS)
    return()
  endif()
  cmake_parse_arguments(PCH "" "" "EXTRA" ${ARGN})
  if(target STREQUAL host)
    target_precompile_headers(${target} PRIVATE ${QWELL_PCH_HEADERS} ${PCH_EXTRA})
  else()
    target_precompile_headers(${target} REUSE_FROM ${host})
  endif()
  # With the precompiled header GCC 12 inlines libstdc++'s std::string copies differently
  # and reports its known false positives inside them (char_traits.h's __builtin_memcpy:
  # -Wstringop-overflow "bound between 9223372036854775810 and 18446744073709551615",
  # -Warray-bounds "pointer overflow between offset [2, 9223372036854775807]"), which the
  # same sources compiled without it do not show, even with -Wsystem-headers.
  target_compile_options(${target} PRIVATE "$<$<CXX_COMPILER_ID:GNU>:-Wno-stringop-overflow;-Wno-array-bounds>")
endfunction()
qwell_pch(qwell_precision qwell_precision)
foreach(layer qwell_elliptic qwell_dynamics qwell_tables_check qwell_figures qwell_atlas_threads)
  qwell_pch(${layer} qwell_precision)
endforeach()
# The model and the atlas are compiled with OpenMP (they link it): their own header.
qwell_pch(qwell_model qwell_model)
qwell_pch(qwell_atlas qwell_model)

# qwell::qwell: every layer (and the threaded atlas backend), for the tests, the
# benchmarks, the Python module and the installed package.
add_library(qwell INTERFACE)
add_library(qwell::qwell ALIAS qwell)
target_link_libraries(qwell INTERFACE qwell::io qwell::parallel qwell::precision qwell::elliptic qwell::model qwell::dynamics
                      qwell::tables_check qwell::figures qwell::atlas qwell::atlas_threads)
set_target_properties(qwell PROPERTIES EXPORT_NAME qwell)

# ---- the claims catalogue and the checker ----
# Data compiled in so that verify reads no files: the catalogue, the committed reference
# runs of Sec. 7 and the committed certified verdicts (issue 13). The sources are written
# at build time (cmake/embed_files.cmake), so a changed data file recompiles one source;
# the globs re-run the configure step only when a file is added or removed.
function(qwell_embed output template variable mode)
  string(JOIN "|" files ${ARGN})
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DTEMPLATE=${template} -DOUTPUT=${output} -DVARIABLE=${variable} -DMODE=${mode}
            "-DFILES=${files}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    DEPENDS ${ARGN} ${template} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    COMMENT "Embedding ${variable} in ${output}"
    VERBATIM)
endfunction()
set(QWELL_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
qwell_embed(${QWELL_GENERATED}/claims_data.cpp ${CMAKE_CURRENT_SOURCE_DIR}/verify/claims_data.cpp.in
            QWELL_CLAIMS_JSON text ${CMAKE_CURRENT_SOURCE_DIR}/verify/claims.json)
file(GLOB QWELL_SIMULATION_TABLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tables/simulation/*.csv)
qwell_embed(${QWELL_GENERATED}/simulation_tables_data.cpp ${CMAKE_CURRENT_SOURCE_DIR}/verify/simulation_tables_data.cpp.in
            QWELL_SIMULATION_ENTRIES entries ${QWELL_SIMULATION_TABLES})
# The histories are longer than the 64 KiB literal ISO C++ guarantees; GCC has no such limit.
set_source_files_properties(${QWELL_GENERATED}/simulation_tables_data.cpp PROPERTIES
  COMPILE_OPTIONS -Wno-overlength-strings)
file(GLOB QWELL_CERTIFIED_TABLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tables/certified/*.json
     ${CMAKE_CURRENT_SOURCE_DIR}/tables/certified/*_summary.csv)
qwell_embed(${QWELL_GENERATED}/certified_tables_data.cpp ${CMAKE_CURRENT_SOURCE_DIR}/verify/certified_tables_data.cpp.in
            QWELL_CERTIFIED_ENTRIES entries ${QWELL_CERTIFIED_TABLES})

# The catalogue reader (no GiNaC): qwell check and qwell tables use only this.
add_library(qwell_catalogue verify/catalogue.cpp ${QWELL_GENERATED}/claims_data.cpp)
add_library(qwell::catalogue ALIAS qwell_catalogue)
target_include_directories(qwell_catalogue PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/verify>)
target_link_libraries(qwell_catalogue PUBLIC qwell::tables_check PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(qwell_catalogue PRIVATE ${QWELL_WARNINGS})
qwell_pch(qwell_catalogue qwell_catalogue)
# The generated data sources are string literals only.
set_source_files_properties(${QWELL_GENERATED}/claims_data.cpp ${QWELL_GENERATED}/simulation_tables_data.cpp
  ${QWELL_GENERATED}/certified_tables_data.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

add_library(qwell_verify
  verify/check_support.cpp
  verify/checker.cpp
  verify/independent_routes.cpp
  verify/mutations.cpp
  verify/printed_numbers.cpp
  verify/report.cpp
  verify/simulation_claims.cpp
  ${QWELL_GENERATED}/simulation_tables_data.cpp
  ${QWELL_GENERATED}/certified_tables_data.cpp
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
target_link_libraries(qwell_verify PUBLIC qwell::catalogue qwell::dynamics GiNaC::GiNaC PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
# The claims' glue (catalogue reading, GiNaC calls, evidence text) at -O1, as the command's: the
# numbers it checks are computed by the -O3 layers below, and a cold build spends ~1/7 of its CPU here.
target_compile_options(qwell_verify PRIVATE ${QWELL_WARNINGS} $<$<CONFIG:Release>:-O1>)
qwell_pch(qwell_verify qwell_catalogue)

# ---- the command line ----
# The command's objects, compiled once: linked into `qwell` (threads) and, with
# -DQWELL_MPI=ON, into build/mpi/qwell (MPI ranks under mpirun), which differ only in
# the atlas backend they link.
add_library(qwell_command OBJECT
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
target_link_libraries(qwell_command PUBLIC qwell::figures qwell::atlas qwell::io qwell::parallel qwell::catalogue qwell::verify
                      CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
# Option parsing and reporting at -O1 (CLI11, fmt and nlohmann-json instantiations: ~1/4 of a cold
# build's CPU at -O3, ~30 % less at -O1); every number is computed by the -O3 library layers.
target_compile_options(qwell_command PRIVATE ${QWELL_WARNINGS} $<$<CONFIG:Release>:-O1>)
# One version for `qwell --version` and the atlas manifest: the project's.
target_compile_definitions(qwell_command PRIVATE QWELL_VERSION="${PROJECT_VERSION}")
# The command's sources also parse CLI11, nlohmann-json and fmt (~10 s of each one's 16-19 s).
qwell_pch(qwell_command qwell_command EXTRA <CLI/CLI.hpp> <nlohmann/json.hpp> <fmt/format.h>)
add_executable(qwell_cli)
target_link_libraries(qwell_cli PRIVATE qwell_command qwell::atlas_threads)
set_target_properties(qwell_cli PROPERTIES OUTPUT_NAME qwell)

# ---- the atlas over MPI ranks (-DQWELL_MPI=ON): a backend and an executable, over the same library ----
if(QWELL_MPI)
  # The C API, found through the CXX component (the project enables only C++).
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(qwell_atlas_mpi STATIC
    src/qwell/atlas/chunk_distribution_mpi.cpp
    src/qwell/atlas/mpi_session.cpp
    src/qwell/atlas/mpi_manager_worker.cpp
  )
  add_library(qwell::atlas_mpi ALIAS qwell_atlas_mpi)
  set_source_files_properties(src/qwell/atlas/mpi_manager_worker.cpp PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
  target_link_libraries(qwell_atlas_mpi PUBLIC qwell::atlas PRIVATE MPI::MPI_CXX $<LINK_ONLY:OpenMP::OpenMP_CXX>)
  target_compile_options(qwell_atlas_mpi PRIVATE ${QWELL_WARNINGS})
  add_executable(qwell_mpi)
  target_link_libraries(qwell_mpi PRIVATE qwell_command qwell::atlas_mpi)
  set_target_properties(qwell_mpi PROPERTIES OUTPUT_NAME qwell RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/mpi)
endif()

# ---- install and export ----
# qwell::qwell and one target per layer (qwell::precision, qwell::model, ...); no MPI.
include(CMakePackageConfigHelpers)
get_property(QWELL_LAYER_TARGETS GLOBAL PROPERTY QWELL_LAYER_TARGETS)
install(TARGETS qwell ${QWELL_LAYER_TARGETS} EXPORT qwellTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS qwell_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(QWELL_MPI)
  install(PROGRAMS $<TARGET_FILE:qwell_mpi> DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME qwell-mpi)
endif()
install(DIRECTORY src/qwell DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(EXPORT qwellTargets NAMESPACE qwell:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/qwell)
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
# The precompiled headers for the executables of tests/ and bench/ that link the library
# (reusing the verify library's) and for the Python module (the layers'); not for the MPI
# backend's (MPI's flags) nor for executables that do not link qwell.
set(dirs "")
if(QWELL_BUILD_TESTS)
  list(APPEND dirs tests)
endif()
if(QWELL_BUILD_BENCH)
  list(APPEND dirs bench)
endif()
foreach(dir ${dirs})
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    get_target_property(links ${target} LINK_LIBRARIES)
    if(type STREQUAL "EXECUTABLE" AND "qwell::qwell" IN_LIST links AND NOT "qwell::atlas_mpi" IN_LIST links)
      qwell_pch(${target} qwell_catalogue)
    endif()
  endforeach()
endforeach()
if(TARGET qwell_python)
  qwell_pch(qwell_python qwell_precision)
endif()
