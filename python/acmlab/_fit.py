"""Calibration: :func:`fit` and its :class:`FitResult`."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Iterable, Mapping, Sequence

import numpy as np

from . import _acmlab
from ._acmlab import Preset
from ._errors import MeasurementError
from ._common import Progress, _progress, _base

if TYPE_CHECKING:
    import pandas as _pandas  # type: ignore[import-untyped, unused-ignore]


@dataclass
class FitResult:
    """A calibration (``acmlab fit``): the fitted keys with their standard deviations, the
    nuisances (time shift, angle offset), the fit's quality and the calibrated preset.
    ``report`` is what ``acmlab fit --json`` writes."""

    report: dict[str, Any]
    preset: Preset
    #: With ``damping_model``: each law fitted, best first by BIC (``model``, ``aic``,
    #: ``delta_aic``, ``bic``, ``delta_bic``, ``n``, ``k``, ``report``).
    damping_models: list[dict[str, Any]] | None = None

    @property
    def values(self) -> dict[str, float]:
        """Fitted value of each free key (SI, the key's unit)."""
        return {k: v["value"] for k, v in self.report["parameters"].items()}

    @property
    def start(self) -> dict[str, float]:
        """Start value of each free key."""
        return {k: v["start"] for k, v in self.report["parameters"].items()}

    @property
    def std(self) -> dict[str, float]:
        """Standard deviation of each free key (inf where the data cannot tell it)."""
        return {
            k: (float("inf") if v["std"] is None else v["std"])
            for k, v in self.report["parameters"].items()
        }

    @property
    def correlation(self) -> "_pandas.DataFrame":
        """Correlation of the estimated parameters (keys and nuisances)."""
        import pandas as pd  # type: ignore[import-untyped, unused-ignore]

        names = self.report["estimated"]
        return pd.DataFrame(self.report["correlation"], index=names, columns=names)

    @property
    def time_shift_s(self) -> float:
        """Recording time at which the burst starts, s."""
        return float(self.report["time_shift_s"])

    @property
    def angle_offset_deg(self) -> float:
        """The tracker's zero error (measured − model), °."""
        return float(self.report["angle_offset_deg"])

    @property
    def rms_deg(self) -> float:
        """RMS residual, °."""
        return float(self.report["rms_deg"])

    @property
    def converged(self) -> bool:
        """Whether the solver converged within its budget."""
        return bool(self.report["converged"])

    @property
    def warnings(self) -> list[str]:
        """What the fit warns about (not converged, a key not identifiable, …)."""
        return list(self.report["warnings"])

    def __repr__(self) -> str:
        keys = ", ".join(f"{k} = {v:.5g} ± {self.std[k]:.2g}" for k, v in self.values.items())
        return f"FitResult({keys}; RMS {self.rms_deg:.4f}°, converged {self.converged})"


def _measured(measured: Any) -> Any:
    """A path, a DataFrame or a (t, angle_deg) pair as the native module takes it."""
    if isinstance(measured, (str, os.PathLike)):
        return os.fspath(measured)
    label = "measured"
    try:
        import pandas as pd  # type: ignore[import-untyped, unused-ignore]

        if isinstance(measured, pd.DataFrame):
            frame = measured.reset_index() if measured.index.name == "t_s" else measured
            t_col = "t_s" if "t_s" in frame.columns else frame.columns[0]
            a_col = next(
                (c for c in ("angle_deg", "flap_deg") if c in frame.columns),
                frame.columns[1] if len(frame.columns) > 1 else None,
            )
            if a_col is None:
                raise MeasurementError("measured: the DataFrame needs a time and an angle column")
            measured = (frame[t_col].to_numpy(), frame[a_col].to_numpy())
            label = "DataFrame"
    except ImportError:
        pass
    if not (isinstance(measured, (tuple, list)) and len(measured) == 2):
        raise MeasurementError(
            "measured: give a file path, a DataFrame (t_s, angle_deg) or a (t, angle_deg) pair of arrays"
        )
    try:
        t = np.ascontiguousarray(measured[0], dtype=np.float64).ravel()
        a = np.ascontiguousarray(measured[1], dtype=np.float64).ravel()
    except (TypeError, ValueError) as e:
        raise MeasurementError(f"measured: time and angle must be numbers ({e})") from None
    return (t, a, f"{label} ({len(t)} samples)")


def fit(
    measured: Any,
    free: Iterable[str] = (),
    *,
    damping_model: str | None = None,
    bounds: Mapping[str, tuple[float, float]] | None = None,
    time_shift: float | None = None,
    angle_offset: float | None = None,
    starts: int = 1,
    seed: int = 1,
    huber: float | None = None,
    jobs: int | None = None,
    progress: Progress = None,
    preset: Preset | None = None,
    frequency: float | None = None,
    voltage: float | None = None,
    cycles: int | None = None,
    waveform: str | None = None,
    dt: float | None = None,
    cells: str | None = None,
    beta: float | None = None,
    gamma: float | None = None,
    set: Mapping[str, Any] | Sequence[str] | None = None,
) -> FitResult:
    """Calibrates the ``free`` preset keys to a measured flap curve (``acmlab fit``):
    ``measured`` is a CSV path, a DataFrame (``t_s`` and ``angle_deg`` columns, or the first
    two) or a ``(t, angle_deg)`` pair of arrays; NaN angles (a lost marker) are left out.
    The time shift and angle offset are estimated unless held.

    ``damping_model`` fits a damping law with its own keys freed (beside ``free``):
    ``"viscous"``, ``"rayleigh"``, ``"loss-factor"``, ``"friction"``, or ``"auto"`` for every
    one, ranked by BIC (``damping_models``: best first, each with AIC, BIC, their differences
    and its report); ``report`` and ``preset`` are then the best law's."""
    b = [(k, float(lo), float(hi)) for k, (lo, hi) in (bounds or {}).items()]
    out = _acmlab.fit(
        _measured(measured),
        list(free),
        preset,
        _base(frequency=frequency, voltage=voltage, cycles=cycles, waveform=waveform, dt=dt,
              cells=cells, beta=beta, gamma=gamma, set=set),
        b,
        time_shift,
        angle_offset,
        starts,
        seed,
        huber,
        jobs=jobs,
        progress=_progress(progress, "fitting"),
        damping_model=damping_model,
    )
    ranking = json.loads(out["damping_models_json"]) if "damping_models_json" in out else None
    return FitResult(
        report=json.loads(out["report_json"]),
        preset=Preset.from_toml(out["preset_toml"]),
        damping_models=None if ranking is None else ranking["ranking"],
    )
