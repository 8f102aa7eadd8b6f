"""acmlab's FMU driven by FMPy (`acmlab fmu --out flap.fmu` writes it): a voltage ramp from the
importer against the preset's own burst run inside the FMU.

    python examples/python/fmu_fmpy.py flap.fmu fmu.png
"""
import sys

import matplotlib.pyplot as plt
import numpy as np
from fmpy import simulate_fmu

fmu, png = sys.argv[1], sys.argv[2]
t = np.arange(0.0, 12.005, 0.01)  # a ramp to 750 V and back, held over 10-ms steps
ramp = np.array(list(zip(t, np.interp(t, [0, 3, 6, 9], [0, 750, 750, 0]))), dtype=[("time", float), ("voltage", float)])
driven = simulate_fmu(fmu, stop_time=12.0, output_interval=0.01, input=ramp)
own = simulate_fmu(fmu, stop_time=12.0, output_interval=0.01, start_values={"internal_excitation": True})
plt.figure(figsize=(8, 3.6))
plt.plot(driven["time"], np.degrees(driven["flap_angle"]), label="a voltage ramp from FMPy")
plt.plot(own["time"], np.degrees(own["flap_angle"]), label="the preset's own 750-V, 2-Hz burst")
plt.xlabel("t, s"), plt.ylabel("flap angle, °"), plt.legend(), plt.tight_layout(), plt.savefig(png, dpi=110)
print(f"largest error estimate {np.degrees(driven['error_estimate']).max():.4f}° → {png}")
