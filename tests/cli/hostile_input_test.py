#!/usr/bin/env python3
"""Hostile input is refused before any work, by `seiche check` and `seiche run` alike: exit code 2
and a message naming the key (docs/user-guide.md, "When things go wrong"). Each case below ran,
hung or crashed before it was refused."""
import os, re, subprocess, sys, tempfile, xml.etree.ElementTree as ET

seiche = sys.argv[1]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tiny_case import VALID
WALLS = VALID + """
[[geometry]]
shape = "box"
kind = "wall"
min = [0.0, 0.0]
max = [0.5, 0.6]
fill = "hollow"
open = ["+y"]
"""

def run(args, text, timeout=60):
    """Runs seiche with CASE and DIR replaced; a hang is a failure (timeout)."""
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "case.toml")
        with open(path, "w") as f:
            f.write(text)
        cmd = [seiche] + [a.replace("CASE", path).replace("DIR", d) for a in args]
        try:
            r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            raise AssertionError(f"{cmd} did not finish within {timeout} s (a hang)")
        return r, r.stderr.replace(path, "CASE")

def refused(text, pattern, commands=("check", "run"), extra=()):
    """Both check and run exit 2 with a message matching pattern, and the message is short."""
    for c in commands:
        args = [c, "CASE"] + (["-o", "DIR/out"] if c == "run" else []) + list(extra)
        r, msg = run(args, text)
        assert r.returncode == 2, f"{c}: exit {r.returncode}, expected 2\nstdout: {r.stdout[-2000:]}\nstderr: {r.stderr[-2000:]}"
        assert re.search(pattern, msg), f"{c}: stderr does not match {pattern!r}:\n{msg}"
        assert len(msg) < 2000, f"{c}: the message is {len(msg)} characters long"
        print(f"ok: {c}: {msg.strip().splitlines()[0][:150]}")

# Loops whose trip count the user set: an interval below the time's round-off, a tiny end time
# (its default checkpoint interval is end_time / 10), a huge end time.
refused(VALID + "\n[output]\nframe_interval = 1e-13\n", r"key 'output.frame_interval': 1e-13 s makes 1e\+11 frames")
refused(VALID + "\n[probes]\ninterval = 1e-18\n", r"key 'probes.interval': .* probe samples")
refused(VALID.replace("end_time = 0.01", "end_time = 1e300"), r"key 'case.end_time': 1e\+300 is beyond what a run can carry")
refused(VALID, r"--end-time: expected a finite number greater than 0", commands=("run",), extra=("--end-time", "inf"))
refused(VALID, r"--end-time: expected a finite number greater than 0", commands=("run",), extra=("--end-time", "1e300"))
# A tiny end time runs (one short step to it) instead of hanging.
r, msg = run(["run", "CASE", "-o", "DIR/out"], VALID.replace("end_time = 0.01", "end_time = 1e-20"))
assert r.returncode == 0, msg
assert "Done: t = 1e-20 s in 1 steps" in r.stdout, r.stdout
print("ok: end_time = 1e-20 runs one step to it")

# 64-bit integers beyond int: refused, not wrapped around after the range check.
refused(WALLS.replace('open = ["+y"]', 'open = ["+y"]\nlayers = 4294967297'), r"key 'geometry\[1\].layers': 4294967297 is out of range")
refused(WALLS + '\n[walls]\nmodel = "repulsive"\nrepulsion_beta = 4294967296\n', r"key 'walls.repulsion_beta': 4294967296 is out of range")
refused(WALLS + '\n[walls]\nmodel = "repulsive"\nrepulsion_beta = 64\n', r"key 'walls.repulsion_beta': must be at most 16")

# Values single precision cannot carry.
refused(VALID.replace("[fluid]\n", "[fluid]\ndensity = 1e300\n"), r"key 'fluid.density': 1e\+300 is beyond")
refused(VALID.replace("[fluid]\n", "[fluid]\ndensity = 1e7\n"), r"key 'fluid.density': must be at most 100000")
refused(VALID.replace("max_speed = 2.0", "sound_speed = 1e300"), r"key 'fluid.sound_speed': 1e\+300 is beyond")
refused(VALID.replace("max_speed = 2.0", "sound_speed = 1e-300"), r"key 'fluid.sound_speed': must be at least 0.001")
refused(VALID.replace("[fluid]\n", "[fluid]\nalpha = 1e300\n"), r"key 'fluid.alpha': 1e\+300 is beyond")
refused(VALID.replace("[fluid]\n", "[fluid]\nbackground_pressure = 1e300\n"), r"key 'fluid.background_pressure': 1e\+300 is beyond")
refused(VALID + "\n[physics]\ngravity = [0, 1e300]\n", r"key 'physics.gravity\[1\]': 1e\+300 is beyond")
refused(VALID + "\n[physics]\ngravity = [0, -1e5]\n", r"key 'physics.gravity\[1\]': must be at least -10000")

