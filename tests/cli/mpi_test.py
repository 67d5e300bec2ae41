#!/usr/bin/env python3
"""Runs over several MPI ranks (docs/user-guide.md, "Runs on several ranks"): the same case on 1, 2
and 3 ranks writes the same bytes (every frame, the PVD, every probe series) as one process, for
WCSPH, Riemann SPH with shifting, a 3-D case, walls that move and turn, a periodic channel and
turbulent channels (the mixing length, SPS, k-epsilon); ISPH (hypre's solve over the ranks) on 2 and 3 ranks within
stated bounds of one process, a dam break and a closed box; frames written in pieces, one per
rank, that hold the one-process frame bit for bit; a run stopped by Ctrl-C on
3 ranks and continued on 2 ends with the bytes of a run never stopped; kill -9 of one rank ends
every rank, leaves the last checkpoint whole, and a restart on one process from it ends like the
uninterrupted run; what cannot run distributed yet is refused with the key and the reason.
Arguments: seiche, source directory, mpirun."""
import os, re, signal, subprocess, sys, tempfile, time

import output_tree
from tiny_case import VALID

seiche, src, mpirun = sys.argv[1], sys.argv[2], sys.argv[3]
env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")

def edit(text, edits, extra=""):
    for a, b in edits:
        assert a in text, a
        text = text.replace(a, b)
    return text + extra

def case_text(path, edits, extra=""):
    return edit(open(os.path.join(src, path)).read(), edits, extra)

DAM = [("dp = 0.005", "dp = 0.02"), ("end_time = 1.4", "end_time = 0.6"), ("interval = 1e-4", "interval = 1e-3"),
       ("min = [-0.05, -0.05]", "min = [-0.1, -0.1]"), ("max = [1.67, 1.0]", "max = [1.72, 1.0]")]
TURB = [("end_time = 45.0", "end_time = 0.25"), ("interval = 0.5", "interval = 0.01"), ("frame_interval = 5.0", "frame_interval = 0.05"),
        ("max_length = 1.8e-3", "")]
CASES = {
    # WCSPH as shipped (Fourtakas diffusion, Adami walls), past the impact on the far wall.
    "wcsph": case_text("cases/dam_break_2d.toml", DAM),
    # Riemann SPH with Lind's shifting (a pass that reads the neighbours' free-surface flags).
    "riemann_shifting": case_text("cases/dam_break_2d.toml", DAM + [
        ('density_diffusion = "fourtakas"\ndelta = 0.1', 'density_diffusion = "none"\nscheme = "riemann"')],
        '\n[shifting]\nmodel = "lind"\n'),
    # 3-D, with a post in the tank and a sensor on it.
    "3d": case_text("cases/dam_break_3d.toml", [("end_time = 1.0", "end_time = 0.12"), ("dp = 0.02", "dp = 0.04"),
                                                ("min = [-0.08, -0.08, -0.08]", "min = [-0.16, -0.16, -0.16]"),
                                                ("max = [1.68, 0.75, 0.8]", "max = [1.76, 0.83, 0.8]")]),
    # Walls that move: a piston wave maker (translation) and a gate turning about its hinge as a
    # CSV table says (rotation), with the water's force and moment on every wall block.
    "piston": case_text("cases/wave_flume_2d.toml", [("end_time = 9.5", "end_time = 0.15")]),
    "gate": case_text("cases/flap_gate_2d.toml", [
        ("end_time = 1.5", "end_time = 0.1"),
        ('file = "flap_gate_opening.csv"', f'file = "{os.path.join(src, "cases", "flap_gate_opening.csv")}"')]),
    # Turbulence in a periodic channel cut across its plates: SPS LES with no-slip walls, and
    # k-epsilon (k and epsilon transported) with Spalding's wall function.
    # The mixing length, whose wall distance reads walls beyond a rank's halo (the middle rank
    # of three holds neither plate).
    "mixing_length": case_text("validation/cases/turbulent_channel_2d.toml", TURB),
    "sps": case_text("validation/cases/turbulent_channel_2d.toml", TURB + [('model = "mixing_length"', 'model = "sps"')]),
    "k_epsilon": case_text("validation/cases/turbulent_channel_2d.toml", TURB + [
        ('model = "mixing_length"', 'model = "k_epsilon"\nwall_function = "spalding"\ninitial_k = 1e-4\ninitial_epsilon = 1e-5'),
        ('slip = "no_slip"', 'slip = "free_slip"'), ('ghost_velocity = "extrapolated"', '')]),
}
# The tiny case of the command-line tests as a channel, periodic along x and driven by a tilt of
# gravity, with a pressure probe on its bed and a level gauge beside the periodic boundary.
CASES["periodic"] = edit(VALID, [("end_time = 0.01", "end_time = 0.3"), ("dp = 0.05", "dp = 0.02"), ("max = [0.5, 0.5]", "max = [0.5, 0.3]"),
                                 ("max_speed = 2.0", 'max_speed = 0.5\nviscosity = "laminar"\nkinematic_viscosity = 1e-3')], """
[physics]
gravity = [1.0, -9.81]
[walls]
model = "adami"
[domain]
min = [0.0, -0.1]
max = [0.5, 0.5]
periodic = ["x"]
[output]
frame_interval = 0.05
[probes]
interval = 0.005
pressure = [{ name = "bed", position = [0.25, 0.01] }]
level = [{ name = "surface", position = [0.05, 0.0] }]
[[geometry]]
shape = "box"
kind = "wall"
min = [0.0, -0.08]
max = [0.5, 0.0]
""")

