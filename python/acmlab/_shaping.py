"""Input shaping: :func:`shaper` and its :class:`Shaper`."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from . import _acmlab


@dataclass(frozen=True)
class Shaper:
    """An input shaper: impulses at exact ``times`` (s) with ``amplitudes`` (summing to 1),
    designed for ``modes`` ((f_n Hz undamped, ζ) pairs)."""

    kind: str
    times: np.ndarray
    amplitudes: np.ndarray
    modes: tuple[tuple[float, float], ...]

    @property
    def duration(self) -> float:
        """Time of the last impulse, s (the delay the shaper adds to a command)."""
        return float(self.times[-1])

    def residual(self, f_hz: float, zeta: float | None = None) -> float:
        """Residual vibration (share of the unshaped) on a mode of undamped natural frequency
        ``f_hz`` and damping ``zeta`` (default: the first designed mode's)."""
        z = self.modes[0][1] if zeta is None else zeta
        return _acmlab.residual_vibration_of(
            [float(t) for t in self.times], [float(a) for a in self.amplitudes],
            float(f_hz), float(z),
        )


def shaper(
    kind: str,
    f_hz: float | Sequence[float],
    zeta: float | Sequence[float],
    *,
    tolerance: float = 0.05,
    band: tuple[float, float] | None = None,
) -> Shaper:
    """The impulses of an input shaper (``acmlab shaper``): ``kind`` one of ``zv``, ``mzv``,
    ``zvd``, ``zvdd``, ``ei``, ``ei2``, ``ei3``, ``si``; ``f_hz`` the undamped natural
    frequency of the mode (a list: one shaper per mode, convolved), ``zeta`` its damping ratio
    (one, or one per mode); ``tolerance`` the insensitive shapers' V_tol, ``band`` (low, high)
    Hz the band ``si`` holds it over (default ±10 % about the mode)."""
    times, amplitudes = _acmlab.shaper(kind, f_hz, zeta, tolerance, band)
    fs = [float(f_hz)] if isinstance(f_hz, (int, float)) else [float(f) for f in f_hz]
    zs = [float(zeta)] if isinstance(zeta, (int, float)) else [float(z) for z in zeta]
    modes = tuple((f, zs[0] if len(zs) == 1 else zs[i]) for i, f in enumerate(fs))
    return Shaper(
        kind=kind,
        times=np.asarray(times, dtype=np.float64),
        amplitudes=np.asarray(amplitudes, dtype=np.float64),
        modes=modes,
    )
