"""The native module of acmlab: conversions between Python and the acmlab library."""

import os
from typing import Any, Callable, ClassVar, Iterator, Mapping, Sequence, final

_Progress = Callable[[int, int | None], Any] | None

__version__: str
OUTPUTS: list[str]
__all__ = [
    "OUTPUTS",
    "Preset",
    "StudyTask",
    "__version__",
    "export_fmu",
    "fit",
    "modes",
    "render",
    "residual_vibration_of",
    "shaper",
    "simulate",
    "sobol_indices",
    "study",
    "study_indices",
    "study_task",
    "merge_parts",
    "sweep",
    "write_part",
]

@final
class Preset:
    """A parameter set of the mechanism (the default demonstrator unless loaded), validated."""

    __hash__: ClassVar[None]  # type: ignore[assignment]
    def __new__(cls) -> Preset: ...
    @staticmethod
    def load(path: str | os.PathLike[str]) -> Preset: ...
    @staticmethod
    def from_toml(text: str) -> Preset: ...
    def to_toml(self) -> str: ...
    def save(self, path: str | os.PathLike[str]) -> None: ...
    def keys(self) -> list[str]: ...
    def items(self) -> list[tuple[str, Any]]: ...
    def to_dict(self) -> dict[str, Any]: ...
    def __getitem__(self, key: str, /) -> Any: ...
    def __setitem__(self, key: str, value: Any, /) -> None: ...
    def __delitem__(self, key: str, /) -> None: ...
    def __contains__(self, key: str, /) -> bool: ...
    def __len__(self) -> int: ...
    def __iter__(self) -> Iterator[str]: ...
    def update(self, values: Mapping[str, Any] | None = None, **more: Any) -> None: ...
    def copy(self) -> Preset: ...
    def __copy__(self) -> Preset: ...
    def __deepcopy__(self, _memo: Any) -> Preset: ...
    def __eq__(self, other: object, /) -> bool: ...
    def __reduce__(self) -> tuple[Any, tuple[str]]: ...

def simulate(
    preset: Preset | None = None,
    base: Mapping[str, Any] | None = None,
    estimate: bool = True,
    progress: _Progress = None,
) -> dict[str, Any]: ...
def study(
    vary: Sequence[str],
    preset: Preset | None = None,
    base: Mapping[str, Any] | None = None,
    sample: str | None = None,
    method: str | None = None,
    seed: int | None = None,
    jobs: int | None = None,
    out: str | None = None,
    resume: bool = False,
    plot: str | None = None,
    chart_output: str | None = None,
    progress: _Progress = None,
    second_order: bool = False,
) -> dict[str, Any]: ...
def sweep(
    preset: Preset | None = None,
    base: Mapping[str, Any] | None = None,
    start: float = 0.1,
    stop: float = 20.0,
    points: int = 40,
    decay: float = 4.0,
    jobs: int | None = None,
    progress: _Progress = None,
) -> dict[str, Any]: ...
def fit(
    measured: str | tuple[Any, Any, str],
    free: Sequence[str],
    preset: Preset | None = None,
    base: Mapping[str, Any] | None = None,
    bounds: Sequence[tuple[str, float, float]] | None = None,
    time_shift: float | None = None,
    angle_offset: float | None = None,
    starts: int = 1,
    seed: int = 1,
    huber: float | None = None,
    fd_step: float = 0.001,
    patience: int = 30,
    jobs: int | None = None,
    progress: _Progress = None,
    damping_model: str | None = None,
) -> dict[str, Any]: ...
def modes(
    preset: Preset | None = None,
    held_voltage: float | None = None,
    base: Mapping[str, Any] | None = None,
) -> str: ...
def render(
    time: float,
    preset: Preset | None = None,
    base: Mapping[str, Any] | None = None,
    width: int = 1280,
    height: int = 720,
    camera: str = "front",
    msaa: int = 4,
    springs: bool = False,
    coloring: str = "material",
    trace: bool = False,
    exaggeration: float = 1.0,
    hud: bool = True,
) -> dict[str, Any]: ...
def shaper(
    kind: str,
    f_hz: float | Sequence[float],
    zeta: float | Sequence[float],
    tolerance: float = 0.05,
    band: tuple[float, float] | None = None,
) -> tuple[list[float], list[float]]: ...
def residual_vibration_of(
    times: Sequence[float], amplitudes: Sequence[float], f_hz: float, zeta: float
) -> float: ...
def sobol_indices(
    y: Sequence[float],
    num_vars: int,
    second_order: bool = False,
    num_resamples: int = 100,
    conf_level: float = 0.95,
    seed: int = 1,
) -> dict[str, Any]: ...
def study_indices(
    header: Sequence[str],
    rows: Sequence[Sequence[str]],
    keys: Sequence[str],
    outputs: Sequence[str],
    design: str | None = None,
    num_resamples: int = 100,
    conf_level: float = 0.95,
    seed: int = 1,
) -> dict[str, Any]: ...
def study_task(
    vary: Sequence[str],
    preset: Preset | None = None,
    base: Mapping[str, Any] | None = None,
    sample: str | None = None,
    method: str | None = None,
    seed: int | None = None,
    second_order: bool = False,
) -> dict[str, Any]: ...
@final
class StudyTask:
    """A study rebuilt from its spec text in this process, to run its points."""

    def __new__(cls, spec: str) -> StudyTask: ...
    @property
    def spec_hash(self) -> str: ...
    @property
    def total_points(self) -> int: ...
    def run(self, indices: Sequence[int]) -> list[list[str]]: ...
    def failed_rows(self, indices: Sequence[int], reason: str) -> list[list[str]]: ...

def write_part(manifest: str, rows: Sequence[Sequence[str]], path: str | os.PathLike[str]) -> None: ...
def merge_parts(
    parts: Sequence[str | os.PathLike[str]],
    out: str | os.PathLike[str],
    plot: str | os.PathLike[str] | None = None,
    chart_output: str | None = None,
) -> dict[str, Any]: ...
def export_fmu(
    path: str | os.PathLike[str],
    preset: Preset | None = None,
    base: Mapping[str, Any] | None = None,
    library: str | os.PathLike[str] | None = None,
    stop: float | None = None,
    step: float = 0.01,
) -> str: ...
