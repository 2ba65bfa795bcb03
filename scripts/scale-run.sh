#!/usr/bin/env bash
# The scale run (issue 7): 100 agents over 4 hosts (network namespaces joined
# by a bridge, UDP only between them), at 10 Hz, discovering each other
# through a Fast DDS Discovery Server that `umbra launch` starts on host 0.
# Then `umbra simulate` on the same scenario, and the two final
# configurations compared (scripts/compare_runs.py).
#
#   scale-run.sh BUILD_BIN_DIR OUT_DIR [SCENARIO.yaml] [HOSTS]
#
# Defaults: scenarios/hundred-robots.yaml, 4 hosts. Writes OUT_DIR/launch
# (the run directory, traffic.json), OUT_DIR/simulate and OUT_DIR/scale.json,
# prints the comparison, and exits 0 when the launch converged and matched
# simulate within 1e-3 x the region's diameter; 1 otherwise; 2 on bad input.
# Needs root (namespaces), iproute2, python3 and python3-yaml.
# UMBRA_SCALE_ARGS adds flags to `umbra launch` (e.g. --all-states).
set -euo pipefail

die() { echo "scale-run: $*" >&2; exit 2; }
(($# >= 2 && $# <= 4)) || die "usage: $0 BUILD_BIN_DIR OUT_DIR [SCENARIO.yaml] [HOSTS]"
BIN=$(cd "$1" 2>/dev/null && pwd) || die "no such bin dir: $1"
OUT=$2
HERE=$(cd "$(dirname "$0")" && pwd)
SCENARIO=$(realpath -e "${3:-$HERE/../scenarios/hundred-robots.yaml}" 2>/dev/null) || die "no such scenario: ${3:-}"
HOSTS=${4:-4}
for exe in umbra umbra-agent umbra-sim; do [[ -x $BIN/$exe ]] || die "$BIN/$exe is missing"; done
command -v fast-discovery-server >/dev/null || die "fast-discovery-server is missing (Debian package fastdds-tools)"
mkdir -p "$OUT" && OUT=$(cd "$OUT" && pwd)
rm -rf "$OUT/launch" "$OUT/simulate"

"$BIN/umbra" simulate "$SCENARIO" --out "$OUT/simulate" >"$OUT/simulate.txt" || true
launch_status=0
# The domain keeps a stray run elsewhere on this machine from mixing in; the
# namespaces keep every datagram inside the rig anyway.
"$HERE/multihost-rig.sh" "$HOSTS" "$OUT/launch" -- env PATH="$BIN:$PATH" sh -c \
  'umbra launch "$0" --out "$1" --domain 134 --transport network --hosts "$UMBRA_RIG_HOSTS" \
     --discovery-server "$UMBRA_RIG_ADDR0:11811" --start-discovery-server --quiet $2' \
  "$SCENARIO" "$OUT/launch" "${UMBRA_SCALE_ARGS:-}" >"$OUT/launch.txt" 2>&1 || launch_status=$?
cat "$OUT/launch.txt" | tail -1
compare_status=0
python3 "$HERE/compare_runs.py" "$SCENARIO" "$OUT/launch" "$OUT/simulate" >"$OUT/scale.json" || compare_status=$?
cat "$OUT/scale.json"
((compare_status != 2)) || die "could not compare the runs (see above)"
((launch_status == 0 && compare_status == 0))
