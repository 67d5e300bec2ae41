#!/usr/bin/env bash
# The cost of open boundaries at about a million particles: the 2-D dam-break benchmark
# (cases/bench_dam_break_2d.toml) against the open channel (cases/channel_inflow_2d.toml) run with
# the benchmark's numerical settings (cubic spline, h = sqrt(2) dp, dynamic walls, Verlet,
# Fourtakas diffusion, alpha = 0.1), both at about 1.03 M particles; `seiche check --build` times
# each (the steps in about a second, no outputs), `repeats` times, alternating.
# Usage: scripts/open-boundary-speed.sh [repeats] [seiche binary]
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3}
bin=${2:-build/release/bin/seiche}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e 's/^dp = 0.01$/dp = 0.0014/' cases/bench_dam_break_2d.toml > "$work/dam.toml"
/usr/bin/python3 - "$work/chan.toml" <<'PY'
import sys
s = open('cases/channel_inflow_2d.toml').read()
dp = 1 / 3200
w = 3 * dp  # walls and buffers: three layers (the support is 2.83 dp)
def sub(a, b):
    global s
    assert a in s, a
    s = s.replace(a, b)
sub('dp = 0.005', f'dp = {dp!r}')
sub('kernel = "wendland_c2"\nh_over_dp = 1.5', 'kernel = "cubic_spline"\nh_over_dp = 1.4142136')
sub('[walls]\nmodel = "adami"\nslip = "free_slip"',
    '[time]\nintegrator = "verlet"\nverlet_euler_every = 40\ncfl = 0.2\n\n[walls]\nmodel = "dynamic"\nslip = "no_slip"')
sub('alpha = 0.01', 'alpha = 0.1')
sub('min = [-0.025, -0.025]\nmax = [1.025, 0.0]', f'min = [{-w!r}, {-w!r}]\nmax = [{1 + w!r}, 0.0]')
sub('min = [-0.025, 0.0]\nmax = [0.0, 0.2]', f'min = [{-w!r}, 0.0]\nmax = [0.0, 0.2]')
sub('min = [1.0, 0.0]\nmax = [1.025, 0.2]', f'min = [1.0, 0.0]\nmax = [{1 + w!r}, 0.2]')
open(sys.argv[1], 'w').write(s)
PY
grep -q '^dp = 0.0014' "$work/dam.toml"
for r in $(seq "$repeats"); do
  for c in dam chan; do
    "$bin" check --build "$work/$c.toml" | awk -v c="$c" '/^particles/ {p=$2} /^cost/ {for (i=1;i<=NF;i++) if ($i=="M") r=$(i-1); print c, p, r}'
  done
done | awk '{print; s[$1]=s[$1] " " $3} END {print "M particle-steps/s: dam break" s["dam"] "; open channel" s["chan"]}'
