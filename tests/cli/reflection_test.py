"""scripts/reflection.py on gauges of a known sum of an incident and a reflected regular wave:
it finds their heights and the reflection coefficient; gauges half a wavelength apart are refused."""
import math
import os
import subprocess
import sys
import tempfile

src = sys.argv[1]
script = os.path.join(src, "scripts", "reflection.py")
T, h, g = 1.5, 0.4, 9.81
omega = 2 * math.pi / T
k = omega * omega / g
for _ in range(100):
    t = math.tanh(k * h)
    k -= (g * k * t - omega * omega) / (g * t + g * k * h * (1 - t * t))
L = 2 * math.pi / k
H_i, H_r, phase = 0.04, 0.012, 0.7  # K_r = 0.3


def write_case(d, xs):
    gauges = "".join(f'\n[[probes.level]]\nname = "R{i}"\nposition = [{x!r}, 0.2]\n' for i, x in enumerate(xs))
    path = os.path.join(d, "flume.toml")
    with open(path, "w") as f:
        f.write('[physics]\ngravity = [0.0, -9.81]\n\n[[geometry]]\nshape = "box"\nkind = "wall"\n'
                f'motion = {{ type = "piston_wave", wave_height = 0.04, period = {T}, water_depth = {h} }}\n' + gauges)
    return path


def write_csv(d, xs):
    path = os.path.join(d, "level.csv")
    with open(path, "w") as f:
        f.write("time," + ",".join(f"R{i}" for i in range(len(xs))) + "\n")
        for n in range(2000):
            t = n * 0.01
            etas = [h + H_i / 2 * math.cos(omega * t - k * x) + H_r / 2 * math.cos(omega * t + k * x + phase) for x in xs]
            f.write(f"{t}," + ",".join(f"{e:.9g}" for e in etas) + "\n")
    return path


with tempfile.TemporaryDirectory() as d:
    xs = [2.0, 2.0 + L / 10, 2.0 + L / 4]
    out = subprocess.run(["/usr/bin/python3", script, write_csv(d, xs), "--case", write_case(d, xs), "--from", "3"],
                         capture_output=True, text=True)
    print(out.stdout, out.stderr)
    assert out.returncode == 0, out.stderr
    line = out.stdout.strip().splitlines()[-1]
    words = line.replace(",", "").split()
    h_inc, h_ref, kr = float(words[3]), float(words[6]), float(words[-1])
    assert abs(h_inc - H_i) < 1e-3 * H_i, line
    assert abs(h_ref - H_r) < 1e-2 * H_r, line
    assert abs(kr - H_r / H_i) < 3e-3, line
    # Half a wavelength apart: refused, not a wrong answer.
    xs = [1.0, 1.0 + L / 2, 1.0 + L]
    out = subprocess.run(["/usr/bin/python3", script, write_csv(d, xs), "--case", write_case(d, xs), "--from", "3"],
                         capture_output=True, text=True)
    assert out.returncode != 0 and "half a wavelength" in out.stderr, out.stdout + out.stderr
print("reflection.py: ok")