# Memory: refused from the geometry's estimate before any particle is built (a 1e8-particle case
# used to end in std::bad_alloc; check of 2e7 particles took 3 GB and 30 s).
refused(VALID.replace("dp = 0.05", "dp = 0.00001"), r"key 'sph.dp': the geometry would make about 2\.5e\+09 particles .* more than this machine's memory")
refused(VALID, r"key 'sph.dp': .* more than --max-memory \(1e-06 GB\)", extra=("--max-memory", "1e-6"))
big = VALID.replace("dp = 0.05", "dp = 0.0001")  # 2.5e7 particles, about 5 GB
r, msg = run(["check", "CASE"], big, timeout=30)
assert r.returncode == 0 and "particles   about 2.5e+07" in r.stdout and "--build" in r.stdout, (r.returncode, r.stdout, msg)
print("ok: check of a 2.5e7-particle case prints the estimate without building it")

# A probe outside the domain would write NaN for the whole run.
refused(VALID + '\n[[probes.pressure]]\nname = "far"\nposition = [5.0, 0.1]\n',
        r"key 'probes.pressure\[0\].position': probe \"far\" lies outside the domain: x = 5 m")
# A 2 MB expression is not echoed whole.
refused(VALID.replace('kind = "fluid"', 'kind = "fluid"\npressure = "' + "x+" * 1000000 + '"'), r"key 'geometry\[0\].pressure': .*characters\)")
# A quoted key with an index beyond any integer (found by the case reader's fuzzer: it escaped as
# std::out_of_range, exit 1).
refused('"geometry[99999999999999999999]" = 1\n' + VALID, r"error: key 'geometry\[99999999999999999999\]': expected a table", commands=("check",))
# A directory given as the case.
with tempfile.TemporaryDirectory() as d:
    for c in ("check", "run"):
        r = subprocess.run([seiche, c, d], capture_output=True, text=True, timeout=30)
        assert r.returncode == 2 and "is a directory, not a case file" in r.stderr, (c, r.returncode, r.stderr)
print("ok: a directory as the case is refused")
# Threads beyond any use (10000 failed inside libgomp).
refused(VALID, r"--threads: expected a thread count from 1 to \d+", commands=("run",), extra=("--threads", "10000"))

# A case name with XML's special characters gives a PVD that XML readers parse.
r, msg = run(["run", "CASE", "-o", "DIR/out"], VALID.replace("[case]\n", '[case]\nname = "tank&co<1>"\n'))
assert r.returncode == 0, msg
with tempfile.TemporaryDirectory() as d:
    path = os.path.join(d, "case.toml")
    open(path, "w").write(VALID.replace("[case]\n", '[case]\nname = "tank&co"\n'))
    r = subprocess.run([seiche, "run", path, "-o", d + "/out"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    root = ET.parse(os.path.join(d, "out", "tank&co.pvd")).getroot()
    files = [e.get("file") for e in root.iter("DataSet")]
    assert files and all(f.startswith("frames/tank&co_") for f in files), files
    assert all(os.path.exists(os.path.join(d, "out", f)) for f in files)
print("ok: a case named tank&co writes a well-formed PVD")

# The run ends at case.end_time, not a step past it.
with tempfile.TemporaryDirectory() as d:
    path = os.path.join(d, "case.toml")
    open(path, "w").write(VALID.replace("end_time = 0.01", "end_time = 0.0123"))
    r = subprocess.run([seiche, "run", path, "-o", d + "/out"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "Done: t = 0.0123 s" in r.stdout, (r.stdout, r.stderr)
    times = [float(e.get("timestep")) for e in ET.parse(os.path.join(d, "out", "case.pvd")).getroot().iter("DataSet")]
    assert times[-1] == 0.0123, times[-3:]
    first = len(os.listdir(os.path.join(d, "out", "frames")))
    # A fresh run into the same directory leaves no frame of the earlier one (fewer frames now).
    open(path, "w").write(VALID.replace("end_time = 0.01", "end_time = 0.0123") + "\n[output]\nframe_interval = 0.005\n")
    r = subprocess.run([seiche, "run", path, "-o", d + "/out"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and f"Removed {first} frame(s) of an earlier run" in r.stdout, r.stdout
    frames = sorted(os.listdir(os.path.join(d, "out", "frames")))
    listed = [os.path.basename(e.get("file")) for e in ET.parse(os.path.join(d, "out", "case.pvd")).getroot().iter("DataSet")]
    assert frames == sorted(listed), (frames, listed)
print("ok: the run ends at end_time; a fresh run removes the frames of an earlier one")
print("all hostile-input checks passed")
