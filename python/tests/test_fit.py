"""`acmlab.fit` recovers a key from a measurement made with the package itself."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

import acmlab

RUN = dict(frequency=1.0, cycles=2, voltage=750.0, dt=0.004)


@pytest.fixture(scope="module")
def synthetic():
    """The flap curve of a mechanism 30 % more damped than the default, every 10 ms."""
    true = acmlab.Preset()["actuator.passive_damping_grade"] * 1.3
    run = acmlab.simulate(duration=5.0, set={"actuator.passive_damping_grade": true}, **RUN)
    every = slice(None, None, 5)
    return true, run.t[every], run.flap_deg[every]


def test_fit_recovers_the_damping_grade(synthetic):
    true, t, angle = synthetic
    result = acmlab.fit((t, angle), ["actuator.passive_damping_grade"], **RUN)
    got = result.values["actuator.passive_damping_grade"]
    assert abs(got / true - 1) < 0.01, (got, true)
    assert result.converged, result.warnings
    assert result.rms_deg < 0.01
    assert abs(result.time_shift_s) < 0.01 and abs(result.angle_offset_deg) < 0.01
    assert result.preset["actuator.passive_damping_grade"] == got
    assert "actuator.passive_damping_grade" in result.correlation.index
    assert result.std["actuator.passive_damping_grade"] > 0


def test_fit_takes_a_dataframe_and_a_file(synthetic, tmp_path):
    true, t, angle = synthetic
    frame = pd.DataFrame({"t_s": t, "angle_deg": angle})
    from_frame = acmlab.fit(frame, ["actuator.passive_damping_grade"], time_shift=0.0, **RUN)
    path = tmp_path / "m.csv"
    frame.to_csv(path, index=False)
    from_file = acmlab.fit(path, ["actuator.passive_damping_grade"], time_shift=0.0, **RUN)
    a = from_frame.values["actuator.passive_damping_grade"]
    b = from_file.values["actuator.passive_damping_grade"]
    assert abs(a / true - 1) < 0.01 and abs(b / a - 1) < 1e-6
    assert from_frame.time_shift_s == 0.0
    assert np.isfinite(from_file.rms_deg)


def test_fit_ranks_the_damping_law_a_recording_was_made_with():
    """A Rayleigh recording (α = 2 1/s, β = 0.03 s) with 0.15° of noise: ``damping_model=
    "auto"`` ranks Rayleigh first by BIC and recovers α, β within two deviations."""
    run_args = dict(frequency=0.5, cycles=2, voltage=750.0, dt=0.002)
    law = {
        "damping.model": "rayleigh",
        "damping.rayleigh_mass_per_s": 2.0,
        "damping.rayleigh_stiffness_s": 0.03,
    }
    run = acmlab.simulate(duration=7.0, set=law, **run_args)
    every = slice(None, None, 10)
    t, angle = run.t[every], run.flap_deg[every]
    angle = angle + np.random.default_rng(5).normal(0.0, 0.15, len(angle))
    result = acmlab.fit((t, angle), damping_model="auto", **run_args)
    ranking = result.damping_models
    assert ranking is not None and ranking[0]["model"] == "rayleigh", ranking
    assert [r["delta_bic"] for r in ranking][0] == 0.0
    assert all(r["delta_bic"] > 10 for r in ranking[1:]), ranking
    assert result.preset["damping.model"] == "rayleigh"
    for key, truth in [("damping.rayleigh_mass_per_s", 2.0), ("damping.rayleigh_stiffness_s", 0.03)]:
        assert abs(result.values[key] - truth) <= 2 * result.std[key], (key, result.values[key])
    with pytest.raises(acmlab.SpecError, match="damping_model"):
        acmlab.fit((t, angle), damping_model="hysteretic", **run_args)
