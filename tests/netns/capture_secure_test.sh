#!/usr/bin/env bash
# ctest driver of netns_capture_secure: in a network namespace of its own (so
# its loopback carries only this test's traffic), captures every datagram of
# a plain and then a secure `umbra launch` of a two-robot mission, and fails
# unless the mission's name shows in the plain capture (the capture works) and
# never in the secure one (DDS Security encrypts it). Exit 77 when not root or
# when namespaces cannot be made.
#
#   capture_secure_test.sh BIN_DIR SCENARIO.yaml [DOMAIN]
set -uo pipefail
bin=${1:?usage: capture_secure_test.sh BIN_DIR SCENARIO.yaml [DOMAIN]}
scenario=${2:?usage: capture_secure_test.sh BIN_DIR SCENARIO.yaml [DOMAIN]}
domain=${3:-134}
here=$(cd "$(dirname "$0")" && pwd)
python=/usr/bin/python3

if (($(id -u) != 0)); then
  echo "netns_capture_secure: skipped: needs root for a network namespace and a packet socket"
  exit 77
fi
if ! unshare -n true 2>/dev/null; then
  echo "netns_capture_secure: skipped: cannot make a network namespace here"
  exit 77
fi
work=$(mktemp -d /tmp/umbra-capture.XXXXXX)
marker="capture-marker-5d1e9b"
sed "s/^name: .*/name: $marker/" "$scenario" >"$work/mission.yaml"
"$bin/umbra" keys init "$work/keys" >/dev/null &&
  "$bin/umbra" keys issue "$work/keys" --robots 1-2 --supervisor --bridge >/dev/null || exit 1

# capture MODE [launch flags...]: one launch inside a fresh namespace, every
# datagram on its loopback appended to $work/MODE.bin.
capture() {
  local mode=$1
  shift
  unshare -n bash -c '
    set -u
    ip link set lo up
    "$1" "$2/sniff.py" "$2/$3.bin" & sniffer=$!
    for _ in $(seq 100); do [[ -f "$2/$3.bin" ]] && break; sleep 0.05; done
    "$4/umbra" launch "$2/mission.yaml" --out "$2/run-$3" --domain "$5" --quiet "${@:6}" >"$2/$3.log" 2>&1
    status=$?
    kill "$sniffer"; wait "$sniffer"
    exit $status' _ "$python" "$work" "$mode" "$bin" "$domain" "$@"
}
cp "$here/sniff.py" "$work/sniff.py"
status=0
capture plain || { echo "plain launch failed: $work/plain.log"; status=1; }
capture secure --secure "$work/keys" || { echo "secure launch failed: $work/secure.log"; status=1; }
plain_hits=$(grep -a -c "$marker" "$work/plain.bin" || true)
secure_hits=$(grep -a -c "$marker" "$work/secure.bin" || true)
echo "captured: plain $(stat -c %s "$work/plain.bin") bytes, $plain_hits with the mission name; secure $(stat -c %s "$work/secure.bin") bytes, $secure_hits"
((plain_hits > 0)) || { echo "FAIL: the plain capture lacks the mission name: the capture does not work"; status=1; }
((secure_hits == 0)) || { echo "FAIL: the mission name travels in clear on a secure team"; status=1; }
((status == 0)) && rm -rf "$work"
exit $status
