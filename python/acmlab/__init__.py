"""acmlab from Python: the piezo-driven compliant flap as a rapier3d multibody.

Every call runs the same library as the ``acmlab`` command line, with the GIL released, and
returns the CLI's numbers: :func:`simulate` a :class:`Run` (numpy series, the summary of
``acmlab simulate --json``), :func:`study` and :func:`sweep` pandas DataFrames with the CLI's
columns, :func:`fit` a :class:`FitResult`, :func:`modes` the linearised modes and
:func:`render` an :class:`Image`. Ctrl-C stops a run; ``progress=True`` draws a bar.
"""

from __future__ import annotations

import json
import os
import sys
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Callable, Iterable, Mapping, Sequence, Union

import numpy as np

from . import _acmlab
from ._acmlab import Preset, __version__
from ._errors import (
    AcmlabError,
    MeasurementError,
    OutputError,
    PresetError,
    RenderError,
    SimulationError,
    SpecError,
    UnknownKeyError,
)

if TYPE_CHECKING:
    import pandas as _pandas  # type: ignore[import-untyped, unused-ignore]

__all__ = [
    "AcmlabError",
    "FitResult",
    "Image",
    "MeasurementError",
    "Mode",
    "Modes",
    "OutputError",
    "Preset",
    "PresetError",
    "RenderError",
    "Run",
    "Shaper",
    "SimulationError",
    "SpecError",
    "UnknownKeyError",
    "__version__",
    "fit",
    "modes",
    "render",
    "shaper",
    "simulate",
    "sobol_indices",
    "study",
    "sweep",
]

#: ``progress=``: True for a bar (tqdm if installed, else a line on stderr), or a
#: callable ``(done, total)`` (total None when unknown).
Progress = Union[bool, Callable[[int, "int | None"], Any], None]


def _progress(progress: Progress, what: str) -> Callable[[int, int | None], Any] | None:
    """The callable the native module calls from the calling thread."""
    if progress is None or progress is False:
        return None
    if callable(progress):
        return progress
    try:
        from tqdm.auto import tqdm  # type: ignore[import-untyped]

        bar: Any = None

        def draw(done: int, total: int | None) -> None:
            nonlocal bar
            if bar is None:
                bar = tqdm(total=total, desc=what, leave=False)
            if total is not None and bar.total != total:
                bar.total = total
            bar.n = done
            bar.refresh()
            if total is not None and done >= total:
                bar.close()

        return draw
    except ImportError:
        last = [-1]

        def line(done: int, total: int | None) -> None:
            share = int(100 * done / total) if total else done
            if share != last[0]:
                last[0] = share
                end = "\n" if total and done >= total else "\r"
                of = f"/{total}" if total else ""
                sys.stderr.write(f"{what}: {done}{of} ({share} %){end}" if total else f"{what}: {done} model runs{end}")
                sys.stderr.flush()

        return line


def _base(**kwargs: Any) -> dict[str, Any]:
    """The keyword arguments every run shares, without the unset ones."""
    return {k: v for k, v in kwargs.items() if v is not None}


# ---------------------------------------------------------------------------------------
# simulate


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


# ---------------------------------------------------------------------------------------
# input shaping


@dataclass(frozen=True)
class Shaper:
    """An input shaper: impulses at exact ``times`` (s) with ``amplitudes`` (summing to 1),
    designed for ``modes`` ((f_n Hz undamped, ζ) pairs)."""

    kind: str
    times: np.ndarray
    amplitudes: np.ndarray
    modes: tuple[tuple[float, float], ...]

    @property
    def duration(self) -> float:
        """Time of the last impulse, s (the delay the shaper adds to a command)."""
        return float(self.times[-1])

    def residual(self, f_hz: float, zeta: float | None = None) -> float:
        """Residual vibration (share of the unshaped) on a mode of undamped natural frequency
        ``f_hz`` and damping ``zeta`` (default: the first designed mode's)."""
        z = self.modes[0][1] if zeta is None else zeta
        return _acmlab.residual_vibration_of(
            [float(t) for t in self.times], [float(a) for a in self.amplitudes],
            float(f_hz), float(z),
        )


