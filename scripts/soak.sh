#!/usr/bin/env bash
# Soak benchmark (not a test): long runs of the shipped cases, printing how far mass, energy and
# momentum drift. The 2-D still tank for about 10^6 steps, the 2-D dam break for about 10^5.
#   scripts/soak.sh [threads] [still-tank-steps] [dam-break-steps]
# The end times come from `seiche check`'s initial time step; the table is docs/performance.md's
# "Soak". Output goes to build/soak/.
set -euo pipefail
cd "$(dirname "$0")/.."
threads=${1:-2}
still_steps=${2:-1000000}
dam_steps=${3:-100000}
bin=${SEICHE_BIN:-build/release/bin/seiche}
out=build/soak
mkdir -p "$out"

dt_of() { "$bin" check "$1" | sed -n 's/^initial dt *\([0-9.e+-]*\) s.*/\1/p'; }

run_one() {  # case-file steps frame-interval name
  local src=$1 steps=$2 frames=$3 name=$4
  local dt end
  dt=$(dt_of "$src")
  end=$(/usr/bin/python3 -c "print(f'{$dt * $steps:.6g}')")
  sed -e "s/^end_time = .*/end_time = $end/" -e "s/^frame_interval = .*/frame_interval = $frames/" \
      -e "/^checkpoint_interval/d" "$src" > "$out/$name.toml"
  echo "== $name: about $steps steps (end_time $end s from dt $dt s), $threads threads"
  /usr/bin/time -f "wall %e s, peak memory %M kB" "$bin" run "$out/$name.toml" -o "$out/$name" --threads "$threads" -q
  /usr/bin/python3 - "$out/$name/probes/global.csv" "$out/$name/checkpoint.bin" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
f = lambda r, k: float(r[k])
first, last = rows[0], rows[-1]
m0 = f(first, "mass")
e = [f(r, "kinetic_energy") + f(r, "potential_energy") for r in rows]
mom = [k for k in first if k.startswith("momentum_")]
print(f"   t = {f(first,'time'):g} .. {f(last,'time'):g} s, {len(rows)} samples")
print(f"   mass: relative drift {abs(f(last,'mass') - m0) / m0:.3g}; removed particles {last['removed']}")
print(f"   energy (kinetic + potential): first {e[0]:.6g} J, last {e[-1]:.6g} J, change {(e[-1]-e[0])/abs(e[0]):.3g} of the first, most {max(e):.6g}")
print(f"   kinetic energy at the end: {f(last,'kinetic_energy'):.4g} J")
for k in mom:
    print(f"   {k}: largest |value| {max(abs(f(r,k)) for r in rows):.4g} kg m/s, at the end {f(last,k):.4g}")
PY
}

run_one cases/hydrostatic_2d.toml "$still_steps" 20 still_tank_2d
run_one cases/dam_break_2d.toml "$dam_steps" 0.5 dam_break_2d
