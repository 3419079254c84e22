#!/usr/bin/env bash
# Crash safety under SIGKILL at random moments (label soak, run by hand):
#   tests/cli_kill_stress.sh build/apps/isph [KILLS]
# A dam break writing a frame every other step (so that many kills land inside a frame's write) is
# killed KILLS times (default 30) at a random moment; each time every frame its XDMF lists must be
# read back from particles.h5, every diagnostics row must be whole, and the run must continue
# from its checkpoint.
set -euo pipefail
isph=$1 kills=${2:-30}
scene=$(dirname "$0")/../assets/scenes/dam_break_2d.yaml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export HDF5_USE_FILE_LOCKING=FALSE
for ((k = 1; k <= kills; k++)); do
  rm -rf "$out/run"
  "$isph" run "$scene" --out "$out/run" --threads 2 --quiet --set render.enabled=false \
    --set dx=0.003 --set time.output_interval=0.002 --set checkpoint.every_steps=7 --end-time 1 &
  pid=$!
  sleep "$(awk -v s="$RANDOM" 'BEGIN { srand(s); printf "%.3f", 0.3 + 2.2 * rand() }')"
  kill -KILL "$pid"
  wait "$pid" 2>/dev/null || true
  n=$(grep -c '<Grid Name="frame_' "$out/run/particles.xmf" || true)
  for ((f = 0; f < n; f++)); do
    h5dump -d "/$(printf 'frame_%05d' $f)/position" -H "$out/run/particles.h5" >/dev/null ||
      { echo "kill $k: frame $f of $n unreadable" >&2; exit 1; }
  done
  cols=$(head -1 "$out/run/diagnostics.csv" | tr ',' '\n' | wc -l)
  awk -F, -v c="$cols" 'NF != c { bad = 1 } END { exit bad }' "$out/run/diagnostics.csv" ||
    { echo "kill $k: partial diagnostics row" >&2; exit 1; }
  if [ -f "$out/run/checkpoint.isph" ]; then
    "$isph" run --restart "$out/run" --threads 2 --quiet --end-time 0.06 ||
      { echo "kill $k: restart failed" >&2; exit 1; }
  fi
  echo "kill $k: $n frames readable"
done
echo "cli_kill_stress: $kills kills, every output readable"
