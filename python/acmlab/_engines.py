"""Studies on the caller's engine: a dask ``Client``, a ``concurrent.futures`` pool (threads,
or processes started by spawn) or a map-like callable (SciPy's ``workers=`` convention, so
``ray.util.multiprocessing.Pool().map`` fits).

What travels to a worker is plain data — the study's spec text and a chunk's point indices —
and :func:`_run_chunk`, which rebuilds the study there (once per process) and runs the chunk
at one thread with the GIL released. Each finished chunk becomes a part file in the
``--shard`` format (``part-<spec hash>-<first>-<last>.csv`` with its manifest) as it arrives,
so a lost worker loses nothing written; the parts are merged by the library's merge, which
refuses a missing or doubled point. A chunk the engine could not run (its worker died, the
task raised ``retries + 1`` times) becomes failed status rows in a ``…-failed.csv`` part,
which ``resume=True`` runs again. A chunk whose worker died under it (dask's ``KilledWorker``)
is run again alone once the others are in: a crashing point takes the chunks beside it down.
"""

from __future__ import annotations

import concurrent.futures as cf
import csv
import glob
import os
from dataclasses import dataclass
from typing import Any, Callable, Iterator, Sequence

from . import _acmlab
from ._errors import SpecError

#: Rebuilt studies of this process, by spec text (a worker runs many chunks of one study).
_TASKS: dict[str, Any] = {}


def _task(spec: str) -> Any:
    task = _TASKS.get(spec)
    if task is None:
        if len(_TASKS) >= 4:
            _TASKS.clear()
        task = _TASKS[spec] = _acmlab.StudyTask(spec)
    return task


def _run_chunk(spec: str, indices: Sequence[int], attempt: int = 0) -> list[list[str]]:
    """Runs the points ``indices`` of the study ``spec`` here, at one thread: their rows.
    ``attempt`` (0 the first try) is part of the task's arguments only so that an engine which
    names a task by its arguments — dask's pure tasks — runs a retry afresh instead of handing
    back the failed task of the same name (seen: a chunk run again alone after a KilledWorker
    failed at once, with its first try's error)."""
    del attempt
    return _task(spec).run(list(indices))


def _run_chunk_caught(payload: tuple[str, Sequence[int]]) -> tuple[bool, Any]:
    """:func:`_run_chunk` for map callables, whose one exception would end the whole map:
    ``(True, rows)`` or ``(False, "Type: message")``."""
    try:
        return True, _run_chunk(*payload)
    except Exception as e:  # noqa: BLE001 - reported as the chunk's status rows
        return False, f"{type(e).__name__}: {e}"


@dataclass(frozen=True)
class StudyPlan:
    """A study as plain data (it pickles with pickle and cloudpickle): the spec text every
    worker rebuilds the study from, its hash, points, table columns and manifest."""

    spec: str
    spec_hash: str
    total_points: int
    columns: tuple[str, ...]
    manifest: str
    design: str
    keys: tuple[str, ...]

    @classmethod
    def of(cls, described: dict[str, Any]) -> "StudyPlan":
        return cls(
            spec=described["spec"],
            spec_hash=described["spec_hash"],
            total_points=int(described["total_points"]),
            columns=tuple(described["columns"]),
            manifest=described["manifest"],
            design=described["design"],
            keys=tuple(described["keys"]),
        )

    def chunks(self, chunk_size: int) -> list[tuple[int, ...]]:
        """The study's points in chunks of ``chunk_size``, in order."""
        n = self.total_points
        return [tuple(range(a, min(a + chunk_size, n))) for a in range(0, n, chunk_size)]

    def part_path(self, parts: str, chunk: Sequence[int], failed: bool = False) -> str:
        """Where a chunk's part file goes in the folder ``parts``."""
        tail = "-failed" if failed else ""
        return os.path.join(
            parts, f"part-{self.spec_hash}-{min(chunk):07d}-{max(chunk):07d}{tail}.csv"
        )

    def part_files(self, parts: str) -> list[str]:
        """This study's part files in ``parts`` (failed ones too), in point order."""
        return sorted(glob.glob(os.path.join(glob.escape(parts), f"part-{self.spec_hash}-*.csv")))


def _remove_part(path: str) -> None:
    for p in (path, path + ".manifest.json"):
        try:
            os.remove(p)
        except FileNotFoundError:
            pass


def _points_in(path: str) -> list[int]:
    with open(path, newline="") as f:
        rows = csv.reader(f)
        next(rows, None)
        return [int(r[0]) for r in rows if r]


_KINDS = (
    "executor: expected a concurrent.futures.Executor (ThreadPoolExecutor, or "
    "ProcessPoolExecutor with mp_context=multiprocessing.get_context('spawn')), a dask "
    "distributed.Client, or a map-like callable (func, iterable) -> iterable such as "
    "ray.util.multiprocessing.Pool().map"
)


def engine_of(executor: Any, retries: int) -> tuple[str, Any, int]:
    """``("futures", executor, own retries)`` or ``("map", callable, own retries)`` for what
    the caller gave; a dask Client retries itself (its executor's ``retries``)."""
    module = type(executor).__module__ or ""
    if module.startswith("distributed") and hasattr(executor, "get_executor"):
        return "futures", executor.get_executor(retries=retries), 0
    if isinstance(executor, cf.ProcessPoolExecutor):
        context = getattr(executor, "_mp_context", None)
        method = context.get_start_method() if context is not None else None
        if method == "fork":
            raise ValueError(
                "executor: a ProcessPoolExecutor that forks is unsafe here (a child forked "
                "from a process with running threads): give it "
                "mp_context=multiprocessing.get_context('spawn')"
            )
        return "futures", executor, retries
    if isinstance(executor, cf.Executor):
        return "futures", executor, retries
    if callable(executor):
        return "map", executor, retries
    raise TypeError(f"{_KINDS}, not {type(executor).__module__}.{type(executor).__qualname__}")


