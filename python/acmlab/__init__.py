"""acmlab from Python: the piezo-driven compliant flap as a rapier3d multibody.

Every call runs the same library as the ``acmlab`` command line, with the GIL released, and
returns the CLI's numbers: :func:`simulate` a :class:`Run` (numpy series, the summary of
``acmlab simulate --json``), :func:`study` and :func:`sweep` pandas DataFrames with the CLI's
columns, :func:`fit` a :class:`FitResult`, :func:`modes` the linearised modes and
:func:`render` an :class:`Image`, :func:`sobol_indices` and :func:`study_indices` Sobol
indices. A study runs on the local pool or on the caller's engine (``executor=``: a dask
``Client``, a ``concurrent.futures`` pool, a map callable such as Ray's ``Pool().map``).
Ctrl-C stops a run; ``progress=True`` draws a bar.

The names live in modules by topic (``_simulate``, ``_study``, ``_engines``,
``_sensitivity``, …); this module hands them on.
"""

from __future__ import annotations

from ._acmlab import Preset, __version__
from ._common import Progress
from ._errors import (
    AcmlabError,
    MeasurementError,
    OutputError,
    PresetError,
    RenderError,
    SimulationError,
    SpecError,
    UnknownKeyError,
)
from ._fit import FitResult, fit
from ._fmu import export_fmu
from ._modes import Mode, Modes, modes
from ._render import Image, render
from ._sensitivity import sobol_indices, study_indices
from ._shaping import Shaper, shaper
from ._simulate import Run, simulate
from ._study import iter_study, study, sweep

__all__ = [
    "AcmlabError",
    "FitResult",
    "Image",
    "MeasurementError",
    "Mode",
    "Modes",
    "OutputError",
    "Preset",
    "PresetError",
    "Progress",
    "RenderError",
    "Run",
    "Shaper",
    "SimulationError",
    "SpecError",
    "UnknownKeyError",
    "__version__",
    "export_fmu",
    "fit",
    "iter_study",
    "modes",
    "render",
    "shaper",
    "simulate",
    "sobol_indices",
    "study",
    "study_indices",
    "sweep",
]
