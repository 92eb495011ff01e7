#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz preset: clang, AddressSanitizer + UBSan) and runs each
# for SECONDS (default 60) from a working copy of its seed corpus (docs/fuzzing.md).
# Prints one line per target (executions, coverage, findings); exits 1 if any target found
# a crash, a hang or a leak: its input is left in build/fuzz/findings/<target>/, to be fixed
# and then added to fuzz/regressions/<target>/ (replayed by the normal test suite).
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  mapfile -t targets < <(ls fuzz/corpus)
fi

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target "${targets[@]}"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0"
failed=0
for target in "${targets[@]}"; do
  work="build/fuzz/corpus/$target"
  findings="build/fuzz/findings/$target"
  mkdir -p "$work" "$findings"
  cp -n "fuzz/corpus/$target"/* "$work"/ 2>/dev/null || true
  log="build/fuzz/$target.log"
  if build/fuzz/fuzz/"$target" -max_total_time="$seconds" -timeout=60 -rss_limit_mb=4096 \
      -print_final_stats=1 -artifact_prefix="$findings/" "$work" >"$log" 2>&1; then
    # The target survived. Files in findings/ then come from the trial-read child
    # processes of unsealed HDF5 files (core/hdf5_probe.h; their stderr goes to /dev/null):
    # the HDF5 library failing inside the child, which tailsim turned into an InputError.
    # (libFuzzer's slow-unit-* files are inputs that ran long but within -timeout.)
    caught=$(find "$findings" -type f ! -name 'slow-unit-*' | wc -l)
    rm -f "$findings"/*
    status="ok"
    [ "$caught" -gt 0 ] && status="ok ($caught HDF5 library failures caught in trial-read children)"
  else
    status="FINDING (see $log)"
    failed=1
    echo "--- last lines of $log:"
    grep -v '^#[0-9]' "$log" | tail -40
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo 0)
  echo "fuzz $target: ${seconds}s, $runs executions, coverage $cov edges, corpus $(ls "$work" | wc -l) inputs: $status"
done
exit $failed
