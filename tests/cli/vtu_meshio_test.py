#!/usr/bin/env python3
"""Runs a short case with `seiche run` and reads what it wrote the way users' tools do:
VTU frames and the PVD series with meshio (Debian's python3-meshio), probe CSVs with numpy."""
import os, subprocess, sys, tempfile, xml.etree.ElementTree as ET
import meshio
import numpy as np

seiche, src = sys.argv[1], sys.argv[2]
with tempfile.TemporaryDirectory() as d:
    r = subprocess.run([seiche, "run", os.path.join(src, "cases/hydrostatic_2d.toml"), "-o", d, "--end-time", "0.05"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert f"Results in {d}/" in r.stdout, r.stdout
    pvd = ET.parse(os.path.join(d, "hydrostatic_2d.pvd")).getroot()
    sets = pvd.find("Collection").findall("DataSet")
    assert len(sets) >= 2, "at least the initial and the final frame"
    times = [float(s.get("timestep")) for s in sets]
    assert times == sorted(times) and times[0] == 0.0, times
    for s in sets:
        m = meshio.read(os.path.join(d, s.get("file")))
        n = len(m.points)
        assert n > 1000, n
        for name in ("velocity", "pressure", "density", "kind", "material", "id"):
            assert name in m.point_data, (name, list(m.point_data))
            assert len(m.point_data[name]) == n
        pd = {k: (v.reshape(n) if v.size == n else v) for k, v in m.point_data.items()}
        assert pd["velocity"].shape == (n, 3)
        kind = pd["kind"]
        fluid = kind == 0
        assert fluid.sum() == 1250 and (kind == 1).sum() == n - 1250
        assert np.all(pd["material"] == 0), "one material: the [fluid] one"
        assert np.all(m.points[:, 2] == 0.0), "2-D frames lie in the z = 0 plane"
        assert np.all(m.points[fluid, 0] > 0) and np.all(m.points[fluid, 0] < 1), "fluid inside the tank"
        rho = pd["density"]
        assert np.all(np.abs(rho[fluid] / 1000 - 1) < 0.01), (rho.min(), rho.max())
        p = pd["pressure"][fluid]
        y = m.points[fluid, 1]
        # Hydrostatic to within a few percent of rho g H: deep particles have high pressure.
        assert abs(np.polyfit(y, p, 1)[0] / (-1000 * 9.81) - 1) < 0.05, np.polyfit(y, p, 1)
        assert len(np.unique(pd["id"])) == n
    g = np.genfromtxt(os.path.join(d, "probes/global.csv"), delimiter=",", names=True)
    assert g["time"][0] == 0 and g["time"][-1] >= 0.05
    assert np.all(g["fluid_particles"] == 1250)
    assert np.allclose(g["mass"], g["mass"][0], rtol=1e-6)
    pr = np.genfromtxt(os.path.join(d, "probes/pressure.csv"), delimiter=",", names=True)
    assert abs(pr["bottom"][-1] / (1000 * 9.81 * 0.5) - 1) < 0.05, pr["bottom"][-1]
    lv = np.genfromtxt(os.path.join(d, "probes/level.csv"), delimiter=",", names=True)
    assert np.all(np.abs(lv["centre"] - 0.5) < 0.01), lv["centre"]
print("VTU, PVD and CSV outputs read back correctly")
