#!/usr/bin/env python3
"""Runs `SEICHE ARGS...` and passes when it exits 0 and its standard output matches REGEX
(Python's re, searched with DOTALL). CTest's PASS_REGULAR_EXPRESSION ignores the exit status, so
a command that printed its summary and then failed would pass there.
Usage: expect_output.py REGEX SEICHE [ARGS...]"""
import re, subprocess, sys

regex, cmd = sys.argv[1], sys.argv[2:]
r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
assert r.returncode == 0, f"{cmd} exited {r.returncode}\nstdout:\n{r.stdout}\nstderr:\n{r.stderr}"
assert re.search(regex, r.stdout, re.DOTALL), f"{cmd}: no match for {regex!r} in\n{r.stdout}"
print(f"{' '.join(cmd[1:])}: exit 0, output as expected")
