"""Shared by the topics: the ``progress=`` argument, the keyword arguments every run shares, and
the CLI's tables as pandas DataFrames."""

from __future__ import annotations

import sys
from typing import TYPE_CHECKING, Any, Callable, Union

if TYPE_CHECKING:
    import pandas as _pandas  # type: ignore[import-untyped, unused-ignore]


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

def _frame(table: dict[str, Any]) -> "_pandas.DataFrame":
    import pandas as pd  # type: ignore[import-untyped, unused-ignore]

    columns = table["columns"]
    return pd.DataFrame({name: columns[name] for name in table["header"]})
