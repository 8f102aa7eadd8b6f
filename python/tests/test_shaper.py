"""`acmlab.shaper` gives the closed forms and the CLI's impulses; `simulate(shaper=…)` shapes
the command as `simulate --shaper` does; bad input is an exception naming the argument."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import acmlab


def test_zvd_equals_its_closed_form():
    f, zeta = 0.65, 0.05
    s = acmlab.shaper("zvd", f, zeta)
    k = math.exp(-zeta * math.pi / math.sqrt(1 - zeta**2))
    td = 1 / (f * math.sqrt(1 - zeta**2))
    np.testing.assert_allclose(s.amplitudes, np.array([1, 2 * k, k * k]) / (1 + k) ** 2, rtol=1e-12)
    np.testing.assert_allclose(s.times, [0, td / 2, td], rtol=1e-12)
    assert s.duration == pytest.approx(td, rel=1e-12)
    assert s.residual(f) < 1e-12
    # ZVD is robust: 10 % off the mode it still leaves only a few percent.
    assert s.residual(1.1 * f) < 0.05
    assert acmlab.shaper("zv", f, zeta).residual(1.1 * f) > 0.1


def test_two_modes_are_convolved():
    s = acmlab.shaper("zv", [0.65, 3.0], [0.05, 0.02])
    assert len(s.times) == 4
    assert s.residual(0.65, 0.05) < 1e-12 and s.residual(3.0, 0.02) < 1e-12
    assert s.amplitudes.sum() == pytest.approx(1.0)


def test_the_shaper_command_prints_the_same_impulses(cli):
    out = cli("shaper", "ei", "--shaper-mode-hz", "0.7", "--shaper-zeta", "0.08").stdout
    rows = [line.split() for line in out.splitlines() if line.strip()[:1].isdigit()]
    times = [float(r[1]) for r in rows]
    s = acmlab.shaper("ei", 0.7, 0.08)
    np.testing.assert_allclose(s.times, times, atol=5e-10)


def test_simulate_shapes_a_move_and_reports_it():
    run = acmlab.simulate(
        waveform="step", step_from=350.0, voltage=400.0, shaper="zvd", duration=3.0
    )
    shaping = run.shaping
    assert shaping is not None
    assert shaping["command"]["kind"] == "zvd"
    assert shaping["clipped_steps"] == 0
    assert len(shaping["command"]["train"]["impulses"]) == 3
    # The run starts at rest at 350 V.
    assert run.series["voltage_v"][0] == pytest.approx(350 + 50 * shaping["applied"]["impulses"][0]["amplitude"])
    json.dumps(run.summary)
    assert acmlab.simulate(duration=1.0).shaping is None


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(shaper="zx"), "zx"),
        (dict(shaper="zvd", shaper_zeta=1.5), "shaper_zeta"),
        (dict(step_from=100.0), "step_from"),
        (dict(shaper="si", shaper_band=(0.8, 0.5)), "shaper_band"),
    ],
)
def test_bad_shaping_input_is_refused(kwargs, name):
    with pytest.raises(acmlab.PresetError, match=name):
        acmlab.simulate(duration=1.0, **kwargs)


def test_bad_shaper_arguments_are_refused():
    with pytest.raises(acmlab.PresetError, match="zeta"):
        acmlab.shaper("zvd", 0.65, 1.0)
    with pytest.raises(acmlab.PresetError, match="kind"):
        acmlab.shaper("zq", 0.65, 0.05)
    with pytest.raises(acmlab.PresetError, match="zeta"):
        acmlab.shaper("zv", [0.6, 3.0], [0.1, 0.2, 0.3])
