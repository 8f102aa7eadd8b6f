"""One run: :func:`simulate` and its :class:`Run`."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Mapping, Sequence

import numpy as np

from . import _acmlab
from ._acmlab import Preset
from ._common import Progress, _progress, _base

if TYPE_CHECKING:
    import pandas as _pandas  # type: ignore[import-untyped, unused-ignore]


@dataclass
class Run:
    """One run of the multibody model, as ``acmlab simulate`` makes it.

    ``series`` holds the CSV's columns (``t_s``, ``voltage_v``, ``flap_deg``, …; SI units,
    angles in degrees) as float64 arrays; ``summary`` what ``simulate --json`` writes
    (``summary_deg``, ``flap_analogue``, ``error_estimate_rms_deg``, …); ``regime`` the
    sentence ``simulate`` prints."""

    series: dict[str, np.ndarray]
    summary: dict[str, Any]
    regime: str
    columns: list[str] = field(default_factory=list)

    @property
    def t(self) -> np.ndarray:
        """Time, s."""
        return self.series["t_s"]

    @property
    def flap_deg(self) -> np.ndarray:
        """Flap angle, °."""
        return self.series["flap_deg"]

    @property
    def shaping(self) -> dict[str, Any] | None:
        """What the input shaper did (``command``: kind, modes, exact impulses; ``grid_s``,
        ``splits``, ``applied``, ``clipped_steps``), None for an unshaped run."""
        s = self.summary.get("shaping")
        return None if s is None else dict(s)

    @property
    def control(self) -> dict[str, Any] | None:
        """A closed loop's figures (``tracking``: ``rms_error_deg``, ``rms_error_pct``,
        ``overshoot_pct``, ``settling_time_s``, …; ``linear``: ``margins``, ``stable``), None
        in open loop."""
        c = self.summary.get("control")
        return None if c is None else dict(c)

    @property
    def phase_margin_deg(self) -> float | None:
        """The linearised loop's phase margin, ° (None in open loop)."""
        lin = (self.control or {}).get("linear") or {}
        pm = (lin.get("margins") or {}).get("phase_margin_deg")
        return None if pm is None else float(pm)

    @property
    def regime_code(self) -> str | None:
        """The regime as the JSON names it (``under_critical``, …; None for a step)."""
        s = self.summary.get("summary_deg") or {}
        r = s.get("regime")
        return None if r is None else str(r)

    def to_pandas(self) -> "_pandas.DataFrame":
        """The series as a DataFrame indexed by ``t_s``."""
        import pandas as pd  # type: ignore[import-untyped, unused-ignore]

        names = self.columns or list(self.series)
        frame = pd.DataFrame({n: self.series[n] for n in names})
        return frame.set_index("t_s")

    def _summary_rows(self) -> list[tuple[str, str]]:
        s = self.summary.get("summary_deg") or {}
        rows: list[tuple[str, str]] = [("regime", self.regime)]
        for key, label in [
            ("mean", "mean opening, °"),
            ("amplitude", "oscillation amplitude, °"),
            ("phase_lag_deg", "phase lag, °"),
            ("peak", "peak, °"),
            ("final_value", "final, °"),
        ]:
            v = s.get(key)
            if v is not None:
                rows.append((label, f"{v:.4f}"))
        for key, label in [
            ("time_step_s", "time step, s"),
            ("error_estimate_rms_deg", "error estimate (RMS), °"),
            ("error_estimate_max_deg", "error estimate (max), °"),
            ("error_estimate_rate_per_halving", "its error's fall per halving of the step"),
            ("wall_time_s", "wall time, s"),
        ]:
            v = self.summary.get(key)
            if v is not None:
                rows.append((label, f"{v:.4g}"))
        return rows

    def _repr_html_(self) -> str:
        import html

        body = "".join(
            f"<tr><th style='text-align:left'>{html.escape(k)}</th><td style='text-align:left'>{html.escape(v)}</td></tr>"
            for k, v in self._summary_rows()
        )
        return f"<table><caption>acmlab run, {len(self.t)} samples</caption>{body}</table>"

    def __repr__(self) -> str:
        inner = ", ".join(f"{k}: {v}" for k, v in self._summary_rows()[1:4])
        return f"Run({len(self.t)} samples; {inner})"


def simulate(
    preset: Preset | None = None,
    *,
    frequency: float | None = None,
    voltage: float | None = None,
    cycles: int | None = None,
    waveform: str | None = None,
    chirp_to: float | None = None,
    step_from: float | None = None,
    shaper: str | None = None,
    shaper_mode_hz: float | Sequence[float] | None = None,
    shaper_zeta: float | Sequence[float] | None = None,
    shaper_tolerance: float | None = None,
    shaper_band: tuple[float, float] | None = None,
    control: str | None = None,
    setpoint: str | None = None,
    swing: float | None = None,
    kp: float | None = None,
    ki: float | None = None,
    kd: float | None = None,
    velocity_gain: float | None = None,
    duration: float | None = None,
    dt: float | None = None,
    tolerance: float | None = None,
    cells: str | None = None,
    active_cells: int | None = None,
    output_interval: float | None = None,
    beta: float | None = None,
    gamma: float | None = None,
    set: Mapping[str, Any] | Sequence[str] | None = None,
    estimate: bool = True,
    progress: Progress = None,
) -> Run:
    """Simulates the mechanism (``acmlab simulate``): a burst of ``cycles`` at ``frequency`` Hz
    and ``voltage`` V, then free decay (default duration: the burst plus 6 s). ``tolerance``
    (° RMS of the flap angle, default 0.01) chooses the step unless ``dt`` (s) fixes it;
    ``set`` overrides preset keys (``{"flap.counterweight_mass_kg": 0.05}``).
    ``waveform="step"`` with ``step_from`` (V) moves from that voltage to ``voltage``;
    ``shaper`` (``"zv"``, ``"zvd"``, ``"ei"``, ``"si"``, …) shapes the command for the flap mode
    at the operating point, or for ``shaper_mode_hz`` (undamped, Hz) and ``shaper_zeta``;
    ``Run.shaping`` reports what it did. ``control="feedback"`` closes a loop on the flap
    angle (``setpoint`` ``"step"``, ``"pulsating"``, ``"sine"``; ``swing`` °; gains ``kp`` V/°,
    ``ki`` V/(°·s), ``kd`` V·s/°, ``velocity_gain`` V·s/°); ``Run.control`` holds the tracking
    and the linearised loop's margins."""
    out = _acmlab.simulate(
        preset,
        _base(
            frequency=frequency, voltage=voltage, cycles=cycles, waveform=waveform,
            chirp_to=chirp_to, step_from=step_from, shaper=shaper,
            shaper_mode_hz=shaper_mode_hz, shaper_zeta=shaper_zeta,
            shaper_tolerance=shaper_tolerance, shaper_band=shaper_band, control=control,
            setpoint=setpoint, swing=swing, kp=kp, ki=ki, kd=kd, velocity_gain=velocity_gain,
            duration=duration,
            dt=dt, tolerance=tolerance, cells=cells, active_cells=active_cells,
            output_interval=output_interval, beta=beta, gamma=gamma, set=set,
        ),
        estimate,
        _progress(progress, "simulating"),
    )
    return Run(
        series=out["series"],
        summary=json.loads(out["summary_json"]),
        regime=out["regime"],
        columns=list(out["columns"]),
    )
