#!/usr/bin/env bash
# SLURM batch job of a coupled case (cases/shotcrete or a copy of it), on SLURM_NTASKS
# MPI ranks. Submit from the repository root (or set SHOTCRETE_ROOT), after `make deps
# build` on a node that sees the same cache (~/.cache/shotcrete-cfd-dem or
# SHOTCRETE_CACHE):
#
#   sbatch --ntasks=16 --time=24:00:00 scripts/slurm/coupled.sbatch cases/shotcrete
#
# Five minutes before the time limit SLURM sends SIGUSR1 to this script (--signal
# B:USR1@300), which passes it to the Allrun and so to the solver: it finishes its
# step, writes a checkpoint and stops (exit status 75). The job then requeues itself;
# the next start of the same job runs the same Allrun, which resumes from the newest
# complete checkpoint (and skips every set-up step whose inputs are unchanged). A job
# killed without warning (node failure, scancel --signal=KILL) resumes from the
# checkpoint before. ledger.jsonl in the case lists every attempt.
#
# Ranks: SLURM_NTASKS (--ntasks). Launcher: srun when SLURM's MPI plugin suits the MPI
# the solver is built with, mpirun otherwise (SHOTCRETE_LAUNCHER=srun|mpirun, default
# mpirun, which reads the allocation from SLURM). A site OpenFOAM loaded as a module
# before submitting is kept by scripts/env.sh (the solver must be built against it).
#
#SBATCH --job-name=shotcrete
#SBATCH --ntasks=2
#SBATCH --time=24:00:00
#SBATCH --signal=B:USR1@300
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=%x-%j.out
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail

case_dir="${1:?usage: sbatch [--ntasks N] scripts/slurm/coupled.sbatch CASE_DIR}"
root="${SHOTCRETE_ROOT:-${SLURM_SUBMIT_DIR:-$PWD}}"
[ -f "$root/scripts/env.sh" ] || {
    echo "coupled.sbatch: $root is not the repository root: submit from it or set SHOTCRETE_ROOT" >&2
    exit 2
}
case "$case_dir" in /*) ;; *) case_dir="$root/$case_dir" ;; esac
source "$root/scripts/env.sh"
export SHOTCRETE_LAUNCHER="${SHOTCRETE_LAUNCHER:-mpirun}"

echo "job ${SLURM_JOB_ID:-?} (restart count ${SLURM_RESTART_COUNT:-0}) on $(hostname):" \
    "$case_dir, ${SLURM_NTASKS:-1} ranks, $(date -u +%FT%TZ)"

# The Allrun in the background, so that this shell can pass the warning signal on.
"$case_dir/Allrun" -np "${SLURM_NTASKS:-1}" &
pid=$!
trap 'kill -USR1 "$pid" 2>/dev/null || true' USR1 TERM
status=0
while :; do
    status=0
    wait "$pid" || status=$?
    kill -0 "$pid" 2>/dev/null || break
done

if [ "$status" = 75 ] && [ -n "${SLURM_JOB_ID:-}" ]; then
    echo "stopped at a checkpoint: requeueing job $SLURM_JOB_ID to resume"
    scontrol requeue "$SLURM_JOB_ID"
fi
exit "$status"
