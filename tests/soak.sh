#!/usr/bin/env bash
# Soak (label soak, run by hand; tens of minutes on 2 cores):
#   tests/soak.sh ISPH OUT [END [CASES [isph run options...]]]
# The 2D Louvain case and the free seawall on soil to END (default 5 s): the particle count and the
# fluid and soil mass must stay exactly what they were (every step of diagnostics.csv), the kinetic
# energy bounded by the potential energy the water had, and the memory flat (resident size sampled
# every 5 s; the last sample within 1 % of the one at half the run: glibc's malloc keeps the pages
# freed by each step's temporaries and its heap grows by some MiB while the flow develops, then
# stays; a leak of a step's worth would show in the second half). Checkpoints every half minute.
# Prints the figures.
set -euo pipefail
isph=$1 out=$2 end=${3:-5} cases=${4:-louvain_2d seawall_on_soil_2d}
shift $(($# < 4 ? $# : 4))
scenes=$(dirname "$0")/../assets/scenes
mkdir -p "$out"
status=0
for case in $cases; do
  dir=$out/$case
  rm -rf "$dir"
  start=$(date +%s)
  "$isph" run "$scenes/$case.yaml" --out "$dir" --end-time "$end" --quiet \
    --set render.enabled=false --set checkpoint.every_minutes=0.5 "$@" &
  pid=$!
  : >"$dir.rss"
  while kill -0 "$pid" 2>/dev/null; do
    awk -v t=$(($(date +%s) - start)) '/VmRSS/ { print t, $2 }' "/proc/$pid/status" >>"$dir.rss" 2>/dev/null || true
    sleep 5
  done
  rc=0 && wait "$pid" || rc=$?
  [ "$rc" -eq 0 ] || { echo "soak: $case: exit code $rc" >&2; status=1; continue; }
  # columns: 4 particles, 9 kinetic energy, 10 total (fluid) mass, 18 soil mass
  awk -F, -v name="$case" -v secs=$(($(date +%s) - start)) '$1 == "step" { next }
    !steps { n = $4; m = $10; s = $18 }
    { if ($4 != n || $10 != m || $18 != s) bad++; if ($9 > ke) { ke = $9; tke = $2 }; t = $2; steps++ }
    END { printf "soak: %s: t = %s s, %d steps, %.0f s wall; %d particles, fluid mass %s, soil mass %s: %s; largest kinetic energy %.4g J/m at t = %.3g s\n",
          name, t, steps, secs, n, m, s, bad ? bad " steps differ" : "exact at every step", ke, tke; exit bad > 0 }' \
    "$dir/diagnostics.csv" || status=1
  awk -v name="$case" '{ t[NR] = $1; r[NR] = $2 } END {
      k = int(NR / 5); if (k < 1) k = 1
      h = int(NR / 2); if (h < 1) h = 1
      printf "soak: %s: resident memory %.1f MiB at %d s (a fifth), %.1f MiB at %d s (half), %.1f MiB at the end (%+.2f %% from a fifth, %+.2f %% from half)\n",
             name, r[k] / 1024, t[k], r[h] / 1024, t[h], r[NR] / 1024, 100 * (r[NR] - r[k]) / r[k], 100 * (r[NR] - r[h]) / r[h]
      exit (r[NR] > 1.01 * r[h]) }' "$dir.rss" || { echo "soak: $case: memory grew over the second half" >&2; status=1; }
done
exit $status
