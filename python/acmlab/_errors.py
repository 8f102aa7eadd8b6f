"""acmlab's exceptions: each is an :class:`AcmlabError` and the builtin a Python user
catches; ``str(e)`` is the command line's one-line message, naming the field and the
allowed range."""

from __future__ import annotations


class AcmlabError(Exception):
    """Base class of every error acmlab raises."""


class PresetError(AcmlabError, ValueError):
    """A preset value outside its allowed range or of the wrong type."""


class UnknownKeyError(AcmlabError, KeyError):
    """A preset key or table the schema does not have (a typo)."""

    def __str__(self) -> str:
        # KeyError would quote the message; the CLI's line reads better as it is.
        return str(self.args[0]) if self.args else ""


class MeasurementError(AcmlabError, ValueError):
    """A measured curve that cannot be read or fitted."""


class SpecError(AcmlabError, ValueError):
    """A study's or a fit's specification that cannot run."""


class SimulationError(AcmlabError, RuntimeError):
    """A run that failed (diverged, or could not be built)."""


class RenderError(AcmlabError, RuntimeError):
    """No renderer (not even a software one) or a device error."""


class OutputError(AcmlabError, OSError):
    """A file or folder that cannot be read or written."""
