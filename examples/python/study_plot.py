#!/usr/bin/env python3
"""A design study into a DataFrame and a plot of it: how the mean opening and the forced
amplitude of the flap depend on the excitation frequency, for three counterweights.

    python examples/python/study_plot.py [study.png]

The same table as `acmlab study --vary excitation.frequency_hz=0.3:3:log:6
--vary flap.counterweight_mass_kg=0.04,0.048,0.056 --voltage 750 --cycles 5 --out s.csv`.
"""
import sys

import acmlab

frame = acmlab.study(
    {"excitation.frequency_hz": "0.3:3:log:6", "flap.counterweight_mass_kg": [0.04, 0.048, 0.056]},
    voltage=750,
    cycles=5,
    progress=True,
)
print(frame[["excitation.frequency_hz", "flap.counterweight_mass_kg", "mean_opening_deg",
             "amplitude_deg", "r_operating", "regime"]].to_string(index=False))

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("(pip install matplotlib for the plot)")
    sys.exit(0)

fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
for mass, group in frame.groupby("flap.counterweight_mass_kg"):
    label = f"counterweight {mass * 1e3:.0f} g"
    top.semilogx(group["excitation.frequency_hz"], group["mean_opening_deg"], "o-", label=label)
    bottom.semilogx(group["excitation.frequency_hz"], group["amplitude_deg"], "o-", label=label)
top.set_ylabel("mean opening, °")
bottom.set_ylabel("forced amplitude, °")
bottom.set_xlabel("excitation frequency, Hz")
top.legend()
top.set_title("750 V pulsating, 5 cycles")
out = sys.argv[1] if len(sys.argv) > 1 else "study.png"
fig.tight_layout()
fig.savefig(out, dpi=100)
print(f"plot → {out}")
