#!/usr/bin/env python3
"""Incident and reflected regular waves from three (or more) level gauges: the least-squares method
of Mansard & Funke (1980), "The measurement of incident and reflected spectra using a least squares
method", Proc. 17th Coastal Eng. Conf., 154-172.

Each gauge p at x_p records eta_p(t); over a whole number of wave periods its Fourier coefficient
at the wave's angular frequency omega is c_p = (2/N) sum eta_p(t) exp(-i omega t). A wave
travelling towards +x and one towards -x, of complex amplitudes A_I and A_R, give
c_p = A_I exp(-i k x_p) + A_R exp(+i k x_p), k from omega^2 = g k tanh(k h); with three gauges
A_I and A_R follow by least squares. The reflection coefficient is K_r = |A_R| / |A_I|.

  scripts/reflection.py RUN_DIR_OR_LEVEL_CSV --case CASE.toml [--gauges G1 G2 G3] [--from T0] [--to T1]
                        [--period T] [--depth h] [--gravity g]

The gauges' x and, when the case has a piston wave maker, the period and the depth are read from
the case file; --period and --depth override them. The window [T0, T1] is cut to a whole number
of periods. Needs numpy (Debian: python3-numpy; run with /usr/bin/python3).
"""
import argparse
import csv
import math
import os
import sys
import tomllib

import numpy as np


def wave_number(omega, depth, g):
    k = omega * omega / g if omega * omega / g * depth > 1 else omega / math.sqrt(g * depth)
    for _ in range(100):
        t = math.tanh(k * depth)
        step = (g * k * t - omega * omega) / (g * t + g * k * depth * (1 - t * t))
        k -= step
        if abs(step) < 1e-14 * k:
            break
    return k


def analyse(times, series, xs, period, depth, g, t0, t1):
    """(H_incident, H_reflected, K_r, periods used) from gauge series over [t0, t1]."""
    omega = 2 * math.pi / period
    k = wave_number(omega, depth, g)
    t = np.asarray(times)
    n_periods = math.floor((t1 - t0) / period)
    if n_periods < 1:
        raise ValueError(f"the window {t0}..{t1} s holds no whole period of {period} s")
    mask = (t >= t0) & (t < t0 + n_periods * period)
    tt = t[mask]
    if len(tt) < 8 * n_periods:
        raise ValueError("fewer than 8 samples a period in the window: sample the gauges more often")
    # The Fourier coefficient of each gauge at omega (trapezoidal weights over the window).
    w = np.gradient(tt)
    rows, rhs = [], []
    for x, eta in zip(xs, series):
        e = np.asarray(eta)[mask]
        e = e - np.sum(w * e) / np.sum(w)
        c = 2 * np.sum(w * e * np.exp(-1j * omega * tt)) / np.sum(w)
        rows.append([np.exp(-1j * k * x), np.exp(1j * k * x)])
        rhs.append(c)
    m = np.array(rows)
    if np.linalg.cond(m) > 10:
        raise ValueError("the gauges are spaced (near) a multiple of half a wavelength apart, where incident and "
                         "reflected waves cannot be told apart: space them about L/10 and L/4 apart")
    (a_i, a_r), *_ = np.linalg.lstsq(m, np.array(rhs), rcond=None)
    return 2 * abs(a_i), 2 * abs(a_r), abs(a_r) / abs(a_i), n_periods


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run", help="a run's output directory (its probes/level.csv) or a level CSV")
    ap.add_argument("--case", required=True, help="the case file (gauge positions, wave maker)")
    ap.add_argument("--gauges", nargs="+", help="gauge names (default: every level gauge of the case)")
    ap.add_argument("--from", dest="t0", type=float, default=None, help="window start, s (default: 2 ramps)")
    ap.add_argument("--to", dest="t1", type=float, default=None, help="window end, s (default: the end)")
    ap.add_argument("--period", type=float)
    ap.add_argument("--depth", type=float)
    ap.add_argument("--gravity", type=float, default=None)
    a = ap.parse_args()

    with open(a.case, "rb") as f:
        case = tomllib.load(f)
    gauges = {p["name"]: p["position"][0] for p in case.get("probes", {}).get("level", [])}
    names = a.gauges or list(gauges)
    if len(names) < 2:
        sys.exit("reflection.py: needs two gauges or more (three for a least-squares fit)")
    for n in names:
        if n not in gauges:
            sys.exit(f"reflection.py: {a.case} has no level gauge named {n}")
    paddle = next((g["motion"] for g in case.get("geometry", [])
                   if isinstance(g.get("motion"), dict) and g["motion"].get("type") == "piston_wave"), {})
    period = a.period or paddle.get("period")
    depth = a.depth or paddle.get("water_depth")
    if not period or not depth:
        sys.exit("reflection.py: give --period and --depth (the case has no piston wave maker to take them from)")
    grav = case.get("physics", {}).get("gravity", [0.0, -9.81])
    g = a.gravity or math.sqrt(sum(c * c for c in grav))

    path = os.path.join(a.run, "probes", "level.csv") if os.path.isdir(a.run) else a.run
    with open(path) as f:
        rows = list(csv.DictReader(f))
    times = [float(r["time"]) for r in rows]
    series = [[float(r[n]) for r in rows] for n in names]
    ramp = paddle.get("ramp", 2 * period)
    t0 = a.t0 if a.t0 is not None else 2 * ramp
    t1 = a.t1 if a.t1 is not None else times[-1]
    try:
        h_i, h_r, kr, n = analyse(times, series, [gauges[n] for n in names], period, depth, g, t0, t1)
    except ValueError as e:
        sys.exit(f"reflection.py: {e}")
    print(f"gauges {', '.join(names)} at x = {', '.join(f'{gauges[n]:g}' for n in names)} m; "
          f"T = {period:g} s, h = {depth:g} m, L = {2 * math.pi / wave_number(2 * math.pi / period, depth, g):.4g} m; "
          f"{n} periods from t = {t0:g} s")
    print(f"incident wave height {h_i:.5g} m, reflected {h_r:.5g} m, reflection coefficient {kr:.4f}")


if __name__ == "__main__":
    main()
