#!/usr/bin/env python3
"""The Python package against the command line, in one run on this machine:

1. overhead: `acmlab.simulate(...)` against `acmlab simulate ... --json` (the whole process)
   for the same run, alternated, median of N pairs (target: ≤ 5 % more);
2. the GIL and the cores: two threads simulating at once against the same two runs one after
   the other, at the defaults and without the estimate (target on 2 cores: ≥ 1.6× faster);
   two threads each running a study on an executor of its own against one after the other
   (target: ≤ 0.6 × the time);
3. Ctrl-C: seconds from SIGINT to the KeyboardInterrupt for a simulate, a study, a fit and a sweep,
   each in its own process (target: ≤ 0.5 s).

    python benches/python_overhead.py [--pairs 5] [--bin target/release/acmlab]

Run it with the package and the binary of the same profile (release for figures to quote).
"""
from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import acmlab

RUN = dict(frequency=0.5, cycles=10, voltage=750.0)
CLI_RUN = ["--frequency", "0.5", "--cycles", "10", "--voltage", "750"]

INTERRUPTED = r'''
import os, signal, sys, threading, time
import numpy as np
import acmlab
kind = sys.argv[1]
def later():
    time.sleep(1.5)
    global sent
    sent = time.monotonic()
    os.kill(os.getpid(), signal.SIGINT)
threading.Thread(target=later, daemon=True).start()
try:
    if kind == "simulate":
        acmlab.simulate(frequency=0.5, cycles=200, voltage=750.0)
    elif kind == "study":
        acmlab.study({"excitation.frequency_hz": "0.3:3:log:40"}, cycles=10, out=sys.argv[2])
    elif kind == "sweep":
        acmlab.sweep(start=0.1, stop=20, points=200, cycles=10)
    else:
        t = np.linspace(0, 20, 2001)
        y = np.sin(t)
        acmlab.fit((t, y), ["actuator.passive_damping_grade", "actuator.d33_m_per_v"], frequency=0.5, cycles=10, starts=20)
    print("finished before the interrupt")
except KeyboardInterrupt:
    print(f"{time.monotonic() - sent:.3f}")
'''


def overhead(binary: str, pairs: int) -> None:
    python, cli = [], []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "s.json")
        acmlab.simulate(**RUN)  # warm caches
        for _ in range(pairs):
            t0 = time.perf_counter()
            acmlab.simulate(**RUN)
            python.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            subprocess.run([binary, "simulate", *CLI_RUN, "--json", out], check=True, capture_output=True)
            cli.append(time.perf_counter() - t0)
    p, c = statistics.median(python), statistics.median(cli)
    print(f"simulate 0.5 Hz × 10 (26 s simulated): Python {p:.3f} s, CLI process {c:.3f} s "
          f"(median of {pairs}): Python/CLI = {p / c:.3f} ({100 * (p / c - 1):+.1f} %; target ≤ +5 %)")


def threads(reps: int = 3) -> None:
    # Two runs one after the other against the same two on two threads at once, twice: at the
    # defaults (the tolerance and the error estimate: a lone run steps its companions on the
    # other core, two runs at once share the process's two cores, src/run/cores.rs), and one
    # thread each (no estimate).
    for label, kwargs in [
        ("at the defaults (tolerance 0.01°, estimate)", {}),
        ("no estimate, dt = 2 ms", {"estimate": False, "dt": 0.002}),
    ]:
        def one() -> None:
            acmlab.simulate(frequency=0.5, cycles=30, voltage=750.0, **kwargs)

        one()  # warm-up
        ratios = []
        for _ in range(reps):
            t0 = time.perf_counter()
            one()
            one()
            serial = time.perf_counter() - t0
            workers = [threading.Thread(target=one) for _ in range(2)]
            t0 = time.perf_counter()
            for w in workers:
                w.start()
            for w in workers:
                w.join()
            parallel = time.perf_counter() - t0
            ratios.append((serial / parallel, serial, parallel))
        ratio, serial, parallel = statistics.median(ratios)
        print(f"two runs (0.5 Hz × 30, {label}) one after the other {serial:.3f} s, on two "
              f"threads at once {parallel:.3f} s: {ratio:.2f}× (median of {reps}; target ≥ 1.6× "
              f"on 2 cores; {os.cpu_count()} CPUs here)")


def study_threads(reps: int = 3) -> None:
    # Two studies, each on a one-thread pool of its own (chunks run at one thread, the GIL
    # released), one after the other against both at once from two Python threads.
    from concurrent.futures import ThreadPoolExecutor

    vary = {"flap.counterweight_mass_kg": "0.044:0.052", "excitation.voltage_amplitude_v": "500:900"}

    def one() -> None:
        with ThreadPoolExecutor(1) as pool:
            acmlab.study(vary, sample="saltelli:8", executor=pool, chunk_size=4)

    one()  # warm-up
    shares = []
    for _ in range(reps):
        t0 = time.perf_counter()
        one()
        one()
        serial = time.perf_counter() - t0
        workers = [threading.Thread(target=one) for _ in range(2)]
        t0 = time.perf_counter()
        for w in workers:
            w.start()
        for w in workers:
            w.join()
        parallel = time.perf_counter() - t0
        shares.append((parallel / serial, serial, parallel))
    share, serial, parallel = statistics.median(shares)
    print(f"two 32-run studies (executor= a one-thread pool each) one after the other {serial:.3f} s, "
          f"from two threads at once {parallel:.3f} s: {share:.2f} × (median of {reps}; target ≤ 0.6)")


def interrupts() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        for kind in ["simulate", "study", "fit", "sweep"]:
            done = subprocess.run(
                [sys.executable, "-c", INTERRUPTED, kind, str(Path(tmp) / f"{kind}.csv")],
                capture_output=True, text=True,
            )
            line = done.stdout.strip().splitlines()[-1] if done.stdout.strip() else done.stderr.strip()[-200:]
            print(f"Ctrl-C during a {kind}: KeyboardInterrupt {line} s after SIGINT (target ≤ 0.5 s)")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--pairs", type=int, default=5)
    ap.add_argument("--bin", default=os.environ.get("ACMLAB_BIN", "target/release/acmlab"))
    a = ap.parse_args()
    print(f"acmlab {acmlab.__version__}, binary {a.bin}")
    overhead(a.bin, a.pairs)
    threads()
    study_threads()
    interrupts()


if __name__ == "__main__":
    main()
