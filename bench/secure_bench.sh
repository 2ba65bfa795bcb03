#!/usr/bin/env bash
# Plain against secure teams (issue 14, docs/benchmarks.md): for each N, one
# `umbra launch` of `umbra random-mission --seed 3 --robots N N --radius 0 0`
# plain and one with --secure, each in a network namespace of its own (its
# loopback carries only that run). Reports when the team was heard, the run's
# outcome, and the loopback bytes per agent per second over the whole run
# (discovery and teardown included). Needs root (unshare -n).
#
#   bench/secure_bench.sh [BUILD_BIN_DIR] [N ...]      (default N: 10 25)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/bin}; shift || true
sizes=("$@"); [[ ${#sizes[@]} -gt 0 ]] || sizes=(10 25)
max_time_s=${UMBRA_BENCH_SECONDS:-15}
(($(id -u) == 0)) || { echo "secure_bench: needs root for network namespaces" >&2; exit 2; }
work=$(mktemp -d /tmp/umbra-secure-bench.XXXXXX)
biggest=$(printf '%s\n' "${sizes[@]}" | sort -n | tail -1)
"$bin/umbra" keys init "$work/keys" >/dev/null
"$bin/umbra" keys issue "$work/keys" --robots "1-$biggest" --supervisor --bridge >/dev/null
export SKIP_DEFAULT_XML_FILE=1
domain=200
printf '%4s %7s %8s %14s %6s %14s\n' N mode heard_s outcome exit bytes/agent/s
for n in "${sizes[@]}"; do
  "$bin/umbra" random-mission --seed 3 --robots "$n" "$n" --radius 0 0 --max-time "$max_time_s" \
    --out "$work/m$n.yaml" >/dev/null
  for mode in plain secure; do
    domain=$((domain + 1))
    flags=()
    [[ $mode == secure ]] && flags=(--secure "$work/keys")
    unshare -n bash -c '
      ip link set lo up
      lo_bytes() { awk "/ lo:/ {print \$2}" /proc/net/dev; }
      b0=$(lo_bytes); t0=$(date +%s.%N)
      timeout -k 30 600 "$1/umbra" launch "$2/m$3.yaml" --out "$2/run-$4-$3" --domain "$5" --quiet "${@:6}" \
        >"$2/$4-$3.log" 2>&1
      status=$?
      t1=$(date +%s.%N); b1=$(lo_bytes)
      heard=$(grep -o "heard after [0-9.]* s" "$2/$4-$3.log" | head -1 | grep -o "[0-9.]*" || echo -)
      outcome=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[\"outcome\"])" \
        "$2/run-$4-$3/summary.json" 2>/dev/null || echo none)
      printf "%4s %7s %8s %14s %6s %14.0f\n" "$3" "$4" "$heard" "$outcome" "$status" \
        "$(echo "($b1 - $b0) / $3 / ($t1 - $t0)" | bc -l)"
    ' _ "$bin" "$work" "$n" "$mode" "$domain" "${flags[@]}"
  done
done
echo "logs and runs: $work"
