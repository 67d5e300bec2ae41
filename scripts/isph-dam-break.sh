#!/usr/bin/env bash
# The ISPH dam-break experiment of docs/formulations.md ("Known limitation: ISPH on the dam break"):
# the Lobovsky case of validation/cases at H/dp = 30 with the ISPH keys of the validation report
# (laminar viscosity, no density diffusion, Lind shifting, the ISPH default CFL), once with each
# PPE Laplacian, then the Morris Laplacian with the Lennard-Jones wall guard (walls.guard), and per
# frame the front position, the largest speed and the pressure range of the fluid, and the number
# of fluid particles below the floor. About 15 min on 1 thread. Usage: scripts/isph-dam-break.sh [threads]
set -euo pipefail
cd "$(dirname "$0")/.."
threads=${1:-2}
bin=$PWD/build/release/bin/seiche
out=$(mktemp -d)
for run in consistent morris morris_guard; do
  lap=${run%_guard}
  scripts/isph_case.py dam "$out/$run.toml" --laplacian "$lap" --frame-interval 0.01 $([ "$run" != "$lap" ] && echo --guard)
  echo "== isph.laplacian = \"$lap\"$([ "$run" != "$lap" ] && echo ', walls.guard = "lennard_jones"')"
  "$bin" run "$out/$run.toml" -o "$out/$run" --threads "$threads" > "$out/$run.log" 2>&1 || true
  grep -E "^error" "$out/$run.log" | cut -c1-160 || echo "reached the end time"
  /usr/bin/python3 - "$out/$run" <<'PY'
import glob, sys, meshio, numpy as np
print(" t (s)    t*    front (m)  max |u| (m/s)  p min..max (Pa)  below floor")
for f in sorted(glob.glob(sys.argv[1] + '/frames/*.vtu'))[::4]:
    m = meshio.read(f); d = m.point_data; fl = d['kind'].ravel() == 0
    x = m.points[fl]; p = d['pressure'].ravel()[fl]; v = np.linalg.norm(d['velocity'][fl], axis=1)
    t = 0.01 * int(f[-10:-4])
    print(f"{t:6.2f} {t * (9.81 / 0.3) ** 0.5:6.2f} {x[:, 0].max():9.3f} {v.max():10.2f}   {p.min():8.0f}..{p.max():<8.0f} {int((x[:, 1] < 0).sum()):6d}")
PY
done
rm -rf "$out"
