#!/usr/bin/env bash
# Distributed-runtime benchmark: `umbra launch` with N agents at 20 Hz for a
# fixed time, on loopback + shared memory only, then the agents' own loop
# statistics (rate, pose-to-command latency, CPU, memory, samples received).
# Usage: bench/runtime_bench.sh [BUILD_DIR] [N ...]   (default N: 10 25 50)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}; shift || true
sizes=("$@"); [[ ${#sizes[@]} -gt 0 ]] || sizes=(10 25 50)
duration_s=${UMBRA_BENCH_SECONDS:-20}
work=$(mktemp -d)
export SKIP_DEFAULT_XML_FILE=1
domain=120
printf '%4s %9s %9s %9s %7s %9s %9s %11s %9s\n' N rate_hz p50_ms p99_ms missed cpu_pct rss_MB samples/s H_gain
for n in "${sizes[@]}"; do
  python3 "$root/bench/bench_mission.py" "$n" "$duration_s" > "$work/s$n.yaml"
  domain=$((domain + 1))
  "$build/bin/umbra" launch "$work/s$n.yaml" --out "$work/run$n" --domain "$domain" --quiet \
    --child-log-level warn > "$work/launch$n.log" 2>&1 || true
  python3 - "$work/run$n/summary.json" "$n" "$duration_s" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); n = int(sys.argv[2]); d = float(sys.argv[3])
r = s["runtime"]
print("%4d %9.2f %9.2f %9.2f %7d %9.1f %9.1f %11.1f %9.3g" % (
    n, r["mean_rate_hz"], r["mean_latency_p50_ms"], r["worst_latency_p99_ms"], r["missed_periods"],
    100 * r["mean_cpu_s"] / d, r["mean_max_rss_kb"] / 1024, r["mean_samples_per_s"],
    s["H_final"] - s["H_initial"]))
PY
done
rm -rf "$work"
