#!/usr/bin/env bash
# ctest driver of netns_multihost (issue 7): sixteen agents spread over three
# hosts (scripts/multihost-rig.sh: network namespaces, UDP only between them),
# discovering each other through the Fast DDS Discovery Server that
# `umbra launch --start-discovery-server` runs on host 0. Fails unless
#  - the run converged and matches `umbra simulate` within 1e-3 x diameter,
#  - every host's eth0 carried traffic (the agents really were on three hosts),
#  - the neighbour filter cut what an agent hears below 3/4 of the team, and
#    each agent moved its filter at least once,
#  - every agent's last reported cell masses (computed from the neighbours its
#    filter let through) equal those of the full-information cells at the
#    team's last reported positions (`umbra eval`), to 1e-4 relative.
# Exit 77 (skipped) when not root or `ip netns` is unavailable.
#
#   multihost_test.sh BIN_DIR [WORK_DIR] [DOMAIN] [LAUNCH_FLAG...]
# LAUNCH_FLAGs go to `umbra launch` (netns_multihost: --no-tile-partitions). With
# tile partitions (the default) the test
# also requires every agent to have moved its partitions.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
bin=${1:?usage: multihost_test.sh BIN_DIR [WORK_DIR] [DOMAIN]}
work=${2:-$(mktemp -d /tmp/umbra-netns-multihost.XXXXXX)}
domain=${3:-113}
shift $(($# < 3 ? $# : 3))
flags=("$@")
scenario=$here/sixteen-robots.yaml

if (($(id -u) != 0)); then echo "netns_multihost: skipped: needs root"; exit 77; fi
probe="umbra-probe$$"
if ! command -v ip >/dev/null || ! ip netns add "$probe" 2>/dev/null; then
  echo "netns_multihost: skipped: 'ip netns' is unavailable"
  exit 77
fi
ip netns del "$probe"
command -v fast-discovery-server >/dev/null || { echo "netns_multihost: fast-discovery-server is missing"; exit 1; }
mkdir -p "$work"
rm -rf "$work/launch" "$work/simulate"

"$bin/umbra" simulate "$scenario" --out "$work/simulate" >/dev/null || { echo "simulate failed"; exit 1; }
"$here/../../scripts/multihost-rig.sh" 3 "$work/launch" -- env PATH="$bin:$PATH" sh -c \
  'out=$1 domain=$2; shift 2
   umbra launch "$0" --out "$out" --domain "$domain" --transport network --hosts "$UMBRA_RIG_HOSTS" \
     --discovery-server "$UMBRA_RIG_ADDR0:11811" --start-discovery-server --quiet "$@"' \
  "$scenario" "$work/launch" "$domain" "${flags[@]}"
status=$?
if ((status != 0)); then echo "netns_multihost: launch exited $status (logs in $work/launch/logs)"; exit 1; fi
python3 "$here/../../scripts/compare_runs.py" "$scenario" "$work/launch" "$work/simulate" || {
  echo "netns_multihost: the launch does not match simulate"; exit 1; }
python3 - "$work/launch/states.csv" "$work/positions.csv" <<'PY' || exit 1
import csv, sys
last = {}
for row in csv.DictReader(open(sys.argv[1])):
    last[int(row["id"])] = row
with open(sys.argv[2], "w") as out:
    out.write("id,x,y\n")
    for rid, row in sorted(last.items()):
        out.write(f"{rid},{row['x']},{row['y']}\n")
PY
"$bin/umbra" eval --mission "$scenario" --positions "$work/positions.csv" --json >"$work/full-information.json" || {
  echo "netns_multihost: umbra eval failed"; exit 1; }
python3 - "$work/launch" "$work/full-information.json" "${flags[*]:-}" <<'PY'
import csv, json, sys
run = sys.argv[1]
tiles = not any(flag in sys.argv[3] for flag in ("--no-tile-partitions", "--all-states"))
full = {a["id"]: a for a in json.load(open(sys.argv[2]))["agents"]}
last = {}
for row in csv.DictReader(open(f"{run}/states.csv")):
    last[int(row["id"])] = row
traffic = json.load(open(f"{run}/traffic.json"))
summary = json.load(open(f"{run}/summary.json"))
errors = []
for host in traffic["per_host"]:
    if host["eth0_rx_bytes"] == 0 or host["eth0_tx_bytes"] == 0:
        errors.append(f"no traffic on eth0 of {host['ns']}")
agents = summary["runtime"]["per_agent"]
if len(agents) != 16:
    errors.append(f"{len(agents)} of 16 agents reported statistics")
for rid, a in agents.items():
    heard_share = a["peer_states_per_s"] / (15 * a["rate_hz"]) if a["rate_hz"] > 0 else 1.0
    if heard_share >= 0.75:
        errors.append(f"agent {rid} heard {heard_share:.0%} of the team's states")
    if a["filter_changes"] < 1:
        errors.append(f"agent {rid} never moved its filter")
    # With tiles: its writer entered its tile, its reader left "every tile" for those its box meets.
    if tiles and a.get("partition_changes", 0) < 2:
        errors.append(f"agent {rid} changed partitions {a.get('partition_changes', 0)} times (expected >= 2)")
    if a.get("team_heard_s") is None:
        errors.append(f"agent {rid} never discovered the whole team")
for rid, row in last.items():
    # 1e-4 relative: the team still creeps by under a millimetre a period at
    # convergence, and the states a cell was computed from are a period old.
    mass1, expected1 = float(row["mass1"]), full[rid]["mass1"]
    mass2, expected2 = float(row["mass2"]), full[rid]["mass2"]
    if abs(mass1 - expected1) > 1e-4 * expected1 or abs(mass2 - expected2) > 1e-4 * max(expected2, 1e-3):
        errors.append(f"agent {rid}'s cell masses {mass1}, {row['mass2']} differ from the full-information "
                      f"cell's {expected1}, {full[rid]['mass2']}")
print("netns_multihost:", "; ".join(errors) if errors else "ok",
      f"(eth0 bytes per host: {[h['eth0_rx_bytes'] for h in traffic['per_host']]})")
sys.exit(1 if errors else 0)
PY
