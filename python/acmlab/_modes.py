"""The linearised modes: :func:`modes`."""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

import numpy as np

from . import _acmlab
from ._acmlab import Preset
from ._common import _base


@dataclass
class Mode:
    """One mode of the linearised mechanism (the fields of ``acmlab modes --json``)."""

    natural_frequency_hz: float
    damped_frequency_hz: float
    damping_ratio: float
    flap_participation: float
    undamped_frequency_hz: float | None = None
    damping_estimated: bool | None = None
    shape_rad: np.ndarray | None = None


class Modes(list):  # type: ignore[type-arg]
    """The modes from the lowest up, with the operating point they belong to."""

    cells: str
    held_voltage_v: float
    equilibrium_flap_deg: float
    flap_mode: Mode
    flap_mode_index: int | None
    coordinates: list[str]
    static_gain_deg_per_v: float | None
    report: dict[str, Any]


def _mode(d: Mapping[str, Any]) -> Mode:
    shape = d.get("shape_rad")
    return Mode(
        natural_frequency_hz=d["natural_frequency_hz"],
        damped_frequency_hz=d["damped_frequency_hz"],
        damping_ratio=d["damping_ratio"],
        flap_participation=d.get("flap_participation", 1.0),
        undamped_frequency_hz=d.get("undamped_frequency_hz"),
        damping_estimated=d.get("damping_estimated"),
        shape_rad=None if shape is None else np.asarray(shape, dtype=np.float64),
    )


def modes(
    preset: Preset | None = None,
    held_voltage: float | None = None,
    *,
    cells: str | None = None,
    set: Mapping[str, Any] | Sequence[str] | None = None,
) -> Modes:
    """The modes at an operating point (``acmlab modes``): the mechanism linearised about
    its equilibrium with ``held_voltage`` V on both MFCs (default 0, the start); the full
    cell's flap mode identified from a free decay."""
    report = json.loads(_acmlab.modes(preset, held_voltage, _base(cells=cells, set=set)))
    out = Modes(_mode(m) for m in report["modes"])
    out.cells = report["cells"]
    out.held_voltage_v = report["held_voltage_v"]
    out.equilibrium_flap_deg = report["equilibrium_flap_deg"]
    out.flap_mode = _mode(report["flap_mode"])
    out.flap_mode_index = report.get("flap_mode_index")
    out.coordinates = list(report.get("coordinates", []))
    out.static_gain_deg_per_v = report.get("static_gain_deg_per_v")
    out.report = report
    return out
