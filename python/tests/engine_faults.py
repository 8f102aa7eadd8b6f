"""Faults the engine tests inject, in a module of their own so that spawned workers (a process
pool, dask's) import them by name."""

from __future__ import annotations

import concurrent.futures as cf
import os
from typing import Any, Callable


def abort_at(point: int, fn: Callable[..., Any], spec: str, chunk: Any, *rest: Any) -> Any:
    """Runs the chunk unless it holds ``point``: then the process dies as a crash would."""
    if point in chunk:
        os.abort()
    return fn(spec, chunk, *rest)


def raise_first(marker: str, fn: Callable[..., Any], spec: str, chunk: Any, *rest: Any) -> Any:
    """Raises the first two times a chunk is tried (``marker``: a folder counting tries)."""
    tries = os.path.join(marker, f"tries-{min(chunk)}")
    with open(tries, "a") as f:
        f.write("x")
    if os.path.getsize(tries) <= 2:
        raise RuntimeError(f"a transient fault on chunk {min(chunk)}")
    return fn(spec, chunk, *rest)


class Wrapping(cf.Executor):
    """An executor that runs every task through ``wrap(*wrap_args, fn, *args)`` on ``inner``,
    and counts the tasks it was given."""

    def __init__(self, inner: cf.Executor, wrap: Callable[..., Any] | None = None, *wrap_args: Any):
        self.inner, self.wrap, self.wrap_args = inner, wrap, wrap_args
        self.submitted = 0

    def submit(self, fn, /, *args, **kwargs):  # type: ignore[no-untyped-def, override]
        self.submitted += 1
        if self.wrap is None:
            return self.inner.submit(fn, *args, **kwargs)
        return self.inner.submit(self.wrap, *self.wrap_args, fn, *args, **kwargs)

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        self.inner.shutdown(wait=wait, cancel_futures=cancel_futures)
