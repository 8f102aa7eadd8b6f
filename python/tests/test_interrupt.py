"""Ctrl-C stops a study (KeyboardInterrupt, before it finishes) and leaves its partial file
resumable, as from the CLI."""

from __future__ import annotations

import os
import signal
import threading
import time

import pandas as pd
import pytest

import acmlab

VARY = {"excitation.frequency_hz": "0.5:2:log:6"}


@pytest.fixture(autouse=True)
def python_handles_sigint():
    """Python's own SIGINT handler for each test: a shell that starts pytest in the background
    (`cmd &` without job control) has it ignore SIGINT, and Python then raises nothing."""
    before = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, before)
BASE = dict(cycles=2, voltage=600.0, duration=3.0, jobs=1)


def test_sigint_stops_a_study_which_then_resumes(tmp_path):
    out = tmp_path / "s.csv"
    partial = tmp_path / "s.csv.partial"

    def interrupt_after_the_first_row() -> None:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            if partial.exists() and len(partial.read_text().splitlines()) >= 2:
                os.kill(os.getpid(), signal.SIGINT)
                return
            time.sleep(0.01)

    watcher = threading.Thread(target=interrupt_after_the_first_row, daemon=True)
    watcher.start()
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        acmlab.study(VARY, out=out, **BASE)
    watcher.join()
    assert not out.exists(), "the study finished before the interrupt"
    rows = len(partial.read_text().splitlines()) - 1
    assert 1 <= rows < 6, rows
    resumed = acmlab.study(VARY, out=out, resume=True, **BASE)
    whole = acmlab.study(VARY, **BASE)
    pd.testing.assert_frame_equal(
        resumed.drop(columns="wall_time_s"), whole.drop(columns="wall_time_s"), check_exact=True
    )
    assert out.exists() and not partial.exists()
    assert time.monotonic() - started < 600


def test_sigint_stops_a_sweep():
    """A sweep of 200 frequencies (minutes of runs) stops at Ctrl-C, not after its points."""
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            acmlab.sweep(start=0.1, stop=20.0, points=200, cycles=10)
    finally:
        timer.cancel()
