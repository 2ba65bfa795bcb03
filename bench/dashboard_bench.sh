#!/usr/bin/env bash
# What the live dashboard costs: `umbra launch` of runtime_bench.sh's mission
# with N agents at 20 Hz, once without `--dashboard` and once with it and a
# client reading the stream as a page does. Prints the supervisor process's
# own CPU (the dashboard runs inside it), the frames the client got per
# second, and two latencies at the client: frame (built -> received) and
# state (an agent's state heard by the supervisor -> received).
# Loopback only (the launch's default profile; the server on 127.0.0.1).
# Usage: bench/dashboard_bench.sh [BUILD_DIR] [N ...]   (default N: 10 50)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}; shift || true
sizes=("$@"); [[ ${#sizes[@]} -gt 0 ]] || sizes=(10 50)
duration_s=${UMBRA_BENCH_SECONDS:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export SKIP_DEFAULT_XML_FILE=1
domain=180
printf '%4s %10s %14s %10s %16s %16s\n' N dashboard supervisor_cpu frames/s frame_p50/p99_ms state_p50/p99_ms
for n in "${sizes[@]}"; do
  python3 "$root/bench/bench_mission.py" "$n" "$duration_s" > "$work/s$n.yaml"
  for mode in off on; do
    domain=$((domain + 1))
    python3 - "$build/bin/umbra" "$work/s$n.yaml" "$work/run$n$mode" "$domain" "$mode" "$n" <<'PY'
import http.client, json, os, statistics, subprocess, sys, threading, time
umbra, mission, out, domain, mode, n = sys.argv[1:7]
args = [umbra, "launch", mission, "--out", out, "--domain", domain, "--quiet", "--child-log-level", "warn"]
if mode == "on":
    args += ["--dashboard", "0"]
launch = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
ticks = os.sysconf("SC_CLK_TCK")
cpu = [0.0]
def sample_cpu():  # the supervisor's own user + system time, until it exits
    while launch.poll() is None:
        try:
            fields = open(f"/proc/{launch.pid}/stat").read().rsplit(")", 1)[1].split()
            cpu[0] = (int(fields[11]) + int(fields[12])) / ticks
        except (OSError, IndexError):
            pass
        time.sleep(0.2)
threading.Thread(target=sample_cpu, daemon=True).start()
frames, frame_ms, state_ms, first, last = 0, [], [], None, None
if mode == "on":
    port = None
    for line in launch.stderr:
        if line.startswith("dashboard: http://127.0.0.1:"):
            port = int(line.split(":")[3].split("/")[0])
            break
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
    conn.request("GET", "/events")
    response = conn.getresponse()
    event = None
    try:
        for raw in response:
            line = raw.decode().rstrip("\n")
            if line.startswith("event: "):
                event = line[7:]
            elif line.startswith("data: ") and event == "frame":
                now = time.time()
                f = json.loads(line[6:])
                frames += 1
                first = first or now
                last = now
                frame_ms.append(1e3 * (now - f["stamp_unix_s"]))
                for r in f["robots"]:
                    if r["state"] == "live" and r["heard_ago"] is not None:
                        state_ms.append(1e3 * (now - f["stamp_unix_s"] + r["heard_ago"]))
    except (http.client.IncompleteRead, ConnectionError, OSError):
        pass
launch.wait()
def p(values, q):
    return statistics.quantiles(values, n=100)[q - 1] if len(values) > 1 else float("nan")
rate = (frames - 1) / (last - first) if frames > 1 and last > first else float("nan")
lat = lambda v: f"{p(v, 50):.1f}/{p(v, 99):.1f}" if v else "-"
print("%4s %10s %12.2f s %10.1f %16s %16s" % (n, mode, cpu[0], rate, lat(frame_ms), lat(state_ms)))
PY
  done
done
