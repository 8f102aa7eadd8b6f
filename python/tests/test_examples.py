"""The scripts of examples/python run as a reader would run them, and write what they say."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from conftest import REPO

EXAMPLES = REPO / "examples" / "python"


@pytest.mark.parametrize(
    "script,output",
    [("study_plot.py", "study.png"), ("fit_measured.py", "calibrated.toml"), ("render_frame.py", "frame.png")],
)
def test_example_runs(script, output, tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run(
        [sys.executable, str(EXAMPLES / script), str(tmp_path / output)],
        cwd=tmp_path, capture_output=True, text=True, env=env, timeout=600,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert (tmp_path / output).stat().st_size > 100
    if script == "fit_measured.py":
        assert "(+0." in done.stdout or "(-0." in done.stdout, done.stdout  # within 1 %
