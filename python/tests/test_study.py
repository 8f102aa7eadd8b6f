"""`acmlab.study` and `acmlab.sweep` give the CLI's tables: the same columns and values."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd

import acmlab
from conftest import read_csv

VARY = {"excitation.frequency_hz": "0.5:2:log:2", "flap.counterweight_mass_kg": [0.04, 0.056]}
BASE = dict(cycles=2, voltage=600.0, duration=3.0)
CLI_BASE = ["--cycles", "2", "--voltage", "600", "--duration", "3"]
CLI_VARY = ["--vary", "excitation.frequency_hz=0.5:2:log:2", "--vary", "flap.counterweight_mass_kg=0.04,0.056"]


def _same(frame: pd.DataFrame, cli_csv) -> None:
    expected = read_csv(cli_csv)
    assert list(frame.columns) == list(expected.columns)
    pd.testing.assert_frame_equal(
        frame.drop(columns="wall_time_s"), expected.drop(columns="wall_time_s"), check_exact=True
    )


def test_study_equals_the_cli_csv(cli, tmp_path):
    frame = acmlab.study(VARY, **BASE)
    cli("study", *CLI_VARY, *CLI_BASE, "--out", str(tmp_path / "cli.csv"))
    _same(frame, tmp_path / "cli.csv")
    assert (frame["status"] == "ok").all() and len(frame) == 4


def test_study_out_writes_the_cli_files(cli, tmp_path):
    acmlab.study(VARY, out=tmp_path / "py.csv", **BASE)
    cli("study", *CLI_VARY, *CLI_BASE, "--out", str(tmp_path / "cli.csv"))
    _same(read_csv(tmp_path / "py.csv"), tmp_path / "cli.csv")
    py = json.loads((tmp_path / "py.csv.manifest.json").read_text())
    ref = json.loads((tmp_path / "cli.csv.manifest.json").read_text())
    assert py["spec_hash"] == ref["spec_hash"]
    assert py["outcomes"] == ref["outcomes"] == {"ok": 4, "invalid": 0, "failed": 0}


def test_sampled_and_morris_designs(cli, tmp_path):
    frame = acmlab.study(
        {"excitation.frequency_hz": "0.5:2", "flap.counterweight_mass_kg": "0.04:0.056"},
        sample="lhs:3", seed=7, **BASE,
    )
    cli(
        "study", "--vary", "excitation.frequency_hz=0.5:2", "--vary",
        "flap.counterweight_mass_kg=0.04:0.056", "--sample", "lhs:3", "--seed", "7", *CLI_BASE,
        "--out", str(tmp_path / "lhs.csv"),
    )
    _same(frame, tmp_path / "lhs.csv")


def test_sweep_equals_the_cli_csv(cli, tmp_path):
    frame = acmlab.sweep(start=0.5, stop=3.0, points=3, cycles=3, decay=1.0)
    cli("sweep", "--from", "0.5", "--to", "3", "--points", "3", "--cycles", "3", "--decay", "1",
        "--csv", str(tmp_path / "sweep.csv"))
    expected = read_csv(tmp_path / "sweep.csv")
    pd.testing.assert_frame_equal(frame, expected, check_exact=True)
    assert np.isfinite(frame["amplitude_deg"]).all()
