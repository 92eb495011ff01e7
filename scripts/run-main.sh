#!/usr/bin/env bash
# Sets up, builds and runs tailsim's main job on the default data: `tailsim pipeline` on the
# shipped SYNTHETIC campaign (data/campaign/, docs/campaign.md): check -> estimate -> build ->
# replay validation -> publish into ./tables, report in ./pipeline/report.html. The real NASA
# maneuvers in ../shared/data/nasa-twin-otter/ are estimated and replayed too when present.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target tailsim
build/release/tailsim pipeline "$@"
