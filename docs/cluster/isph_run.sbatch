#!/bin/bash
# A Slurm job for `isph run` over MPI ranks (docs/parallel.md): 2 nodes of 32 cores, one rank a
# core and one thread a rank. Submit with `sbatch docs/cluster/isph_run.sbatch SCENE [OUT]`.
# isph must be built on (or for) the cluster with the same Open MPI it runs under; rank 0 writes
# every output into OUT, which must be on a file system the first node sees.
# Over several ranks no checkpoint is written yet: ask for the time the whole run needs.
#SBATCH --job-name=isph
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=12:00:00
#SBATCH --output=isph-%j.log
set -euo pipefail
scene=${1:?usage: sbatch isph_run.sbatch SCENE [OUT]}
out=${2:-runs/$(basename "$scene" .yaml)-$SLURM_JOB_ID}
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
# Open MPI under Slurm: srun starts the ranks through PMIx (or use mpirun inside the allocation).
srun --mpi=pmix isph run "$scene" --out "$out"
