#!/usr/bin/env bash
# How far ISPH gets on the Lobovsky dam break at H/dp = 30 is a matter of chance as much as of
# settings (docs/formulations.md, "Known limitation: ISPH on the dam break"): this script runs one
# setting several times, unmoved and with the water's initial positions moved by at most 1e-6 dp
# (geometry[].jitter, one seed per run), two runs at a time on one thread each, and prints where
# each stopped, so that a setting is judged by the spread of its runs, not by one.
# Usage: scripts/isph-dam-break-seeds.sh RUNS [isph_case.py options...]
#   e.g. scripts/isph-dam-break-seeds.sh 4 --laplacian morris --guard
# SEICHE=path/to/seiche overrides build/release/bin/seiche. About 4 min per run at 1 thread;
# RUNS = 4 takes about 8 min on a 2-core machine.
set -euo pipefail
cd "$(dirname "$0")/.."
SEICHE=${SEICHE:-build/release/bin/seiche}
runs=$1
shift
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
one() {  # k [options]: k = 0 unmoved, k > 0 jittered with seed k
  local k=$1 seed=()
  shift
  if [ "$k" -gt 0 ]; then seed=(--seed "$k"); fi
  scripts/isph_case.py dam "$tmp/r$k.toml" "$@" "${seed[@]}" > /dev/null
  "$SEICHE" run "$tmp/r$k.toml" -o "$tmp/r$k" --threads 1 --quiet > "$tmp/r$k.log" 2>&1 || true
}
for ((k = 0; k < runs; k += 2)); do
  one "$k" "$@" &
  if ((k + 1 < runs)); then one $((k + 1)) "$@" & fi
  wait
done
echo "ISPH, Lobovsky dam break, H/dp = 30, isph_case.py $*:"
for ((k = 0; k < runs; ++k)); do
  label=$([ "$k" -eq 0 ] && echo "unmoved" || echo "jittered 1e-6 dp, seed $k")
  stop=$(grep -o "unstable at step [0-9]*, t = [0-9.]* s" "$tmp/r$k.log" | sed 's/.*t = //') || true
  where=$(grep -o "x = ([^)]*)" "$tmp/r$k.log" | head -1) || true
  if [ -n "$stop" ]; then
    echo "  $label: stopped at t = $stop (t* = $(/usr/bin/python3 -c "print(f'{${stop% s} * (9.81 / 0.3) ** 0.5:.2f}')")), $where"
  elif grep -q "Error\|error" "$tmp/r$k.log"; then
    echo "  $label: $(grep -i -m1 error "$tmp/r$k.log")"
  else
    echo "  $label: reached t = 1.4 s (t* = 8.01)"
  fi
done
