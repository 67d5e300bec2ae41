#!/usr/bin/env python3
"""Ctrl-C (SIGINT) stops a run cleanly with a checkpoint; `--restart` continues it to the end."""
import os, re, signal, subprocess, sys, tempfile, time

seiche, src = sys.argv[1], sys.argv[2]
case = os.path.join(src, "cases/surge_front_2d.toml")
with tempfile.TemporaryDirectory() as d:
    p = subprocess.Popen([seiche, "run", case, "-o", d], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while not os.path.exists(os.path.join(d, "frames", "surge_front_2d_000002.vtu")):
        assert time.time() < deadline and p.poll() is None, "the run did not get going"
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 3, (p.returncode, err)
    assert "stopped on request" in err and "--restart" in err, err
    assert os.path.exists(os.path.join(d, "checkpoint.bin"))
    assert not os.path.exists(os.path.join(d, "checkpoint.bin.tmp"))
    stopped = re.search(r"stopped on request at t = ([0-9.e+-]+) s \(step (\d+)\)", err)
    assert stopped, err
    r = subprocess.run([seiche, "run", case, "-o", d, "--restart"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert "Done: t = 0.25" in r.stdout, r.stdout
    # It went on from where it stopped, not from t = 0 ...
    resumed = re.search(r"Restarted from .*checkpoint\.bin at t = ([0-9.e+-]+) s \(step (\d+)\)", r.stdout)
    assert resumed, r.stdout
    assert resumed.group(1) == stopped.group(1) and resumed.group(2) == stopped.group(2), (stopped.group(0), resumed.group(0))
    assert float(resumed.group(1)) > 0
    # ... and the series lists every frame once, in order, from t = 0 to the end.
    pvd = open(os.path.join(d, "surge_front_2d.pvd")).read()
    times = [float(t) for t in re.findall(r'timestep="([^"]+)"', pvd)]
    files = re.findall(r'file="([^"]+)"', pvd)
    assert times and times[0] == 0 and abs(times[-1] - 0.25) < 0.01, times
    assert all(b > a for a, b in zip(times, times[1:])), times
    assert len(set(files)) == len(files) and all(os.path.exists(os.path.join(d, f)) for f in files), files
print(f"interrupted at t = {stopped.group(1)} s, restarted there and finished; {len(times)} frames in the series")
