#!/bin/bash
# The escape atlas on a Slurm cluster: R ranks (one per node here) x C threads.
# Build once with MPI:  cmake -S . -B build -DQWELL_MPI=ON && cmake --build build --target qwell_mpi
# Submit:               sbatch examples/slurm/atlas.sbatch
# Resubmit the same script after a timeout, a node failure or a lost rank: --resume
# continues from the chunks already committed in $OUT (each chunk is written
# atomically by rank 0; the final CSVs are identical to an uninterrupted run's).
#SBATCH --job-name=qwell-atlas
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=12:00:00
#SBATCH --output=qwell-atlas-%j.log
set -euo pipefail

QWELL=${QWELL:-$PWD/build/mpi/qwell}
OUT=${OUT:-$PWD/atlas-out}
GRID=(--Omega 0.8:1.6:201 --f 0.05:0.40:176 --T 100,300,1000,2000)

# Rank 0 is the manager (it also computes); every rank runs the same command line.
# One rank per node, its threads on the node's cores: OpenMP's default thread count
# follows the rank's binding, so bind each rank to its allocation, not to one core.
export OMP_NUM_THREADS=$SLURM_CPUS_PER_TASK
resume=()
[ -f "$OUT/manifest.json" ] && resume=(--resume)
# OpenMPI's mpirun reads the node list and task count from the Slurm allocation.
mpirun -n "$SLURM_NTASKS" --map-by ppr:1:node:PE="$SLURM_CPUS_PER_TASK" --bind-to core \
  "$QWELL" atlas "${GRID[@]}" --threads "$SLURM_CPUS_PER_TASK" --out "$OUT" --quiet "${resume[@]}"
