"""`acmlab.sobol_indices` against SALib 1.x (a test dependency) on the Ishigami function:
the same indices on the same samples to 1e-9, the bootstrap half-widths within 10 % (the two
draw their resamples differently), and the exact indices within 0.03 at N = 1024."""

from __future__ import annotations

import numpy as np
import pytest

import acmlab
from SALib.analyze import sobol as sobol_analyze  # type: ignore[import-untyped]
from SALib.sample import sobol as sobol_sample  # type: ignore[import-untyped]

PROBLEM = {"num_vars": 3, "names": ["x1", "x2", "x3"], "bounds": [[-np.pi, np.pi]] * 3}
EXACT_S1 = np.array([0.3139, 0.4424, 0.0])
EXACT_ST = np.array([0.5576, 0.4424, 0.2437])


def ishigami(x: np.ndarray) -> np.ndarray:
    return np.sin(x[:, 0]) + 7 * np.sin(x[:, 1]) ** 2 + 0.1 * x[:, 2] ** 4 * np.sin(x[:, 0])


@pytest.mark.parametrize("second_order", [False, True])
def test_the_indices_are_salibs_on_the_same_samples(second_order):
    x = sobol_sample.sample(PROBLEM, 1024, calc_second_order=second_order, seed=3)
    y = ishigami(x)
    ours = acmlab.sobol_indices(y, 3, second_order=second_order, num_resamples=1000)
    theirs = sobol_analyze.analyze(
        PROBLEM, y, calc_second_order=second_order, num_resamples=1000, seed=5
    )
    for key in ["S1", "ST"] + (["S2"] if second_order else []):
        a, b = np.asarray(ours[key]), np.asarray(theirs[key])
        mask = np.isfinite(b)
        np.testing.assert_allclose(a[mask], b[mask], rtol=0, atol=1e-9, err_msg=key)
    for key in ["S1_conf", "ST_conf"]:
        np.testing.assert_allclose(ours[key], theirs[key], rtol=0.10, err_msg=key)
    assert np.all(np.abs(ours["S1"] - EXACT_S1) < 0.03)
    assert np.all(np.abs(ours["ST"] - EXACT_ST) < 0.03)


def test_a_length_that_fits_no_layout_is_refused():
    with pytest.raises(acmlab.SpecError, match="fit no Saltelli sample"):
        acmlab.sobol_indices(np.ones(1023), 3)
    with pytest.raises(TypeError, match="dtype"):
        acmlab.sobol_indices(np.array(["a"] * 10), 3)
