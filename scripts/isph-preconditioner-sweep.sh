#!/usr/bin/env bash
# The ISPH preconditioner measurement of docs/performance.md: the cost of a step of the two ISPH
# cases of the validation report with each preconditioner setting (isph.preconditioner,
# isph.ilut_drop_tolerance, isph.ilut_fill_factor), run with `seiche run`:
#   cavity:    the Re = 100 lid-driven cavity with the validation's ISPH keys (Wendland C2 at
#              h = 1.5 dp, Lind shifting, the Lennard-Jones wall guard) at L/dp = 100, to t = 0.1 s;
#   dam break: the Lobovsky dam break with the validation's ISPH keys at H/dp = 30, to t = 0.3 s.
# Prints, per setting, the wall time, the steps, and the mean and largest BiCGSTAB iterations of
# the pressure solve (probes/solver.csv). About 6 min on 2 threads.
# Usage: scripts/isph-preconditioner-sweep.sh [threads]
set -euo pipefail
cd "$(dirname "$0")/.."
threads=${1:-2}
bin=$PWD/build/release/bin/seiche
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
make_case() {  # case(cavity|dam) preconditioner-setting(jacobi | DROP,FILL) file
  /usr/bin/python3 - "$@" <<'PY'
import re, sys
case, setting, path = sys.argv[1:4]
if case == 'cavity':
    t = open('validation/cases/cavity_re100.toml').read()
    t = t.replace('density_diffusion = "molteni"', 'density_diffusion = "none"\nscheme = "isph"').replace('delta = 0.1\n', '')
    t = t.replace('kernel = "wendland_c4"', 'kernel = "wendland_c2"').replace('h_over_dp = 2.0', 'h_over_dp = 1.5')
    t = t.replace('dp = 0.02', 'dp = 0.01')
    t = t.replace('min = [-0.08, 1.0]', 'min = [-0.03, 1.0]').replace('max = [1.08, 1.08]', 'max = [1.03, 1.03]')  # lid 3 dp
else:
    t = open('validation/cases/dam_break_lobovsky_2d.toml').read()
    t = t.replace('[sph]\n', '[sph]\nscheme = "isph"\n', 1)
    t = re.sub(r'\ndp = [0-9.e-]+', '\ndp = 0.01', t, count=1)            # H/dp = 30
    t = re.sub(r'density_diffusion = "[a-z_]+"', 'density_diffusion = "none"', t)
    t = re.sub(r'\n(delta|alpha|integrator|cfl) = [^\n]*', '', t)
    t = t.replace('viscosity = "artificial"', 'viscosity = "laminar"')
t = t.replace('[walls]\n', '[walls]\nguard = "lennard_jones"\n', 1)
if setting == 'jacobi':
    t += '\n[isph]\npreconditioner = "jacobi"\n'
else:
    drop, fill = setting.split(',')
    t += f'\n[isph]\nilut_drop_tolerance = {drop}\nilut_fill_factor = {fill}\n'
t += '\n[shifting]\nmodel = "lind"\n'
open(path, 'w').write(t)
PY
}
for case in cavity dam; do
  end=$([ "$case" = cavity ] && echo 0.1 || echo 0.3)
  echo "== $case (to t = $end s, $threads threads)"
  printf "%-22s %8s %6s %10s %9s\n" "preconditioner" "wall (s)" "steps" "iter mean" "iter max"
  for setting in 1e-4,10 1e-3,5 1e-3,2 1e-2,2 1e-2,1 jacobi; do
    name="$case-${setting/,/_}"
    make_case "$case" "$setting" "$out/$name.toml"
    s=$(date +%s.%N)
    "$bin" run "$out/$name.toml" -o "$out/$name" --threads "$threads" --end-time "$end" -q > "$out/$name.log" 2>&1 \
      || { echo "$setting: failed: $(grep -m1 error "$out/$name.log" | cut -c1-120)"; continue; }
    e=$(date +%s.%N)
    label=$([ "$setting" = jacobi ] && echo "jacobi" || echo "ilut ${setting/,/ / }")
    awk -F, -v l="$label" -v w="$(echo "$e - $s" | bc)" 'NR > 1 { s += $4; n++; if ($4 > m) m = $4 }
      END { printf "%-22s %8.1f %6d %10.1f %9d\n", l, w, n, s / n, m }' "$out/$name/probes/solver.csv"
  done
done
