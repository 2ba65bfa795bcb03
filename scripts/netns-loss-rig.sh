#!/usr/bin/env bash
# Packet-loss rig (issue 5, section 3): one distributed Umbra run in which the
# bridge (umbra-sim), every agent and the supervisor each live in a network
# namespace of their own, joined by a Linux bridge that sits in a dedicated
# "switch" namespace, and nftables drops P % of the UDP datagrams.
#
#   netns-loss-rig.sh BUILD_BIN_DIR SCENARIO.yaml P_PERCENT OUT_DIR [DOMAIN]
#
# Prints one line:
#   P=30% converged=yes time_s=21.3 inside_region=yes nan_free=yes dropped=30.1%/48211 (...)
# and exits 0 when the run converged, every trajectory point stayed inside the
# region and no CSV/JSON of the run holds a NaN or an infinity; 1 otherwise;
# 2 on a usage or setup error. Needs root, iproute2, nftables, python3 and
# python3-yaml. Details and measured results: docs/reliability.md.
#
# Topology: umbra-<tag>-sw holds bridge br0 (multicast snooping off, so
# discovery multicast is flooded); umbra-<tag>-<k> (k = sup, sim, a<ID>) each
# hold lo and eth0 = 10.77.0.<2+i>/24, a veth whose peer is a bridge port. Both
# veth ends are created directly in their namespaces: nothing is created in, or
# moved through, the root namespace, and no DDS process runs there.
#
# Loss: in every process namespace, an inet input chain drops UDP arriving on
# eth0 with probability P (`numgen random mod 100 < P drop`). Loopback is
# untouched and the switch forwards without filtering, so every datagram from
# one process to another is lost exactly once with probability P, and each
# receiver of a multicast datagram loses it independently. The drop is on
# arrival, not on departure, because a datagram dropped by an output hook fails
# the sender's sendto() with EPERM: the sender would learn of the loss, which a
# real network never tells it. UMBRA_RIG_LOSS_HOOK=output drops on departure
# anyway (a multicast datagram is then lost for all its receivers at once);
# `both` drops on both sides (end-to-end loss 1-(1-P)^2). The kernel reassembles
# IP fragments before the input hook, so a fragmented datagram is dropped as a
# whole. Non-UDP traffic (ARP, IGMP) is never dropped.
#
# Environment knobs (all optional):
#   UMBRA_RIG_HOLD       supervisor --hold, s (default 2)
#   UMBRA_RIG_MARGIN_S   deadline = controller.max_time_s + this, s (default 60)
#   UMBRA_RIG_LOSS_HOOK  input (default), output or both
#   UMBRA_RIG_LOG_LEVEL  --log-level of the bridge and agents (default info)
#   UMBRA_PROFILES       a Fast DDS profiles file for every process (its
#                        umbra_network profile is used), e.g. to try discovery
#                        settings without editing transport/profiles/
#
# Besides the verdict, the line reports the measured loss (dropped/all UDP
# datagrams seen by the loss chains), the wall time, how long the slowest
# process took to receive the mission (mission_s: from the supervisor's start
# to the 'mission' line in its log), when the supervisor had heard from every
# agent (team_s: the latest first row of a robot in states.csv) and how the
# team shut down (exit statuses in logs/exits.txt). time_s counts from the supervisor's start, so it includes
# discovery, the mission's delivery and the --hold.
set -euo pipefail

usage() {
  echo "usage: $0 BUILD_BIN_DIR SCENARIO.yaml P_PERCENT OUT_DIR [DOMAIN]" >&2
  echo "  P_PERCENT: integer 0..100; DOMAIN: 111..119 (default 111)" >&2
  exit 2
}
die() { echo "netns-loss-rig: $*" >&2; exit 2; }

(($# == 4 || $# == 5)) || usage
BIN=$(cd "$1" 2>/dev/null && pwd) || die "no such bin dir: $1"
SCENARIO=$(realpath -e "$2" 2>/dev/null) || die "no such scenario: $2"
P=$3
OUT=$4
DOMAIN=${5:-111}
if ! [[ $P =~ ^[0-9]+$ ]] || ((P > 100)); then
  die "P_PERCENT must be an integer in 0..100, got '$P'"
fi
if ! [[ $DOMAIN =~ ^[0-9]+$ ]] || ((DOMAIN < 111 || DOMAIN > 119)); then
  die "DOMAIN must be in 111..119, got '$DOMAIN'"
fi
HOLD_S=${UMBRA_RIG_HOLD:-2}
MARGIN_S=${UMBRA_RIG_MARGIN_S:-60}
LOSS_HOOK=${UMBRA_RIG_LOSS_HOOK:-input}
LOG_LEVEL=${UMBRA_RIG_LOG_LEVEL:-info}
case $LOSS_HOOK in input | output | both) ;; *) die "UMBRA_RIG_LOSS_HOOK: input, output or both, got '$LOSS_HOOK'" ;; esac
for exe in umbra umbra-agent umbra-sim; do
  [[ -x $BIN/$exe ]] || die "$BIN/$exe is missing (build the umbra, umbra-agent and umbra-sim targets)"