def iter_parts(
    plan: StudyPlan,
    executor: Any,
    *,
    chunk_size: int,
    retries: int,
    parts: str,
    resume: bool,
    progress: Callable[[int, int | None], Any] | None,
) -> Iterator[tuple[list[list[str]], str]]:
    """Runs the study's missing chunks on ``executor``, writing each as a part file in
    ``parts`` as it finishes; yields ``(rows, part file)`` per chunk."""
    kind, engine, own_retries = engine_of(executor, retries)
    os.makedirs(parts, exist_ok=True)
    if not os.access(parts, os.W_OK):
        raise PermissionError(f"parts = {parts!r}: the folder cannot be written")
    existing = plan.part_files(parts)
    if resume:
        # Failed chunks run again; finished ones are kept.
        for p in existing:
            if p.endswith("-failed.csv"):
                _remove_part(p)
    else:
        for p in existing:
            _remove_part(p)
    done: set[int] = set()
    for p in plan.part_files(parts):
        done.update(_points_in(p))
    todo = [c for c in (tuple(i for i in ch if i not in done) for ch in plan.chunks(chunk_size)) if c]
    local = _task(plan.spec)
    total = plan.total_points
    finished = len(done)
    if progress is not None:
        progress(finished, total)

    def keep(chunk: tuple[int, ...], rows: list[list[str]] | None, reason: str | None) -> tuple[list[list[str]], str]:
        nonlocal finished
        if rows is None:
            rows = local.failed_rows(list(chunk), reason or "the engine lost the chunk")
        path = plan.part_path(parts, chunk, failed=reason is not None)
        _acmlab.write_part(plan.manifest, rows, path)
        finished += len(chunk)
        if progress is not None:
            progress(finished, total)
        return rows, path

    if kind == "map":
        pending = list(todo)
        for attempt in range(own_retries + 1):
            if not pending:
                break
            again = []
            last = attempt == own_retries
            for chunk, (ok, value) in zip(
                pending, engine(_run_chunk_caught, [(plan.spec, c) for c in pending])
            ):
                if ok:
                    yield keep(chunk, value, None)
                elif last:
                    yield keep(chunk, None, str(value))
                else:
                    again.append(chunk)
            pending = again
        return

    futures: dict[cf.Future[Any], tuple[tuple[int, ...], int]] = {}
    # Chunks whose worker died under them (dask's KilledWorker): a crashing point takes the
    # chunks beside it on its worker down too, so each is run again alone once the rest are in.
    killed: list[tuple[tuple[int, ...], str]] = []
    try:
        for chunk in todo:
            futures[engine.submit(_run_chunk, plan.spec, chunk, 0)] = (chunk, 0)
        while futures:
            ready, _ = cf.wait(list(futures), return_when=cf.FIRST_COMPLETED)
            for f in ready:
                chunk, tries = futures.pop(f)
                try:
                    rows = f.result()
                except cf.CancelledError:
                    continue
                except Exception as e:  # noqa: BLE001 - the chunk's status rows say why
                    reason = f"{type(e).__name__}: {e}".strip()
                    if type(e).__name__ == "KilledWorker":
                        killed.append((chunk, reason))
                        continue
                    broken = isinstance(e, cf.BrokenExecutor)
                    if tries < own_retries and not broken:
                        retry = engine.submit(_run_chunk, plan.spec, chunk, tries + 1)
                        futures[retry] = (chunk, tries + 1)
                        continue
                    yield keep(chunk, None, reason)
                    continue
                yield keep(chunk, rows, None)
        for chunk, reason in killed:
            alone = engine.submit(_run_chunk, plan.spec, chunk, own_retries + 1)
            futures[alone] = (chunk, 0)
            try:
                rows = alone.result()
            except Exception as e:  # noqa: BLE001 - the chunk's status rows say why
                yield keep(chunk, None, f"{type(e).__name__}: {e}".strip() or reason)
            else:
                yield keep(chunk, rows, None)
            finally:
                futures.pop(alone, None)
    finally:
        for f in futures:
            f.cancel()


def default_chunk_size(total: int) -> int:
    """Points per chunk: about 16 (an engine's ~4 ms per task amortised), fewer for a small
    study so that every worker gets some."""
    return max(1, min(16, -(-total // 8)))


def check_engine_arguments(chunk_size: Any, retries: Any) -> None:
    """Refuses chunk sizes and retries a caller could not mean, naming the argument."""
    if isinstance(chunk_size, bool) or not (chunk_size is None or isinstance(chunk_size, int)):
        raise TypeError(f"chunk_size: an int, not {type(chunk_size).__name__}")
    if chunk_size is not None and not 1 <= chunk_size <= 100_000:
        raise SpecError(f"chunk_size = {chunk_size}: allowed 1 … 100000")
    if isinstance(retries, bool) or not isinstance(retries, int):
        raise TypeError(f"retries: an int, not {type(retries).__name__}")
    if not 0 <= retries <= 100:
        raise SpecError(f"retries = {retries}: allowed 0 … 100")
