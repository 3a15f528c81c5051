#!/usr/bin/env bash
# A neuroevo study as one MPI job (docs/cluster.md). From the repository root, after scripts/build.sh:
#   sbatch scripts/slurm/study.sbatch configs/paper/study_swingup.yaml [results/study_swingup]
# One rank per node; each rank runs one run at a time with all of its node's cores (TBB), and rank 0 hands out the
# next run to whichever rank is free. Slurm sends SIGTERM five minutes before the time limit (--signal): every run
# under way finishes its generation and checkpoints, the job ends with 130, and it is requeued; the same command
# continues the study (finished runs are kept). Outside Slurm the script runs the same study under mpirun with
# NEUROEVO_RANKS ranks (default 2) on this machine.
#SBATCH --job-name=neuroevo-study
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=12:00:00
#SBATCH --signal=TERM@300
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=neuroevo-study-%j.log
set -uo pipefail
study=${1:?usage: sbatch scripts/slurm/study.sbatch STUDY.yaml [OUT]}
out=${2:-results/$(basename "$study" .yaml)}
bin=${NEUROEVO_BIN:-build/bin/neuroevo}

if [[ -n "${SLURM_JOB_ID:-}" ]]; then
  # srun starts the ranks through Slurm's PMIx; --cpu-bind=none leaves each rank's TBB threads free on its cores.
  srun --mpi=pmix --cpu-bind=none "$bin" study "$study" --out "$out"
else
  export OMPI_ALLOW_RUN_AS_ROOT=${OMPI_ALLOW_RUN_AS_ROOT:-1} OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=${OMPI_ALLOW_RUN_AS_ROOT_CONFIRM:-1}
  mpirun -np "${NEUROEVO_RANKS:-2}" --oversubscribe "$bin" study "$study" --out "$out"
fi
code=$?
if [[ $code -eq 130 && -n "${SLURM_JOB_ID:-}" ]]; then
  echo "neuroevo study stopped before the time limit (checkpoints written); requeueing job $SLURM_JOB_ID"
  scontrol requeue "$SLURM_JOB_ID"
fi
exit $code
