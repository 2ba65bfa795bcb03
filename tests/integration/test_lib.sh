# Shared by the shell integration tests (source it): the browser, polling
# with a deadline, and a `umbra launch --dashboard 0` run of one's own.

# Sets $browser to headless Chromium, or exits 77 (skip) when none is installed.
find_browser() {
  browser=""
  for candidate in chromium chromium-browser google-chrome; do
    if command -v "$candidate" >/dev/null 2>&1; then browser=$(command -v "$candidate"); return; fi
  done
  echo "SKIP: no chromium found on PATH"
  exit 77
}

# wait_for SECONDS COMMAND...: runs COMMAND every 0.2 s until it succeeds, for
# at most SECONDS (a condition with a deadline; 0.2 s is the polling period).
wait_for() {
  local deadline=$((SECONDS + $1)); shift
  until "$@"; do
    (( SECONDS < deadline )) || return 1
    sleep 0.2
  done
}

# start_launch UMBRA SCENARIO DOMAIN WORK: `umbra launch --dashboard 0` in the
# background, its output in WORK/launch.{out,err}; sets $launch_pid, $base
# (http://127.0.0.1:PORT) and $token. Exits 1 when no URL comes within 60 s.
start_launch() {
  UMBRA_DOMAIN=$3 "$1" launch "$2" --out "$4/run" --quiet --dashboard 0 >"$4/launch.out" 2>"$4/launch.err" &
  launch_pid=$!
  wait_for 60 grep -q '^dashboard: http://127.0.0.1:' "$4/launch.err" || { cat "$4/launch.err"; exit 1; }
  local url
  url=$(grep -o 'http://127.0.0.1:[0-9]*/?token=[0-9a-f]*' "$4/launch.err" | head -n 1)
  base=${url%%/?token=*}
  token=${url##*token=}
}

# stop_started PID: ends a process this test started (SIGINT, by its pid) and reaps it.
stop_started() {
  if [[ -n "$1" ]] && kill -0 "$1" 2>/dev/null; then kill -INT "$1"; wait "$1" || true; fi
}
