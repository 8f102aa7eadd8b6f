"""The typed stub matches the native module (mypy's stubtest)."""

from __future__ import annotations

import subprocess
import sys


def test_stubtest_finds_the_stub_complete():
    done = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "acmlab"], capture_output=True, text=True
    )
    assert done.returncode == 0, done.stdout + done.stderr
