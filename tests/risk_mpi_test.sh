#!/usr/bin/env bash
# `tailsim risk` under `mpirun -n 1|2|3` gives JSON identical byte for byte to the threaded
# run (docs/risk.md "On a cluster"). Skipped (exit 77) without mpirun or without MPI in
# this build. Usage: risk_mpi_test.sh TAILSIM_EXE
set -euo pipefail
exe=$1
if ! command -v mpirun >/dev/null; then
  echo "risk_mpi_test: mpirun not found: skipped (install openmpi-bin)"; exit 77
fi
if ! ldd "$exe" | grep libmpi >/dev/null; then
  echo "risk_mpi_test: $exe was built without MPI: skipped"; exit 77
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # CI runs as root
export OMPI_MCA_rmaps_base_oversubscribe=1
# Under the asan preset the ranks run without leak detection: OpenMPI 4.1 keeps its
# component registry past MPI_Finalize in components it has unloaded by then, so
# LeakSanitizer sees ~120 kB from unnamed modules that no suppression can name. Memory
# errors are still caught in the ranks, and leaks in tailsim's own risk code are checked by
# cli_risk_test, which runs the same code in one process.
mpi_asan_options="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
args=(risk --db reference --json --samples 7 --seed 13 --flaps 20 --kcas-list 75,80
      --command stick)
"$exe" "${args[@]}" --threads 2 >"$dir/threads.json" 2>/dev/null
for k in 1 2 3; do
  ASAN_OPTIONS="$mpi_asan_options" mpirun --oversubscribe -n "$k" "$exe" "${args[@]}" \
      >"$dir/mpi$k.json" 2>"$dir/mpi$k.err" || {
    echo "risk_mpi_test: mpirun -n $k failed:"; cat "$dir/mpi$k.err"; exit 1; }
  if ! cmp -s "$dir/threads.json" "$dir/mpi$k.json"; then
    echo "risk_mpi_test: mpirun -n $k differs from the threaded run:"
    diff "$dir/threads.json" "$dir/mpi$k.json" | head -20; exit 1
  fi
  echo "risk_mpi_test: mpirun -n $k: identical ($(wc -c <"$dir/mpi$k.json") bytes)"
done
