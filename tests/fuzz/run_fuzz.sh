#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time from the seeds in assets/:
#   run_fuzz.sh FUZZER scene|mesh SECONDS ASSETS WORKDIR
# Scenes are seeds as they are; each mesh goes behind the byte that picks its format (0 STL,
# 1 OBJ, 2 PLY; mesh_fuzz.cpp). New inputs go to WORKDIR/corpus, findings to WORKDIR (crash-*).
set -euo pipefail
fuzzer=$1 kind=$2 seconds=$3 assets=$4 work=$5
mkdir -p "$work/corpus" "$work/seeds"
if [ "$kind" = scene ]; then
  cp "$assets"/scenes/*.yaml "$work/seeds/"
else
  for m in "$assets"/meshes/*.stl "$assets"/meshes/*.obj "$assets"/meshes/*.ply; do
    case "$m" in *.stl) b='\x00' ;; *.obj) b='\x01' ;; *) b='\x02' ;; esac
    { printf "$b"; cat "$m"; } >"$work/seeds/$(basename "$m")"
  done
fi
cd "$work"
exec "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
  -print_final_stats=1 corpus seeds
