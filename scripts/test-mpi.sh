#!/usr/bin/env bash
# The optional MPI build and its tests: installs OpenMPI (install-deps.sh --mpi),
# configures build-mpi/ with -DQWELL_MPI=ON, builds only what the `mpi`-labelled
# tests need and runs them (mpirun --oversubscribe on one machine; as root with
# OpenMPI's run-as-root variables, as CI is).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/install-deps.sh" --mpi
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$here" -B "$here/build-mpi" -DCMAKE_BUILD_TYPE=Release -DQWELL_MPI=ON "${launcher[@]}"
targets=(mpi_distribution_probe qwell_cli)
cmake --build "$here/build-mpi" -j2 --target "${targets[@]}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --test-dir "$here/build-mpi" -L mpi --output-on-failure --no-tests=error
