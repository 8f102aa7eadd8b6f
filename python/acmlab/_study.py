"""Many runs: :func:`study` (a design study on the local pool or the caller's engine),
:func:`iter_study` and :func:`sweep`."""

from __future__ import annotations

import csv
import io
import math
import os
import tempfile
from typing import TYPE_CHECKING, Any, Iterator, Mapping, Sequence

import numpy as np

from . import _acmlab
from ._acmlab import Preset
from ._common import Progress, _base, _frame, _progress
from ._engines import (
    StudyPlan,
    check_engine_arguments,
    default_chunk_size,
    engine_of,
    iter_parts,
)
from ._errors import SpecError

if TYPE_CHECKING:
    import pandas as _pandas  # type: ignore[import-untyped, unused-ignore]


def _levels(key: str, levels: Any) -> str:
    """A ``--vary`` text from a spec string or a list of levels (checked as Python values)."""
    if not isinstance(key, str):
        raise TypeError(f"vary: keys are preset keys as text, not {type(key).__name__} {key!r}")
    if isinstance(levels, str):
        return f"{key}={levels}"
    if isinstance(levels, (int, float, np.number, bool)):
        levels = [levels]
    if not isinstance(levels, (Sequence, np.ndarray)) or isinstance(levels, (bytes, Mapping)):
        raise TypeError(
            f"vary[{key!r}]: a spec text ('FROM:TO:N', 'FROM:TO') or a list of levels, "
            f"not {type(levels).__name__}"
        )
    if len(levels) == 0:
        raise SpecError(f"vary[{key!r}] = []: give at least one level")
    items = []
    for v in levels:
        if isinstance(v, (bool, np.bool_)):
            items.append("true" if v else "false")
        elif isinstance(v, (int, np.integer)):
            items.append(str(int(v)))
        elif isinstance(v, (float, np.floating)):
            if not math.isfinite(v):
                raise SpecError(
                    f"vary[{key!r}] = {list(levels)!r}: {float(v)!r} is not a finite number"
                )
            items.append(repr(float(v)))
        elif isinstance(v, str):
            items.append(v)
        else:
            raise TypeError(
                f"vary[{key!r}]: levels are numbers, text or booleans, not {type(v).__name__} {v!r}"
            )
    return f"{key}={','.join(items)}"


def _vary_texts(vary: Any) -> list[str]:
    """The ``--vary`` texts of a ``vary`` mapping, refused in Python's terms."""
    if not isinstance(vary, Mapping):
        raise TypeError(
            f"vary: a mapping of preset keys to levels, e.g. "
            f"{{'excitation.frequency_hz': '0.3:3:log:6'}}, not {type(vary).__name__}"
        )
    if not vary:
        raise SpecError(
            "vary = {}: nothing varies; give at least one preset key, e.g. "
            "vary={'excitation.frequency_hz': '0.3:3:log:6'}"
        )
    return [_levels(k, v) for k, v in vary.items()]


def _python_words(e: SpecError) -> SpecError:
    """The library's flag names in a spec error as the arguments a Python caller passed."""
    text = str(e)
    for flag, arg in (
        ("--vary ", "vary: "),
        ("--sample ", "sample = "),
        ("--method ", "method = "),
        ("--second-order", "second_order=True"),
        ("--jobs ", "jobs = "),
    ):
        text = text.replace(flag, arg)
    return type(e)(text)


def _attach(frame: Any, design: str, keys: Sequence[str]) -> Any:
    """Records the study's design and varied keys on its DataFrame (``study_indices`` reads
    them)."""
    frame.attrs["acmlab"] = {"design": design, "keys": list(keys)}
    return frame


def _plan(
    vary: Any, preset: Preset | None, base: dict[str, Any], sample: str | None,
    method: str | None, seed: int, second_order: bool,
) -> StudyPlan:
    texts = _vary_texts(vary)
    try:
        described = _acmlab.study_task(texts, preset, base, sample, method, seed, bool(second_order))
    except SpecError as e:
        raise _python_words(e) from None
    return StudyPlan.of(described)


def iter_study(
    vary: Mapping[str, Any],
    *,
    executor: Any,
    chunk_size: int | None = None,
    retries: int = 0,
    parts: str | os.PathLike[str] | None = None,
    resume: bool = False,
    sample: str | None = None,
    method: str | None = None,
    seed: int = 1,
    second_order: bool = False,
    progress: Progress = True,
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
) -> Iterator["_pandas.DataFrame"]:
    """A design study on ``executor`` (as :func:`study`), yielding each chunk's rows as a
    DataFrame as it finishes (a progress bar by default), every chunk kept as a part file in
    ``parts`` first (a temporary folder if None). Stop iterating to cancel; ``resume=True``
    later runs only the chunks not yet in ``parts``."""
    check_engine_arguments(chunk_size, retries)
    engine_of(executor, retries)  # refused before anything runs
    plan = _plan(
        vary, preset,
        _base(
            frequency=frequency, voltage=voltage, cycles=cycles, waveform=waveform,
            chirp_to=chirp_to, duration=duration, dt=dt, tolerance=tolerance, cells=cells,
            active_cells=active_cells, output_interval=output_interval, beta=beta,
            gamma=gamma, set=set,
        ),
        sample, method, seed, second_order,
    )
    if resume and parts is None:
        raise SpecError("resume=True needs parts=DIR, where the finished chunks are kept")
    # Checked now, not at the first next(): the chunks run as they are iterated.
    return _frames(plan, executor, chunk_size, retries, parts, resume, _progress(progress, "study"))


