#!/usr/bin/env bash
# The container test end to end: installs podman, runc, podman-compose and
# debootstrap if missing (UMBRA_CONTAINER_DEPS=1 scripts/install-deps.sh), then
# runs tests/container/container_test.sh: image build from a local Debian base,
# compose up with 6 agents, checks, teardown; then the same with a secure team
# (UMBRA_CONTAINER_SECURE=0 skips that); a failed run runs once more. Needs
# root. Settings pass through (UMBRA_CONTAINER_AGENTS, UMBRA_CONTAINER_JOBS,
# ...; see the test script).
# CI calls it time-boxed: timeout 1500 scripts/container-test.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
UMBRA_CONTAINER_DEPS=1 "$root/scripts/install-deps.sh"
start=$(date +%s)
reruns=()
# One compose run; a failed one runs once more (as ctest reruns a failed test:
# 2 cores, a start-up storm, timing nobody controls), and the end says so.
run() {  # NAME ENV...
  local name=$1
  shift
  env UMBRA_CONTAINER_TESTS=1 "$@" "$root/tests/container/container_test.sh" && return 0
  echo "container-test: the $name run failed; running it once more"
  reruns+=("$name")
  # Not UMBRA_CONTAINER_REUSE_IMAGE: an image left by an older tree must not
  # pass for this one; podman's layer cache makes a good build quick again.
  env UMBRA_CONTAINER_TESTS=1 "$@" "$root/tests/container/container_test.sh"
}
status=0
run plain || status=$?
# Then a secure team from the same (cached) image: one identity per container.
if [[ $status == 0 && "${UMBRA_CONTAINER_SECURE:-1}" == 1 ]]; then
  run secure UMBRA_CONTAINER_SECURE=1 UMBRA_CONTAINER_REUSE_IMAGE=1 || status=$?
fi
((${#reruns[@]} == 0)) || echo "container-test: passed only on a rerun or failed twice: ${reruns[*]}"
echo "container-test: exit $status after $(($(date +%s) - start)) s end to end"
exit $status
