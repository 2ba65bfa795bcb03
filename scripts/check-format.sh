#!/usr/bin/env bash
# Fails when a C++ file of the repository is off .clang-format, naming each
# one (the ctest `format_check`). Fix with: scripts/check-format.sh --fix
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
if ! command -v clang-format >/dev/null; then
  echo "check-format: clang-format not found (UMBRA_EXTRA_DEPS=1 scripts/install-deps.sh installs it)" >&2
  exit 2
fi
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cc' '*.h')
else
  mapfile -t files < <(find . -path ./build\* -prune -o \( -name '*.cc' -o -name '*.h' \) -print | sort)
fi
if ((${#files[@]} == 0)); then echo "check-format: no C++ files found under $root" >&2; exit 2; fi
if [[ "${1:-}" == --fix ]]; then clang-format -i "${files[@]}"; exit 0; fi
off=()
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || off+=("$f")
done
if ((${#off[@]} > 0)); then
  echo "check-format: ${#off[@]} of ${#files[@]} files are off .clang-format ($(clang-format --version)):" >&2
  printf '  %s\n' "${off[@]}" >&2
  echo "fix with: scripts/check-format.sh --fix" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files follow .clang-format"
