#!/usr/bin/env bash
# ThreadSanitizer: builds a clang tree with -fsanitize=thread and runs the
# transport and agent tests in it: the DDS suites (listeners on Fast DDS's
# threads) and the agents' logic (not the minutes-long `loop` suites), then
# teams of TSan-built umbra-agent and umbra-sim processes and the launcher's
# rejoin under a sending thread (UMBRA_TSAN_TESTS, a ctest regex). Every process writes
# its reports to a log directory; any report fails this script, as does a
# failed or missing test. Suppressions (scripts/tsan.supp) cover Fast DDS's
# internals only.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${UMBRA_TSAN_BUILD_DIR:-$root/build-tsan}
teams=${UMBRA_TSAN_TESTS:-'^(Runtime\.(LaunchReachesTheConfigurationOfSimulate|AgentStoppedWithSigterm)|TeamMonitorRejoin\.)'}
# shellcheck source=lib/clang_tree.sh
source "$root/scripts/lib/clang_tree.sh"
configure_clang_tree "$root" "$build" -DUMBRA_SANITIZE_THREADS=ON
cmake --build "$build" -j "$(nproc)" --target tsan_tests
logs=$(mktemp -d)
export TSAN_OPTIONS="suppressions=$root/scripts/tsan.supp:log_path=$logs/tsan:second_deadlock_stack=1:history_size=4"
status=0
cd "$build"
ctest --output-on-failure --timeout 900 -j "$(nproc)" --no-tests=error -L '^dir:(transport|agent)$' -LE loop || status=1
ctest --output-on-failure --timeout 900 --no-tests=error -R "$teams" || status=1
print_sanitizer_reports ThreadSanitizer "$logs" || status=1
rm -rf "$logs"
exit "$status"
