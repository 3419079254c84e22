#!/usr/bin/env bash
# A run killed inside the writing of its outputs: SIGKILL at the n-th write call of the process
# (a preloaded shim, kill_in_write.c) for n spread over its first frames, so that some kills fall
# inside a frame's HDF5 writes and some inside the index's; after each, every frame that
# particles.h5 and particles.xmf list reads back, and the run restarts from its checkpoint.
# Usage: cli_kill_in_write.sh ISPH SHIM SCENE OUT
set -euo pipefail
isph=$1 shim=$2 scene=$3 out=$4
export HDF5_USE_FILE_LOCKING=FALSE
rm -rf "$out" && mkdir -p "$out"
fail() {
  echo "cli_kill_in_write: $*" >&2
  exit 1
}
args=(--end-time 0.03 --set time.output_interval=0.002 --set checkpoint.every_steps=4 --quiet
      --set render.enabled=false)
killed=0
for n in 3 7 12 18 25 33 42 52 63 75 88 102; do
  dir="$out/n$n"
  rc=0
  KILL_AT_WRITE=$n LD_PRELOAD="$shim" "$isph" run "$scene" --out "$dir" "${args[@]}" 2>/dev/null ||
    rc=$?
  [ "$rc" -eq 137 ] && killed=$((killed + 1))
  [ -f "$dir/particles.xmf" ] || continue
  listed=$(grep -c '<Grid Name="frame_' "$dir/particles.xmf" || true)
  for ((k = 0; k < listed; ++k)); do
    h5dump -d "/$(printf 'frame_%05d' "$k")/position" -H "$dir/particles.h5" >/dev/null 2>&1 ||
      fail "killed at write $n: frame $k is listed but unreadable"
  done
  if [ -f "$dir/checkpoint.isph" ]; then
    "$isph" run --restart "$dir" --quiet >/dev/null 2>&1 ||
      fail "killed at write $n: the restart from its checkpoint failed"
  fi
done
[ "$killed" -ge 8 ] || fail "only $killed of 12 runs were killed (the writes are fewer than thought)"
echo "cli_kill_in_write: $killed runs killed inside their writes; every listed frame read back"
