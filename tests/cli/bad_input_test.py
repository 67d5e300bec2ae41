#!/usr/bin/env python3
"""`seiche check` and `seiche run` on bad input: exit code 2 and a message that names the
file, the line and the key."""
import os, re, subprocess, sys, tempfile

seiche = sys.argv[1]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tiny_case import VALID

def expect_error(args, pattern, text=None):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "case.toml")
        if text is not None:
            with open(path, "w") as f:
                f.write(text)
        cmd = [seiche] + [a.replace("CASE", path).replace("DIR", d) for a in args]
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        msg = r.stderr.replace(path, "CASE")
        assert r.returncode == 2, f"{cmd}: exit code {r.returncode}, expected 2\nstderr: {r.stderr}"
        assert re.search(pattern, msg), f"{cmd}: stderr does not match {pattern!r}:\n{msg}"
        print("ok:", " ".join(args), "->", msg.strip().splitlines()[0])

expect_error(["check", "CASE"], r"^CASE:6:1: error: key 'fluid.max_sped': unknown key; did you mean 'fluid.max_speed'\?",
             VALID.replace("max_speed", "max_sped"))
expect_error(["check", "CASE"], r"^CASE:9:6: error: key 'sph.dp': must be greater than 0", VALID.replace("0.05", "-0.05"))
expect_error(["check", "CASE"], r"^CASE:9:6: error: key 'sph.dp': expected a number, got a string",
             VALID.replace("0.05", '"fine"'))
expect_error(["check", "CASE"], r"^CASE:8: error: key 'sph.dp': missing required key \[m\]: Initial particle spacing", VALID.replace("dp = 0.05\n", ""))
expect_error(["check", "CASE"], r"^CASE: error: key 'geometry': the \[\[geometry\]\] blocks make no fluid particles",
             VALID.replace("max = [0.5, 0.5]", "max = [0.01, 0.01]"))
expect_error(["run", "CASE", "-o", "/proc/seiche-no"], r"^error: key '-o/--output': cannot create the output directory '/proc/seiche-no'", VALID)
expect_error(["run", "CASE"], r"^CASE:\d+:\d+: error: key 'output.directory': cannot create the output directory",
             VALID + '\n[output]\ndirectory = "/proc/seiche-no"\n')
expect_error(["check", "DIR/none.toml"], r"none\.toml: error: cannot open the case file")
expect_error(["run", "CASE", "--restart", "-o", "DIR/fresh"], r"no checkpoint to restart from", VALID)
# A bad command line exits 2 too, with the option and what it expected (docs/user-guide.md).
expect_error(["run", "CASE", "--threads", "0"], r"^--threads: expected a thread count from 1 to [0-9]+ \(4 x the [0-9]+ cores here\), got .0.", VALID)
expect_error(["run", "CASE", "--bogus"], r"not expected: --bogus", VALID)
# The device engine: a device that does not exist, a case it does not run (before any GPU is
# looked for), and no GPU here (skipped where `--version` names a device).
expect_error(["run", "CASE", "--device", "tpu"], r"--device: tpu not in \{cpu,gpu\}", VALID)
expect_error(["run", "CASE", "--device", "gpu"],
             r"^CASE:\d+:\d+: error: key 'shifting.model': this case does not run on the device engine \(--device = gpu\): particle shifting runs on the CPU only",
             VALID + '\n[shifting]\nmodel = "lind"\n')
version = subprocess.run([seiche, "--version"], capture_output=True, text=True).stdout
if "device 0 of" not in version:
    expect_error(["run", "CASE", "--device", "gpu"], r"^error: key '--device': --device gpu: .*; run without --device to use the CPU engine", VALID)
print("all bad-input checks passed")
