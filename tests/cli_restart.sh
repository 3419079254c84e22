#!/usr/bin/env bash
# isph run stopped and continued: a run stopped by SIGTERM (exit 5, checkpoint written) and one
# killed with SIGKILL (its outputs read back at once: every frame the XDMF lists is in the HDF5
# file, no partial CSV row), each continued with `isph run --restart`, must end with the frames,
# diagnostics and metrics of the run never stopped, bit for bit (same thread count).
# Usage: cli_restart.sh ISPH SCENE OUT [--set key=value ...]
set -euo pipefail
isph=$1 scene=$2 out=$3
shift 3
export HDF5_USE_FILE_LOCKING=FALSE
rm -rf "$out" && mkdir -p "$out"
args=(--threads 2 --quiet --set render.enabled=false --set checkpoint.every_steps=15 "$@")

fail() {
  echo "cli_restart: $*" >&2
  exit 1
}

frames_in_xmf() {
  if [ -f "$1/particles.xmf" ]; then grep -c '<Grid Name="frame_' "$1/particles.xmf" || true; else echo 0; fi
}

# Every frame the XDMF index names can be read from particles.h5; every CSV row is whole.
check_readable() {
  local dir=$1 n
  n=$(frames_in_xmf "$dir")
  [ "$n" -ge 1 ] || fail "$dir: particles.xmf lists no frame"
  grep -q '</Xdmf>' "$dir/particles.xmf" || fail "$dir: particles.xmf is cut short"
  for ((k = 0; k < n; k++)); do
    h5dump -d "/$(printf 'frame_%05d' $k)/position" -H "$dir/particles.h5" >/dev/null ||
      fail "$dir: frame $k is listed in particles.xmf but unreadable in particles.h5"
  done
  local cols
  cols=$(head -1 "$dir/diagnostics.csv" | tr ',' '\n' | wc -l)
  awk -F, -v c="$cols" 'NF != c { bad = 1 } END { exit bad }' "$dir/diagnostics.csv" ||
    fail "$dir: diagnostics.csv has a partial row"
  [ -z "$(tail -c1 "$dir/diagnostics.csv")" ] || fail "$dir: diagnostics.csv ends mid-row"
}

# Same frames (every dataset, to the last bit), same diagnostics (but the wall-clock columns),
# same metrics as the reference run.
check_same() {
  local a=$1 b=$2
  [ "$(frames_in_xmf "$a")" = "$(frames_in_xmf "$b")" ] || fail "$b: $(frames_in_xmf "$b") frames, uninterrupted $(frames_in_xmf "$a")"
  cmp -s <(h5dump -m %.17g "$a/particles.h5" | tail -n +2) \
    <(h5dump -m %.17g "$b/particles.h5" | tail -n +2) || fail "$b: particles.h5 differs from the uninterrupted run's"
  cmp -s <(cut -d, -f1-10,16,18- "$a/diagnostics.csv") <(cut -d, -f1-10,16,18- "$b/diagnostics.csv") ||
    fail "$b: diagnostics.csv differs from the uninterrupted run's"
  for f in metrics.csv metrics_summary.csv profiles/series.csv probes.csv; do
    [ ! -f "$a/$f" ] || cmp -s "$a/$f" "$b/$f" || fail "$b: $f differs from the uninterrupted run's"
  done
}

# Waits until the run in $1 has written frame $2, or the process $3 has ended.
wait_for_frame() {
  while kill -0 "$3" 2>/dev/null && [ "$(frames_in_xmf "$1")" -lt "$2" ]; do
    sleep 0.05
  done
}

"$isph" run "$scene" --out "$out/whole" "${args[@]}" || fail "uninterrupted run failed"
total=$(frames_in_xmf "$out/whole")
stop_at=$((total / 3))

# SIGTERM: a checkpoint at the step it came, exit code 5.
"$isph" run "$scene" --out "$out/term" "${args[@]}" &
pid=$!
wait_for_frame "$out/term" "$stop_at" "$pid"
kill -TERM "$pid" 2>/dev/null || fail "the run ended before it could be stopped"
rc=0 && wait "$pid" || rc=$?
[ "$rc" -eq 5 ] || fail "SIGTERM: expected exit code 5, got $rc"
[ "$(frames_in_xmf "$out/term")" -lt "$total" ] || fail "SIGTERM: the run was not stopped early"
check_readable "$out/term"
"$isph" run --restart "$out/term" --threads 2 --quiet || fail "restart after SIGTERM failed"
check_same "$out/whole" "$out/term"

# SIGKILL: no chance to write anything; the outputs are read as they are, then the run goes on
# from its last periodic checkpoint.
"$isph" run "$scene" --out "$out/kill" "${args[@]}" &
pid=$!
wait_for_frame "$out/kill" $((2 * stop_at)) "$pid"
kill -KILL "$pid" 2>/dev/null || fail "the run ended before it could be killed"
wait "$pid" 2>/dev/null || true
[ -f "$out/kill/checkpoint.isph" ] || fail "SIGKILL: no periodic checkpoint"
check_readable "$out/kill"
"$isph" run --restart "$out/kill" --threads 2 --quiet || fail "restart after SIGKILL failed"
check_same "$out/whole" "$out/kill"

# A finished run taken further with half its output interval (--set time.output_interval): the new
# frames come after the old ones at multiples of the new interval, up to the new end. (The frame
# count times the new interval lay behind the restored time: the run stepped backwards.)
frame_times() { grep -o '<Time Value="[^"]*"' "$1/particles.xmf" | cut -d'"' -f2; }
cp -r "$out/whole" "$out/further"
read -r dt end < <(frame_times "$out/further" | awk 'NR == 2 { d = $1 } { t = $1 } END { print d, t }')
new_end=$(awk -v t="$end" -v d="$dt" 'BEGIN { printf "%.10g", t + 2 * d }')
"$isph" run --restart "$out/further" --threads 2 --quiet --end-time "$new_end" \
  --set time.output_interval="$(awk -v d="$dt" 'BEGIN { printf "%.10g", d / 2 }')" ||
  fail "restart with another output interval failed"
check_readable "$out/further"
frame_times "$out/further" | awk -v n="$total" -v t="$end" -v d="$dt" '
  NR <= n { next }
  { k++; if (($1 - t) - k * d / 2 > 1e-3 * d || ($1 - t) - k * d / 2 < -1e-3 * d) bad = 1 }
  END { exit !(k == 4 && !bad) }' ||
  fail "restart with half the output interval: new frame times $(frame_times "$out/further" | tail -n +$((total + 1)) | tr '\n' ' ')(expected 4 after $end s, $dt / 2 apart)"

# A damaged checkpoint is refused with a clear message and exit code 2.
printf 'x' | dd of="$out/kill/checkpoint.isph" bs=1 seek=100 conv=notrunc status=none
rc=0 && msg=$("$isph" run --restart "$out/kill" --quiet 2>&1) || rc=$?
[ "$rc" -eq 2 ] || fail "damaged checkpoint: expected exit code 2, got $rc"
[[ "$msg" == *"checksum"* ]] || fail "damaged checkpoint: unclear message: $msg"
echo "cli_restart: $scene: SIGTERM and SIGKILL runs continued bit for bit ($total frames)"