def shaper(
    kind: str,
    f_hz: float | Sequence[float],
    zeta: float | Sequence[float],
    *,
    tolerance: float = 0.05,
    band: tuple[float, float] | None = None,
) -> Shaper:
    """The impulses of an input shaper (``acmlab shaper``): ``kind`` one of ``zv``, ``mzv``,
    ``zvd``, ``zvdd``, ``ei``, ``ei2``, ``ei3``, ``si``; ``f_hz`` the undamped natural
    frequency of the mode (a list: one shaper per mode, convolved), ``zeta`` its damping ratio
    (one, or one per mode); ``tolerance`` the insensitive shapers' V_tol, ``band`` (low, high)
    Hz the band ``si`` holds it over (default ±10 % about the mode)."""
    times, amplitudes = _acmlab.shaper(kind, f_hz, zeta, tolerance, band)
    fs = [float(f_hz)] if isinstance(f_hz, (int, float)) else [float(f) for f in f_hz]
    zs = [float(zeta)] if isinstance(zeta, (int, float)) else [float(z) for z in zeta]
    modes = tuple((f, zs[0] if len(zs) == 1 else zs[i]) for i, f in enumerate(fs))
    return Shaper(
        kind=kind,
        times=np.asarray(times, dtype=np.float64),
        amplitudes=np.asarray(amplitudes, dtype=np.float64),
        modes=modes,
    )


# ---------------------------------------------------------------------------------------
# sensitivity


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


# ---------------------------------------------------------------------------------------
# study, sweep


def _levels(key: str, levels: Any) -> str:
    """A ``--vary`` text from a spec string or a list of levels."""
    if isinstance(levels, str):
        return f"{key}={levels}"
    if isinstance(levels, (int, float, np.number, bool)):
        levels = [levels]
    items = []
    for v in levels:
        if isinstance(v, (bool, np.bool_)):
            items.append("true" if v else "false")
        elif isinstance(v, (int, np.integer)):
            items.append(str(int(v)))
        elif isinstance(v, (float, np.floating)):
            items.append(repr(float(v)))
        else:
            items.append(str(v))
    return f"{key}={','.join(items)}"


def _frame(table: dict[str, Any]) -> "_pandas.DataFrame":
    import pandas as pd  # type: ignore[import-untyped, unused-ignore]

    columns = table["columns"]
    return pd.DataFrame({name: columns[name] for name in table["header"]})


def study(
    vary: Mapping[str, Any],
    *,
    sample: str | None = None,
    method: str | None = None,
    seed: int = 1,
    jobs: int | None = None,
    progress: Progress = None,
    out: str | os.PathLike[str] | None = None,
    resume: bool = False,
    plot: str | os.PathLike[str] | None = None,
    chart_output: str | None = None,
    preset: Preset | None = None,
    frequency: float | None = None,
    voltage: float | None = None,
    cycles: int | None = None,
    waveform: str | None = None,
    chirp_to: float | None = None,
    duration: float | None = None,
    dt: float | None = None,
    tolerance: float | None = None,
    cells: str | None = None,
    active_cells: int | None = None,
    output_interval: float | None = None,
    beta: float | None = None,
    gamma: float | None = None,
    set: Mapping[str, Any] | Sequence[str] | None = None,
) -> "_pandas.DataFrame":
    """A design study (``acmlab study``) over ``vary`` — ``{"excitation.frequency_hz":
    "0.3:3:log:6", "flap.counterweight_mass_kg": [0.04, 0.048]}`` — as a full grid, a
    ``sample`` (``"lhs:N"``, ``"sobol:N"``) or Morris screening (``method="morris:R"``), on
    the library's pool (``jobs`` threads). Returns the CLI's table: one row per point, the
    same columns and values. With ``out`` the same files as the CLI are written (CSV, or
    Parquet for ``.parquet``; resumable with ``resume=True`` after an interruption). ``plot``
    draws the CLI's chart (PNG); ``chart_output`` names the results it shows, comma-separated
    (``"rest_deg,flap_mode_start_hz"``: a panel each for one varied key)."""
    texts = [_levels(k, v) for k, v in vary.items()]
    table = _acmlab.study(
        texts,
        preset,
        _base(
            frequency=frequency, voltage=voltage, cycles=cycles, waveform=waveform,
            chirp_to=chirp_to, duration=duration, dt=dt, tolerance=tolerance, cells=cells,
            active_cells=active_cells, output_interval=output_interval, beta=beta,
            gamma=gamma, set=set,
        ),
        sample,
        method,
        seed,
        jobs,
        None if out is None else os.fspath(out),
        resume,
        None if plot is None else os.fspath(plot),
        chart_output,
        _progress(progress, "study"),
    )
    if "warning" in table:
        import warnings

        warnings.warn(table["warning"], stacklevel=2)
    return _frame(table)


