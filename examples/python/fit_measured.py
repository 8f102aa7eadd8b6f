#!/usr/bin/env python3
"""A fit to a measured DataFrame: the passive damping grade calibrated to a flap curve as an
optical tracker records it (here made with acmlab itself: a mechanism 30 % more damped,
sampled at 100 Hz, 0.02° of noise, a recording that starts 0.3 s before the burst and a few
lost samples), then the calibrated preset saved.

    python examples/python/fit_measured.py [calibrated.toml]
"""
import sys

import numpy as np
import pandas as pd

import acmlab

run = dict(frequency=1.0, cycles=3, voltage=750.0)
true = acmlab.Preset()["actuator.passive_damping_grade"] * 1.3
truth = acmlab.simulate(duration=7.0, set={"actuator.passive_damping_grade": true}, **run)

rng = np.random.default_rng(1)
t = np.arange(0.0, 6.5, 0.01)
angle = np.interp(t, truth.t, truth.flap_deg) + rng.normal(0.0, 0.02, t.size)
angle[rng.choice(t.size, 8, replace=False)] = np.nan  # the tracker lost the marker
measured = pd.DataFrame({"t_s": t + 0.3, "angle_deg": angle})

result = acmlab.fit(measured, ["actuator.passive_damping_grade"], progress=True, **run)
print(result)
got = result.values["actuator.passive_damping_grade"]
print(f"true {true:.1f}, fitted {got:.1f} ± {result.std['actuator.passive_damping_grade']:.1f} "
      f"({100 * (got / true - 1):+.2f} %); time shift {result.time_shift_s:.3f} s, "
      f"angle offset {result.angle_offset_deg:+.4f}°, RMS {result.rms_deg:.4f}°")
for w in result.warnings:
    print("warning:", w)
out = sys.argv[1] if len(sys.argv) > 1 else "calibrated.toml"
result.preset.save(out)
print(f"calibrated preset → {out}")