def _frames(
    plan: StudyPlan, executor: Any, chunk_size: int | None, retries: int,
    parts: str | os.PathLike[str] | None, resume: bool, progress: Any,
) -> Iterator["_pandas.DataFrame"]:
    import pandas as pd  # type: ignore[import-untyped, unused-ignore]

    size = chunk_size or default_chunk_size(plan.total_points)
    with tempfile.TemporaryDirectory(prefix="acmlab-study-") as scratch:
        folder = os.fspath(parts) if parts is not None else scratch
        for rows, _path in iter_parts(
            plan, executor, chunk_size=size, retries=retries, parts=folder, resume=resume,
            progress=progress,
        ):
            frame = pd.read_csv(io.StringIO(_csv_text(plan.columns, rows)))
            yield _attach(frame, plan.design, plan.keys)


def _csv_text(columns: Sequence[str], rows: list[list[str]]) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(columns)
    writer.writerows(rows)
    return buffer.getvalue()


def study(
    vary: Mapping[str, Any],
    *,
    sample: str | None = None,
    method: str | None = None,
    seed: int = 1,
    second_order: bool = False,
    jobs: int | None = None,
    progress: Progress = None,
    out: str | os.PathLike[str] | None = None,
    resume: bool = False,
    plot: str | os.PathLike[str] | None = None,
    chart_output: str | None = None,
    executor: Any = None,
    chunk_size: int | None = None,
    retries: int = 0,
    parts: str | os.PathLike[str] | None = None,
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
    ``sample`` (``"lhs:N"``, ``"sobol:N"``, or ``"saltelli:N"`` for :func:`study_indices`,
    N a power of two, with ``second_order``) or Morris screening (``method="morris:R"``).
    Returns the CLI's table: one row per point, the same columns and values; a point that
    cannot run is a status row. With ``out`` the same files as the CLI are written (CSV, or
    Parquet for ``.parquet``). ``plot`` draws the CLI's chart (PNG); ``chart_output`` names
    the results it shows, comma-separated.

    Without ``executor`` the study runs on the library's pool (``jobs`` threads; ``resume``
    continues ``out``'s partial file). With ``executor`` — a dask ``Client``, a
    ``concurrent.futures`` thread pool or spawned process pool, or a map-like callable
    ``(func, iterable)`` such as ``ray.util.multiprocessing.Pool().map`` — it runs in chunks
    of ``chunk_size`` points (about 16), each retried ``retries`` times and kept as a part
    file in ``parts`` (a temporary folder if None) as it finishes; ``resume=True`` runs only
    the chunks not yet in ``parts``. The parts are merged as ``acmlab study merge`` merges
    shards."""
    base = _base(
        frequency=frequency, voltage=voltage, cycles=cycles, waveform=waveform,
        chirp_to=chirp_to, duration=duration, dt=dt, tolerance=tolerance, cells=cells,
        active_cells=active_cells, output_interval=output_interval, beta=beta,
        gamma=gamma, set=set,
    )
    if executor is None and parts is None:
        texts = _vary_texts(vary)
        try:
            table = _acmlab.study(
                texts, preset, base, sample, method, seed, jobs,
                None if out is None else os.fspath(out), resume,
                None if plot is None else os.fspath(plot), chart_output,
                _progress(progress, "study"), bool(second_order),
            )
        except SpecError as e:
            raise _python_words(e) from None
        if "warning" in table:
            import warnings

            warnings.warn(table["warning"], stacklevel=2)
        return _attach(_frame(table), table["design"], table["keys"])
    if executor is None:
        raise SpecError("parts = DIR keeps an engine's chunks: give executor= too")
    if jobs is not None:
        raise SpecError("jobs is the local pool's; with executor= the engine has the workers")
    check_engine_arguments(chunk_size, retries)
    engine_of(executor, retries)
    if resume and parts is None:
        raise SpecError("resume=True with executor= needs parts=DIR, where the finished chunks are kept")
    plan = _plan(vary, preset, base, sample, method, seed, second_order)
    size = chunk_size or default_chunk_size(plan.total_points)
    with tempfile.TemporaryDirectory(prefix="acmlab-study-") as scratch:
        folder = os.fspath(parts) if parts is not None else os.path.join(scratch, "parts")
        for _ in iter_parts(
            plan, executor, chunk_size=size, retries=retries, parts=folder, resume=resume,
            progress=_progress(progress, "study"),
        ):
            pass
        target = os.fspath(out) if out is not None else os.path.join(scratch, "study.csv")
        table = _acmlab.merge_parts(
            plan.part_files(folder), target, None if plot is None else os.fspath(plot),
            chart_output,
        )
    return _attach(_frame(table), plan.design, plan.keys)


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
