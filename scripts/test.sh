#!/usr/bin/env bash
# Every test:
#   1. build (warnings as errors with -DUMBRA_WERROR=ON) and run ctest: unit,
#      integration (real processes on loopback) and netns (packet loss in
#      network namespaces, root only);
#   2. the unit tests and the DDS suites again under AddressSanitizer + UBSan,
#      and each fuzzer for UMBRA_FUZZ_SECONDS (scripts/sanitize-fuzz.sh);
#   3. the transport and agent suites and two teams under ThreadSanitizer
#      (scripts/sanitize-threads.sh);
#   4. the container test (podman), time-boxed by UMBRA_CONTAINER_TIMEOUT_S
#      (default 1200 s).
# UMBRA_SKIP_SANITIZE=1, UMBRA_SKIP_TSAN=1 or UMBRA_SKIP_CONTAINER=1 skip stages 2, 3 or 4;
# UMBRA_CTEST_ARGS adds ctest arguments, e.g. "-L unit" for the quick suite.
# A test that did not run (netns without root, no chromium) fails the run, as
# do zero tests and a container stage stopped by its time box;
# UMBRA_ALLOW_SKIPS=1 accepts skipped tests. The last lines say what ran.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# Each stage's wall time goes into the summary (CI has a budget).
stage_start=$SECONDS
lap() { lap_s="$((SECONDS - stage_start)) s"; stage_start=$SECONDS; }
UMBRA_EXTRA_DEPS=1 "$root/scripts/build.sh" "$@"
build_dir=${UMBRA_BUILD_DIR:-$root/build}
status=0
lap
stages=("build: $lap_s")
junit="$build_dir/ctest-junit.xml"
rm -f "$junit"
ctest_status=0
(
  cd "$build_dir"
  # shellcheck disable=SC2086
  ctest --output-on-failure --timeout 900 -j "$(nproc)" --no-tests=error --output-junit "$junit" \
    -LE container ${UMBRA_CTEST_ARGS:-}
) || ctest_status=1
# Multi-process suites share 2 cores with timing they do not control: a failed
# test runs once more, alone. The summary names every test that needed it.
verdict_files=("$junit")
if ((ctest_status != 0)) && [[ -f "$junit" ]]; then
  rerun_junit="$build_dir/ctest-junit-rerun.xml"
  rm -f "$rerun_junit"
  (cd "$build_dir" && ctest --rerun-failed --output-on-failure --timeout 900 -j 1 --output-junit "$rerun_junit") || true
  [[ -f "$rerun_junit" ]] && verdict_files+=("$rerun_junit")
fi
ctest_status=0
verdict=$(python3 "$root/scripts/ctest-verdict.py" "${verdict_files[@]}") || ctest_status=1
lap
stages+=("ctest, $lap_s: $verdict")
((ctest_status == 0)) || status=1
if [[ "${UMBRA_SKIP_SANITIZE:-0}" != 1 ]]; then
  if "$root/scripts/sanitize-fuzz.sh"; then lap; stages+=("sanitizers and fuzzers: passed, $lap_s")
  else lap; stages+=("sanitizers and fuzzers: FAILED, $lap_s"); status=1; fi
else
  stages+=("sanitizers and fuzzers: skipped (UMBRA_SKIP_SANITIZE=1)")
fi
if [[ "${UMBRA_SKIP_TSAN:-0}" != 1 ]]; then
  if "$root/scripts/sanitize-threads.sh"; then lap; stages+=("thread sanitizer: passed, $lap_s")
  else lap; stages+=("thread sanitizer: FAILED, $lap_s"); status=1; fi
else
  stages+=("thread sanitizer: skipped (UMBRA_SKIP_TSAN=1)")
fi
if [[ "${UMBRA_SKIP_CONTAINER:-0}" != 1 && -x "$root/scripts/container-test.sh" ]]; then
  # The image build compiles Umbra inside the container; its time box keeps CI
  # inside its budget. A run stopped by the box did not pass.
  box_s=${UMBRA_CONTAINER_TIMEOUT_S:-1200}
  container_status=0
  timeout --kill-after=30 "$box_s" "$root/scripts/container-test.sh" || container_status=$?
  lap
  if [[ $container_status == 124 || $container_status == 137 ]]; then
    stages+=("container test: FAILED, stopped at its ${box_s} s time box, $lap_s"); status=1
  elif [[ $container_status != 0 ]]; then
    stages+=("container test: FAILED (exit $container_status), $lap_s"); status=1
  else
    stages+=("container test: passed, $lap_s")
  fi
else
  stages+=("container test: skipped (UMBRA_SKIP_CONTAINER=1)")
fi
echo "test.sh summary:"
printf '  %s\n' "${stages[@]}"
exit "$status"
