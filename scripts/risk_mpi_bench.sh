#!/usr/bin/env bash
# Samples/s of `tailsim risk` (the default 40-point battery) single-process on 1 and 2
# threads, and under mpirun -n 1, 2 (one thread per rank); the MPI mode's overhead at
# K = 1 (launcher start-up, MPI_Init, gather, finalize): the mean time of a one-run job
# (1 sample, 1 point) under mpirun -n 1 minus the same job without mpirun, 5 runs each.
# Usage: scripts/risk_mpi_bench.sh [TAILSIM_EXE] [SAMPLES]   (build Release first)
set -euo pipefail
exe=${1:-build/release/tailsim}
samples=${2:-20}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
args=(risk --db reference --json --samples "$samples" --seed 1)
time_of() {  # seconds of one run of "$@", output discarded
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>&1
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
report() {
  local label=$1 t=$2
  printf '%-28s %7.2f s  %7.2f samples/s\n' "$label" "$t" "$(echo "$samples / $t" | bc -l)"
}
t1=$(time_of "$exe" "${args[@]}" --threads 1); report "threads 1" "$t1"
t2=$(time_of "$exe" "${args[@]}" --threads 2); report "threads 2" "$t2"
if command -v mpirun >/dev/null; then
  m1=$(time_of mpirun --oversubscribe -n 1 "$exe" "${args[@]}" --threads 1); report "mpirun -n 1" "$m1"
  m2=$(time_of mpirun --oversubscribe -n 2 "$exe" "${args[@]}" --threads 1); report "mpirun -n 2" "$m2"
  tiny=(risk --db reference --json --samples 1 --seed 1 --flaps 0 --kcas-list 100 --ice clean
        --threads 1)
  plain=0 under=0
  for _ in 1 2 3 4 5; do
    plain=$(echo "$plain + $(time_of "$exe" "${tiny[@]}")" | bc -l)
    under=$(echo "$under + $(time_of mpirun -n 1 "$exe" "${tiny[@]}")" | bc -l)
  done
  printf 'one-run job: %.3f s plain, %.3f s under mpirun -n 1: MPI overhead at K = 1 %.3f s\n' \
    "$(echo "$plain / 5" | bc -l)" "$(echo "$under / 5" | bc -l)" "$(echo "($under - $plain) / 5" | bc -l)"
else
  echo "mpirun not found: no MPI figures"
fi
