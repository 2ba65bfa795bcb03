#!/usr/bin/env bash
# Hardening: builds a clang tree with AddressSanitizer + UBSan (and libFuzzer
# coverage), runs the unit tests in it, then the DDS integration suites whose
# processes run threads (UMBRA_ASAN_TESTS, a ctest regex: the transport's, and
# teams of sanitized umbra-agent and umbra-sim processes, and the secure
# participants and `umbra keys` of the short Security tests), then each fuzzer for
# a bounded time on its corpus. Crashes are saved in fuzz/corpus/<target>/ as
# regression cases (and fail this script). Every process logs its reports to
# one directory; any report fails the script, even from a child process whose
# exit the test tolerated.
# UMBRA_FUZZ_SECONDS (default 60) bounds each fuzzer.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${UMBRA_SANITIZE_BUILD_DIR:-$root/build-sanitize}
seconds=${UMBRA_FUZZ_SECONDS:-60}
# shellcheck source=lib/clang_tree.sh
source "$root/scripts/lib/clang_tree.sh"
configure_clang_tree "$root" "$build" -DUMBRA_BUILD_FUZZ=ON
dds=0
grep -q "^UMBRA_BUILD_DDS:BOOL=ON" "$build/CMakeCache.txt" && dds=1
targets=(unit_tests)
((dds)) && targets=(asan_tests scenario_fuzzer samples_fuzzer)
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"
logs=$(mktemp -d)
# Fast DDS 2.9's own RTPSWriter destructor trips new-delete-type-mismatch (not our code).
export ASAN_OPTIONS=new_delete_type_mismatch=0:detect_leaks=1:log_path=$logs/asan
export UBSAN_OPTIONS=print_stacktrace=1:log_path=$logs/ubsan
status=0
(cd "$build" && ctest --output-on-failure -L unit --no-tests=error -j "$(nproc)") || status=1
if ((dds)); then
  tests=${UMBRA_ASAN_TESTS:-'^(PubSub\.|Participant\.|Liveliness\.|Runtime\.(LaunchReachesTheConfigurationOfSimulate|AgentStoppedWithSigterm)|Faults\.(MisbehavingPeer|SecondAgentWithTheSameId)|IdClaim\.|Security\.(KeysOutputs|FaultyIdentities|EachRole|ARobotSpeaks|AnExpiredIdentity)|SecuritySplitCa\.)'}
  (cd "$build" && ctest --output-on-failure --timeout 900 --no-tests=error -j "$(nproc)" -R "$tests") || status=1
fi
print_sanitizer_reports sanitizers "$logs" || exit 1
rm -rf "$logs"
((status == 0)) || exit 1
# The fuzzers report on stderr, beside libFuzzer's own crash output.
export ASAN_OPTIONS=new_delete_type_mismatch=0:detect_leaks=1
export UBSAN_OPTIONS=print_stacktrace=1
for target in scenario samples; do
  corpus="$root/fuzz/corpus/$target"
  work=$(mktemp -d)
  echo "fuzzing ${target} for ${seconds} s"
  # Regression inputs first (every file of the corpus must pass), then new inputs.
  "$build/bin/${target}_fuzzer" -runs=0 "$corpus"
  "$build/bin/${target}_fuzzer" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
    -artifact_prefix="$corpus/crash-" "$work" "$corpus"
  rm -rf "$work"
done
