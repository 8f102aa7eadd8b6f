"""Variance-based sensitivity: Sobol indices of any outputs in SALib's layout
(:func:`sobol_indices`) and of a study's table (:func:`study_indices`)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Sequence

import numpy as np

from . import _acmlab
from ._common import _frame

if TYPE_CHECKING:
    import pandas as _pandas  # type: ignore[import-untyped, unused-ignore]


def sobol_indices(
    y: Any,
    num_vars: int,
    *,
    second_order: bool = False,
    num_resamples: int = 100,
    conf_level: float = 0.95,
    seed: int = 1,
) -> dict[str, np.ndarray]:
    """Sobol indices of outputs ``y`` in SALib's Saltelli layout (``N·(D+2)`` values, or
    ``N·(2D+2)`` with ``second_order``) for ``num_vars`` = D inputs: ``S1``, ``ST`` (and
    ``S2``) with bootstrap half-widths ``S1_conf``, ``ST_conf`` (``S2_conf``) at ``conf_level``
    over ``num_resamples`` resamples drawn with ``seed`` — the keys and estimators of
    ``SALib.analyze.sobol.analyze``. A length that fits neither layout is refused."""
    values = np.asarray(y)
    if values.dtype.kind not in "fiu":
        raise TypeError(f"y: an array of numbers, not of dtype {values.dtype}")
    out = _acmlab.sobol_indices(
        [float(v) for v in values.ravel()], int(num_vars), bool(second_order),
        int(num_resamples), float(conf_level), int(seed),
    )
    return {k: (np.asarray(v, dtype=np.float64) if k != "N" else v) for k, v in out.items()}


#: The outputs :func:`study_indices` takes when none are named.
DEFAULT_OUTPUTS = ("mean_opening_deg", "amplitude_deg", "flap_mode_operating_hz")


def study_indices(
    table: Any,
    outputs: str | Sequence[str] | None = None,
    *,
    num_resamples: int = 100,
    conf_level: float = 0.95,
    seed: int = 1,
) -> "_pandas.DataFrame":
    """Sobol indices of a Saltelli study's ``outputs`` (column names, e.g. ``"amplitude_deg"``,
    ``"flap_mode_operating_hz"``) over its varied keys, from the DataFrame :func:`study`
    returned (``sample="saltelli:N"``) or one read from the CLI's table: one row per output
    and index (``S1``, ``ST``, ``S2`` per pair), each with its bootstrap ``half_width`` at
    ``conf_level`` from ``num_resamples`` resamples — the table ``acmlab study indices
    --out`` writes. A table that is not a whole Saltelli sample (a missing or invalid point,
    rows out of Saltelli's order, another design) is refused, naming the point."""
    import pandas as pd  # type: ignore[import-untyped, unused-ignore]

    if not isinstance(table, pd.DataFrame):
        raise TypeError(f"table: a study's pandas DataFrame, not {type(table).__name__}")
    if outputs is None:
        names = list(DEFAULT_OUTPUTS)
    elif isinstance(outputs, str):
        names = [outputs]
    else:
        names = [str(o) for o in outputs]
    header = [str(c) for c in table.columns]
    known = table.attrs.get("acmlab", {})
    keys = list(known.get("keys", []))
    if not keys:
        first_output = next((i for i, h in enumerate(header) if h in _acmlab.OUTPUTS), len(header))
        keys = header[1:first_output] if header and header[0] == "point" else []
    for name, value in (("num_resamples", num_resamples), ("seed", seed)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise TypeError(f"{name}: an int, not {type(value).__name__}")
    if not isinstance(conf_level, (int, float, np.floating)) or isinstance(conf_level, bool):
        raise TypeError(f"conf_level: a number, not {type(conf_level).__name__}")
    cells = table.astype(str).values.tolist()
    out = _acmlab.study_indices(
        header, cells, keys, names, known.get("design"), int(num_resamples), float(conf_level),
        int(seed),
    )
    return _frame(out)
