#!/usr/bin/env bash
# What the neighbour filter buys (issue 7, docs/benchmarks.md): distributed
# runs of N = 10, 25, 50, 100 agents over 4 hosts (scripts/multihost-rig.sh,
# Discovery Server on host 0, 10 Hz), each with tile partitions (the default), the filter alone and
# --all-states, at constant robot density (a lattice of sites 3.67 m x 3 m
# apart, as scenarios/hundred-robots.yaml), each held converged for 15 s.
#
#   [UMBRA_BENCH_MODES="tiles filter all"] bench/scale_bench.sh BUILD_BIN_DIR OUT_DIR ["N1 N2 ..."]
#
# Per run it reports, from the agents' statistics and the rig's counters:
#   peer_states_per_s  AgentState samples an agent receives per second (mean)
#   wire_bytes_per_agent_s  bytes that crossed the hosts' eth0 per agent per
#                      second of the run (discovery included)
#   discovery_s        median and max time from an agent's start until it had
#                      discovered the state writer of every robot
#   cpu_pct            mean CPU of an agent (user + system) over the run
#   rate_hz, converged, time_s
# Writes OUT_DIR/results.jsonl and prints a Markdown table. Needs root.
set -euo pipefail

die() { echo "scale_bench: $*" >&2; exit 2; }
(($# >= 2)) || die "usage: $0 BUILD_BIN_DIR OUT_DIR [\"N1 N2 ...\"]"
BIN=$(cd "$1" && pwd) || die "no such bin dir: $1"
mkdir -p "$2" && OUT=$(cd "$2" && pwd)
SIZES=${3:-"10 25 50 100"}
# tiles: the default; filter: --no-tile-partitions (the filter alone); all: --all-states
MODES=${UMBRA_BENCH_MODES:-"tiles filter all"}
HOLD_S=15  # converged this long before a run ends
HERE=$(cd "$(dirname "$0")" && pwd)
RIG=$HERE/../scripts/multihost-rig.sh
: >"$OUT/results.jsonl"

scenario() {  # scenario N FILE: N robots on a lattice of N sites
  python3 - "$1" "$2" <<'EOF'
import math, random, sys
n, path = int(sys.argv[1]), sys.argv[2]
random.seed(n)
nx = {10: 5, 25: 5, 50: 10, 100: 10}.get(n) or math.ceil(math.sqrt(n))
ny = math.ceil(n / nx)
sites = [(2.0 + 3.67 * i, 1.5 + 3.0 * j) for j in range(ny) for i in range(nx)][:n]
w, h = 3.67 * nx + 0.5, 3.0 * ny
out = [f"name: bench-{n}", f"region: [[0, 0], [{w:.2f}, 0], [{w:.2f}, {h:.2f}], [0, {h:.2f}]]",
       "k1: 1.0", "k2: 1.0", "interest:"]
out += [f"  - {{mean: [{x:.2f}, {y:.2f}], sigma2: 0.6, weight: 1.0}}" for x, y in sites]
out += ["avoid:", f"  - {{mean: [{w / 3:.2f}, {h / 2:.2f}], sigma2: 2.0, weight: 0.5}}", "robots:"]
for k, (x, y) in enumerate(sites):
    sx = min(max(0.3, 1.5 + 0.95 * (x - 1.5) + random.uniform(-0.6, 0.6)), w - 0.3)
    sy = min(max(0.3, 1.5 + 0.95 * (y - 1.5) + random.uniform(-0.6, 0.6)), h - 0.3)
    out.append(f"  - {{id: {k + 1}, start: [{sx:.2f}, {sy:.2f}]}}")
out += ["controller: {gain: 2.0, rate_hz: 10, tolerance: 2.0e-4, max_time_s: 60}",
        "hardware: {max_speed_mps: 1.0, max_accel_mps2: 4.0, cmd_timeout_s: 0.5, rate_hz: 50, pose_rate_hz: 20}"]
open(path, "w").write("\n".join(out) + "\n")
EOF
}

for n in $SIZES; do
  scenario "$n" "$OUT/bench-$n.yaml"
  for mode in $MODES; do
    run=$OUT/n$n-$mode
    rm -rf "$run"
    case $mode in all) extra=--all-states ;; tiles) extra=--tile-partitions ;; *) extra=--no-tile-partitions ;; esac
    status=0
    "$RIG" 4 "$run" -- env PATH="$BIN:$PATH" sh -c \
      'umbra launch "$0" --out "$1" --domain 135 --transport network --hosts "$UMBRA_RIG_HOSTS" \
         --discovery-server "$UMBRA_RIG_ADDR0:11811" --start-discovery-server --hold "$3" --quiet $2' \
      "$OUT/bench-$n.yaml" "$run" "$extra" "$HOLD_S" >"$run.txt" 2>&1 || status=$?
    python3 - "$run" "$n" "$mode" "$status" "$HOLD_S" >>"$OUT/results.jsonl" <<'EOF'
