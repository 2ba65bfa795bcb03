#!/usr/bin/env bash
# A live mission change through the dashboard's API (what its Publish button
# sends): `umbra launch --dashboard 0` on a mission, then, with the token, an
# observer moved. A bad edit is refused with its reason and publishes
# nothing; the good one becomes the next mission version, recorded in the run
# directory (missions/) with every robot starting where it was; every agent
# follows it; and the team ends where `umbra simulate` of that recorded
# mission ends (within 1e-3 of the region's diameter). A standalone
# `umbra dashboard` on the domain shows the same team, follows the new
# version, and refuses control.
#
#   dashboard_mission_test.sh UMBRA_BINARY SCENARIO.yaml DOMAIN COMPARE_RUNS.py
set -euo pipefail
source "$(dirname "$0")/test_lib.sh"

umbra=${1:?usage: $0 UMBRA_BINARY SCENARIO.yaml DOMAIN COMPARE_RUNS.py}
scenario=${2:?}
domain=${3:?}
compare=${4:?}

work=$(mktemp -d "${TMPDIR:-/tmp}/umbra-dashboard-mission.XXXXXX")
launch_pid=""
watcher_pid=""
cleanup() {
  stop_started "$launch_pid"
  stop_started "$watcher_pid"
  rm -rf "$work"
}
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

start_launch "$umbra" "$scenario" "$domain" "$work"

UMBRA_DOMAIN=$domain "$umbra" dashboard --listen 0 >"$work/watcher.out" 2>"$work/watcher.err" &
watcher_pid=$!
wait_for 60 grep -q '^dashboard: http://127.0.0.1:' "$work/watcher.err" || { cat "$work/watcher.err"; exit 1; }
watcher=$(grep -o 'http://127.0.0.1:[0-9]*' "$work/watcher.err" | head -n 1)
grep -q 'token' "$work/watcher.err" && fail "the watching dashboard printed a token"

frame() { curl -s --max-time 2 "${1:-$base}/api/frame"; }
# Every robot live on mission version $1 (in the frames of dashboard $2).
all_on() {
  frame "${2:-}" | python3 -c '
import json, sys
f = json.load(sys.stdin) or {}
robots = f.get("robots", [])
sys.exit(0 if robots and all(r["state"] == "live" and r["version"] == int(sys.argv[1]) for r in robots) else 1)' "$1"
}
running_for() { frame | python3 -c 'import json, sys; f = json.load(sys.stdin) or {}; sys.exit(0 if f.get("t", 0) >= float(sys.argv[1]) else 1)' "$1"; }
post() { curl -s -o "$work/reply.json" -w '%{http_code}' -X POST -H "X-Umbra-Token: $token" -d "$1" "$base/api/mission"; }

wait_for 60 running_for 4 || fail "the run never reached t = 4 s"
first=$(curl -s "$base/api/mission" | python3 -c 'import json, sys; print(json.load(sys.stdin)["version"])')

# A bad edit: refused, named, nothing published.
code=$(post '{"avoid": [{"mean": [5, 5], "cov": [0.1, 0, 0.1], "weight": -1}]}')
[[ "$code" == 400 ]] || fail "a negative weight answered $code"
grep -q 'weight' "$work/reply.json" || fail "the refusal does not name the weight: $(cat "$work/reply.json")"
code=$(curl -s -o /dev/null -w '%{http_code}' -X POST -d '{"k2": 2}' "$base/api/mission")
[[ "$code" == 403 ]] || fail "an edit without the token answered $code"

# The first observer moves 0.4 m right and 0.4 m up.
edit=$(curl -s "$base/api/mission" | python3 -c '
import json, sys
m = json.load(sys.stdin)
x, y = m["avoid"][0]["mean"]
m["avoid"][0]["mean"] = [round(x + 0.4, 6), round(y + 0.4, 6)]
print(json.dumps({"avoid": m["avoid"]}))')
code=$(post "$edit")
[[ "$code" == 202 ]] || fail "the edit answered $code: $(cat "$work/reply.json")"
second=$((first + 1))
wait_for 60 all_on "$second" || fail "not every agent took mission version $second: $(frame | head -c 600)"
wait_for 30 all_on "$second" "$watcher" || fail "the watching dashboard did not follow version $second: $(frame "$watcher" | head -c 300)"
code=$(curl -s -o /dev/null -w '%{http_code}' -X POST -H "X-Umbra-Token: $token" -d '{"action":"stop"}' "$watcher/api/command")
[[ "$code" == 403 ]] || fail "the watching dashboard answered $code to a stop"
kill -INT "$watcher_pid"
wait "$watcher_pid" && status=0 || status=$?
watcher_pid=""
[[ $status -eq 0 ]] || fail "umbra dashboard exited $status on Ctrl-C: $(tail -n 3 "$work/watcher.err")"

wait "$launch_pid" && status=0 || status=$?
launch_pid=""
[[ $status -eq 0 ]] || fail "umbra launch exited $status: $(cat "$work/launch.out")"
recorded="$work/run/missions/v$second.yaml"
[[ -s "$work/run/missions/v$first.yaml" && -s "$recorded" ]] || fail "missions/ lacks a version: $(ls "$work/run/missions")"
[[ $(tail -n +2 "$work/run/missions/missions.csv" | wc -l) -eq 2 ]] || fail "missions.csv: $(cat "$work/run/missions/missions.csv")"
python3 - "$recorded" "$edit" <<'PY' || fail "the recorded mission lacks the moved observer"
import json, sys, yaml
recorded = yaml.safe_load(open(sys.argv[1]))["avoid"][0]["mean"]
wanted = json.loads(sys.argv[2])["avoid"][0]["mean"]
sys.exit(0 if max(abs(a - b) for a, b in zip(recorded, wanted)) < 1e-9 else 1)
PY

# The recorded mission, re-simulated from the positions at the change.
"$umbra" simulate "$recorded" --out "$work/sim" --quiet || fail "umbra simulate of the recorded mission failed"
python3 "$compare" "$recorded" "$work/run" "$work/sim" || fail "the team did not end where simulate of the new mission ends"
cat "$work/launch.out"
if (( failures )); then exit 1; fi
echo "PASS"