done
(($(id -u) == 0)) || die "must run as root (network namespaces)"
for tool in ip nft python3; do
  command -v "$tool" >/dev/null || die "$tool not found (scripts/install-deps.sh with UMBRA_EXTRA_DEPS=1)"
done
ip netns list >/dev/null 2>&1 || die "'ip netns' is not available"

# The scenario facts and the checks on the run directory (python3).
rig_py() { python3 "$(dirname "$0")/netns_loss_rig.py" "$@"; }

facts=$(rig_py info "$SCENARIO") || die "cannot read $SCENARIO"
read -r MAX_TIME_S ROBOT_IDS <<<"$facts"
read -r -a ROBOT_IDS <<<"$ROBOT_IDS"
((${#ROBOT_IDS[@]} > 0)) || die "$SCENARIO has no robots"
((${#ROBOT_IDS[@]} <= 200)) || die "at most 200 robots (one /24 subnet)"
DEADLINE_S=$((MAX_TIME_S + MARGIN_S))

# --- the run directory: fresh, or one this rig made before ---
MARKER=.netns-loss-rig
if [[ -e $OUT ]] && [[ -n $(ls -A "$OUT" 2>/dev/null) ]]; then
  [[ -f $OUT/$MARKER ]] || die "$OUT exists, is not empty and was not made by this rig; refusing to clear it"
  rm -rf -- "${OUT:?}"/* "${OUT:?}/$MARKER"
fi
mkdir -p "$OUT/logs"
OUT=$(cd "$OUT" && pwd)
LOGS=$OUT/logs
echo "netns-loss-rig $(date -Is) P=$P domain=$DOMAIN scenario=$SCENARIO" >"$OUT/$MARKER"

# --- namespaces, bridge, veths, loss rules; torn down by the EXIT trap ---
TAG="loss$$"
# A namespace left by a rig that was SIGKILLed (no EXIT trap) may carry our pid: pick another tag.
while ip netns list | grep -q "^umbra-$TAG-"; do TAG="loss$$-$RANDOM"; done
SW="umbra-$TAG-sw"
CREATED=()   # namespaces this run created, in creation order
PIDS=()      # pids of the processes this run started
declare -A NS_OF=() ADDR_OF=()

declare -A EXIT_OF=()  # pid -> exit status, for the processes stop_pids reaped
stop_pids() {  # SIGTERM, a deadline for a clean exit, then SIGKILL
  local sig_deadline=$((SECONDS + 10)) pid alive status
  (($# > 0)) || return 0
  kill -TERM "$@" 2>/dev/null || true
  while ((SECONDS < sig_deadline)); do
    alive=0
    for pid in "$@"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    ((alive)) || break
    sleep 0.1  # polling interval of the wait, not a synchronisation
  done
  for pid in "$@"; do
    if kill -0 "$pid" 2>/dev/null; then kill -KILL "$pid" 2>/dev/null || true; fi
  done
  for pid in "$@"; do
    status=0
    wait "$pid" 2>/dev/null || status=$?
    EXIT_OF[$pid]=$status
  done
}

teardown() {  # stop what we started, delete what we created; idempotent
  local ns stray=()
  ((${#PIDS[@]} == 0)) || stop_pids "${PIDS[@]}"
  PIDS=()
  for ns in "${CREATED[@]}"; do
    # Anything still inside a namespace of ours was started by us (ip netns exec).
    mapfile -t stray < <(ip netns pids "$ns" 2>/dev/null)
    ((${#stray[@]} == 0)) || stop_pids "${stray[@]}"
  done
  for ((i = ${#CREATED[@]} - 1; i >= 0; i--)); do
    ip netns del "${CREATED[i]}" 2>/dev/null || echo "netns-loss-rig: could not delete ${CREATED[i]}" >&2
  done
  CREATED=()
}
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  teardown
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# shellcheck source=lib/netns.sh
source "$(dirname "$0")/lib/netns.sh"

loss_rules() {  # the nft table of one process namespace
  local chains=()
  [[ $LOSS_HOOK == output || $LOSS_HOOK == both ]] && chains+=("out output oifname")
  [[ $LOSS_HOOK == input || $LOSS_HOOK == both ]] && chains+=("in input iifname")
  echo "table inet umbra_loss {"
  for c in "${chains[@]}"; do
    read -r name hook ifmatch <<<"$c"
    echo "  chain $name {"
    echo "    type filter hook $hook priority 0; policy accept;"
    echo "    $ifmatch \"eth0\" meta l4proto udp counter"
    echo "    $ifmatch \"eth0\" meta l4proto udp numgen random mod 100 < $P counter drop"
    echo "  }"
  done
  echo "}"
}

add_switch "$SW"

ENDPOINTS=(sup sim)
for id in "${ROBOT_IDS[@]}"; do ENDPOINTS+=("a$id"); done
for i in "${!ENDPOINTS[@]}"; do
  k=${ENDPOINTS[i]}
  ns="umbra-$TAG-$k"
  NS_OF[$k]=$ns
  ADDR_OF[$k]=10.77.0.$((i + 2))
  add_ns "$ns"
  must ip -n "$SW" link add "p$i" type veth peer name eth0 netns "$ns"
  must ip -n "$SW" link set "p$i" master br0 up
  must ip -n "$ns" addr add "${ADDR_OF[$k]}/24" dev eth0
  must ip -n "$ns" link set eth0 up
  # DDS discovery multicasts to 239.255.0.1: route it out of eth0.
  must ip -n "$ns" route add 224.0.0.0/4 dev eth0
  loss_rules | ip netns exec "$ns" nft -f - || die "setup failed: nft rules in $ns"
done

# Wait, with a deadline, until every eth0 has carrier and its address is usable.
link_deadline=$((SECONDS + 10))
for k in "${ENDPOINTS[@]}"; do
  until ip -n "${NS_OF[$k]}" -br addr show dev eth0 | grep -q "UP.*${ADDR_OF[$k]}/"; do
    ((SECONDS < link_deadline)) || die "eth0 in ${NS_OF[$k]} did not come up"
    sleep 0.05  # polling interval of the wait, not a synchronisation
  done
done
{
  echo "# topology of run $TAG (loss hook: $LOSS_HOOK, P = $P %)"
  echo "switch $SW: br0"
  for k in "${ENDPOINTS[@]}"; do echo "$k ${NS_OF[$k]} ${ADDR_OF[$k]}"; done
} >"$LOGS/topology.txt"

# --- the processes; each one alone in its namespace, logs in OUT/logs ---
run_in() {  # run_in ENDPOINT LOGFILE CMD... : start CMD in ENDPOINT's namespace
  local k=$1 log=$2
  shift 2
  # ip netns exec execs CMD (and env execs it again), so $! is the program's pid.
  (cd "$LOGS" && exec ip netns exec "${NS_OF[$k]}" env -u ROS_DISCOVERY_SERVER \
    -u FASTRTPS_DEFAULT_PROFILES_FILE SKIP_DEFAULT_XML_FILE=1 UMBRA_TRANSPORT=network \
    UMBRA_DOMAIN="$DOMAIN" "$@" >"$log" 2>&1) &
  LAST_PID=$!
  PIDS+=("$LAST_PID")
}
DDS=(--domain "$DOMAIN" --transport network)

run_in sim "$LOGS/sim.log" "$BIN/umbra-sim" "${DDS[@]}" --log-level "$LOG_LEVEL"
SIM_PID=$LAST_PID
declare -A AGENT_PID=()
for id in "${ROBOT_IDS[@]}"; do
  run_in "a$id" "$LOGS/agent-$id.log" "$BIN/umbra-agent" --id "$id" "${DDS[@]}" \
    --log-level "$LOG_LEVEL" --stats "$LOGS/agent-$id.stats.json"
  AGENT_PID[$id]=$LAST_PID
done
START_S=$SECONDS
START_TOD=$(date +%H:%M:%S.%N)  # the logs' clock, to time the mission's delivery
echo "supervisor started at $START_TOD" >>"$OUT/$MARKER"
run_in sup "$LOGS/supervisor.log" "$BIN/umbra" supervise "$SCENARIO" --out "$OUT" "${DDS[@]}" \
  --expect "${#ROBOT_IDS[@]}" --hold "$HOLD_S" --quiet
SUP_PID=$LAST_PID

# --- wait for the supervisor (it gives up by itself at max_time_s) ---
why=()
while kill -0 "$SUP_PID" 2>/dev/null; do
  if ((SECONDS - START_S > DEADLINE_S)); then
    why+=("supervisor still running after ${DEADLINE_S} s")
    break
  fi
  sleep 0.2  # polling interval of the wait, not a synchronisation
done
SUP_RC=0
if ((${#why[@]} == 0)); then wait "$SUP_PID" || SUP_RC=$?; else SUP_RC=124; fi
WALL_S=$((SECONDS - START_S))
kill -0 "$SIM_PID" 2>/dev/null || why+=("umbra-sim exited early (see logs/sim.log)")
for id in "${ROBOT_IDS[@]}"; do
  kill -0 "${AGENT_PID[$id]}" 2>/dev/null || why+=("agent $id exited early (see logs/agent-$id.log)")
done

# Stop the team (agents write their stats on a clean exit), read the counters, tear down.
# Exit statuses: 0 clean, 137 needed SIGKILL, 139 crashed (SIGSEGV) while stopping.
agent_pids=()
for id in "${ROBOT_IDS[@]}"; do agent_pids+=("${AGENT_PID[$id]}"); done
stop_pids "${agent_pids[@]}" "$SIM_PID"
((SUP_RC != 124)) || { stop_pids "$SUP_PID"; SUP_RC=${EXIT_OF[$SUP_PID]}; }
bad_exits=()
{
  echo "supervisor pid $SUP_PID exit $SUP_RC"
  echo "sim pid $SIM_PID exit ${EXIT_OF[$SIM_PID]}"
  ((${EXIT_OF[$SIM_PID]} == 0)) || bad_exits+=("sim:${EXIT_OF[$SIM_PID]}")
  for id in "${ROBOT_IDS[@]}"; do
    echo "agent-$id pid ${AGENT_PID[$id]} exit ${EXIT_OF[${AGENT_PID[$id]}]}"
    ((${EXIT_OF[${AGENT_PID[$id]}]} == 0)) || bad_exits+=("agent-$id:${EXIT_OF[${AGENT_PID[$id]}]}")
  done
} >"$LOGS/exits.txt"
PIDS=()  # all reaped
sent=0 dropped=0
for k in "${ENDPOINTS[@]}"; do
  ip netns exec "${NS_OF[$k]}" nft list table inet umbra_loss >"$LOGS/nft-$k.txt" 2>&1 || true
  # Per chain: the first counter sees every UDP datagram on eth0, the second the dropped ones
  # (summed over all namespaces: with the input hook, datagrams received and lost).
  while read -r all drop; do
    sent=$((sent + all))
    dropped=$((dropped + drop))
  done < <(awk '/counter packets/ { for (i = 1; i <= NF; i++) if ($i == "packets") c[n++] = $(i + 1) }
               END { for (j = 0; j + 1 < n; j += 2) print c[j], c[j + 1] }' "$LOGS/nft-$k.txt")
done
teardown

# --- verdict ---
converged=no time_s=n/a
if [[ -f $OUT/summary.json ]]; then
  read -r conv t < <(python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print(s.get("converged"), s.get("time_s"))' "$OUT/summary.json")
  [[ $conv == True && $SUP_RC == 0 ]] && converged=yes
  time_s=$(printf '%.1f' "$t")
else
  why+=("no summary.json (supervisor exit $SUP_RC, see logs/supervisor.log)")
fi
[[ $converged == yes || ${#why[@]} -gt 0 ]] || why+=("supervisor: $(tail -n 1 "$LOGS/supervisor.log")")
read -r inside nan_free details < <(rig_py check "$SCENARIO" "$OUT" "$START_TOD")
if ((sent > 0)); then
  loss=$(awk -v d="$dropped" -v s="$sent" 'BEGIN { printf "%.1f%%/%d", 100 * d / s, s }')
else
  loss="n/a"
fi
shutdown=clean
((${#bad_exits[@]} == 0)) || shutdown=$(IFS=','; echo "${bad_exits[*]}")
line="P=$P% converged=$converged time_s=$time_s $inside $nan_free dropped=$loss wall_s=$WALL_S"
line+=" ($details shutdown=$shutdown)"
((${#why[@]} == 0)) || line+=" why: $(IFS=';'; echo "${why[*]}")"
# The loss really happened: traffic went through the loss chains and the
# measured drop rate is within 3σ of P (binomial over the datagrams seen).
loss_ok=no
if ((sent > 0)) && awk -v d="$dropped" -v s="$sent" -v p="$P" 'BEGIN {
      q = p / 100; sigma = sqrt(q * (1 - q) / s); exit !(d / s >= q - 3 * sigma && d / s <= q + 3 * sigma) }'; then
  loss_ok=yes
fi
[[ $loss_ok == yes ]] || line+=" loss_check=failed(expected P=$P% within 3 sigma of ${sent} datagrams)"
echo "$line" | tee -a "$OUT/$MARKER"
[[ $converged == yes && $inside == inside_region=yes && $nan_free == nan_free=yes && $loss_ok == yes &&
   $shutdown == clean ]]
