#!/usr/bin/env bash
# The dashboard under misuse while a team runs: `umbra launch --dashboard 0`,
# and meanwhile a client that opens connections up to the limit and holds
# them, a stream that never reads, malformed, oversized and token-less
# requests. The server must answer each as it should (400, 413/431, 503,
# 403), keep serving, and the team must converge where `umbra simulate` ends.
#
#   dashboard_abuse_test.sh UMBRA_BINARY SCENARIO.yaml DOMAIN COMPARE_RUNS.py
set -euo pipefail
source "$(dirname "$0")/test_lib.sh"
umbra=${1:?usage: $0 UMBRA_BINARY SCENARIO.yaml DOMAIN COMPARE_RUNS.py}
scenario=${2:?}
domain=${3:?}
compare=${4:?}
work=$(mktemp -d "${TMPDIR:-/tmp}/umbra-dashboard-abuse.XXXXXX")
launch_pid=""
cleanup() {
  stop_started "$launch_pid"
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

start_launch "$umbra" "$scenario" "$domain" "$work"
port=${base##*:}

python3 - "$port" <<'PY' || fail "the server misbehaved under misuse"
import socket, sys, time
port = int(sys.argv[1])

def exchange(data, within=5.0):
    s = socket.create_connection(("127.0.0.1", port), timeout=within)
    s.sendall(data)
    got = b""
    try:
        while True:
            chunk = s.recv(65536)
            if not chunk:
                break
            got += chunk
    except socket.timeout:
        pass
    s.close()
    return got.decode(errors="replace")

def status(reply):
    return reply.split(" ", 2)[1] if reply.startswith("HTTP/1.1 ") else "none"

checks = []
def expect(name, reply, wanted):
    checks.append((name, status(reply), wanted))

# A stream that never reads, with a tiny receive buffer.
stuck = socket.socket()
stuck.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
stuck.connect(("127.0.0.1", port))
stuck.sendall(b"GET /events HTTP/1.1\r\nHost: x\r\n\r\n")
for junk in [b"NOT HTTP\r\n\r\n", b"\x00\xff\r\n\r\n", b"GET / HTTP/7\r\n\r\n"] * 50:
    expect("malformed", exchange(junk), "400")
big = b"x" * 200000
expect("oversized body", exchange(b"POST /api/command HTTP/1.1\r\nHost: x\r\nContent-Length: %d\r\n\r\n" % len(big) + big), "413")
expect("oversized header", exchange(b"GET / HTTP/1.1\r\nHost: x\r\nX-Big: " + b"y" * 100000 + b"\r\n\r\n"), "431")
expect("no token", exchange(b'POST /api/command HTTP/1.1\r\nHost: x\r\nContent-Length: 17\r\n\r\n{"action":"stop"}'), "403")
# Connections up to the limit, held open, mid-request.
held = []
for _ in range(70):
    s = socket.create_connection(("127.0.0.1", port), timeout=5)
    s.sendall(b"GET / HTTP/1.1\r\nHost: x\r\n")
    held.append(s)
expect("over the limit", exchange(b"GET / HTTP/1.1\r\nHost: x\r\n\r\n"), "503")
for s in held:
    s.close()
# Service resumes once they are gone.
deadline = time.time() + 15
while status(exchange(b"GET /api/frame HTTP/1.1\r\nHost: x\r\n\r\n")) != "200" and time.time() < deadline:
    time.sleep(0.1)
expect("after the flood", exchange(b"GET /api/frame HTTP/1.1\r\nHost: x\r\n\r\n"), "200")
bad = [(name, got, wanted) for name, got, wanted in checks if got != wanted]
for name, got, wanted in bad[:10]:
    print(f"{name}: got {got}, want {wanted}")
print(f"{len(checks)} misuse requests, {len(bad)} answered wrongly")
sys.exit(1 if bad else 0)
PY

wait "$launch_pid" && status=0 || status=$?
launch_pid=""
[[ $status -eq 0 ]] || fail "umbra launch exited $status: $(cat "$work/launch.out")"
"$umbra" simulate "$scenario" --out "$work/sim" --quiet || fail "umbra simulate failed"
python3 "$compare" "$scenario" "$work/run" "$work/sim" || fail "the team did not end where simulate ends"
cat "$work/launch.out"
echo "PASS"
