#!/usr/bin/env bash
# A sweep over several nodes: one MPI rank per task (rank 0 hands out the runs and runs some
# itself), results in the shared OUT exactly as with `hebbsim sweep --jobs`. Resubmitting the
# same command resumes. Usage:
#   sbatch --nodes=4 --ntasks-per-node=32 scripts/slurm/sweep.sbatch SWEEP OUT [sweep options]
# $HEBBSIM names the executable (default: hebbsim on PATH).
#SBATCH --job-name=hebbsim-sweep
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=16
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=hebbsim-sweep-%j.out
set -euo pipefail
sweep=$1 out=$2
shift 2
hebbsim=${HEBBSIM:-hebbsim}
# OpenMPI under srun talks PMIx. A task that dies must not end the step: rank 0 gives it up
# after --rank-timeout and queues its run again on another rank.
srun --mpi=pmix --kill-on-bad-exit=0 "$hebbsim" sweep "$sweep" --out "$out" "$@" || true
# The job's exit status: is every run there? (--gather names the missing ones.)
exec "$hebbsim" sweep "$sweep" --out "$out" "$@" --quiet --gather
