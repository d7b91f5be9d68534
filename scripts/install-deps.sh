#!/usr/bin/env bash
# The one list of Debian packages qwell needs. README commands and .ci/run call this.
# Boost 1.81 (not Debian's default 1.74): its multiprecision default precision
# is thread-local, which qwell's per-thread PrecisionScope relies on.
# The Python module (python/, `import qwell`): pybind11, numpy and pytest; none of them pulls in
# another Boost (python3-scipy cannot be installed beside libboost1.81-dev: it wants libboost1.74-dev).
# ninja-build: .ci/run builds with Ninja (CMAKE_GENERATOR).
# Installs only what is missing; runs `apt-get update` once, and only if something is missing.
# Optional lists (add their flag): --mpi  OpenMPI for the -DQWELL_MPI=ON build (scripts/test-mpi.sh).
set -euo pipefail
mpi_packages=(openmpi-bin libopenmpi-dev)
packages=(
  build-essential cmake pkg-config ninja-build
  libboost1.81-dev libmpfr-dev libmpfi-dev libgmp-dev
  libginac-dev libcln-dev
  libcli11-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 time
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest
  gnuplot-nox
  clang libclang-rt-14-dev
)
for option in "$@"; do
  case $option in
    --mpi) packages+=("${mpi_packages[@]}") ;;
    *) echo "install-deps: unknown option $option (known: --mpi)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all packages present"
fi
