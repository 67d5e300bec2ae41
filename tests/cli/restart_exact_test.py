#!/usr/bin/env python3
"""Nothing lost, nothing silently wrong (README, "Restarts"): a run killed by SIGINT, SIGTERM or
SIGKILL and continued with --restart ends with the same bytes as a run never stopped (final
checkpoint, every frame, the PVD, every probe series); a damaged checkpoint, a checkpoint of
another case and an edited probe series are refused; two runs cannot share an output directory;
Ctrl-C during set-up stops the run before its first step."""
import os, signal, subprocess, sys, tempfile, time

from output_tree import same_bytes, tree

seiche, src = sys.argv[1], sys.argv[2]
case = os.path.join(src, "cases/surge_front_2d.toml")
CASE = open(case).read().replace("end_time = 0.25", "end_time = 0.15")

def wait_for(path, p, seconds=120):
    deadline = time.time() + seconds
    while not os.path.exists(path):
        assert time.time() < deadline and p.poll() is None, f"the run did not get to {path}"
        time.sleep(0.02)

def seiche_run(args, timeout=300):
    return subprocess.run([seiche, "run"] + args, capture_output=True, text=True, timeout=timeout)

with tempfile.TemporaryDirectory() as top:
    path = os.path.join(top, "surge.toml")
    open(path, "w").write(CASE)
    straight = os.path.join(top, "straight")
    r = seiche_run([path, "-o", straight])
    assert r.returncode == 0, r.stderr
    n = len(tree(straight))

    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGKILL):
        d = os.path.join(top, sig.name)
        p = subprocess.Popen([seiche, "run", path, "-o", d], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        # Past the first periodic checkpoint (end_time / 10), so that SIGKILL has one to restart from.
        wait_for(os.path.join(d, "frames", "surge_front_2d_000009.vtu"), p)
        p.send_signal(sig)
        out, err = p.communicate(timeout=120)
        if sig == signal.SIGKILL:
            assert p.returncode == -signal.SIGKILL, (p.returncode, err)
        else:
            assert p.returncode == 3 and "stopped on request" in err and "Stopping: the run ends" in err, (p.returncode, err)
        r = seiche_run([path, "-o", d, "--restart"])
        assert r.returncode == 0, r.stderr
        same_bytes(straight, d, sig.name)
        print(f"ok: {sig.name} and --restart give the bytes of the uninterrupted run ({n} files)")

    # A damaged checkpoint: one bit of a position flipped.
    d = os.path.join(top, "SIGINT")
    ck = os.path.join(d, "checkpoint.bin")
    data = bytearray(open(ck, "rb").read())
    data[len(data) // 2] ^= 0x10
    open(ck, "wb").write(bytes(data))
    r = seiche_run([path, "-o", d, "--restart"])
    assert r.returncode == 2 and "is damaged or truncated: its checksum (XXH3-64) does not match" in r.stderr, r.stderr
    print("ok: a flipped bit in the checkpoint is refused:", r.stderr.strip()[:120])
    # Truncated.
    open(ck, "wb").write(bytes(data[: len(data) // 3]))
    r = seiche_run([path, "-o", d, "--restart"])
    assert r.returncode == 2 and "checksum" in r.stderr, r.stderr

    # A checkpoint of another case.
    r = seiche_run([os.path.join(src, "cases/hydrostatic_2d.toml"), "-o", straight, "--restart"])
    assert r.returncode == 2 and "was written for other settings" in r.stderr and "geometry[" in r.stderr, r.stderr
    print("ok: another case's checkpoint is refused:", r.stderr.strip().splitlines()[0][:150])
    # The same case with other physics.
    other = os.path.join(top, "other.toml")
    open(other, "w").write(CASE.replace("alpha = 0.02", "alpha = 0.05"))
    r = seiche_run([other, "-o", straight, "--restart"])
    assert r.returncode == 2 and "fluid.alpha: 0.02 in the checkpoint, 0.05 in the case" in r.stderr, r.stderr
    # An edited probe series.
    g = os.path.join(straight, "probes", "global.csv")
    text = open(g).read()
    open(g, "w").write(text.replace(",", ";", 1))
    r = seiche_run([path, "-o", straight, "--restart", "--end-time", "0.2"])
    assert r.returncode == 2 and "is not the series the checkpoint was written with" in r.stderr, r.stderr
    print("ok: an edited probe series is refused")

    # Two runs into one directory: the second is refused while the first runs; a lock left by a
    # killed run is no obstacle.
    d = os.path.join(top, "shared")
    p = subprocess.Popen([seiche, "run", path, "-o", d], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_for(os.path.join(d, "frames", "surge_front_2d_000001.vtu"), p)
    r = seiche_run([path, "-o", d])
    assert r.returncode == 2 and f"another run is writing to {d} (process {p.pid})" in r.stderr, r.stderr
    print("ok: a second run into the directory is refused:", r.stderr.strip()[:120])
    p.kill()
    p.communicate()
    r = seiche_run([path, "-o", d, "--end-time", "0.01"])
    assert r.returncode == 0, r.stderr

    # Ctrl-C while the particles are built (about 2 M here): the run stops before its first step.
    big = os.path.join(top, "big.toml")
    open(big, "w").write(CASE.replace("dp = 0.00584", "dp = 0.0002").replace('max = [0.65, 0.5]', 'max = [0.65, 0.5]\n'))
    p = subprocess.Popen([seiche, "run", big, "-o", os.path.join(top, "big")], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    assert line.startswith("Seiche "), line
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=300)
    assert p.returncode == 3 and "stopped on request during set-up, before the first step" in err, (p.returncode, err)
    print("ok: Ctrl-C during set-up stops the run before its first step")
print("all restart checks passed")
