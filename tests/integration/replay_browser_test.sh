#!/usr/bin/env bash
# replay.html in a real browser: `umbra simulate` writes a run, headless
# Chromium opens its replay.html, and the DOM, the screenshots and the console
# must show a working page.
#
#   replay_browser_test.sh UMBRA_BINARY SCENARIO.yaml
#
# Exit 0 pass, 1 fail, 77 skip (only when no Chromium is installed; CI
# installs it: scripts/install-deps.sh with UMBRA_EXTRA_DEPS=1).
set -euo pipefail

umbra=${1:?usage: $0 UMBRA_BINARY SCENARIO.yaml}
scenario=${2:?usage: $0 UMBRA_BINARY SCENARIO.yaml}
# The page's frame bound (ReplayOptions::max_frames).
readonly kMaxFrames=2000

source "$(dirname "$0")/test_lib.sh"
find_browser

work=$(mktemp -d "${TMPDIR:-/tmp}/umbra-replay-browser.XXXXXX")
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# 1. A run.
"$umbra" simulate "$scenario" --out "$work/run" --quiet
page="$work/run/replay.html"
[[ -s "$page" ]] || { echo "FAIL: umbra simulate wrote no replay.html"; exit 1; }
if grep -Eiq 'https?://|//[a-z0-9.-]+\.[a-z]{2,}/' "$page"; then
  fail "replay.html names a network URL: $(grep -Eio '.{0,20}https?://.{0,20}' "$page" | head -n 1)"
fi

# What the run holds: distinct robots, and the frames the page promises (the
# objective's distinct times, plus the last pose time if it is later, at most kMaxFrames).
robots=$(tail -n +2 "$work/run/trajectory.csv" | cut -d, -f2 | sort -u | wc -l)
times=$(tail -n +2 "$work/run/objective.csv" | cut -d, -f1 | sort -u | wc -l)
last_pose=$(tail -n +2 "$work/run/trajectory.csv" | cut -d, -f1 | sort -g | tail -n 1)
last_objective=$(tail -n +2 "$work/run/objective.csv" | cut -d, -f1 | sort -g | tail -n 1)
if awk -v p="$last_pose" -v o="$last_objective" 'BEGIN { exit !(p > o + 1e-9) }'; then times=$((times + 1)); fi
frames=$((times < kMaxFrames ? times : kMaxFrames))
echo "run: $robots robots, $frames frames expected"

# 2. The browser: the DOM after the scripts ran, and screenshots, at two slider positions.
# The page is a file: the browser runs without a network where it can (a
# network namespace of its own), so nothing it tries leaves this machine.
isolate=()
if unshare -n true 2>/dev/null; then isolate=(unshare -n); fi
open_page() {  # open_page FRACTION NAME: writes NAME.dom, NAME.png, NAME.log
  local flags=(--headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking
               --disable-component-update --disable-sync --disable-quic --enable-logging=stderr --v=0)
  "${isolate[@]}" "$browser" "${flags[@]}" --user-data-dir="$(mktemp -d "$work/profile.XXXXXX")" \
    --dump-dom "file://$page#t=$1" >"$work/$2.dom" 2>"$work/$2.log"
  "${isolate[@]}" "$browser" "${flags[@]}" --user-data-dir="$(mktemp -d "$work/profile.XXXXXX")" \
    --window-size=800,1000 --screenshot="$work/$2.png" "file://$page#t=$1" >>"$work/$2.log" 2>&1
}
open_page 0.0 start
open_page 1.0 end

body_attribute() {  # body_attribute NAME ATTRIBUTE
  grep -o '<body[^>]*>' "$work/$1.dom" | head -n 1 | sed -n "s/.* $2=\"\\([^\"]*\\)\".*/\\1/p"
}
span_text() {  # span_text NAME ID
  sed -n "s/.*<span id=\"$2\">\\([^<]*\\)<\\/span>.*/\\1/p" "$work/$1.dom" | head -n 1
}
array_length() {  # array_length NAME KEY: entries of the embedded JSON's top-level array KEY
  grep -o "\"$2\":\\[[^]]*\\]" "$work/$1.dom" | head -n 1 | sed 's/^[^[]*\[//; s/\]$//' |
    awk -F, '{ print ($0 == "" ? 0 : NF) }'
}

for view in start end; do
  [[ "$(body_attribute $view data-ready)" == 1 ]] || fail "$view: the page's script did not finish"
  # 3. Counts: the body (written by umbra), the spans (written by the page's
  # script from its embedded data), the embedded arrays and the run agree.
  [[ "$(body_attribute $view data-robots)" == "$robots" ]] ||
    fail "$view: data-robots=$(body_attribute $view data-robots), run has $robots robots"
  [[ "$(body_attribute $view data-frames)" == "$frames" ]] ||
    fail "$view: data-frames=$(body_attribute $view data-frames), expected $frames"
  [[ "$(span_text $view robot-count)" == "$robots" ]] ||
    fail "$view: #robot-count says '$(span_text $view robot-count)', run has $robots robots"
  [[ "$(span_text $view frame-count)" == "$frames" ]] ||
    fail "$view: #frame-count says '$(span_text $view frame-count)', expected $frames"
  [[ "$(array_length $view ids)" == "$robots" ]] || fail "$view: embedded ids has $(array_length $view ids) entries"
  [[ "$(array_length $view t)" == "$frames" ]] || fail "$view: embedded t has $(array_length $view t) entries"
  # 5. No script errors: none caught by the page, none on the console.
  [[ -z "$(body_attribute $view data-errors)" ]] || fail "$view: page errors: $(body_attribute $view data-errors)"
  if grep -E 'Uncaught|ERROR:CONSOLE' "$work/$view.log"; then fail "$view: script errors on the console"; fi
  if grep -E ':CONSOLE[:(].*replay\.html' "$work/$view.log"; then fail "$view: the page wrote to the console"; fi
done
# The hash set the slider: first and last frame.
[[ "$(body_attribute start data-frame)" == 0 ]] || fail "#t=0.0 shows frame $(body_attribute start data-frame)"
[[ "$(body_attribute end data-frame)" == $((frames - 1)) ]] ||
  fail "#t=1.0 shows frame $(body_attribute end data-frame), expected $((frames - 1))"

# 4. The two slider positions look different.
for view in start end; do
  [[ "$(head -c 8 "$work/$view.png" | od -An -tx1 | tr -d ' \n')" == 89504e470d0a1a0a ]] ||
    fail "$view: no PNG screenshot"
done
if cmp -s "$work/start.png" "$work/end.png"; then fail "the screenshots at t=0 and t=1 are identical"; fi

if ((failures > 0)); then
  echo "replay_browser: $failures failure(s); chromium logs:"
  tail -n 20 "$work/start.log" "$work/end.log"
  exit 1
fi
echo "replay_browser: pass ($robots robots, $frames frames)"