# ISPH as validation/formulations/isph.toml sets it (laminar viscosity, Lind shifting, its own time
# step), tighter solves: the dam break to t = 0.1 s, and a closed box sloshing under tilted gravity
# (no free surface: each step's pressure is fixed by pinning one particle, a group the cut splits).
ISPH_DAM = case_text("cases/dam_break_2d.toml", DAM + [
    ('density_diffusion = "fourtakas"\ndelta = 0.1', 'scheme = "isph"'), ('integrator = "symplectic"\ncfl = 0.2\n', ''),
    ('viscosity = "artificial"\nalpha = 0.02', 'viscosity = "laminar"\nkinematic_viscosity = 1e-6'),
    ("end_time = 0.6", "end_time = 0.1")], '\n[shifting]\nmodel = "lind"\n[isph]\ntolerance = 1e-8\n')
ISPH_BOX = edit(VALID, [("end_time = 0.01", "end_time = 0.1"), ("dp = 0.05", 'dp = 0.025\nscheme = "isph"'),
                        ("max_speed = 2.0", 'max_speed = 2.0\nviscosity = "laminar"\nkinematic_viscosity = 1e-3')], """
[isph]
tolerance = 1e-8
[physics]
gravity = [3.0, -9.81]
[walls]
model = "adami"
[output]
frame_interval = 0.02
[[geometry]]
shape = "box"
kind = "wall"
min = [0.0, 0.0]
max = [0.5, 0.5]
fill = "hollow"
""")
ISPH_CASES = {"isph_dam": ISPH_DAM, "isph_box": ISPH_BOX}

def read_csv(path):
    import csv
    return list(csv.DictReader(open(path)))

def close_frames(a, b, dp):
    """Every frame of run b against run a's, particle by particle (by identity): positions within
    1e-4 dp, velocities within 1e-4 of the flow's scale, pressures within 3e-4 of the largest.
    Returns the worst of each, as a fraction of its bound."""
    import meshio, numpy as np
    fa, fb = sorted(os.listdir(os.path.join(a, "frames"))), sorted(os.listdir(os.path.join(b, "frames")))
    assert fa == fb and fa, (fa, fb)
    worst = [0.0, 0.0, 0.0]
    for f in fa:
        ma, mb = meshio.read(os.path.join(a, "frames", f)), meshio.read(os.path.join(b, "frames", f))
        ia, ib = np.ravel(ma.point_data["id"]), np.ravel(mb.point_data["id"])
        assert sorted(ia) == sorted(ib), f
        oa, ob = np.argsort(ia), np.argsort(ib)
        x = np.abs(ma.points[oa] - mb.points[ob]).max()
        ua, ub = ma.point_data["velocity"][oa], mb.point_data["velocity"][ob]
        u = np.abs(ua - ub).max() / max(np.abs(ua).max(), 0.1)
        pa, pb = np.ravel(ma.point_data["pressure"])[oa], np.ravel(mb.point_data["pressure"])[ob]
        p = np.abs(pa - pb).max() / np.abs(pa).max()
        for k, (v, bound) in enumerate(((x, 1e-4 * dp), (u, 1e-4), (p, 3e-4))):
            assert v <= bound, f"{b}/{f}: {['positions', 'velocities', 'pressures'][k]} differ by {v:.3g} (bound {bound:.3g})"
            worst[k] = max(worst[k], v / bound)
    return "positions {:.2f}, velocities {:.2f}, pressures {:.2f} of their bounds".format(*worst)

