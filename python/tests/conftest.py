"""Shared fixtures: the repository, the `acmlab` command line the package is compared with."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pandas as pd
import pytest

REPO = Path(__file__).resolve().parents[2]


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line(
        "markers", "slow: starts a heavy engine (Ray); deselect with -m 'not slow'"
    )


def _cli_binary() -> Path:
    """The CLI of the same build as the package: $ACMLAB_BIN, else target/debug/acmlab
    (built here if missing)."""
    if "ACMLAB_BIN" in os.environ:
        return Path(os.environ["ACMLAB_BIN"])
    binary = REPO / "target" / "debug" / "acmlab"
    if not binary.exists():
        subprocess.run(["cargo", "build", "--quiet", "--bin", "acmlab"], cwd=REPO, check=True)
    return binary


@pytest.fixture(scope="session")
def cli():
    """Runs `acmlab ARGS…`; returns the completed process (stdout, stderr as text)."""
    binary = _cli_binary()

    def run(*args: str, check: bool = True) -> subprocess.CompletedProcess[str]:
        done = subprocess.run([str(binary), *args], capture_output=True, text=True)
        if check and done.returncode != 0:
            raise AssertionError(f"acmlab {' '.join(args)} failed ({done.returncode}):\n{done.stderr}")
        return done

    return run


def cli_error_line(done: subprocess.CompletedProcess[str]) -> str:
    """The CLI's one-line error message, without its `error: ` prefix."""
    lines = [l for l in done.stderr.splitlines() if l.startswith("error: ")]
    assert lines, f"no error line in: {done.stderr!r}"
    return lines[0][len("error: "):]


def read_csv(path) -> pd.DataFrame:
    """A CSV with its numbers parsed exactly (pandas 3's default; pandas 2 needs asking)."""
    if int(pd.__version__.split(".")[0]) >= 3:
        return pd.read_csv(path)
    return pd.read_csv(path, float_precision="round_trip")
