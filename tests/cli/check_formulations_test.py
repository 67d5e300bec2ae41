#!/usr/bin/env python3
"""`seiche check` on a case file of each pressure formulation (sph.scheme = "wcsph", "riemann",
"isph"), written the way docs/formulations.md says: each prints its summary and exits 0."""
import os, re, subprocess, sys, tempfile

seiche, src = sys.argv[1], sys.argv[2]
base = open(os.path.join(src, "cases/hydrostatic_2d.toml")).read()
assert 'density_diffusion = "fourtakas"' in base
for scheme in ("wcsph", "riemann", "isph"):
    text = base.replace('density_diffusion = "fourtakas"',
                        f'scheme = "{scheme}"' + ('\ndensity_diffusion = "fourtakas"' if scheme == "wcsph" else ""))
    if scheme == "isph":  # incompressible SPH takes laminar viscosity (docs/formulations.md)
        text = text.replace('viscosity = "artificial"\nalpha = 0.02', 'viscosity = "laminar"\nkinematic_viscosity = 1e-6')
    with tempfile.TemporaryDirectory() as d:
        f = os.path.join(d, f"tank_{scheme}.toml")
        open(f, "w").write(text)
        r = subprocess.run([seiche, "check", "--verbose", f], capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, (scheme, r.stdout, r.stderr)
        assert re.search(r"particles +\d+ \(\d+ fluid, \d+ wall", r.stdout), (scheme, r.stdout)
        m = re.search(r"memory +about ([0-9.]+) MB", r.stdout)
        assert m and float(m.group(1)) > 0, (scheme, r.stdout)
        assert re.search(r'sph\.scheme += "' + scheme + '"', r.stdout), (scheme, r.stdout)
print("seiche check runs for every pressure formulation")
