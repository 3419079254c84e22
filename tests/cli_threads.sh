#!/usr/bin/env bash
# The same run on 1, 2 and 3 threads gives the same bytes: a scene run to END on each, its
# particles.h5 (every frame and field, printed to 17 digits) identical, and so is a run
# stopped on 1 thread and restarted on 2 from its checkpoint (docs/usage.md, "Checkpoints and
# restart").
# Usage: cli_threads.sh ISPH SCENE END OUT [--set key=value ...]
set -euo pipefail
isph=$1 scene=$2 end=$3 out=$4
shift 4
export HDF5_USE_FILE_LOCKING=FALSE
rm -rf "$out" && mkdir -p "$out"
args=(--quiet --set render.enabled=false --set "time.output_interval=$end" "$@")
fail() {
  echo "cli_threads: $*" >&2
  exit 1
}
fields() { h5dump -m %.17g "$1/particles.h5" | tail -n +2; }
for t in 1 2 3; do
  "$isph" run "$scene" --out "$out/t$t" --end-time "$end" --threads "$t" "${args[@]}" ||
    fail "the run on $t thread(s) failed"
done
for t in 2 3; do
  cmp -s <(fields "$out/t1") <(fields "$out/t$t") ||
    fail "particles.h5 on $t threads differs from 1 thread's"
done
# Stopped on 1 thread by SIGTERM once it has checkpointed (which keeps its steps), continued on 2.
"$isph" run "$scene" --out "$out/restarted" --end-time "$end" --threads 1 "${args[@]}" \
  --set checkpoint.every_steps=5 &
run=$!
for _ in $(seq 600); do
  [ -f "$out/restarted/checkpoint.isph" ] && break
  sleep 0.05
done
kill -TERM "$run" 2>/dev/null || true
wait "$run" || true # 5 when stopped, 0 when it ended first
"$isph" run --restart "$out/restarted" --threads 2 --quiet || fail "the restart on 2 threads failed"
cmp -s <(fields "$out/t1") <(fields "$out/restarted") ||
  fail "the run stopped on 1 thread and restarted on 2 differs from the one run on 1"
steps=$(tail -1 "$out/t1/diagnostics.csv" | cut -d, -f1)
echo "cli_threads: $scene to $end s ($steps steps): the same bytes on 1, 2 and 3 threads and restarted"
