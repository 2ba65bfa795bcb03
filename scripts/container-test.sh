#!/usr/bin/env bash
# The container test end to end: installs podman, runc, podman-compose and
# debootstrap if missing (UMBRA_CONTAINER_DEPS=1 scripts/install-deps.sh), then
# runs tests/container/container_test.sh: image build from a local Debian base,
# compose up with 6 agents, checks, teardown; then the same with a secure team
# (UMBRA_CONTAINER_SECURE=0 skips that). Needs root. Settings pass through
# (UMBRA_CONTAINER_AGENTS, UMBRA_CONTAINER_JOBS, ...; see the test script).
# CI calls it time-boxed: timeout 1500 scripts/container-test.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
UMBRA_CONTAINER_DEPS=1 "$root/scripts/install-deps.sh"
start=$(date +%s)
status=0
UMBRA_CONTAINER_TESTS=1 "$root/tests/container/container_test.sh" || status=$?
# Then a secure team from the same (cached) image: one identity per container.
if [[ $status == 0 && "${UMBRA_CONTAINER_SECURE:-1}" == 1 ]]; then
  UMBRA_CONTAINER_TESTS=1 UMBRA_CONTAINER_SECURE=1 UMBRA_CONTAINER_REUSE_IMAGE=1 \
    "$root/tests/container/container_test.sh" || status=$?
fi
echo "container-test: exit $status after $(($(date +%s) - start)) s end to end"
exit $status
