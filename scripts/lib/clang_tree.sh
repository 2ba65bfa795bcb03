# The clang trees of the sanitizer stages (sanitize-fuzz.sh, sanitize-threads.sh).
# configure_clang_tree ROOT BUILD_DIR CMAKE_ARG...: installs what is missing
# and configures BUILD_DIR (RelWithDebInfo, no benchmarks, no Python module:
# a sanitized extension cannot load into an unsanitized python). Line tables are
# all a report needs (file:line); full debug info would add a third to the
# compile time.
configure_clang_tree() {
  local root=$1 build=$2
  shift 2
  UMBRA_EXTRA_DEPS=1 "$root/scripts/install-deps.sh"
  local generator=()
  if [[ ! -f "$build/CMakeCache.txt" ]] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DUMBRA_BUILD_BENCH=OFF -DUMBRA_BUILD_PYTHON=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" "$@" >/dev/null
}

# print_sanitizer_reports LABEL DIR: prints every report file in DIR (one per
# process that reported) and returns 1 if there was any.
print_sanitizer_reports() {
  local label=$1 dir=$2
  local reports=("$dir"/*)
  if [[ ! -e "${reports[0]}" ]]; then echo "$label: no report"; return 0; fi
  echo "$label: ${#reports[@]} processes reported:"
  local report
  for report in "${reports[@]}"; do echo "== $report"; head -60 "$report"; done
  return 1
}
