#!/usr/bin/env bash
# mpiexec for the tests: mpiexec_confined.sh -n RANKS ARGS... runs $ISPH_MPIEXEC (else mpiexec)
# -n RANKS ARGS... with the ranks confined to one CPU, the last this process may use, yielding it
# to one another while they wait (mpi_yield_when_idle). Open MPI's ranks poll while they wait;
# beside a program at work they crawl: a rank that spins shares its core with that program time
# slice by time slice, and one that yields hands it the core for a whole slice at every wait (the
# MPI unit suite on 2 ranks: 3.6 s idle, over 120 s with one core kept busy; the 3-rank dam break
# 0.9 s idle, 48 s busy). On one CPU of their own the ranks yield only to one another and the
# scheduler moves other work to the other CPUs: 9.5 s and 18 s for the suite on 2 and 3 ranks,
# idle or busy alike (docs/parallel.md). The tests check results, not speed.
set -euo pipefail
if [ "${1:-}" != "-n" ] || [ -z "${2:-}" ]; then
  echo "usage: mpiexec_confined.sh -n RANKS ARGS..." >&2
  exit 2
fi
mpiexec=${ISPH_MPIEXEC:-mpiexec}
# The last CPU of this process's affinity list ("0-3,6" -> 6).
last=$(taskset -pc $$ | sed 's/.*: //; s/.*[,-]//')
exec taskset -c "$last" "$mpiexec" --bind-to none --mca mpi_yield_when_idle 1 "$@"
