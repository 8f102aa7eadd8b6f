"""The mechanism as an FMI 2.0 co-simulation FMU: :func:`export_fmu`."""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from typing import Any, Mapping, Sequence

from . import _acmlab
from ._acmlab import Preset
from ._common import _base


def export_fmu(
    path: str | os.PathLike[str],
    preset: Preset | None = None,
    *,
    set: Mapping[str, Any] | Sequence[str] | None = None,
    library: str | os.PathLike[str] | None = None,
    stop: float | None = None,
    step: float = 0.01,
) -> str:
    """Writes the FMU of ``preset`` (the default demonstrator unless given, with ``set``
    applied) to ``path``, as ``acmlab fmu`` does: ``modelDescription.xml``, the binary
    ``library`` (the ``acmlab-fmu`` crate's ``libacmlab_fmu.so``; default
    ``$ACMLAB_FMU_LIBRARY``, else the one beside the ``acmlab`` command line — ``$ACMLAB_BIN``
    or the first on ``PATH`` —, where cargo builds both) and the preset as its resource;
    ``stop`` and ``step`` are its default experiment's. Returns the FMU's GUID."""
    if library is None and "ACMLAB_FMU_LIBRARY" not in os.environ:
        library = _library_beside_the_cli()
    return _acmlab.export_fmu(
        os.fspath(path), preset, _base(set=set),
        None if library is None else os.fspath(library), stop, float(step),
    )


def _library_beside_the_cli() -> Path | None:
    """``libacmlab_fmu.so`` beside ``$ACMLAB_BIN`` or the ``acmlab`` on ``PATH``, if there."""
    for cli in (os.environ.get("ACMLAB_BIN"), shutil.which("acmlab")):
        if cli:
            beside = Path(cli).resolve().parent / "libacmlab_fmu.so"
            if beside.is_file():
                return beside
    return None
