#!/usr/bin/env python3
"""The obvious way to calibrate acmlab, for comparison with `acmlab fit`: scipy's
least_squares calling `acmlab simulate` as a black box (one process per model evaluation),
with the same free keys, nuisances and bounds as

    acmlab fit --measured M --frequency 1 --cycles 5 --voltage 750 \
        --free actuator.passive_damping_grade,actuator.d33_m_per_v

Usage: python3 examples/fit_scipy_baseline.py measured.csv [path/to/acmlab]
Prints the fitted values, the number of model runs and the wall time.
"""
import csv, os, subprocess, sys, tempfile, time

import numpy as np
from scipy.optimize import least_squares

measured = sys.argv[1]
exe = sys.argv[2] if len(sys.argv) > 2 else "acmlab"
data = np.genfromtxt(measured, delimiter=",", skip_header=1)
data = data[np.isfinite(data[:, 1])]
t_meas, y_meas = data[:, 0], data[:, 1]
start = np.array([26804.5, 4.6e-10, 0.77, 0.0])
lower = np.array([26804.5 / 3, 4.6e-10 / 3, -5.0, -10.0])
upper = np.array([26804.5 * 3, 4.6e-10 * 3, 5.0, 10.0])
scale = np.array([26804.5, 4.6e-10, 1.0, 1.0])
runs = 0
tmp = tempfile.mkdtemp()


def model(x):
    global runs
    damping, d33, shift, offset = x * scale
    out = os.path.join(tmp, "run.csv")
    duration = t_meas[-1] - shift + 0.05
    subprocess.run(
        [exe, "simulate", "--frequency=1", "--cycles=5", "--voltage=750",
         f"--duration={duration}", f"--set=actuator.passive_damping_grade={damping}",
         f"--set=actuator.d33_m_per_v={d33}", "--csv", out],
        check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    runs += 1
    with open(out) as f:
        r = list(csv.DictReader(f))
    t = np.array([float(row["t_s"]) for row in r])
    y = np.array([float(row["flap_deg"]) for row in r])
    tau = np.maximum(t_meas - shift, 0.0)
    return np.interp(tau, t, y) + offset - y_meas


started = time.time()
fit = least_squares(model, start / scale, bounds=(lower / scale, upper / scale), x_scale=1.0)
wall = time.time() - started
x = fit.x * scale
rms = np.sqrt(np.mean(fit.fun ** 2))
print(f"scipy least_squares + acmlab simulate: damping {x[0]:.6e}, d33 {x[1]:.6e}, "
      f"shift {x[2]:.5f} s, offset {x[3]:.5f} deg; RMS {rms:.4f} deg; "
      f"{runs} model runs in {wall:.2f} s ({fit.message})")
