#!/usr/bin/env bash
# The optional MPI build and its tests: installs OpenMPI (install-deps.sh --mpi),
# turns build/ into a -DQWELL_MPI=ON build (which adds only the MPI backend,
# qwell_atlas_mpi, and the executables that link it: build/mpi/qwell and
# build/mpi/tests/mpi_distribution_probe; the library is not compiled again),
# builds those and runs the `mpi`-labelled tests (mpirun --oversubscribe on one
# machine; as root with OpenMPI's run-as-root variables, as CI is).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/install-deps.sh" --mpi
# The same options as scripts/build.sh (a changed option would recompile everything).
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release -DQWELL_MPI=ON
targets=(mpi_distribution_probe qwell_mpi)
cmake --build "$here/build" -j2 --target "${targets[@]}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --test-dir "$here/build" -L mpi --output-on-failure --no-tests=error
