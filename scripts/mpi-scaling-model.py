#!/usr/bin/python3
"""A model of a run over many MPI ranks, from what two ranks measure here (docs/performance.md,
"Ranks"):

    scripts/mpi-scaling-model.py [CASE] [END_TIME]

runs the 3-D case (cases/dam_break_3d.toml to t = 0.03 s by default) as one process of one thread
and on 2 ranks of one thread, reads the ranks' summary line (halo copies, the halo's bytes and
messages per step and rank, collective calls per step), and projects one step of a weak-scaling
run, 10^6 particles per rank, to 2 ... 1,000 ranks:

  compute   (N + H) / (threads x eff x R1): every rank computes its halo copies as its own;
            R1 the one-thread speed measured here, eff the threads' efficiency measured here
            (1 process x 2 threads against 1 thread), 16 threads per rank;
  halo      H = (L + 2w)^3 - L^3 copies for a cubic part of side L = N^(1/3) spacings and a halo
            w spacings wide (2 supports and a spacing), an interior rank's;
  traffic   H x the bytes per halo copy and step measured; messages: 26 neighbours x the
            exchanges per step measured; alpha per message, the link's bandwidth shared by the
            ranks of a node (2 per node);
  collectives  each reduction 2 log2(P) alpha; each exchange's size exchange (MPI_Alltoall of one
            integer per rank) P alpha.

The network figures are assumptions, not measurements: InfiniBand HDR (alpha = 1.5 us, 12 GB/s
per node) and 10 Gb Ethernet (alpha = 25 us, 1.2 GB/s per node). What the model leaves out: the
set-up (every rank builds the whole particle set today), the outputs (gathered on the root),
load imbalance, and a rank at the domain's walls (fewer copies).
"""
import math, os, re, subprocess, sys, tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
case = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "cases", "dam_break_3d.toml")
end = sys.argv[2] if len(sys.argv) > 2 else "0.03"
seiche = os.path.join(root, "build", "release", "bin", "seiche")
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMP_NUM_THREADS="1")

def run(args, ranks=None):
    cmd = (["mpirun", "--oversubscribe", "--bind-to", "core", "-n", str(ranks)] if ranks else []) + [seiche, "run", "-q"] + args
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    return r.stdout

def rate(out):
    return float(re.search(r"\(([0-9.]+) M particle-steps/s\)", out).group(1)) * 1e6

with tempfile.TemporaryDirectory() as top:
    one = run([case, "--end-time", end, "--threads", "1", "-o", os.path.join(top, "one")])
    two_threads = run([case, "--end-time", end, "--threads", "2", "-o", os.path.join(top, "two_threads")])
    ranks = run([case, "--end-time", end, "--threads", "1", "-o", os.path.join(top, "ranks")], 2)
m = re.search(r"at the end (\d+) to (\d+) particles per rank, (\d+) halo copies .*?the halo's traffic ([0-9.]+) kB in "
              r"([0-9.]+) messages per step and rank, ([0-9.]+) collective calls per step", ranks)
assert m, ranks
owned = (int(m.group(1)) + int(m.group(2))) / 2
halo = int(m.group(3)) / 2  # per rank
kbytes, messages, collectives = float(m.group(4)), float(m.group(5)), float(m.group(6))
r1, r2, rr = rate(one), rate(two_threads), rate(ranks)
eff = r2 / (2 * r1)
per_copy = kbytes * 1e3 / halo  # bytes per halo copy and step
exchanges = messages  # two ranks: one neighbour each, one message per exchange
print(f"Measured ({os.path.basename(case)} to t = {end} s, this machine, {os.cpu_count()} cores):")
print(f"  1 process x 1 thread {r1 / 1e6:.3f}, x 2 threads {r2 / 1e6:.3f} (efficiency {eff:.2f}), "
      f"2 ranks x 1 thread {rr / 1e6:.3f} M particle-steps/s ({rr / r1:.2f} x one)")
print(f"  per rank: {owned:.0f} particles owned, {halo:.0f} halo copies; {kbytes:.1f} kB in {messages:.1f} messages "
      f"per step ({per_copy:.0f} B per halo copy), {collectives:.1f} collective calls per step")

N, threads, w = 1e6, 16, 7  # particles per rank, threads per rank, halo width in spacings (h = 1.5 dp, Wendland)
L = N ** (1 / 3)
H = (L + 2 * w) ** 3 - L ** 3
B = H * per_copy
print(f"\nProjected step of a rank with {N:.0e} particles, {threads} threads (3-D, an interior rank): halo {H:.3g} copies "
      f"({100 * H / N:.0f} %), {B / 1e6:.1f} MB and {26 * exchanges:.0f} messages per step")
t_ideal = N / (threads * eff * r1)
t_comp = (N + H) / (threads * eff * r1)
print(f"compute: {t_comp * 1e3:.0f} ms per step ({t_ideal * 1e3:.0f} ms without the halo's copies)\n")
print("| network | ranks | halo traffic (ms) | collectives (ms) | step (ms) | efficiency |")
print("|---|---|---|---|---|---|")
for name, alpha, beta in (("InfiniBand HDR", 1.5e-6, 12e9), ("10 Gb Ethernet", 25e-6, 1.2e9)):
    for P in (2, 8, 64, 1000):
        t_halo = 26 * exchanges * alpha + B / (beta / 2)
        t_coll = (collectives - exchanges) * 2 * math.log2(P) * alpha + exchanges * P * alpha
        step = t_comp + t_halo + t_coll
        print(f"| {name} | {P} | {t_halo * 1e3:.1f} | {t_coll * 1e3:.2f} | {step * 1e3:.0f} | {t_ideal / step:.2f} |")
