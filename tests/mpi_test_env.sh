# Sourced by the mpi-labelled shell tests (needs $scenario): OpenMPI's settings
# for one shared machine, a scratch folder, and fail().
# OpenMPI refuses root without these (CI runs as root); vader's single-copy (CMA)
# needs ptrace rights that containers often lack.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
# The tests run beside others: no binding, so ranks may share cores.
export OMPI_MCA_hwloc_base_binding_policy=none OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL ($scenario): $*"; for f in "$work"/*.err; do [ -f "$f" ] && { echo "--- $f"; cat "$f"; }; done; exit 1; }
