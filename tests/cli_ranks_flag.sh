#!/usr/bin/env bash
# `isph run --ranks N` starts itself under mpiexec (here a stand-in that records what it was
# given): `-n N --bind-to core <isph> <the same arguments without --ranks>`, one OpenMP thread a
# rank, and exits with mpiexec's code; with no mpiexec to start, a message and exit code 2.
set -euo pipefail
isph=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cat > "$work/mpiexec" <<'STUB'
#!/usr/bin/env bash
printf "%s\n" "$*" > "$(dirname "$0")/args"
echo "${OMP_NUM_THREADS:-unset}" > "$(dirname "$0")/threads"
exit 7
STUB
chmod +x "$work/mpiexec"
set +e
ISPH_MPIEXEC="$work/mpiexec" "$isph" run "$scene" --ranks 3 --out "$work/out" --quiet
rc=$?
set -e
[ "$rc" -eq 7 ] || { echo "exit code $rc, not mpiexec's 7"; exit 1; }
want="-n 3 --bind-to core $(readlink -f "$isph") run $scene --out $work/out --quiet"
[ "$(cat "$work/args")" = "$want" ] || { echo "launched: $(cat "$work/args"), wanted: $want"; exit 1; }
[ "$(cat "$work/threads")" = 1 ] || { echo "OMP_NUM_THREADS $(cat "$work/threads"), not 1"; exit 1; }
[ ! -e "$work/out" ] || { echo "the launching process wrote $work/out"; exit 1; }
set +e
message=$(ISPH_MPIEXEC="$work/no-such-mpiexec" "$isph" run "$scene" --ranks 2 --out "$work/out" 2>&1)
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "exit code $rc without mpiexec, not 2: $message"; exit 1; }
case "$message" in *"--ranks 2: cannot start"*"ISPH_MPIEXEC"*) ;; *) echo "message: $message"; exit 1 ;; esac
echo "isph run --ranks: launch line, one thread a rank, exit codes checked"
