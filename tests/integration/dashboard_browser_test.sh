#!/usr/bin/env bash
# The live dashboard in a real browser: `umbra launch --dashboard 0` runs a
# team in which agent 3 is killed and restarted; headless Chromium opens the
# page at three moments (running, agent 3 lost, agent 3 back), and the DOM
# must show every robot, the robots moving, H rising, robot 3 lost and then
# back. Control without the token is refused (403); with it, pause and resume
# are accepted, and "stop" ends the run with its outputs written.
#
#   dashboard_browser_test.sh UMBRA_BINARY SCENARIO.yaml DOMAIN
#
# Exit 0 pass, 1 fail, 77 skip (only when no Chromium is installed).
set -euo pipefail

umbra=${1:?usage: $0 UMBRA_BINARY SCENARIO.yaml DOMAIN}
scenario=${2:?usage: $0 UMBRA_BINARY SCENARIO.yaml DOMAIN}
domain=${3:?usage: $0 UMBRA_BINARY SCENARIO.yaml DOMAIN}

source "$(dirname "$0")/test_lib.sh"
find_browser

# The browser needs the page's server, so it cannot go without a network:
# the whole test runs in a network namespace of its own (only its loopback)
# where it can, so nothing the browser tries leaves this machine.
if [[ -z "${UMBRA_DASHBOARD_NETNS:-}" ]] && unshare -n true 2>/dev/null; then
  exec unshare -n env UMBRA_DASHBOARD_NETNS=1 bash -c 'ip link set lo up && exec "$0" "$@"' "$0" "$@"
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/umbra-dashboard-browser.XXXXXX")
launch_pid=""
cleanup() {
  stop_started "$launch_pid"
  rm -rf "$work"
}
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

{ cat "$scenario"; printf 'faults:\n  - {at_s: 8, kill: 3}\n  - {at_s: 16, restart: 3}\n'; } > "$work/mission.yaml"
start_launch "$umbra" "$work/mission.yaml" "$domain" "$work"
echo "dashboard at $base"

# The state of robot $1 in the server's latest frame (what the page draws).
robot_state() {
  curl -s --max-time 2 "$base/api/frame" | python3 -c '
import json, sys
f = json.load(sys.stdin)
print(next((r["state"] for r in (f or {}).get("robots", []) if r["id"] == int(sys.argv[1])), "none"))' "$1"
}
state_is() { [[ "$(robot_state "$1")" == "$2" ]]; }

open_page() {  # open_page URL NAME: writes NAME.dom and NAME.png
  local flags=(--headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking
               --disable-component-update --disable-sync --disable-quic --timeout=3000)
  "$browser" "${flags[@]}" --user-data-dir="$(mktemp -d "$work/profile.XXXXXX")" --dump-dom "$1" \
    >"$work/$2.dom" 2>"$work/$2.log" || true
}
attr() { grep -o "<body[^>]*>" "$work/$1.dom" | grep -o " $2=\"[^\"]*\"" | sed 's/^[^"]*"//; s/"$//'; }

# 1. Running: every robot drawn, no script error.
wait_for 60 state_is 1 live || fail "robot 1 never live"
open_page "$base/" early
[[ "$(attr early data-ready)" == 1 ]] || fail "the page never drew a frame: $(grep -o '<body[^>]*>' "$work/early.dom")"
[[ "$(attr early data-robots)" == 10 ]] || fail "robots drawn: '$(attr early data-robots)', want 10"
[[ -z "$(attr early data-errors)" ]] || fail "script errors: $(attr early data-errors)"

# 2. Control: refused without the token, accepted with it.
code=$(curl -s -o /dev/null -w '%{http_code}' -X POST -d '{"action":"stop"}' "$base/api/command")
[[ "$code" == 403 ]] || fail "stop without the token answered $code, want 403"
for action in pause resume; do
  code=$(curl -s -o "$work/$action.json" -w '%{http_code}' -X POST -H "X-Umbra-Token: $token" \
    -d "{\"action\":\"$action\",\"robot\":5}" "$base/api/command")
  [[ "$code" == 200 ]] || fail "$action with the token answered $code: $(cat "$work/$action.json")"
done

# 3. Agent 3 killed: shown lost.
wait_for 60 state_is 3 lost || fail "robot 3 never shown lost"
open_page "$base/" lost
[[ ",$(attr lost data-lost)," == *,3,* ]] || fail "page's lost robots: '$(attr lost data-lost)', want 3 ($(grep -o '<body[^>]*>' "$work/lost.dom" | cut -c1-300); server: robot 3 $(robot_state 3))"

# 4. Agent 3 restarted: back; the robots moved and H rose since step 1.
wait_for 60 state_is 3 live || fail "robot 3 never shown back"
# The fault events reach the server through the launcher's events.csv, which
# can lag the frames on a loaded host: reopen the page until they are there.
fault_events=("kill robot 3" "restart robot 3" "robot 3 lost" "robot 3 back")
page_shows_the_events() {
  open_page "$base/" back
  local event
  for event in "${fault_events[@]}"; do grep -q "$event</div>" "$work/back.dom" || return 1; done
}
wait_for 30 page_shows_the_events || true
[[ -z "$(attr back data-lost)" ]] || fail "robots still shown lost: '$(attr back data-lost)'"
(( $(attr back data-history) > 10 )) || fail "a page opened late got $(attr back data-history) rows of H from before it opened"
for event in "${fault_events[@]}"; do
  grep -q "$event</div>" "$work/back.dom" || fail "the page's events lack '$event'"
done
python3 - "$(attr early data-h)" "$(attr back data-h)" "$(attr early data-positions)" "$(attr back data-positions)" <<'PY' || fail "H or the positions did not change as they should"
import math, sys
h0, h1 = float(sys.argv[1]), float(sys.argv[2])
p0 = [tuple(map(float, p.split())) for p in sys.argv[3].split(",")]
p1 = [tuple(map(float, p.split())) for p in sys.argv[4].split(",")]
moved = max(math.dist(a, b) for a, b in zip(p0, p1))
print(f"H {h0:.6g} -> {h1:.6g}; the robot that moved most moved {moved:.3f} m")
sys.exit(0 if h1 > h0 and moved > 0.05 else 1)
PY

# 5. "Stop the run" with the token ends the launch as Ctrl-C does: it
# writes its outputs and says it was interrupted.
code=$(curl -s -o "$work/stop.json" -w '%{http_code}' -X POST -H "X-Umbra-Token: $token" \
  -d '{"action":"stop","robot":0}' "$base/api/command")
[[ "$code" == 200 ]] || fail "stop with the token answered $code: $(cat "$work/stop.json")"
wait "$launch_pid" && status=0 || status=$?
launch_pid=""
grep -q "interrupted\|converged" "$work/launch.out" || fail "umbra launch (exit $status) did not end: $(tail -n 3 "$work/launch.err")"
[[ -s "$work/run/summary.json" && -s "$work/run/replay.html" ]] || fail "the stopped run wrote no summary.json or replay.html"
for name in early lost back; do
  [[ -z "$(attr "$name" data-errors)" ]] || fail "$name: script errors: $(attr "$name" data-errors)"
done
echo "$(cat "$work/launch.out")"
if (( failures )); then exit 1; fi
echo "PASS"
