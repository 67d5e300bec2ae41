#!/usr/bin/env bash
# The speed of a run over MPI ranks against one process (docs/performance.md, "Ranks"):
#   scripts/mpi-speed.sh [CASE] [END_TIME] [CORES] [REPEATS]
# runs CASE to END_TIME as one process of one thread, under `mpirun -n 1` (one rank), as one
# process with CORES threads, as CORES independent one-thread processes side by side (the
# machine's ceiling for CORES ranks: their rates summed), on CORES ranks of one thread each, and on 2 ranks of CORES/2
# threads (when CORES >= 4); with a build without MPI in build/nompi (cmake -S . -B build/nompi
# -G Ninja -DCMAKE_BUILD_TYPE=Release -DSEICHE_MPI=OFF; cmake --build build/nompi --target
# seiche), also its one process of one thread. Each REPEATS times (3), interleaved. Prints each
# one's particle-steps per second ("Done:" line), the median and the fastest of its runs, the
# ranks' summary (halo copies, the halo's traffic) and whether the ranks' probe series are the
# one process's, byte for byte.
set -euo pipefail
cd "$(dirname "$0")/.."
case_file=${1:-cases/dam_break_2d.toml}
end=${2:-0.2}
cores=${3:-2}
repeats=${4:-3}
bin=build/release/bin/seiche
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # containers run as root
rate() { sed -n 's/.*(\([0-9.]*\) M particle-steps\/s).*/\1/p'; }
same() { cmp -s "$out/single/probes/pressure.csv" "$1/probes/pressure.csv" && cmp -s "$out/single/probes/level.csv" "$1/probes/level.csv" &&
         cmp -s "$out/single/probes/global.csv" "$1/probes/global.csv" && echo "same bytes" || echo "DIFFERENT"; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
median() { tr ' ' '\n' | grep . | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }'; }
fastest() { tr ' ' '\n' | grep . | sort -g | tail -1; }
declare -A all best
run_one() {  # name, then the command
  local name=$1
  shift
  local o
  o=$("$@")
  [ "$name" = ranks ] && summary=$(echo "$o" | grep "^Ranks:" || true)
  all[$name]="${all[$name]:-} $(echo "$o" | rate)"
  best[$name]=$(echo "${all[$name]}" | median)
}
nompi=build/nompi/bin/seiche
echo "case $case_file to t = $end s on $cores cores ($(nproc) here), $repeats runs each: median (fastest)"
for ((k = 0; k < repeats; k++)); do
  if [ -x "$nompi" ]; then
    run_one nompi "$nompi" run "$case_file" --end-time "$end" -o "$out/nompi" --threads 1 -q
  fi
  run_one single "$bin" run "$case_file" --end-time "$end" -o "$out/single" --threads 1 -q
  run_one rank mpirun -n 1 --bind-to core "$bin" run "$case_file" --end-time "$end" -o "$out/rank" --threads 1 -q
  run_one threads "$bin" run "$case_file" --end-time "$end" -o "$out/threads" --threads "$cores" -q
  # The machine's own ceiling: CORES independent one-thread runs side by side, their rates summed.
  for ((c = 0; c < cores; c++)); do
    "$bin" run "$case_file" --end-time "$end" -o "$out/side_$c" --threads 1 -q > "$out/side_$c.log" &
  done
  wait
  all[side]="${all[side]:-} $(cat "$out"/side_*.log | rate | awk '{ s += $1 } END { print s }')"
  best[side]=$(echo "${all[side]}" | median)
  run_one ranks mpirun --oversubscribe --bind-to core -n "$cores" "$bin" run "$case_file" --end-time "$end" -o "$out/ranks" --threads 1 -q
  if [ "$cores" -ge 4 ]; then
    run_one two mpirun --bind-to none -n 2 "$bin" run "$case_file" --end-time "$end" -o "$out/two" --threads $((cores / 2)) -q
  fi
done
top() { echo "${all[$1]}" | fastest; }
if [ -x "$nompi" ]; then
  echo "build without MPI, 1 thread:     ${best[nompi]} ($(top nompi)) M particle-steps/s"
fi
echo "1 process x 1 thread:            ${best[single]} ($(top single)) M particle-steps/s"
echo "1 rank (mpirun -n 1) x 1 thread: ${best[rank]} ($(top rank)) M particle-steps/s ($(ratio "${best[rank]}" "${best[nompi]:-${best[single]}}") x $([ -x "$nompi" ] && echo "the build without MPI" || echo "one process"))"
echo "1 process x $cores threads:          ${best[threads]} ($(top threads)) M particle-steps/s ($(ratio "${best[threads]}" "${best[single]}") x one thread)"
echo "$cores one-thread runs side by side:  ${best[side]} ($(top side)) M particle-steps/s in all ($(ratio "${best[side]}" "${best[single]}") x one thread)"
echo "$cores ranks x 1 thread:             ${best[ranks]} ($(top ranks)) M particle-steps/s ($(ratio "${best[ranks]}" "${best[single]}") x one thread), $(same "$out/ranks")"
if [ "$cores" -ge 4 ]; then
  echo "2 ranks x $((cores / 2)) threads:          ${best[two]} ($(top two)) M particle-steps/s, $(same "$out/two")"
fi
echo "$summary"
