find_package(GTest REQUIRED)
include(GoogleTest)

function(qwell_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE qwell::qwell qwell::verify GTest::gtest_main)
  # The tests' own sources at -O1: what they exercise is the library (-O3); their gtest
  # expansions compile in ~60 % of the time (test_check.cpp: 13.6 s -> 8.1 s of CPU).
  # The same IEEE arithmetic (no -ffast-math, no FMA contraction at -std=c++20).
  target_compile_options(${name} PRIVATE ${QWELL_WARNINGS} $<$<CONFIG:Release>:-O1>)
  target_compile_definitions(${name} PRIVATE
    QWELL_CLI="$<TARGET_FILE:qwell_cli>"
    QWELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

qwell_test(test_precision test_exact_decimal.cpp test_certify.cpp)
qwell_test(test_elliptic test_complete_k.cpp test_nome_series.cpp)
qwell_test(test_constants test_constants.cpp)
qwell_test(test_model test_model.cpp)
qwell_test(test_maximal_energy_equation test_maximal_energy_equation.cpp)
qwell_test(test_roots test_roots.cpp)
qwell_test(test_threads test_threads.cpp)
# Precision is explicit: results independent of the thread's default, and keep their own precision (issue 23).
qwell_test(test_precision_context test_precision_context.cpp)
# The commands' parallel map (issue 23): input order, every index once, the lowest failure rethrown.
qwell_test(test_parallel_map test_parallel_map.cpp)
# The escape report's text/CSV and JSON serializers write one report alike (issue 23).
qwell_test(test_escape_report test_escape_report.cpp)
target_link_libraries(test_escape_report PRIVATE nlohmann_json::nlohmann_json)
qwell_test(test_domain_sweep test_domain_sweep.cpp)
qwell_test(test_verify test_verify.cpp)

# The catalogue reader links without GiNaC: this target links only it.
add_executable(test_catalogue test_catalogue.cpp)
target_link_libraries(test_catalogue PRIVATE qwell::qwell qwell::catalogue GTest::gtest_main)
target_compile_options(test_catalogue PRIVATE ${QWELL_WARNINGS})
gtest_discover_tests(test_catalogue DISCOVERY_TIMEOUT 60)
qwell_test(test_dynamics test_dynamics.cpp)
# FixedLimbFloat (the lower reference run's Cauchy sums) bit for bit MPFR's products and sums (issue 19).
qwell_test(test_fixed_limb_float test_fixed_limb_float.cpp)
qwell_test(test_interval_cauchy_sums test_interval_cauchy_sums.cpp)
# The recurrences' O(order) part in place and the kept forcing terms: the bits of the expressions (issue 19).
qwell_test(test_forcing_terms test_forcing_terms.cpp)
qwell_test(test_double_enclosures test_double_enclosures.cpp)
qwell_test(test_averaged_energy test_averaged_energy.cpp)
qwell_test(test_simulation_verdicts test_simulation_verdicts.cpp)
qwell_test(test_certified_escape test_certified_escape.cpp)
# The a priori enclosure: a planted too-small first candidate W is rejected by the HOE test (issue 19).
qwell_test(test_a_priori_enclosure test_a_priori_enclosure.cpp)
qwell_test(test_dynamics_cli test_dynamics_cli.cpp)
# A fixed subset of the committed reference runs, recomputed: rows must be byte-identical.
add_test(NAME simulation_tables_subset
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulation_subset.sh $<TARGET_FILE:qwell_cli> ${PROJECT_SOURCE_DIR})
add_dependencies(test_dynamics_cli qwell_cli)
target_link_libraries(test_dynamics_cli PRIVATE nlohmann_json::nlohmann_json)
qwell_test(test_cli test_cli.cpp)
add_dependencies(test_cli qwell_cli)

# The committed tables must be what the committed code generates: every digit
# identical, every radius at most the committed one (compare_tables.py).
add_test(NAME tables_regenerate_identically
  COMMAND bash -c "out=$(mktemp -d) && $<TARGET_FILE:qwell_cli> tables --out $out && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_tables.py ${PROJECT_SOURCE_DIR}/tables $out --exclude=verification-report.md --exclude=verification-mutations.md --exclude=figures --exclude=simulation --exclude=certified --exclude=atlas && rm -rf $out")
# ... and that comparison refuses a changed digit and a grown radius.
add_test(NAME compare_tables_can_fail
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_tables_selftest.sh ${PROJECT_SOURCE_DIR})

# The committed verification report must be what the committed code reports.
add_test(NAME verification_report_regenerates_identically
  COMMAND bash -c "$<TARGET_FILE:qwell_cli> verify --format markdown | diff ${PROJECT_SOURCE_DIR}/tables/verification-report.md -")

# qwell verify --mutations, fast subset: the records whose checks were once
# vacuous (issue 24) each have a perturbation that flips them.
add_test(NAME verification_mutations_subset
  COMMAND bash -c "$<TARGET_FILE:qwell_cli> verify --mutations --only sec43-fig8-dividing-curve sec6-response-branches sec8-three-mechanisms eq28-minus-one-root sec6-left-horizontal fig11-segments abstract-three-mechanisms sec52-mmpi-beyond-Omega-hat sec41-independent-of-xi sec53-dip-right-shift sec42-no-saddle-on-nu0 eq12-beta eq13-omega-coef eq8-hamilton-equations A7-first-coefficient A6-first-term A7-first-harmonic eq5-action-angle | grep -x '18 records, 0 vacuous (holds or erratum that no perturbation flips)'")
# The committed mutation table must be what the committed code reports.
add_test(NAME verification_mutations_regenerate_identically
  COMMAND bash -c "$<TARGET_FILE:qwell_cli> verify --mutations --format markdown | diff ${PROJECT_SOURCE_DIR}/tables/verification-mutations.md -")

# Another project can find_package(qwell) from an installed tree.
add_test(NAME installed_package_is_usable
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})