def same_pieces(one, d, name, ranks):
    """Each frame of run d, in pieces (a .pvtu listing one VTU per rank), against run one's single
    VTU: the same particles with the same values, bit for bit, once sorted by identity; the PVD
    lists the .pvtu files at the same times. Returns the number of frames."""
    import re as regex
    import meshio, numpy as np
    pvd_one = open(os.path.join(one, name + ".pvd")).read()
    pvd = open(os.path.join(d, name + ".pvd")).read()
    assert pvd == pvd_one.replace(".vtu", ".pvtu"), (pvd[:300], pvd_one[:300])
    frames = sorted(f for f in os.listdir(os.path.join(one, "frames")))
    for f in frames:
        pvtu = os.path.join(d, "frames", f.replace(".vtu", ".pvtu"))
        sources = regex.findall(r'<Piece Source="([^"]+)"/>', open(pvtu).read())
        assert len(sources) == ranks, sources
        parts = [meshio.read(os.path.join(d, "frames", s)) for s in sources]
        whole = meshio.read(os.path.join(one, "frames", f))
        ids = np.concatenate([np.ravel(p.point_data["id"]) for p in parts])
        order, ref = np.argsort(ids), np.argsort(np.ravel(whole.point_data["id"]))
        assert np.array_equal(np.concatenate([p.points for p in parts])[order], whole.points[ref]), f
        assert set(parts[0].point_data) == set(whole.point_data), (set(parts[0].point_data), set(whole.point_data))
        for k, v in whole.point_data.items():
            got = np.concatenate([p.point_data[k] for p in parts])[order]
            assert np.array_equal(got, v[ref]), (f, k)
    return len(frames)

# The checkpoint's fields that every step recomputes before reading them (the rates of the last
# step, say) are left in whatever order a sort left them: the checkpoint is compared by what a
# restart from it does (below), not byte for byte.
SKIP = (".seiche.lock", "checkpoint.bin")

def same_bytes(a, b, what):
    return output_tree.same_bytes(a, b, what, SKIP)

def run(args, ranks=None, timeout=600):
    cmd = ([mpirun, "--oversubscribe", "-n", str(ranks)] if ranks else []) + [seiche, "run", "-q"] + args
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)

def wait_for(path, p, seconds=300):
    deadline = time.time() + seconds
    while not os.path.exists(path):
        assert time.time() < deadline and p.poll() is None, f"the run did not get to {path}"
        time.sleep(0.05)

def runs(top, name, text, rank_counts):
    """Writes the case, runs it as one process (NAME_one), then on each rank count (NAME_<ranks>),
    each checked to end well; yields (one, ranks, output directory, result) after each."""
    path = os.path.join(top, name + ".toml")
    open(path, "w").write(text)
    one = os.path.join(top, name + "_one")
    r = run([path, "-o", one])
    assert r.returncode == 0, r.stderr
    for ranks in rank_counts:
        d = os.path.join(top, f"{name}_{ranks}")
        r = run([path, "-o", d], ranks)
        assert r.returncode == 0, (name, ranks, r.stdout, r.stderr)
        yield one, ranks, d, r

