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
  python3 - "$n" "$duration_s" > "$work/s$n.yaml" <<'PY'
import math, sys
n, duration = int(sys.argv[1]), float(sys.argv[2])
side = 10.0 * math.sqrt(n / 10.0)
k = max(2, round(math.sqrt(n / 2)))
print(f"name: bench-{n}")
print(f"region: [[0, 0], [{side}, 0], [{side}, {side}], [0, {side}]]")
print("k1: 1.0\nk2: 1.0\ninterest_floor: 0.001\ninterest:")
for i in range(k):
    for j in range(k):
        print(f"  - {{mean: [{(i + 0.5) * side / k:.3f}, {(j + 0.5) * side / k:.3f}], sigma2: 0.5}}")
print("avoid:\n  - {mean: [%.3f, %.3f], sigma2: 0.1, weight: 0.1}" % (side / 2, side / 2))
print("robots:")
cols = math.ceil(math.sqrt(n))
for r in range(n):
    print(f"  - {{id: {r + 1}, start: [{0.3 + 0.4 * (r % cols):.2f}, {0.3 + 0.4 * (r // cols):.2f}]}}")
print(f"controller: {{gain: 1.0, rate_hz: 20, tolerance: 1.0e-6, max_time_s: {duration}}}")
PY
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