qwell_test(test_check test_check.cpp)
add_dependencies(test_check qwell_cli)
qwell_test(test_tables_atomic test_tables_atomic.cpp)
add_dependencies(test_tables_atomic qwell_cli)

# The example implementation in another language, checked as a maintainer
# would in their CI: a correct run passes, a perturbed one fails.
add_test(NAME python_example_passes_check
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_example_check.sh passes $<TARGET_FILE:qwell_cli> ${PROJECT_SOURCE_DIR})
# The same model piped straight in: standard input, read in one pass.
add_test(NAME python_example_piped_check
  COMMAND bash -c "set -o pipefail && python3 ${PROJECT_SOURCE_DIR}/examples/python/quartic_well.py rows | $<TARGET_FILE:qwell_cli> check - --digits 12 > /dev/null")
add_test(NAME python_example_perturbed_fails_check
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_example_check.sh perturbed $<TARGET_FILE:qwell_cli> ${PROJECT_SOURCE_DIR})

# A short bounded libFuzzer run over qwell check's input parser (clang).
find_program(QWELL_CLANGXX clang++)
if(QWELL_CLANGXX)
  add_test(NAME fuzz_check_input_smoke
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_smoke.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/fuzz 20)
  set_tests_properties(fuzz_check_input_smoke PROPERTIES TIMEOUT 600)
endif()

# The committed figures (data files, gnuplot scripts, SVG) must be exactly what
# the committed code draws; gnuplot's SVG output is byte-stable (no dates; it
# names the gnuplot version, Debian 12's 5.4.4, as the committed files do).
# The PNGs (for the README) are checked for being PNGs, not byte-compared.
add_test(NAME figures_regenerate_identically
  COMMAND bash -c "out=$(mktemp -d) && $<TARGET_FILE:qwell_cli> plot --out $out/figures --format svg --simulation ${PROJECT_SOURCE_DIR}/tables/simulation --atlas ${PROJECT_SOURCE_DIR}/tables/atlas && diff -r --exclude='*.png' ${PROJECT_SOURCE_DIR}/tables/figures $out/figures && rm -rf $out")
