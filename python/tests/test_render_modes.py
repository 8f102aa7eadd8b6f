"""`acmlab.render` draws the CLI's still; `acmlab.modes` gives `acmlab modes --json`."""

from __future__ import annotations

import json
import struct

import numpy as np

import acmlab


def test_render_is_the_cli_still(cli, tmp_path):
    image = acmlab.render(time=1.0, width=320, height=200, frequency=2.0, cycles=2)
    png = image._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", png[16:24])
    assert (width, height) == (320, 200)
    pixels = image.to_numpy()
    assert pixels.shape == (200, 320, 4) and pixels.dtype == np.uint8
    assert len(np.unique(pixels.reshape(-1, 4), axis=0)) > 10, "a blank frame"
    cli("render", "--still", "1", "--width", "320", "--height", "200", "--frequency", "2",
        "--cycles", "2", "--out", str(tmp_path / "still.png"))
    assert (tmp_path / "still.png").read_bytes() == image.png


def test_modes_equal_the_cli_json(cli, tmp_path):
    modes = acmlab.modes(held_voltage=375.0)
    cli("modes", "--held-voltage", "375", "--json", str(tmp_path / "m.json"))
    ref = json.loads((tmp_path / "m.json").read_text())
    assert modes.report == ref
    assert len(modes) == len(ref["modes"])
    first = modes[0]
    assert first.natural_frequency_hz == ref["modes"][0]["natural_frequency_hz"]
    assert isinstance(first.shape_rad, np.ndarray) and first.shape_rad.shape == (len(ref["coordinates"]),)
    assert modes.flap_mode.natural_frequency_hz == ref["flap_mode"]["natural_frequency_hz"]
    assert 0.4 < modes.flap_mode.natural_frequency_hz < 0.8