with tempfile.TemporaryDirectory() as top:
    for name, text in CASES.items():
        for one, ranks, d, r in runs(top, name, text, (1, 2, 3)):
            if ranks > 1:
                assert f"on {ranks} MPI ranks" in r.stdout, r.stdout
                cuts = re.search(r"Ranks: \d+, the domain cut (\d+) time", r.stdout)
                assert cuts, r.stdout
                if name == "wcsph" and ranks == 3:  # the collapse moves the load: the domain is cut again
                    assert int(cuts.group(1)) >= 2, r.stdout
            n = same_bytes(one, d, f"{name} on {ranks} rank(s)")
        print(f"ok: {name}: 1, 2 and 3 ranks write the bytes of one process ({n} files)")

    # Frames in pieces (output.frame_pieces): each rank writes its own particles and the root a
    # .pvtu listing the pieces; together they hold the one-process frame's particles and values,
    # bit for bit; the probe series are its bytes.
    pieces = os.path.join(top, "pieces.toml")
    open(pieces, "w").write(edit(CASES["wcsph"], [("[output]\n", "[output]\nframe_pieces = true\n")]))
    d = os.path.join(top, "pieces_3")
    r = run([pieces, "-o", d], 3)
    assert r.returncode == 0, r.stderr
    one = os.path.join(top, "wcsph_one")
    for f in sorted(os.listdir(os.path.join(one, "probes"))):
        assert open(os.path.join(one, "probes", f), "rb").read() == open(os.path.join(d, "probes", f), "rb").read(), f
    n = same_pieces(one, d, "dam_break_2d", 3)
    print(f"ok: frames in pieces on 3 ranks hold the one process's {n} frames bit for bit")

    path = os.path.join(top, "wcsph.toml")
    # Ctrl-C (mpirun passes SIGINT to every rank) on 3 ranks, --restart on 2.
    d = os.path.join(top, "stopped")
    p = subprocess.Popen([mpirun, "--oversubscribe", "-n", "3", seiche, "run", "-q", path, "-o", d],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    wait_for(os.path.join(d, "frames", "dam_break_2d_000010.vtu"), p)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode != 0 and "stopped on request" in err, (p.returncode, err)
    assert err.count("stopped on request") == 1, err  # said once, by the root
    assert "MPI_ABORT" not in err, err  # the ranks ended together, in order
    r = run([path, "-o", d, "--restart"], 2)
    assert r.returncode == 0, r.stderr
    n = same_bytes(one, d, "stopped on 3 ranks, continued on 2")
    print(f"ok: stopped on 3 ranks and continued on 2: the bytes of the uninterrupted run ({n} files)")

    # kill -9 of one rank: every rank ends, the checkpoint is whole and restarts on one process.
    d = os.path.join(top, "killed")
    p = subprocess.Popen([mpirun, "--oversubscribe", "-n", "2", seiche, "run", "-q", path, "-o", d],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    wait_for(os.path.join(d, "frames", "dam_break_2d_000012.vtu"), p)  # past the first checkpoint (t = 0.1 s)
    ranks = subprocess.run(["pgrep", "-P", str(p.pid)], capture_output=True, text=True).stdout.split()
    assert len(ranks) == 2, ranks
    os.kill(int(ranks[-1]), signal.SIGKILL)
    p.communicate(timeout=120)
    assert p.returncode != 0, p.returncode
    for pid in ranks:
        assert not os.path.exists(f"/proc/{pid}") or open(f"/proc/{pid}/stat").read().split()[2] == "Z", f"rank {pid} still runs"
    assert os.path.exists(os.path.join(d, "checkpoint.bin")) and not os.path.exists(os.path.join(d, "checkpoint.bin.tmp"))
    r = run([path, "-o", d, "--restart"])
    assert r.returncode == 0, r.stderr
    n = same_bytes(one, d, "one rank killed, continued on one process")
    print(f"ok: kill -9 of one rank ended both; the restart on one process gives the uninterrupted run's bytes ({n} files)")

    # ISPH: hypre solves the pressure system over the ranks, its sums in another order than one
    # process's (Eigen): the runs agree within what the solve's tolerance leaves (isph.tolerance =
    # 1e-8 here), not byte for byte. Measured on 2 and 3 ranks: positions within 1.2e-5 dp,
    # velocities within 1.5e-6 of the largest, pressures within 7.5e-5 of the largest (the dam
    # break's last, shortened step: its length follows the time's round-off); the bounds
    # (close_frames) are 4 to 70 times those.
    for name, text in ISPH_CASES.items():
        for one, ranks, d, r in runs(top, name, text, (2, 3)):
            worst = close_frames(one, d, 0.02 if name == "isph_dam" else 0.025)
            solves = read_csv(os.path.join(d, "probes", "solver.csv"))
            assert len(solves) == len(read_csv(os.path.join(one, "probes", "solver.csv"))), "another number of steps"
            assert all(float(r["residual"]) <= float(r["tolerance"]) for r in solves)
            if name == "isph_box":  # one group with no free surface, across the ranks: one particle pinned each step
                assert all(r["pinned"] == "1" for r in solves), solves[:3]
            print(f"ok: {name} on {ranks} ranks within the bounds of one process: {worst}")

    # What is not distributed yet: refused before the first step, naming the key.
    floating = os.path.join(top, "floating.toml")
    open(floating, "w").write(case_text("cases/floating_box_2d.toml", []))
    r = run([floating, "-o", os.path.join(top, "floating")], 2)
    assert r.returncode != 0 and "key 'geometry'" in r.stderr and "runs on one MPI rank only" in r.stderr, r.stderr
    print("ok: floating bodies on 2 ranks are refused:", r.stderr.strip().splitlines()[0][:160])

    # Commands that run as one process say so under mpirun.
    r = subprocess.run([mpirun, "--oversubscribe", "-n", "2", seiche, "validate", "--quick"], capture_output=True, text=True,
                       timeout=120, env=env)
    assert r.returncode != 0 and "only `run` and `check` take several MPI ranks" in r.stderr, r.stderr
    print("ok: validate under mpirun is refused")