add_test(NAME figures_svg_and_png_are_well_formed
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/figures_well_formed.py ${PROJECT_SOURCE_DIR}/tables/figures)

qwell_test(test_figures test_figures.cpp)
add_dependencies(test_figures qwell_cli)

# The committed certified verdict at Fig. 14's parameters is what the committed code proves (seconds).
add_test(NAME certified_fig14_regenerates_identically
  COMMAND bash -c "$<TARGET_FILE:qwell_cli> escape --Omega 1.184 --f 0.25 --T 2000 --certify --format json | diff ${PROJECT_SOURCE_DIR}/tables/certified/fig14.json -")

# escape-scan --certify: the same bytes whatever the thread count.
add_test(NAME certified_scan_threads_identical
  COMMAND bash -c "a=$($<TARGET_FILE:qwell_cli> escape-scan --Omega 1.1:1.184:2 --f 0.22:0.225:2 --T 60 --certify --threads 1 --quiet) && b=$($<TARGET_FILE:qwell_cli> escape-scan --Omega 1.1:1.184:2 --f 0.22:0.225:2 --T 60 --certify --threads 2 --quiet) && [ \"$a\" = \"$b\" ] && echo \"$a\" | grep -q ',true,escape,'")

# The committed certified Fig. 15 grid (tables/certified/fig15_T300.csv, bench/certified_escape.sh fig15):
# two fixed rows of it, a proved alternation at Omega = 1.13 (no escape to T = 300 at f = 0.215, escape at
# 0.22), are what the committed code proves, byte for byte (seconds).
add_test(NAME certified_fig15_rows_regenerate_identically
  COMMAND bash -c "table=${PROJECT_SOURCE_DIR}/tables/certified/fig15_T300.csv && diff <($<TARGET_FILE:qwell_cli> escape-scan --quiet --Omega 1.13:1.13:1 --f 0.215:0.22:2 --T 300 --certify --threads 2) <(head -1 $table && grep -E '^1[.]13,0[.](215|22),' $table)")
# The certified grid at T = 1000 (T=1000 bench/certified_escape.sh fig15): its row at (1.12, 0.22), an
# escape proved at t = 319.6, after T = 300 (no escape there), byte for byte (3 s).
add_test(NAME certified_fig15_T1000_row_regenerates_identically
  COMMAND bash -c "table=${PROJECT_SOURCE_DIR}/tables/certified/fig15_T1000.csv && diff <($<TARGET_FILE:qwell_cli> escape-scan --quiet --Omega 1.12:1.12:1 --f 0.22:0.22:1 --T 1000 --certify --threads 1) <(head -1 $table && grep -E '^1[.]12,0[.]22,' $table)")
# The certified grid at T = 2000 (T=2000 bench/certified_escape.sh fig15): its row at (1.17, 0.2), an
# escape proved at t = 1310.1 with 62 certified digits, where T = 1000 proved no escape (10 s).
add_test(NAME certified_fig15_T2000_row_regenerates_identically
  COMMAND bash -c "table=${PROJECT_SOURCE_DIR}/tables/certified/fig15_T2000.csv && diff <($<TARGET_FILE:qwell_cli> escape-scan --quiet --Omega 1.17:1.17:1 --f 0.2:0.2:1 --T 2000 --certify --threads 1) <(head -1 $table && grep -E '^1[.]17,0[.]2,' $table)")
qwell_test(test_check_first_pass test_check_first_pass.cpp)
add_dependencies(test_check_first_pass qwell_cli)

# The escape atlas (issue 14): layout, manifest, folder rules, thread-count independence.
qwell_test(test_atlas test_atlas.cpp)
add_dependencies(test_atlas qwell_cli)
# The atlas's statistics: phases, Wilson intervals, quantiles, lines, box counting.
qwell_test(test_atlas_statistics test_atlas_statistics.cpp)
# Kill -9 after some chunks, --resume: byte-identical to an uninterrupted run, finished chunks kept.
add_test(NAME atlas_kill_and_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/atlas_resume.sh $<TARGET_FILE:qwell_cli>)
# A few committed atlas chunks, deleted from a copy and recomputed by scripts/atlas-tables.sh: same bytes.
add_test(NAME atlas_tables_subset
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/atlas_tables_subset.sh $<TARGET_FILE:qwell_cli> ${PROJECT_SOURCE_DIR})

