find_package(GTest REQUIRED)
include(GoogleTest)

function(qwell_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE qwell::qwell qwell::verify GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${QWELL_WARNINGS})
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
qwell_test(test_domain_sweep test_domain_sweep.cpp)
qwell_test(test_verify test_verify.cpp)

# The catalogue reader links without GiNaC: this target links only it.
add_executable(test_catalogue test_catalogue.cpp)
target_link_libraries(test_catalogue PRIVATE qwell::qwell qwell::catalogue GTest::gtest_main)
target_compile_options(test_catalogue PRIVATE ${QWELL_WARNINGS})
gtest_discover_tests(test_catalogue DISCOVERY_TIMEOUT 60)
qwell_test(test_dynamics test_dynamics.cpp)
qwell_test(test_averaged_energy test_averaged_energy.cpp)
qwell_test(test_simulation_verdicts test_simulation_verdicts.cpp)
qwell_test(test_certified_escape test_certified_escape.cpp)
qwell_test(test_dynamics_cli test_dynamics_cli.cpp)
# A fixed subset of the committed reference runs, recomputed: rows must be byte-identical.
add_test(NAME simulation_tables_subset
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulation_subset.sh $<TARGET_FILE:qwell_cli> ${PROJECT_SOURCE_DIR})
add_dependencies(test_dynamics_cli qwell_cli)
target_link_libraries(test_dynamics_cli PRIVATE nlohmann_json::nlohmann_json)
qwell_test(test_cli test_cli.cpp)
add_dependencies(test_cli qwell_cli)

# The committed tables must be exactly what the committed code generates.
add_test(NAME tables_regenerate_identically
  COMMAND bash -c "out=$(mktemp -d) && $<TARGET_FILE:qwell_cli> tables --out $out && diff -r --exclude=verification-report.md --exclude=verification-mutations.md --exclude=figures --exclude=simulation --exclude=certified --exclude=atlas ${PROJECT_SOURCE_DIR}/tables $out && rm -rf $out")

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
  COMMAND bash -c "out=$(mktemp -d) && python3 ${PROJECT_SOURCE_DIR}/examples/python/quartic_well.py rows > $out/rows.csv && python3 ${PROJECT_SOURCE_DIR}/examples/python/quartic_well.py envelope > $out/envelope.csv && $<TARGET_FILE:qwell_cli> check $out/rows.csv --digits 12 && $<TARGET_FILE:qwell_cli> check $out/envelope.csv --digits 12 --format junit > $out/junit.xml && python3 -c 'import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); n = len(r.iter(\"testcase\").__class__.__name__) and len(list(r.iter(\"testcase\"))); sys.exit(0 if n == 1005 else 1)' $out/junit.xml && rm -rf $out")
# The same model piped straight in: standard input, read in one pass.
add_test(NAME python_example_piped_check
  COMMAND bash -c "set -o pipefail && python3 ${PROJECT_SOURCE_DIR}/examples/python/quartic_well.py rows | $<TARGET_FILE:qwell_cli> check - --digits 12 > /dev/null")
add_test(NAME python_example_perturbed_fails_check
  COMMAND bash -c "out=$(mktemp -d) && python3 ${PROJECT_SOURCE_DIR}/examples/python/quartic_well.py rows | sed 's/^beta,0.78689/beta,0.78699/' > $out/rows.csv && ! $<TARGET_FILE:qwell_cli> check $out/rows.csv --digits 12 > /dev/null; status=$?; rm -rf $out; exit $status")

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
  COMMAND python3 -c "import glob, sys, xml.etree.ElementTree as E; d = sys.argv[1]; svgs = sorted(glob.glob(d + '/*.svg')); pngs = sorted(glob.glob(d + '/*.png')); ok = len(svgs) == len(pngs) == 15 and all(E.parse(s).getroot().tag.endswith('svg') and len(list(E.parse(s).getroot().iter())) > 50 for s in svgs) and all(open(p, 'rb').read(8) == bytes([137, 80, 78, 71, 13, 10, 26, 10]) for p in pngs); sys.exit(0 if ok else 1)" ${PROJECT_SOURCE_DIR}/tables/figures)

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

# The MPI backend of the chunk queue (-DQWELL_MPI=ON only; label `mpi`, run by scripts/test-mpi.sh).
if(QWELL_MPI)
  add_executable(mpi_distribution_probe mpi_distribution_probe.cpp)
  target_link_libraries(mpi_distribution_probe PRIVATE qwell::qwell CLI11::CLI11 fmt::fmt)
  target_compile_options(mpi_distribution_probe PRIVATE ${QWELL_WARNINGS})
  foreach(scenario bytes_identical worker_throws manager_throws manager_exits_early rank_killed)
    add_test(NAME mpi_probe_${scenario}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_distribution.sh ${scenario} $<TARGET_FILE:mpi_distribution_probe>)
    set_tests_properties(mpi_probe_${scenario} PROPERTIES LABELS mpi TIMEOUT 120)
  endforeach()
endif()
if(QWELL_MPI)
  foreach(scenario bytes_identical rank_killed refused)
    add_test(NAME mpi_atlas_${scenario}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_atlas.sh ${scenario} $<TARGET_FILE:qwell_cli>)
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
