#!/bin/bash
# A flexb sweep on a Slurm cluster (README, "Maps"): one MPI job, rank 0 dispatches the points one
# at a time to the other ranks and writes DIR/sweep.csv as they finish; resubmitting the same
# script continues an interrupted sweep (--resume computes only the points not in the CSV).
# Submit: sbatch sweep-cluster.slurm      (adjust the partition, the time and the module line)
# flexb: installed with `cmake --install` (under srun/mpirun `flexb sweep` replaces itself with
# bin/flexb-mpi, which loads the MPI engine lib/flexb/libflexb_sweep_mpi.so), or the build
# tree's, which finds both there.
#SBATCH --job-name=flexb-sweep
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=32          # one rank per core: the analyses are single-threaded
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=flexb-sweep-%j.log
set -euo pipefail
# module load openmpi                 # where the cluster provides Open MPI as a module
# Each point is independent, so a bigger job only needs more ranks; rank 0 only dispatches
# and writes, so N ranks compute with N - 1.
srun --mpi=pmix flexb sweep scenes/ch4-suppression-tc1.toml \
  --over axial.epsilon=0:0.04:201 --over axial.omega=5:300:201 --log axial.omega \
  --what run --out "$SLURM_SUBMIT_DIR/suppression-tc1" --resume --quiet
# Without srun's PMIx support: mpirun -n "$SLURM_NTASKS" flexb sweep ... (same arguments).
