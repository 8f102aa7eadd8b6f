#!/usr/bin/env python3
"""The FMU through FMPy against the command line, in one run on this machine:

1. the 26-s experiment (750 V, 0.5 Hz × 10, the preset's own excitation inside the FMU) at a
   10-ms communication step, the whole `simulate_fmu` call, against `acmlab simulate` of the same
   run as a whole process at the same tolerance (target: ≤ 1.3 ×);
2. the overhead of one `DoStep`: the same run at the FMU's `time_step` of 1 ms, communicated at
   1 ms and at 10 ms — the difference over the extra steps.

    python benches/fmu_fmpy.py [--bin target/release/acmlab] [--reps 3]
"""
from __future__ import annotations

import argparse
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

from fmpy import simulate_fmu

REPO = Path(__file__).resolve().parents[1]
RUN = ["--set", "excitation.frequency_hz=0.5", "--set", "excitation.cycles=10", "--set",
       "excitation.voltage_amplitude_v=750"]


def best(reps: int, f) -> float:
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default=str(REPO / "target" / "release" / "acmlab"))
    ap.add_argument("--reps", type=int, default=3)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        fmu = str(Path(tmp) / "flap.fmu")
        subprocess.run([a.bin, "fmu", "--out", fmu, *RUN], check=True, stdout=subprocess.DEVNULL)
        stop = 26.0
        cli = best(a.reps, lambda: subprocess.run([a.bin, "simulate", *RUN, "--duration", str(stop)],
                                                  check=True, stdout=subprocess.DEVNULL))
        own = {"internal_excitation": True}
        fmpy_10 = best(a.reps, lambda: simulate_fmu(fmu, stop_time=stop, output_interval=0.01, start_values=own))
        print(f"26-s run: acmlab simulate (whole process) {cli:.3f} s, FMPy at 10 ms {fmpy_10:.3f} s: "
              f"{fmpy_10 / cli:.2f} × (target ≤ 1.3)")
        # The FMU's own time: one extracted, loaded instance, only the DoStep loop timed.
        import fmpy
        from fmpy import read_model_description
        from fmpy.fmi2 import FMU2Slave

        md = read_model_description(fmu)
        folder = fmpy.extract(fmu, unzipdir=str(Path(tmp) / "unzipped"))
        refs = {v.name: v.valueReference for v in md.modelVariables}

        def loop() -> None:
            s = FMU2Slave(guid=md.guid, unzipDirectory=folder,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
            s.instantiate()
            s.setupExperiment(startTime=0.0)
            s.setBoolean([refs["internal_excitation"]], [True])
            s.enterInitializationMode()
            s.exitInitializationMode()
            for k in range(int(round(stop / 0.01))):
                s.doStep(currentCommunicationPoint=round(0.01 * k, 9), communicationStepSize=0.01)
            s.terminate()
            s.freeInstance()

        inside = best(a.reps, loop)
        print(f"the same run in one loaded instance (instantiate, initialise, 2600 DoSteps): {inside:.3f} s, "
              f"{inside / cli:.2f} × acmlab simulate")
        fine = dict(own, time_step=0.001)
        at_1 = best(a.reps, lambda: simulate_fmu(fmu, stop_time=stop, output_interval=0.001, start_values=fine))
        at_10 = best(a.reps, lambda: simulate_fmu(fmu, stop_time=stop, output_interval=0.01, start_values=fine))
        extra = stop / 0.001 - stop / 0.01
        print(f"the run at 1 ms: communicated at 1 ms {at_1:.3f} s, at 10 ms {at_10:.3f} s: "
              f"{(at_1 - at_10) / extra * 1e6:.1f} µs per DoStep (FMPy's Python loop included)")


if __name__ == "__main__":
    main()
