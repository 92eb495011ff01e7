#!/usr/bin/env bash
# Installs the release build into a temporary prefix, builds examples/ against it with
# find_package(tailsim), publishes the default build's database into a temporary registry
# and replays a shipped synthetic maneuver with the example program. Run after
# scripts/run-tests.sh (it uses build/release). CI runs it (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install build/release --prefix "$work/prefix" >/dev/null
cmake -S examples -B "$work/examples" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/examples"
"$work/prefix/bin/tailsim" build --out "$work/candidate.h5"
"$work/prefix/bin/tailsim" db publish "$work/candidate.h5" --unaccepted --version 1.0.0 --registry "$work/tables"
"$work/examples/replay_published" "$work/tables" 1.0.0 \
  data/campaign/f00_ct000_clean_cmb_edbl_a3211_r211_84kt.csv
