#!/usr/bin/env bash
# Multi-host rig (issue 7): K "hosts" on this machine, each a network
# namespace with its own lo and eth0, joined by a Linux bridge in a switch
# namespace. Only UDP between hosts, no shared memory, nothing in the root
# namespace. Runs one command on host 0 and records the traffic.
#
#   multihost-rig.sh K OUT_DIR -- COMMAND [ARG...]
#
# COMMAND runs inside host 0 (umbra-<tag>-h0, 10.79.0.10) with
#   UMBRA_RIG_HOSTS  the K namespace names, comma-separated (for `umbra launch --hosts`)
#   UMBRA_RIG_ADDR0  host 0's address (for a Discovery Server: ADDR0:11811)
# Host k has eth0 = 10.79.0.(10+k)/24 and a multicast route, so the
# umbra_network profile (multicast discovery) and a Discovery Server both work.
# On exit the rig writes OUT_DIR/traffic.json: per host, eth0 and lo byte and
# packet counters; eth0 counts exactly what crossed the "wire"; and
# OUT_DIR/traffic-timeline.csv, each host's eth0 byte counters every 0.5 s
# (unix time, absolute counter values). The rig exits
# with COMMAND's status (2 on a usage or setup error). Needs root and iproute2.
#
# Example (4 hosts, 100 agents, Discovery Server on host 0):
#   scripts/multihost-rig.sh 4 runs/scale -- sh -c 'umbra launch scenarios/hundred-robots.yaml \
#     --out runs/scale --transport network --hosts "$UMBRA_RIG_HOSTS" \
#     --discovery-server "$UMBRA_RIG_ADDR0:11811" --start-discovery-server'
set -euo pipefail

die() { echo "multihost-rig: $*" >&2; exit 2; }
(($# >= 4)) && [[ $3 == -- ]] || die "usage: $0 K OUT_DIR -- COMMAND [ARG...]"
K=$1
OUT=$2
shift 3
[[ $K =~ ^[0-9]+$ ]] && ((K >= 1 && K <= 32)) || die "K must be an integer in 1..32, got '$K'"
(($(id -u) == 0)) || die "must run as root (network namespaces)"
command -v ip >/dev/null || die "needs iproute2 (ip)"
mkdir -p "$OUT" || die "cannot create $OUT"
OUT=$(cd "$OUT" && pwd)

TAG="mh$$"
while ip netns list | grep -q "^umbra-$TAG-"; do TAG="mh$$-$RANDOM"; done
CREATED=()
HOSTS=()

teardown() {  # kill what still runs in our namespaces (we started it), delete them
  local ns pids=()
  [[ -z ${SAMPLER:-} ]] || kill "$SAMPLER" 2>/dev/null || true
  for ns in "${CREATED[@]}"; do
    mapfile -t pids < <(ip netns pids "$ns" 2>/dev/null)
    ((${#pids[@]} == 0)) || kill -KILL "${pids[@]}" 2>/dev/null || true
  done
  for ((i = ${#CREATED[@]} - 1; i >= 0; i--)); do ip netns del "${CREATED[i]}" 2>/dev/null || true; done
  CREATED=()
}
trap 'rc=$?; trap - EXIT; teardown; exit $rc' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# shellcheck source=lib/netns.sh
source "$(dirname "$0")/lib/netns.sh"

SW="umbra-$TAG-sw"
add_switch "$SW"
for ((k = 0; k < K; k++)); do
  ns="umbra-$TAG-h$k"
  add_ns "$ns"
  HOSTS+=("$ns")
  must ip -n "$SW" link add "p$k" type veth peer name eth0 netns "$ns"
  must ip -n "$SW" link set "p$k" master br0 up
  must ip -n "$ns" addr add "10.79.0.$((10 + k))/24" dev eth0
  must ip -n "$ns" link set eth0 up
  must ip -n "$ns" route add 224.0.0.0/4 dev eth0  # DDS discovery multicast
done
deadline=$((SECONDS + 10))
for ((k = 0; k < K; k++)); do
  until ip -n "${HOSTS[k]}" -br addr show dev eth0 | grep -q "UP.*10.79.0.$((10 + k))/"; do
    ((SECONDS < deadline)) || die "eth0 of ${HOSTS[k]} did not come up"
    sleep 0.05  # polling interval of the wait, not a synchronisation
  done
done

counters() {  # counters NS DEV: "rx_bytes tx_bytes rx_packets tx_packets"
  local s
  s=$(ip netns exec "$1" cat "/sys/class/net/$2/statistics/rx_bytes" "/sys/class/net/$2/statistics/tx_bytes" \
    "/sys/class/net/$2/statistics/rx_packets" "/sys/class/net/$2/statistics/tx_packets" | tr '\n' ' ')
  echo "$s"
}
declare -A BEFORE=()
for ns in "${HOSTS[@]}"; do BEFORE[$ns.eth0]=$(counters "$ns" eth0); BEFORE[$ns.lo]=$(counters "$ns" lo); done

# A timeline of the eth0 counters, to cut them to part of a run (bench/scale_bench.sh).
sample_timeline() {
  echo "unix_s,ns,eth0_rx_bytes,eth0_tx_bytes"
  while :; do
    local now
    now=$(date +%s.%N)
    for ns in "${HOSTS[@]}"; do
      read -r rx tx _ <<<"$(counters "$ns" eth0)"
      echo "$now,$ns,$rx,$tx"
    done
    sleep 0.5  # sampling interval
  done
}
sample_timeline >"$OUT/traffic-timeline.csv" 2>/dev/null &
SAMPLER=$!

hosts_csv=$(IFS=,; echo "${HOSTS[*]}")
start_s=$(date +%s.%N)
status=0
ip netns exec "${HOSTS[0]}" env UMBRA_RIG_HOSTS="$hosts_csv" UMBRA_RIG_ADDR0=10.79.0.10 "$@" || status=$?
end_s=$(date +%s.%N)
kill "$SAMPLER" 2>/dev/null || true
wait "$SAMPLER" 2>/dev/null || true

{
  echo "{\"hosts\": $K, \"command_status\": $status, \"wall_s\": $(awk -v a="$start_s" -v b="$end_s" 'BEGIN { printf "%.3f", b - a }'), \"per_host\": ["
  for ((k = 0; k < K; k++)); do
    ns=${HOSTS[k]}
    read -r e_rx0 e_tx0 e_rp0 e_tp0 <<<"${BEFORE[$ns.eth0]}"
    read -r l_rx0 l_tx0 l_rp0 l_tp0 <<<"${BEFORE[$ns.lo]}"
    read -r e_rx e_tx e_rp e_tp <<<"$(counters "$ns" eth0)"
    read -r l_rx l_tx l_rp l_tp <<<"$(counters "$ns" lo)"
    sep=$([[ $k -lt $((K - 1)) ]] && echo , || true)
    echo "  {\"ns\": \"$ns\", \"eth0_rx_bytes\": $((e_rx - e_rx0)), \"eth0_tx_bytes\": $((e_tx - e_tx0)),"
    echo "   \"eth0_rx_packets\": $((e_rp - e_rp0)), \"eth0_tx_packets\": $((e_tp - e_tp0)),"
    echo "   \"lo_bytes\": $((l_rx - l_rx0)), \"lo_packets\": $((l_rp - l_rp0))}$sep"
  done
  echo "]}"
} >"$OUT/traffic.json"
exit "$status"