# The MPI backend of the chunk queue (-DQWELL_MPI=ON only; label `mpi`, run by scripts/test-mpi.sh):
# the probe and build/mpi/qwell link the atlas layer and the MPI backend (qwell_atlas_mpi).
if(QWELL_MPI)
  add_executable(mpi_distribution_probe mpi_distribution_probe.cpp)
  target_link_libraries(mpi_distribution_probe PRIVATE qwell::atlas qwell::atlas_mpi CLI11::CLI11 fmt::fmt)
  target_compile_options(mpi_distribution_probe PRIVATE ${QWELL_WARNINGS} $<$<CONFIG:Release>:-O1>)
  set_target_properties(mpi_distribution_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/mpi/tests)
  foreach(scenario bytes_identical worker_throws manager_throws manager_exits_early rank_killed)
    add_test(NAME mpi_probe_${scenario}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_distribution.sh ${scenario} $<TARGET_FILE:mpi_distribution_probe>)
    set_tests_properties(mpi_probe_${scenario} PROPERTIES LABELS mpi TIMEOUT 120)
  endforeach()
  foreach(scenario bytes_identical rank_killed refused)
    add_test(NAME mpi_atlas_${scenario}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_atlas.sh ${scenario} $<TARGET_FILE:qwell_mpi>)
    set_tests_properties(mpi_atlas_${scenario} PROPERTIES LABELS mpi TIMEOUT 300)
  endforeach()
endif()

# Adversarial output paths, standard output, options and gnuplot (issue 18):
# device nodes and FIFOs, symbolic links, full and read-only file systems (a
# small tmpfs, as root; skipped otherwise), a failing or crashing stub gnuplot.
add_test(NAME adversarial_io
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/adversarial_io.sh $<TARGET_FILE:qwell_cli> ${PROJECT_SOURCE_DIR})
# qwell check-trajectory (issue 21)
qwell_test(test_trajectory_check test_trajectory_check.cpp)
add_dependencies(test_trajectory_check qwell_cli)
target_link_libraries(test_trajectory_check PRIVATE nlohmann_json::nlohmann_json)
# The scipy example (issue 21) to T = 100: skipped, with its reason, when scipy cannot be had.
add_test(NAME scipy_trajectory_example
  COMMAND bash ${PROJECT_SOURCE_DIR}/examples/scipy_trajectory.sh $<TARGET_FILE:qwell_cli> 100)
set_tests_properties(scipy_trajectory_example PROPERTIES SKIP_REGULAR_EXPRESSION "^skipped: " TIMEOUT 900)
# Issue 18, the numerics of escape: every numeric field at grazing points against its verdict, the
# first-beat quadrature near Omega*, tiny f and huge Omega, and the work limits checked first.
qwell_test(test_escape_numbers test_escape_numbers.cpp)
add_dependencies(test_escape_numbers qwell_cli)
target_link_libraries(test_escape_numbers PRIVATE nlohmann_json::nlohmann_json)
# A seeded sweep of valid points at short T, every integrator: never exit 2 or 3, max |q| never beside
# a contradicting verdict (scripts/adversarial.sh numerics; 10^4 points without the count).
add_test(NAME adversarial_numerics_sweep
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/adversarial.sh $<TARGET_FILE:qwell_cli> numerics 240 18)

