#!/usr/bin/env bash
# The speed of a run over MPI ranks against one process (docs/performance.md, "Ranks"):
#   scripts/mpi-speed.sh [CASE] [END_TIME] [CORES]
# runs CASE to END_TIME as one process with CORES threads, then on CORES ranks of one thread each,
# then on 2 ranks of CORES/2 threads (when CORES >= 4), and prints each run's particle-steps per
# second ("Done:" line) and whether its probe series are the one process's, byte for byte.
set -euo pipefail
cd "$(dirname "$0")/.."
case_file=${1:-cases/dam_break_2d.toml}
end=${2:-0.2}
cores=${3:-2}
bin=build/release/bin/seiche
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # containers run as root
rate() { sed -n 's/.*(\([0-9.]*\) M particle-steps\/s).*/\1/p'; }
same() { cmp -s "$out/one/probes/pressure.csv" "$1/probes/pressure.csv" && cmp -s "$out/one/probes/level.csv" "$1/probes/level.csv" &&
         cmp -s "$out/one/probes/global.csv" "$1/probes/global.csv" && echo "same bytes" || echo "DIFFERENT"; }
echo "case $case_file to t = $end s on $cores cores ($(nproc) here)"
r=$("$bin" run "$case_file" --end-time "$end" -o "$out/one" --threads "$cores" -q | rate)
echo "1 process x $cores threads: $r M particle-steps/s"
r=$(mpirun --oversubscribe --bind-to core -n "$cores" "$bin" run "$case_file" --end-time "$end" -o "$out/ranks" --threads 1 -q | rate)
echo "$cores ranks x 1 thread:    $r M particle-steps/s, $(same "$out/ranks")"
if [ "$cores" -ge 4 ]; then
  r=$(mpirun --bind-to none -n 2 "$bin" run "$case_file" --end-time "$end" -o "$out/two" --threads $((cores / 2)) -q | rate)
  echo "2 ranks x $((cores / 2)) threads:    $r M particle-steps/s, $(same "$out/two")"
fi
