"""The book's Python side: the generated API reference is up to date, and every
```python,runs block of the book and the README runs (book/src/writing-the-book.md)."""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
FENCE = re.compile(r"^```(\S*)\s*$")


def documents() -> list[Path]:
    return [REPO / "README.md", *sorted((REPO / "book" / "src").rglob("*.md"))]


def blocks(path: Path) -> list[tuple[str, str, int]]:
    """The fenced blocks of a Markdown file: (info string, text, line of the fence)."""
    out, info, body, start = [], None, [], 0
    for n, line in enumerate(path.read_text().splitlines(), start=1):
        match = FENCE.match(line)
        if match and info is None:
            info, body, start = match.group(1), [], n
        elif line.startswith("```") and info is not None:
            out.append((info, "\n".join(body) + "\n", start))
            info = None
        elif info is not None:
            body.append(line)
    return out


def runnable() -> list[tuple[str, str, str | None]]:
    """(place, code, expected output) of every ```python,runs block."""
    out = []
    for doc in documents():
        found = blocks(doc)
        for k, (info, code, line) in enumerate(found):
            attrs = re.split(r"[, ]", info)
            if attrs[0] == "python" and "runs" in attrs:
                nxt = found[k + 1] if k + 1 < len(found) else None
                expected = nxt[1] if nxt and "output" in re.split(r"[, ]", nxt[0]) else None
                out.append((f"{doc.relative_to(REPO)}:{line}", code, expected))
    return out


def test_the_python_api_reference_is_up_to_date() -> None:
    spec = importlib.util.spec_from_file_location("python_api", REPO / "book" / "tools" / "python_api.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    chapter = REPO / "book" / "src" / "reference" / "python-api.md"
    assert chapter.read_text() == module.render(), (
        "stale: python book/tools/python_api.py > book/src/reference/python-api.md"
    )


def test_there_are_runnable_python_examples() -> None:
    assert len(runnable()) >= 3


@pytest.mark.parametrize("place,code,expected", runnable(), ids=[r[0] for r in runnable()])
def test_a_runnable_python_example_runs(place: str, code: str, expected: str | None, tmp_path: Path) -> None:
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, f"{place}\n{code}\n{done.stderr}"
    if expected:
        lines = iter(done.stdout.splitlines())
        for want in (w.strip() for w in expected.splitlines()):
            if want and want != "…":
                assert any(want in got for got in lines), f"{place}: no line with {want!r} in\n{done.stdout}"