# The layering (CMakeLists.txt, one target per layer): a source of a layer that includes a
# header of a higher layer (or of a layer it does not link) does not compile; one that
# includes its own and lower layers' headers does. Each probe is one generated source,
# an EXCLUDE_FROM_ALL object target linking only that layer's target (its include roots
# and flags), built at test time by tests/layer_probe.cmake.
function(qwell_layer_probe name layer expect)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/layer_probes/${name}.cpp)
  set(text "// Generated by tests/CMakeLists.txt: a source of ${layer}; expected to ${expect}.\n")
  foreach(header ${ARGN})
    string(APPEND text "#include \"${header}\"\n")
  endforeach()
  string(APPEND text "int layer_probe_${name}() { return 0; }\n")
  file(CONFIGURE OUTPUT ${source} CONTENT "${text}" @ONLY)
  add_library(layer_probe_${name} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(layer_probe_${name} PRIVATE ${layer})
  target_compile_options(layer_probe_${name} PRIVATE ${QWELL_WARNINGS})
  qwell_pch(layer_probe_${name} qwell_catalogue)
  list(GET ARGN -1 header)
  add_test(NAME layer_probe_${name}
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DTARGET=layer_probe_${name} -DEXPECT=${expect}
            -DHEADER=${header} -P ${CMAKE_CURRENT_SOURCE_DIR}/layer_probe.cmake)
  # One build of the tree at a time.
  set_tests_properties(layer_probe_${name} PROPERTIES RESOURCE_LOCK qwell_build_tree TIMEOUT 300)
endfunction()
# Upward, one per boundary (the last header is the one that must not be found).
qwell_layer_probe(precision_includes_io qwell::precision fail qwell/io/output_file.hpp)
qwell_layer_probe(precision_includes_elliptic qwell::precision fail qwell/elliptic/agm.hpp)
qwell_layer_probe(elliptic_includes_model qwell::elliptic fail qwell/model/constants.hpp)
qwell_layer_probe(model_includes_dynamics qwell::model fail qwell/dynamics/escape_run.hpp)
qwell_layer_probe(dynamics_includes_tables qwell::dynamics fail qwell/tables/csv.hpp)
qwell_layer_probe(dynamics_includes_check qwell::dynamics fail qwell/check/check_rows.hpp)
qwell_layer_probe(check_includes_figures qwell::tables_check fail qwell/figures/figure_support.hpp)
qwell_layer_probe(tables_includes_atlas qwell::tables_check fail qwell/atlas/atlas_grid.hpp)
qwell_layer_probe(figures_includes_atlas qwell::figures fail qwell/atlas/atlas_grid.hpp)
qwell_layer_probe(atlas_includes_figures qwell::atlas fail qwell/figures/figure_support.hpp)
# Downward: the same mechanism lets a layer see its own and every lower layer's headers.
qwell_layer_probe(model_includes_lower qwell::model compile
  qwell/precision/exact_decimal.hpp qwell/elliptic/agm.hpp qwell/model/free_orbit.hpp)
qwell_layer_probe(atlas_includes_lower qwell::atlas compile
  qwell/io/output_file.hpp qwell/precision/exact_decimal.hpp qwell/elliptic/agm.hpp qwell/model/constants.hpp
  qwell/dynamics/escape_run.hpp qwell/tables/csv.hpp qwell/check/check_rows.hpp qwell/atlas/atlas_grid.hpp)
# A quoted include relative to the including file ("../dynamics/x.hpp") would find the header
# beside it and bypass the include roots: every include in src/qwell is "qwell/<folder>/<file>".
add_test(NAME layer_includes_are_rooted
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layer_includes.cmake)

# A fresh clone has no ctest timing history, so ctest -j2 would start tests in the order
# above and could end on a long one running alone: the long ones (seconds on a quiet
# 2-core machine, build/Testing/Temporary/CTestCostData.txt) start first.
foreach(long fuzz_check_input_smoke:60 scipy_trajectory_example:30 adversarial_numerics_sweep:24
             installed_package_is_usable:12 certified_fig15_T2000_row_regenerates_identically:10 atlas_tables_subset:7 certified_fig15_rows_regenerate_identically:6
             certified_scan_threads_identical:5 figures_regenerate_identically:4 adversarial_io:4)
  string(REPLACE ":" ";" long ${long})
  list(GET long 0 name)
  list(GET long 1 seconds)
  if(TEST ${name})
    set_tests_properties(${name} PROPERTIES COST ${seconds})
  endif()
endforeach()
