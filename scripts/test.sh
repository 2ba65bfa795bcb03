#!/usr/bin/env bash
# Every test: build, then run ctest (unit and integration labels).
# UMBRA_CTEST_ARGS adds ctest arguments, e.g. "-L unit" for the quick suite.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
UMBRA_EXTRA_DEPS=1 "$root/scripts/build.sh" "$@"
build_dir=${UMBRA_BUILD_DIR:-$root/build}
cd "$build_dir"
# shellcheck disable=SC2086
ctest --output-on-failure --timeout 600 -j "$(nproc)" ${UMBRA_CTEST_ARGS:-}
