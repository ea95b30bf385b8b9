#!/bin/bash
# Slurm job template for the full vertical mixer of Schmelzle et al. (2018, sec. 4.2):
# 50 000 + 50 000 particles, vessel 112 mm, tool at 36 rpm, film and lattice model.
# Adapt partition, account, modules and paths to your cluster; submit with
#   sbatch job.slurm                      (lattice model, N' = 151)
#   sbatch --export=ALL,NPOINTS=1 job.slurm   (film model)
# The paper mixes for 10-20 s (5e6-1e7 steps of 2e-6 s); TROT below is the mixing time of
# one job. At ~1.5 ms per step for 2000 particles on one core, 100 000 particles on 64 ranks
# take roughly 1-2 s of wall time per 1000 steps: 10 s of mixing is then ~3-5 days, so split
# long runs into chained jobs (write_restart / read_restart) if your queue limit is shorter.
#SBATCH --job-name=granliq-mixer
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=48:00:00
#SBATCH --output=mixer.%j.out
##SBATCH --partition=compute
##SBATCH --account=myproject

set -euo pipefail
# module load gcc openmpi fftw     # cluster specific
LMP=${LMP:-$HOME/granular-liquid/build/lmp}
DECK=${DECK:-$SLURM_SUBMIT_DIR/in.mixer}
NPOINTS=${NPOINTS:-151}
TROT=${TROT:-10.0}
TFILL=${TFILL:-0.25}
if [ "$NPOINTS" = 1 ]; then NAME=film; else NAME=lattice$NPOINTS; fi
RUN=$SLURM_SUBMIT_DIR/run.$NAME.$SLURM_JOB_ID
mkdir -p "$RUN"
cd "$RUN"
export OMP_NUM_THREADS=1
srun --mpi=pmix "$LMP" -in "$DECK" -log log.$NAME -screen none \
     -var scale 1.0 -var npoints "$NPOINTS" -var tfill "$TFILL" -var trot "$TROT" \
     -var thermo 10000 -var out "$NAME"
# plots (python3 + matplotlib on the login node is enough):
#   python3 $SLURM_SUBMIT_DIR/plot_mixer.py mixer.png run.film.*/film=film run.lattice151.*/lattice151=lattice