import csv, json, statistics, sys
run, n, mode, status, hold = sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4]), float(sys.argv[5])
summary = json.load(open(f"{run}/summary.json"))
traffic = json.load(open(f"{run}/traffic.json"))
agents = list(summary["runtime"]["per_agent"].values())
wall = traffic["wall_s"]
wire = sum(h["eth0_rx_bytes"] for h in traffic["per_host"])

def wire_rate(t0, t1):
    """eth0 bytes received by all hosts per agent per second between unix times t0 and t1."""
    rows = list(csv.DictReader(open(f"{run}/traffic-timeline.csv")))
    def total_at(t):  # the first sample at or after t, summed over hosts
        times = sorted({float(r["unix_s"]) for r in rows if float(r["unix_s"]) >= t})
        at = [r for r in rows if times and float(r["unix_s"]) == times[0]]
        return (times[0], sum(int(r["eth0_rx_bytes"]) for r in at)) if times else None
    a, b = total_at(t0), total_at(t1)
    return None if a is None or b is None or b[0] <= a[0] else (b[1] - a[1]) / n / (b[0] - a[0])

started, finished = summary.get("started_unix_s"), summary.get("finished_unix_s")
running = wire_rate(started, finished - 1.0) if started and finished else None
converged = wire_rate(finished - hold + 1.0, finished - 1.0) if finished and summary["converged"] else None
heard = sorted(a["team_heard_s"] for a in agents if a.get("team_heard_s") is not None)
print(json.dumps({
    "n": n, "mode": mode, "status": status, "converged": summary["converged"], "time_s": summary["time_s"],
    "rate_hz": statistics.mean(a["rate_hz"] for a in agents),
    "peer_states_per_s": statistics.mean(a["peer_states_per_s"] for a in agents),
    "peer_states_per_s_running": statistics.mean(a.get("peer_states_per_s_running", 0.0) for a in agents),
    "wire_bytes_per_agent_s": wire / n / wall,
    "wire_bytes_per_agent_s_running": running, "wire_bytes_per_agent_s_converged": converged,
    "partition_changes": statistics.mean(a.get("partition_changes", 0) for a in agents),
    "discovery_median_s": statistics.median(heard) if heard else None,
    "discovery_max_s": heard[-1] if heard else None, "discovered": len(heard),
    "cpu_pct": 100 * statistics.mean(a["cpu_s"] for a in agents) / wall,
    "filter_changes": statistics.mean(a["filter_changes"] for a in agents),
    "wall_s": wall}))
EOF
    tail -1 "$OUT/results.jsonl"
  done
done

python3 - "$OUT/results.jsonl" <<'EOF'
import json, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
kb = lambda v: f"{v / 1e3:.1f}" if v is not None else "-"
print("| N | filter | states in /agent/s (running / whole run) | wire kB/agent/s (converged / running / whole run) "
      "| discovery median / max s | CPU %/agent | rate Hz | converged (s) |")
print("|---|---|---|---|---|---|---|---|")
for r in rows:
    d = f"{r['discovery_median_s']:.1f} / {r['discovery_max_s']:.1f}" if r["discovery_median_s"] else "-"
    c = f"yes ({r['time_s']:.0f})" if r["converged"] else f"no ({r['time_s']:.0f})"
    print(f"| {r['n']} | {dict(filter='filter alone', all='off', tiles='tiles (default)')[r['mode']]} | "
          f"{r['peer_states_per_s_running']:.0f} / {r['peer_states_per_s']:.0f} | "
          f"{kb(r['wire_bytes_per_agent_s_converged'])} / {kb(r['wire_bytes_per_agent_s_running'])} / "
          f"{kb(r['wire_bytes_per_agent_s'])} | {d} | {r['cpu_pct']:.1f} | {r['rate_hz']:.2f} | {c} |")
EOF
