#!/usr/bin/env bash
# A scene on several nodes with Slurm: one MPI rank per socket, OpenMP
# threads on the socket's cores (docs/scaling.md). Submit from the project
# root after tools/dev build:
#
#   sbatch tools/slurm/scene.sbatch dam-break --dx 0.005 --end-time 2
#
# The rank count is --nodes x --ntasks-per-node; each rank's threads are
# --cpus-per-task. Keep at least ~50 k particles per rank: below that the
# halo exchange outweighs the work (docs/scaling.md, the model).
#SBATCH --job-name=sph-scene
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=2
#SBATCH --cpus-per-task=16
#SBATCH --time=04:00:00
#SBATCH --output=%x-%j.log

set -euo pipefail
scene="${1:?usage: sbatch tools/slurm/scene.sbatch <scene> [scene flags]}"
shift
export OMP_PROC_BIND=close OMP_PLACES=cores
out="results/${scene}-${SLURM_JOB_ID}"
# srun starts the ranks (PMI); every rank writes its piece of each frame to
# the shared folder, rank 0 the .pvtp/.pvd index, probes.csv and run.json.
srun --cpu-bind=cores build/scenes/"$scene" --threads "$SLURM_CPUS_PER_TASK" --out "$out" "$@"
