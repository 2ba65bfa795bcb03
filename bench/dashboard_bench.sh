#!/usr/bin/env bash
# What the live dashboard costs: `umbra launch` of runtime_bench.sh's mission
# with N agents at 20 Hz, once without `--dashboard` and once with it and a
# client reading the stream as a page does. Prints the supervisor process's
# own CPU (the dashboard runs inside it), the frames the client got per
# second, and two latencies at the client: frame (built -> received) and
# state (an agent's state heard by the supervisor -> received). Mode
# "abused" adds, for the whole run, a client that misuses the server (held
# connections up to the limit, a stream that never reads, malformed and
# oversized requests in a loop), and the team's loop rate and missed periods
# (from the agents' statistics) tell whether the team felt it.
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
printf '%4s %10s %14s %10s %16s %16s %8s %7s %10s\n' N dashboard supervisor_cpu frames/s frame_p50/p99_ms \
  state_p50/p99_ms rate_hz missed misuse_req
for n in "${sizes[@]}"; do
  python3 "$root/bench/bench_mission.py" "$n" "$duration_s" > "$work/s$n.yaml"
  for mode in ${UMBRA_BENCH_MODES:-off on abused}; do
    domain=$((domain + 1))
    python3 - "$build/bin/umbra" "$work/s$n.yaml" "$work/run$n$mode" "$domain" "$mode" "$n" <<'PY'
import http.client, json, os, statistics, subprocess, sys, threading, time
umbra, mission, out, domain, mode, n = sys.argv[1:7]
args = [umbra, "launch", mission, "--out", out, "--domain", domain, "--quiet", "--child-log-level", "warn"]
if mode != "off":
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
misuse = [0]
def misuse_loop(port):  # runs until the server goes away
    import socket
    # An attacker elsewhere spends none of this machine's CPU: this one only gets what the
    # team leaves (UMBRA_BENCH_MISUSE_NICE, default 19), so what is measured is the server's cost.
    os.setpriority(os.PRIO_PROCESS, threading.get_native_id(), int(os.environ.get("UMBRA_BENCH_MISUSE_NICE", "19")))
    held, stuck = [], socket.socket()
    stuck.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    stuck.connect(("127.0.0.1", port))
    stuck.sendall(b"GET /events HTTP/1.1\r\nHost: x\r\n\r\n")
    junk = [b"NOT HTTP\r\n\r\n", b"GET / HTTP/7\r\n\r\n",
            b"POST /api/command HTTP/1.1\r\nContent-Length: 200000\r\n\r\n" + b"x" * 200000]
    while launch.poll() is None:
        try:
            while len(held) < 40:
                s = socket.create_connection(("127.0.0.1", port), timeout=2)
                s.sendall(b"GET / HTTP/1.1\r\n")  # never finished
                held.append(s)
            s = socket.create_connection(("127.0.0.1", port), timeout=2)
            s.sendall(junk[misuse[0] % len(junk)])
            s.recv(4096)
            s.close()
            misuse[0] += 1
        except OSError:
            held = [h for h in held if h.fileno() >= 0][-20:]
            time.sleep(0.01)
if mode != "off":
    port = None
    for line in launch.stderr:
        if line.startswith("dashboard: http://127.0.0.1:"):
            port = int(line.split(":")[3].split("/")[0])
            break
    if mode == "abused":
        threading.Thread(target=misuse_loop, args=(port,), daemon=True).start()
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
runtime = json.load(open(f"{out}/summary.json"))["runtime"]
print("%4s %10s %12.2f s %10.1f %16s %16s %8.2f %7d %10d" % (n, mode, cpu[0], rate, lat(frame_ms), lat(state_ms),
      runtime["mean_rate_hz"], runtime["missed_periods"], misuse[0]))
PY
  done
done
