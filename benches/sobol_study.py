#!/usr/bin/env python3
"""The Sobol study of the demonstrator at scale, in one run on this machine: five parameters —
the passive layer's modulus E_p, its damping grade, the counterweight, d33 and the voltage —
on the flap amplitude and the operating-point flap mode, Saltelli's sample at N base points
(N·7 runs; N = 1024: 7168), run

1. by the command line, ``acmlab study --jobs 2`` (the whole process);
2. through a 2-worker dask ``LocalCluster`` (``acmlab.study(executor=client)``, chunks of 16);
3. (``--slurm``) as the shipped ``examples/study_slurm.sbatch`` job array of two one-CPU
   tasks on a Slurm that is up (``eval "$(bash benches/slurm_up.sh /tmp/slurm)"`` starts a
   one-node one as root), its parts merged.

It prints each wall time, the dask / ``--jobs 2`` ratio (target ≤ 1.15) and the indices with
their 95 % half-widths (from the CLI's table; the other ways' rows are checked equal to it).

    python benches/sobol_study.py [--n 1024] [--bin target/release/acmlab] [--slurm]

Run it with the package and the binary of the same profile (release for figures to quote);
targets: the N = 1024 study ≤ 5 min on 2 cores at the default tolerance.
"""
from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

import acmlab

REPO = Path(__file__).resolve().parents[1]

#: The five parameters and their ranges (± about 15 % around the demonstrator's values; the
#: voltage over the MFC's useful positive range).
VARY = {
    "actuator.passive_youngs_modulus_pa": "42e9:58e9",
    "actuator.passive_damping_grade": "22000:32000",
    "flap.counterweight_mass_kg": "0.044:0.052",
    "actuator.d33_m_per_v": "3.9e-10:5.3e-10",
    "excitation.voltage_amplitude_v": "500:1000",
}
OUTPUTS = ["amplitude_deg", "flap_mode_operating_hz"]


def cli_study(binary: str, n: int, out: Path) -> float:
    args = [binary, "study", "--sample", f"saltelli:{n}", "--jobs", "2", "--out", str(out)]
    for key, levels in VARY.items():
        args += ["--vary", f"{key}={levels}"]
    started = time.monotonic()
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
    return time.monotonic() - started


def dask_study(n: int, parts: Path) -> tuple[float, pd.DataFrame]:
    from distributed import Client, LocalCluster

    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, Client(cluster) as client:
        client.run(lambda: None)  # the workers are up before the clock starts
        started = time.monotonic()
        frame = acmlab.study(VARY, sample=f"saltelli:{n}", executor=client, parts=parts)
        return time.monotonic() - started, frame


def slurm_study(binary: str, n: int, folder: Path) -> float:
    folder.mkdir(parents=True, exist_ok=True)
    vary = " ".join(f"{k}={v}" for k, v in VARY.items())
    env = dict(os.environ, ACMLAB=binary, VARY=vary, BASE=f"--sample saltelli:{n}")
    started = time.monotonic()
    subprocess.run(
        # --chdir: sbatch takes the working folder from $PWD, not from its own cwd.
        ["sbatch", "--parsable", "--wait", "--array=1-2", "--cpus-per-task=1", "--chdir", str(folder),
         str(REPO / "examples" / "study_slurm.sbatch")],
        cwd=folder, env=env, check=True, capture_output=True, text=True,
    )
    parts = sorted(str(p) for p in folder.glob("study-part-*.csv"))
    subprocess.run([binary, "study", "merge", *parts, "--out", str(folder / "merged.csv")], check=True,
                   stdout=subprocess.DEVNULL)
    return time.monotonic() - started


def without_wall_time(frame: pd.DataFrame) -> pd.DataFrame:
    return frame.drop(columns=["wall_time_s"]).sort_values("point").reset_index(drop=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=1024, help="Saltelli's N (a power of two)")
    ap.add_argument("--bin", default=str(REPO / "target" / "release" / "acmlab"))
    ap.add_argument("--slurm", action="store_true", help="also as the Slurm example (a running Slurm)")
    ap.add_argument("--no-dask", action="store_true", help="leave out the dask LocalCluster")
    args = ap.parse_args()
    runs = args.n * (len(VARY) + 2)
    print(f"Sobol study: {len(VARY)} parameters, N = {args.n}: {runs} runs, 2 cores")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        table = folder / "cli.csv"
        wall = cli_study(args.bin, args.n, table)
        print(f"acmlab study --jobs 2: {wall:.1f} s ({wall / runs * 1000:.1f} ms a run)")
        reference = without_wall_time(pd.read_csv(table))
        if not args.no_dask:
            dask_wall, frame = dask_study(args.n, folder / "dask-parts")
            same = without_wall_time(frame).equals(reference)
            print(f"dask LocalCluster, 2 workers: {dask_wall:.1f} s, {dask_wall / wall:.3f} × --jobs 2 "
                  f"(target ≤ 1.15); rows equal to the CLI's: {same}")
        if args.slurm:
            if shutil.which("sbatch") is None:
                sys.exit("--slurm: no sbatch on PATH")
            slurm_wall = slurm_study(args.bin, args.n, folder / "slurm")
            merged = without_wall_time(pd.read_csv(folder / "slurm" / "merged.csv"))
            print(f"Slurm example, 2 one-CPU array tasks: {slurm_wall:.1f} s, {slurm_wall / wall:.3f} × "
                  f"--jobs 2; merged rows equal to the CLI's: {merged.equals(reference)}")
        indices = acmlab.study_indices(pd.read_csv(table), OUTPUTS)
        print("indices (95 % half-widths, 100 bootstrap resamples):")
        wide = indices.pivot_table(index=["output", "key"], columns="index", values=["value", "half_width"])
        for (output, key), row in wide.iterrows():
            print(f"  {output:<24} {key:<38} S1 {row[('value', 'S1')]:7.3f} ± {row[('half_width', 'S1')]:.3f}"
                  f"   ST {row[('value', 'ST')]:7.3f} ± {row[('half_width', 'ST')]:.3f}")


if __name__ == "__main__":
    main()
