"""The flap loop linearised by acmlab against python-control 0.10.2 (a test dependency) on the
same plant: acmlab's margins, overshoot and 2 % settling time within 1 %, and the
integral-only gain limit k_i·K_s < 2ζω_n just below (stable) and just above (unstable) in both."""

from __future__ import annotations

import json

import numpy as np
import pytest

import control  # type: ignore[import-untyped]


def analysis(cli, tmp_path, *args: str) -> dict:
    out = tmp_path / "loop.json"
    cli("tune", *args, "--json", str(out))
    return json.loads(out.read_text())


def plant_and_controller(d: dict):
    a = np.array(d["plant_a"])
    b = np.array(d["plant_b"]).reshape(-1, 1)
    c = np.array(d["plant_c"]).reshape(1, -1)
    plant = control.ss(a, b, c, 0)
    g = d["gains"]
    tf = 1 / (2 * np.pi * g["derivative_filter_hz"])
    s = control.tf("s")
    pid = g["kp"] + g["ki"] / s + g["kd"] * s / (1 + s * tf)
    return plant, pid


def test_the_tuned_pid_has_python_controls_overshoot_settling_and_phase_margin(cli, tmp_path):
    d = analysis(cli, tmp_path)
    plant, pid = plant_and_controller(d)
    loop = control.series(pid, plant)
    gm, pm, _, _, wgc, _ = control.stability_margins(loop)
    m = d["margins_no_delay"]
    assert m["phase_margin_deg"] == pytest.approx(pm, rel=0.01)
    assert m["gain_crossover_hz"] == pytest.approx(wgc / (2 * np.pi), rel=0.01)
    closed = control.feedback(loop, 1)
    info = control.step_info(closed, T=np.arange(0, 20, 1e-3), SettlingTimeThreshold=0.02)
    s = d["step_info_no_delay"]
    assert s["overshoot_pct"] == pytest.approx(info["Overshoot"], rel=0.01)
    assert s["settling_time_s"] == pytest.approx(info["SettlingTime"], rel=0.01)
    # With the sensor's delay the tuning meets its 60°.
    assert d["with_delay"]["margins"]["phase_margin_deg"] == pytest.approx(60.0, abs=0.05)


def test_an_integral_loop_has_python_controls_gain_margin(cli, tmp_path):
    d = analysis(cli, tmp_path, "--keep-gains", "--kp", "0", "--ki", "20", "--kd", "0")
    plant, pid = plant_and_controller(d)
    gm, pm, _, wpc, wgc, _ = control.stability_margins(control.series(pid, plant))
    m = d["margins_no_delay"]
    assert m["gain_margin"] == pytest.approx(gm, rel=0.01)
    assert m["phase_margin_deg"] == pytest.approx(pm, rel=0.01)
    assert m["phase_crossover_hz"] == pytest.approx(wpc / (2 * np.pi), rel=0.01)


@pytest.mark.parametrize("factor, stable", [(0.95, True), (1.05, False)])
def test_the_integral_only_gain_limit_holds_in_both(cli, tmp_path, factor, stable):
    limit = analysis(cli, tmp_path, "--keep-gains")["integral_gain_limit"]
    ki = factor * limit
    d = analysis(cli, tmp_path, "--keep-gains", "--kp", "0", "--ki", repr(ki), "--kd", "0")
    assert d["stable_no_delay"] is stable
    plant, pid = plant_and_controller(d)
    poles = control.poles(control.feedback(control.series(pid, plant), 1))
    assert bool(np.all(poles.real < 0)) is stable


def test_simulate_closes_the_loop_from_python():
    import acmlab

    run = acmlab.simulate(control="feedback", setpoint="step", swing=5.0, duration=4.0)
    c = run.control
    assert c is not None and c["mode"] == "feedback"
    assert c["tracking"]["overshoot_pct"] is not None
    assert run.phase_margin_deg == pytest.approx(c["linear"]["margins"]["phase_margin_deg"])
    assert c["linear"]["stable"] is True
    with pytest.raises(acmlab.PresetError, match="kp"):
        acmlab.simulate(control="feedback", kp=float("nan"), duration=1.0)
    assert acmlab.simulate(duration=1.0).control is None
