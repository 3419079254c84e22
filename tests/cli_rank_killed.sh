#!/usr/bin/env bash
# A rank of a run over 2 ranks killed by SIGKILL after the run's first frames: the launcher takes
# the whole run down, with a non-zero exit code and a line naming the signal, within seconds (not
# a hang in the next exchange), and every frame the XDMF lists reads back from the parallel HDF5
# file; the last checkpoint restarts the run on 2 ranks to its end.
# Usage: cli_rank_killed.sh MPIEXEC ISPH SCENE OUT
set -euo pipefail
mpiexec=$1 isph=$2 scene=$3 out=$4
export HDF5_USE_FILE_LOCKING=FALSE
rm -rf "$out" "$out.log"
fail() {
  echo "cli_rank_killed: $*" >&2
  exit 1
}
frames_in_xmf() {
  if [ -f "$out/particles.xmf" ]; then grep -c '<Grid Name="frame_' "$out/particles.xmf" || true; else echo 0; fi
}
args=(--quiet --set time.output_interval=0.005 --set checkpoint.every_steps=10
      --set render.enabled=false)
"$mpiexec" -n 2 --oversubscribe "$isph" run "$scene" --out "$out" --end-time 0.2 "${args[@]}" \
  2>"$out.log" &
launcher=$!
for _ in $(seq 600); do
  [ "$(frames_in_xmf)" -ge 3 ] && break
  kill -0 "$launcher" 2>/dev/null || fail "the run ended before it could be killed"
  sleep 0.1
done
[ "$(frames_in_xmf)" -ge 3 ] || fail "no third frame within 60 s"
rank=$(pgrep -P "$launcher" -f "$isph" | tail -1)
[ -n "$rank" ] || fail "no rank process under the launcher"
kill -KILL "$rank"
for _ in $(seq 300); do
  kill -0 "$launcher" 2>/dev/null || break
  sleep 0.1
done
if kill -0 "$launcher" 2>/dev/null; then
  kill -KILL "$launcher"
  fail "the launcher still ran 30 s after a rank was killed (a hang)"
fi
rc=0
wait "$launcher" || rc=$?
[ "$rc" -ne 0 ] || fail "exit code 0 after a rank was killed"
grep -qi "signal 9" "$out.log" || fail "no line naming the signal: $(cat "$out.log")"
n=$(frames_in_xmf)
for ((k = 0; k < n; ++k)); do
  h5dump -d "/$(printf 'frame_%05d' "$k")/position" -H "$out/particles.h5" >/dev/null ||
    fail "frame $k is listed in particles.xmf but unreadable in particles.h5"
done
[ -f "$out/checkpoint.isph" ] || fail "no checkpoint was written before the kill"
"$mpiexec" -n 2 --oversubscribe "$isph" run --restart "$out" --end-time 0.05 --quiet ||
  fail "the restart from the last checkpoint failed"
echo "cli_rank_killed: exit code $rc after the kill, $n frames readable, restarted to 0.05 s"
