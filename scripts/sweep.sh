#!/usr/bin/env bash
# Missions nobody chose: `umbra random-mission` for seeds FIRST..FIRST+COUNT-1,
# each run with `umbra simulate`; one CSV row per mission and a tally.
#   scripts/sweep.sh [--count N] [--first S] [--radius MIN MAX] [--points] [--unicycle] [--out DIR]
# Defaults: 100 missions from seed 1, radii 0.1-0.3 m, into runs/sweep.
# `--points` runs the same missions (regions, densities, starts) with point
# robots, the paper's flow: pile-ups exit 3. `--unicycle` draws differential
# drives (hardware.model: unicycle) with random start headings.
# Exit 0 when every mission converged with no overlap and H never fell.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
umbra=${UMBRA_BIN:-${UMBRA_BUILD_DIR:-$root/build}/bin/umbra}
count=100 first=1 rmin=0.1 rmax=0.3 out=$root/runs/sweep points=() drive=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --count) count=$2; shift 2 ;;
    --first) first=$2; shift 2 ;;
    --radius) rmin=$2; rmax=$3; shift 3 ;;
    --points) points=(--points); shift ;;
    --unicycle) drive=(--unicycle); shift ;;
    --out) out=$2; shift 2 ;;
    *) echo "sweep.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[[ -x $umbra ]] || { echo "sweep.sh: no $umbra; build first (scripts/build.sh)" >&2; exit 2; }
mkdir -p "$out"
# Run a copy: a rebuild during the sweep must not swap the binary under it.
cp "$umbra" "$out/umbra" && umbra=$out/umbra
table=$out/sweep.csv
echo "seed,robots,exit,outcome,time_s,wall_s,min_separation_m,overlaps,contacts,h_decreases" > "$table"
field() { sed -n "s/.*\"$1\": *\([^,}]*\).*/\1/p" "$2" | head -1 | tr -d '"'; }
for ((seed = first; seed < first + count; ++seed)); do
  mission=$out/mission-$seed.yaml run=$out/run-$seed
  "$umbra" random-mission --seed "$seed" --radius "$rmin" "$rmax" "${points[@]}" "${drive[@]}" --out "$mission"
  status=0
  "$umbra" simulate "$mission" --out "$run" --quiet > "$run.log" 2>&1 || status=$?
  summary=$run/summary.json
  robots=$(grep -c "{id:" "$mission")
  # H may only fall by round-off (1e-12 relative) from one row to the next.
  falls=$(awk -F, 'NR > 2 && $2 < prev - 1e-12 * (prev < 0 ? -prev : prev) - 1e-12 { n++ } NR > 1 { prev = $2 } END { print n + 0 }' \
    "$run/objective.csv")
  contacts=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['contacts']))" "$summary")
  echo "$seed,$robots,$status,$(field outcome "$summary"),$(field time_s "$summary"),$(field wall_time_s "$summary"),$(field min_separation_m "$summary"),$(field overlaps "$summary"),$contacts,$falls" >> "$table"
done
awk -F, -v rmin="$rmin" -v rmax="$rmax" -v points="${points[*]:+ (as point robots)}" -v drive="${drive[*]:+, unicycles}" 'NR > 1 {
    n++; outcome[$4]++; if ($8 > 0) overlapped++; if ($10 > 0) fell++
    if (min == "" || $7 < min) min = $7; wall += $6; if ($3 == 0) t += $5
  } END {
    printf "sweep: %d missions, radius %s-%s m%s%s: converged %d, not_converged %d, singular %d; ", n, rmin, rmax, points, drive, outcome["converged"], outcome["not_converged"], outcome["singular"]
    printf "runs with overlaps %d, runs where H fell %d, smallest gap %s m; mean converged time %.1f s; simulate wall %.1f s\n", overlapped, fell, min, (outcome["converged"] ? t / outcome["converged"] : 0), wall
    # Point robots pass when every run converged or was reported singular.
    ok = points ? outcome["converged"] + outcome["singular"] == n : outcome["converged"] == n
    exit (ok && overlapped == 0 && fell == 0) ? 0 : 1
  }' "$table"
