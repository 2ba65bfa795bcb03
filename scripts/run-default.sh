#!/usr/bin/env bash
# The main job: build, then run the bundled default scenario distributed (one
# process per robot plus the simulated hardware, on this host only) into runs/default.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# Only what the run needs: the CLI, the agent and the bridge (no tests or benchmarks).
UMBRA_BUILD_TARGETS="umbra umbra-agent umbra-sim" "$root/scripts/build.sh"
cd "$root"
exec "${UMBRA_BUILD_DIR:-$root/build}/bin/umbra" launch scenarios/default.yaml --out runs/default "$@"