def sweep(
    preset: Preset | None = None,
    *,
    start: float = 0.1,
    stop: float = 20.0,
    points: int = 40,
    decay: float = 4.0,
    jobs: int | None = None,
    progress: Progress = None,
    voltage: float | None = None,
    cycles: int | None = None,
    dt: float | None = None,
    tolerance: float | None = None,
    cells: str | None = None,
    beta: float | None = None,
    gamma: float | None = None,
    set: Mapping[str, Any] | Sequence[str] | None = None,
) -> "_pandas.DataFrame":
    """The frequency response (``acmlab sweep``): ``points`` log-spaced frequencies from
    ``start`` to ``stop`` Hz, each a burst (750 V, 10 cycles unless given) and ``decay`` s;
    the multibody model's mean and amplitude beside the analytic and linear curves."""
    table = _acmlab.sweep(
        preset,
        _base(voltage=voltage, cycles=cycles, dt=dt, tolerance=tolerance, cells=cells,
              beta=beta, gamma=gamma, set=set),
        start,
        stop,
        points,
        decay,
        jobs,
        _progress(progress, "sweep"),
    )
    return _frame(table)


# ---------------------------------------------------------------------------------------
# fit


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


# ---------------------------------------------------------------------------------------
# modes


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


# ---------------------------------------------------------------------------------------
# render


@dataclass
class Image:
    """A rendered frame: ``png`` (bytes), ``to_numpy()`` (H×W×4 uint8, RGBA)."""

    png: bytes
    rgba: np.ndarray
    flap_deg: float
    adapter: str = ""

    @property
    def width(self) -> int:
        """Width, px."""
        return int(self.rgba.shape[1])

    @property
    def height(self) -> int:
        """Height, px."""
        return int(self.rgba.shape[0])

    def to_numpy(self) -> np.ndarray:
        """The pixels, H×W×4 uint8 (RGBA), as ``mujoco.Renderer.render`` gives an array."""
        return self.rgba

    def save(self, path: str | os.PathLike[str]) -> None:
        """Writes the PNG."""
        try:
            with open(path, "wb") as f:
                f.write(self.png)
        except OSError as e:
            raise OutputError(f"{os.fspath(path)}: cannot write ({e.strerror})") from None

    def _repr_png_(self) -> bytes:
        return self.png

    def __repr__(self) -> str:
        return f"Image({self.width}×{self.height}, flap at {self.flap_deg:.2f}°)"


def render(
    preset: Preset | None = None,
    *,
    time: float,
    width: int = 1280,
    height: int = 720,
    camera: str = "front",
    msaa: int = 4,
    springs: bool = False,
    coloring: str = "material",
    trace: bool = False,
    exaggeration: float = 1.0,
    hud: bool = True,
    frequency: float | None = None,
    voltage: float | None = None,
    cycles: int | None = None,
    waveform: str | None = None,
    dt: float | None = None,
    tolerance: float | None = None,
    cells: str | None = None,
    set: Mapping[str, Any] | Sequence[str] | None = None,
) -> Image:
    """One frame at ``time`` s of a run (``acmlab render --still``), drawn on a headless GPU
    (Mesa's software renderer where there is none)."""
    out = _acmlab.render(
        time,
        preset,
        _base(frequency=frequency, voltage=voltage, cycles=cycles, waveform=waveform, dt=dt,
              tolerance=tolerance, cells=cells, set=set),
        width,
        height,
        camera,
        msaa,
        springs,
        coloring,
        trace,
        exaggeration,
        hud,
    )
    return Image(png=bytes(out["png"]), rgba=out["rgba"], flap_deg=out["flap_deg"], adapter=out["adapter"])
