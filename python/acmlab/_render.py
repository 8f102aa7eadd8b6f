"""Pictures: :func:`render` and its :class:`Image`."""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

import numpy as np

from . import _acmlab
from ._acmlab import Preset
from ._errors import OutputError
from ._common import _base


@dataclass
class Image:
    """A rendered frame: ``png`` (bytes), ``to_numpy()`` (H×W×4 uint8, RGBA)."""

    png: bytes
    rgba: np.ndarray
    flap_deg: float
    adapter: str = ""

    @property
    def width(self) -> int:
        """Width, px."""
        return int(self.rgba.shape[1])

    @property
    def height(self) -> int:
        """Height, px."""
        return int(self.rgba.shape[0])

    def to_numpy(self) -> np.ndarray:
        """The pixels, H×W×4 uint8 (RGBA), as ``mujoco.Renderer.render`` gives an array."""
        return self.rgba

    def save(self, path: str | os.PathLike[str]) -> None:
        """Writes the PNG."""
        try:
            with open(path, "wb") as f:
                f.write(self.png)
        except OSError as e:
            raise OutputError(f"{os.fspath(path)}: cannot write ({e.strerror})") from None

    def _repr_png_(self) -> bytes:
        return self.png

    def __repr__(self) -> str:
        return f"Image({self.width}×{self.height}, flap at {self.flap_deg:.2f}°)"


def render(
    preset: Preset | None = None,
    *,
    time: float,
    width: int = 1280,
    height: int = 720,
    camera: str = "front",
    msaa: int = 4,
    springs: bool = False,
    coloring: str = "material",
    trace: bool = False,
    exaggeration: float = 1.0,
    hud: bool = True,
    frequency: float | None = None,
    voltage: float | None = None,
    cycles: int | None = None,
    waveform: str | None = None,
    dt: float | None = None,
    tolerance: float | None = None,
    cells: str | None = None,
    set: Mapping[str, Any] | Sequence[str] | None = None,
) -> Image:
    """One frame at ``time`` s of a run (``acmlab render --still``), drawn on a headless GPU
    (Mesa's software renderer where there is none)."""
    out = _acmlab.render(
        time,
        preset,
        _base(frequency=frequency, voltage=voltage, cycles=cycles, waveform=waveform, dt=dt,
              tolerance=tolerance, cells=cells, set=set),
        width,
        height,
        camera,
        msaa,
        springs,
        coloring,
        trace,
        exaggeration,
        hud,
    )
    return Image(png=bytes(out["png"]), rgba=out["rgba"], flap_deg=out["flap_deg"], adapter=out["adapter"])
