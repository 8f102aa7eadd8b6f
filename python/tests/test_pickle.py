"""Presets and runs pickle, so they cross a process pool."""

from __future__ import annotations

import copy
import multiprocessing
import pickle
from concurrent.futures import ProcessPoolExecutor

import numpy as np

import acmlab


def short(mass: float) -> acmlab.Preset:
    p = acmlab.Preset()
    p.update({"excitation.frequency_hz": 2.0, "excitation.cycles": 1, "flap.counterweight_mass_kg": mass})
    p["simulation.time_step_s"] = 0.004
    return p


def test_a_preset_round_trips_through_pickle_and_copy():
    p = short(0.05)
    back = pickle.loads(pickle.dumps(p))
    assert back == p and back is not p
    assert back["flap.counterweight_mass_kg"] == 0.05
    c = copy.deepcopy(p)
    c["flap.counterweight_mass_kg"] = 0.06
    assert p["flap.counterweight_mass_kg"] == 0.05 and c != p
    assert acmlab.Preset.from_toml(p.to_toml()) == p


def test_simulate_maps_over_a_process_pool():
    presets = [short(0.04), short(0.056)]
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=2, mp_context=ctx) as pool:
        runs = list(pool.map(acmlab.simulate, presets))
    here = [acmlab.simulate(p) for p in presets]
    for a, b in zip(runs, here):
        np.testing.assert_array_equal(a.flap_deg, b.flap_deg)
        assert a.summary["summary_deg"] == b.summary["summary_deg"]
    assert runs[0].summary["summary_deg"] != runs[1].summary["summary_deg"]
    assert pickle.loads(pickle.dumps(runs[0])).regime == runs[0].regime
