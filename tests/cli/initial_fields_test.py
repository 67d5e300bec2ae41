#!/usr/bin/env python3
"""The validation's Taylor-Green case file run as a user runs it (`seiche run`, no comparison
module): its fluid block's velocity and pressure expressions must give the analytical vortex
in the first VTU frame, read with meshio (Debian's python3-meshio)."""
import os, subprocess, sys, tempfile, xml.etree.ElementTree as ET
import meshio
import numpy as np

seiche, src = sys.argv[1], sys.argv[2]
case = os.path.join(src, "validation/cases/taylor_green_2d.toml")
with tempfile.TemporaryDirectory() as d:
    r = subprocess.run([seiche, "run", case, "-o", d, "--end-time", "0.02", "--threads", "1"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    sets = ET.parse(os.path.join(d, "taylor_green_2d.pvd")).getroot().find("Collection").findall("DataSet")
    assert float(sets[0].get("timestep")) == 0.0
    frames = [meshio.read(os.path.join(d, s.get("file"))) for s in (sets[0], sets[-1])]
    for m, t in zip(frames, (0.0, float(sets[-1].get("timestep")))):
        x, y = m.points[:, 0], m.points[:, 1]
        u = m.point_data["velocity"]
        k, b = 2 * np.pi, -2 * 0.01 * (2 * np.pi) ** 2  # L = 1 m, nu = 0.01 m^2/s
        a = np.exp(b * t)
        ue = np.stack([-a * np.cos(k * x) * np.sin(k * y), a * np.sin(k * x) * np.cos(k * y)], axis=1)
        err = np.abs(u[:, :2] - ue).max()
        # t = 0: the expressions themselves (single precision); a few steps later, the flow still follows it.
        assert err < (1e-5 if t == 0 else 0.01), (t, err)
        assert np.abs(u[:, :2]).max() > 0.9 * a, "a vortex, not fluid at rest"
        if t > 0:
            # Its amplitude (least squares on the analytical shape) has decayed as exp(-2 nu k^2 t),
            # 1.6 % by t = 0.02 s: measured 0.98416 against 0.98410. 1e-3 tells a frozen vortex (or a
            # viscosity off by a tenth) from the right one.
            f = ue / a
            fit = float((u[:, :2] * f).sum() / (f * f).sum())
            assert abs(fit - a) < 1e-3, (t, fit, a)
    p = frames[0].point_data["pressure"].reshape(-1)
    x, y = frames[0].points[:, 0], frames[0].points[:, 1]
    pe = -(np.cos(4 * np.pi * x) + np.cos(4 * np.pi * y)) / 4
    assert np.abs(p - pe).max() < 1e-3, np.abs(p - pe).max()
print("the Taylor-Green case file starts from the analytical vortex")
