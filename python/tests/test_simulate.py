"""`acmlab.simulate` gives the CLI's numbers: its summary is `simulate --json`'s, its series
`simulate --csv`'s, bit for bit."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd

import acmlab
from conftest import read_csv

# Timings differ run to run; everything else must not.
TIMINGS = {"wall_time_s", "real_time_factor"}


def test_simulate_equals_the_cli_bit_for_bit(cli, tmp_path):
    args = dict(frequency=2.0, cycles=3, voltage=600.0, duration=4.0)
    run = acmlab.simulate(**args)
    cli(
        "simulate", "--frequency", "2", "--cycles", "3", "--voltage", "600", "--duration", "4",
        "--json", str(tmp_path / "s.json"), "--csv", str(tmp_path / "s.csv"),
    )
    summary = json.loads((tmp_path / "s.json").read_text())
    for key in TIMINGS:
        summary.pop(key)
        run.summary.pop(key)
    assert run.summary == summary
    table = read_csv(tmp_path / "s.csv")
    assert list(table.columns) == run.columns == list(run.series)
    for name in table.columns:
        assert run.series[name].dtype == np.float64
        np.testing.assert_array_equal(run.series[name], table[name].to_numpy(), err_msg=name)
    assert run.t is run.series["t_s"]


def test_the_run_says_its_regime_and_error(cli):
    run = acmlab.simulate(frequency=2.0, cycles=3, voltage=600.0, duration=4.0)
    done = cli("simulate", "--frequency", "2", "--cycles", "3", "--voltage", "600", "--duration", "4")
    printed = next(l for l in done.stdout.splitlines() if l.startswith("regime: "))
    assert printed == "regime: " + run.regime
    assert run.summary["error_estimate_rms_deg"] > 0
    # The cost model's first step on this 2-Hz run is 2 ms, plain, with its own measured rate.
    assert not run.summary["extrapolated"]
    assert run.summary["time_step_s"] == 0.002
    assert 2.0 <= run.summary["error_estimate_rate_per_halving"] <= 4.0
    assert "per halving" in run._repr_html_()
    assert run.summary["tolerance_deg"] == 0.01
    frame = run.to_pandas()
    assert frame.index.name == "t_s" and "flap_deg" in frame.columns
    assert "<table>" in run._repr_html_() and "regime" in run._repr_html_()


def test_a_preset_and_set_change_the_run():
    p = acmlab.Preset()
    p["flap.counterweight_mass_kg"] = 0.06
    heavy = acmlab.simulate(p, frequency=1.0, cycles=2, duration=3.0, dt=0.004)
    same = acmlab.simulate(
        frequency=1.0, cycles=2, duration=3.0, dt=0.004, set={"flap.counterweight_mass_kg": 0.06}
    )
    texts = acmlab.simulate(
        frequency=1.0, cycles=2, duration=3.0, dt=0.004, set=["flap.counterweight_mass_kg=0.06"]
    )
    default = acmlab.simulate(frequency=1.0, cycles=2, duration=3.0, dt=0.004)
    np.testing.assert_array_equal(heavy.flap_deg, same.flap_deg)
    np.testing.assert_array_equal(heavy.flap_deg, texts.flap_deg)
    assert not np.array_equal(heavy.flap_deg, default.flap_deg)
    assert heavy.summary["time_step_s"] == 0.004
