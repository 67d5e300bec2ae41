#!/usr/bin/env bash
# The 2-D still tank of validation/cases/hydrostatic_tank_2d.toml (H = 0.5 m, h = 2 dp, compensated
# sums, as the hydrostatic validation module runs it) with the given walls, frames every FRAME s, and
# what its frames say about where the pressure error comes from: over the last quarter of the run
# (each particle's pressure and position averaged over its frames), the pressure L2 and mean error
# against rho0 g (H - y) relative to rho0 g H; a least-squares fit p = a + b y of the interior
# (8 dp or more from every wall and from the top), as the height where it is zero, above H, and
# -b / (rho0 g); the mean height of the lowest layer and distance of the outermost columns from the
# tank's walls (y = 0, x = 0 and 1 m; the fill starts at dp / 2); and frame by frame, the interior's
# mean error (its range and standard deviation over those frames) and the range of the water's top
# at the middle of the tank; and the mean distance to the nearest neighbour in the last frame. Minutes at H/dp = 40 and 80 on 2 threads (45 s and 3 min for 1.5 s).
# Usage: scripts/still-tank-frames.sh H/dp WALLS [END_TIME [FRAME [WALL_OFFSET_DP]]] [-- path/to/seiche]
#   WALL_OFFSET_DP moves the tank's walls out by that many dp at the floor and 1.5 times it at the
#   sides (the fluid block unchanged), so that the fluid starts further from them.
set -euo pipefail
cd "$(dirname "$0")/.."
N=$1; WALLS=$2; END=${3:-1.5}; FRAME=${4:-0.025}; OFF=${5:-0}
SEICHE=build/release/bin/seiche
[[ "${6:-}" == "--" ]] && SEICHE=$7
PY=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$PY" - "$N" "$WALLS" "$END" "$FRAME" "$OFF" "$tmp/case.toml" <<'PY'
import re, sys
n, walls, end, frame, off, out = sys.argv[1:]
dp = 0.5 / int(n); off = float(off) * dp
t = open('validation/cases/hydrostatic_tank_2d.toml').read()
t = re.sub(r'\ndp = [0-9.e-]+', f'\ndp = {dp!r}', t, count=1)
t = t.replace('model = "adami"', f'model = "{walls}"')
t = re.sub(r'\nend_time = [0-9.e-]+', f'\nend_time = {end}', t, count=1)
if off > 0:
    t = t.replace('min = [0.0, 0.0]\nmax = [1.0, 0.6]', f'min = [{-1.5 * off!r}, {-off!r}]\nmax = [{1 + 1.5 * off!r}, 0.6]')
t += f'\n[output]\nframe_interval = {frame}\n\n[time]\ncompensated_sums = true\n'
open(out, 'w').write(t)
PY
"$SEICHE" run "$tmp/case.toml" -o "$tmp/out" --threads 2 -q | grep '^Done'
"$PY" - "$tmp/out" <<'PY'
import sys, glob
import numpy as np, meshio
H, g, rho0 = 0.5, 9.81, 1000.0
frames = sorted(glob.glob(sys.argv[1] + '/frames/*.vtu'))
use = frames[int(0.75 * (len(frames) - 1)):]
P, X, Y, per_frame, top = [], [], [], [], []
for f in use:
    m = meshio.read(f)
    fl = np.ravel(m.point_data['kind']) == 0
    o = np.argsort(np.ravel(m.point_data['id'])[fl])
    p = np.ravel(m.point_data['pressure'])[fl][o]; x = m.points[fl][o, 0]; y = m.points[fl][o, 1]
    P.append(p); X.append(x); Y.append(y)
    dp = H / np.sqrt(fl.sum() / 2)
    inner = (np.minimum(np.minimum(y, x), 1 - x) > 8 * dp) & (y < H - 8 * dp)
    per_frame.append(100 * np.mean((p - rho0 * g * (H - y))[inner]) / (rho0 * g * H))
    mid = (x > 0.45) & (x < 0.55)
    top.append(np.sort(y[mid])[-max(1, int(mid.sum() * dp / H)):].mean())
p, x, y = np.mean(P, 0), np.mean(X, 0), np.mean(Y, 0)
dp = H / np.sqrt(len(p) / 2)
err = (p - rho0 * g * (H - y)) / (rho0 * g * H)
inner = (np.minimum(np.minimum(y, x), 1 - x) > 8 * dp) & (y < H - 8 * dp)
b, a = np.polyfit(y[inner], p[inner], 1)
mid = (x > 0.3) & (x < 0.7); side = (y > 0.1) & (y < 0.4)
k_mid = int(mid.sum() * dp / H); k_side = int(side.sum() * dp)
print(f'{len(use)} frames (the last quarter); dp = {dp:g} m')
print(f'pressure L2 {100 * np.sqrt(np.mean(err ** 2)):.2f} %, mean error {100 * err.mean():+.2f} % of rho0 g H')
print(f'interior fit: zero at {1e3 * (-a / b - H):+.2f} mm above H, slope {-b / (rho0 * g):.4f} rho0 g')
print(f'lowest layer at {np.sort(y[mid])[:k_mid].mean() / dp:.2f} dp, outer columns at '
      f'{np.sort(x[side])[:k_side].mean() / dp:.2f} and {(1 - np.sort(x[side])[-k_side:].mean()) / dp:.2f} dp from the walls')
xy = np.column_stack([X[-1], Y[-1]])  # the last frame: each particle's nearest neighbour, in chunks
nn = np.concatenate([np.sort(((xy[k:k + 1000, None, :] - xy[None, :, :]) ** 2).sum(-1), axis=1)[:, 1]
                     for k in range(0, len(xy), 1000)]) ** 0.5
print(f'nearest neighbour at the end, on average: {nn.mean() / dp:.4f} dp, {nn[inner].mean() / dp:.4f} dp in the interior (the fill: 1)')
print(f'interior mean error frame by frame: {min(per_frame):+.1f} to {max(per_frame):+.1f} %, standard deviation '
      f'{np.std(per_frame):.1f} %; the top at the middle ranges over {1e3 * (max(top) - min(top)):.1f} mm')
PY
