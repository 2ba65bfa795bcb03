#!/usr/bin/env bash
# ctest driver of netns_loss: runs scripts/netns-loss-rig.sh at P = 0, 10, 30
# and 50 % on a scenario (tests/netns/four-robots.yaml by default), one run
# after the other, and fails if any run did not converge, left the region,
# wrote a NaN, sent no traffic through the loss chains, measured a drop rate
# more than 3σ from P, or did not shut down cleanly (every process exit 0). Exit 77 (ctest SKIP_RETURN_CODE) when not root or when `ip netns`
# is unavailable.
#
#   loss_test.sh BIN_DIR [SCENARIO.yaml] [WORK_DIR] [DOMAIN]
#
# WORK_DIR (default: a fresh /tmp/umbra-netns-loss.XXXXXX) gets one run
# directory per P (pP/, with logs/); DOMAIN defaults to 112.
# UMBRA_NETNS_LOSSES="0 30" picks other loss percentages.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
rig=$here/../../scripts/netns-loss-rig.sh
bin=${1:?usage: loss_test.sh BIN_DIR [SCENARIO.yaml] [WORK_DIR] [DOMAIN]}
scenario=${2:-$here/four-robots.yaml}
work=${3:-}
domain=${4:-112}
read -r -a losses <<<"${UMBRA_NETNS_LOSSES:-0 10 30 50}"

if (($(id -u) != 0)); then
  echo "netns_loss: skipped: needs root for network namespaces"
  exit 77
fi
# `ip netns list` works even where namespaces cannot be made (e.g. an
# unprivileged container), so probe with a namespace of our own.
probe="umbra-probe$$"
if ! command -v ip >/dev/null || ! ip netns add "$probe" 2>/dev/null; then
  echo "netns_loss: skipped: 'ip netns' is unavailable"
  exit 77
fi
ip netns del "$probe"
if [[ -z $work ]]; then
  work=$(mktemp -d /tmp/umbra-netns-loss.XXXXXX)
fi
mkdir -p "$work"

failed=0
results=()
for p in "${losses[@]}"; do
  start_s=$SECONDS
  line=$("$rig" "$bin" "$scenario" "$p" "$work/p$p" "$domain")
  rc=$?
  [[ -n $line ]] || line="P=$p% rig failed to run (exit $rc), see $work/p$p"
  results+=("$line [rig ${rc}, $((SECONDS - start_s)) s]")
  echo "${results[-1]}"
  ((rc == 0)) || failed=1
done

echo "netns_loss: $(basename "$scenario"), runs in $work"
printf '  %s\n' "${results[@]}"
if ((failed)); then
  echo "netns_loss: FAILED (logs in $work/p*/logs)"
  exit 1
fi
echo "netns_loss: all ${#losses[@]} runs converged inside the region, NaN-free, at the loss asked, shut down cleanly"
