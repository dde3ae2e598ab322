"""A study: its levels (a case clone each, with its parameters set) and ``study.json``.

A study directory holds ``study.json`` (what was planned: the case, the levels, their
parameters and commands), ``jobs.txt`` (one ``python -m studies run-level`` line per
level, for a job array) and ``levels/<name>/``, one clone of the case per level. The
parameters of a level are set in its clone's ``caseParameters`` with
`casesetup.set_parameters` only, and only where the case already has them: a name the
case does not know is refused (a typo would otherwise be a silent no-op).
"""

from __future__ import annotations

import json
import shutil
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from casesetup import ParameterError, load_parameters, set_parameters

STUDY_FORMAT = "shotcrete-study"
STUDY_VERSION = 1
STUDY_FILE = "study.json"
JOBS_FILE = "jobs.txt"
LEVELS_DIR = "levels"

# What a clone leaves behind: results of earlier runs, reports and studies of the case.
_NOT_CLONED = (
    "processor*",
    "postProcessing",
    "log.*",
    "[1-9]*",
    "0.*",
    "report",
    "studies",
    ".report.*",
)
_NOT_CLONED_DEM = ("post", "caseParameters.lmp")


@dataclass(frozen=True)
class Level:
    """One level of a study: a name, what it varies, and the parameters it sets.

    Attributes
    ----------
    name : str
        Directory name under ``levels/`` (letters, digits, ``.-_``).
    axis : str
        What the level varies (``base``, ``mesh``, ``maxCo``, ``demStep``,
        ``couplingInterval``, ``smoothing``, ``mode``, ``reference``, or a suite case).
    parameters : dict
        ``section/key`` -> value, set in the clone's ``caseParameters``.
    description : str
        One line for the table.
    mesh_factor : float or None
        The mesh level's size factor h (``mesh/levelFactors``) for Richardson
        extrapolation; None for levels outside the mesh group.
    prepare : str or None
        A preparation step before the run: ``steadyAir`` (a frozen-air level takes its
        air from a steady solution on its mesh, `studies.runner.prepare_steady_air`).
    unavailable : str or None
        Why the level cannot run with this tree (then it is listed, never run).
    """

    name: str
    axis: str
    parameters: dict[str, Any] = field(default_factory=dict)
    description: str = ""
    mesh_factor: float | None = None
    prepare: str | None = None
    unavailable: str | None = None


@dataclass
class Study:
    """A planned study, as written in ``study.json``."""

    kind: str
    case: str
    directory: str
    reference: str | None
    base: str | None
    levels: list[Level]
    commands: dict[str, list[str]]
    window: list[float] | None = None
    reference_metrics: str | None = None
    created: str = ""
    options: dict[str, Any] = field(default_factory=dict)

    def level(self, name: str) -> Level:
        """The level called ``name``; KeyError naming the known ones otherwise."""
        for level in self.levels:
            if level.name == name:
                return level
        raise KeyError(f"no level {name!r} in {self.directory}: {', '.join(self.names)}")

    @property
    def names(self) -> list[str]:
        """Level names, in plan order."""
        return [level.name for level in self.levels]

    def level_dir(self, name: str) -> Path:
        """``levels/<name>`` of the study."""
        return Path(self.directory) / LEVELS_DIR / name

    def to_dict(self) -> dict[str, Any]:
        """The ``study.json`` content."""
        data = asdict(self)
        return {"format": STUDY_FORMAT, "version": STUDY_VERSION, **data}


def load_study(directory: str | Path) -> Study:
    """Read ``study.json`` of a study directory.

    Raises
    ------
    FileNotFoundError, ValueError
        No ``study.json``, or not a study of this format.
    """
    path = Path(directory) / STUDY_FILE
    data = json.loads(path.read_text())
    if data.get("format") != STUDY_FORMAT or data.get("version") != STUDY_VERSION:
        raise ValueError(f"{path}: not a {STUDY_FORMAT} file of version {STUDY_VERSION}")
    levels = [Level(**level) for level in data["levels"]]
    keep = {k: v for k, v in data.items() if k not in ("format", "version", "levels")}
    return Study(levels=levels, **keep)


def write_study(study: Study) -> None:
    """Write ``study.json`` and ``jobs.txt`` (a complete file or the previous one)."""
    from postprocessing.atomic import write_atomically

    root = Path(study.directory)
    write_atomically(root / STUDY_FILE, json.dumps(study.to_dict(), indent=2) + "\n")
    lines = [
        f"python -m studies run-level {root} {level.name}"
        for level in study.levels
        if level.unavailable is None
    ]
    write_atomically(root / JOBS_FILE, "\n".join(lines) + "\n")


def clone_case(source: Path, dest: Path) -> Path:
    """Copy a case's inputs (no results, reports or studies) to ``dest``."""
    shutil.copytree(source, dest, ignore=shutil.ignore_patterns(*_NOT_CLONED), symlinks=True)
    dem = dest / "DEM"
    for name in _NOT_CLONED_DEM:
        target = dem / name
        if target.is_dir():
            shutil.rmtree(target)
        elif target.exists():
            target.unlink()
    return dest


def check_parameter_names(case: Path, parameters: Mapping[str, Any]) -> None:
    """Refuse parameters the case's ``caseParameters`` does not have.

    Raises
    ------
    casesetup.ParameterError
        Naming the parameter and the file.
    """
    params = load_parameters(case)
    for name in parameters:
        if not params.has(name):
            raise ParameterError(
                f"{params.source}: parameter {name} is missing; a study sets only "
                "parameters the case already has"
            )


def plan_study(
    kind: str,
    case: str | Path,
    directory: str | Path,
    levels: Sequence[Level],
    commands: Mapping[str, list[str]],
    reference: str | None = None,
    base: str | None = None,
    window: Sequence[float] | None = None,
    reference_metrics: str | Path | None = None,
    options: Mapping[str, Any] | None = None,
) -> Study:
    """Clone the case per level, set each level's parameters, write ``study.json``.

    A level directory that exists already is kept as it is (a study is resumed, not
    replanned); its parameters must be the planned ones.

    Parameters
    ----------
    kind : str
        ``ladder`` or ``stiff``.
    case : str or Path
        The case directory cloned.
    directory : str or Path
        The study directory (created).
    levels : sequence of Level
    commands : mapping of str to list of str
        Level name -> the command that runs it in its directory (`studies.backends`).
    reference, base : str, optional
        Level names: the errors are taken against ``reference``; ``base`` is the level
        the others vary from.
    window : (float, float), optional
        The analysis window of every level's report; None: the reference's steady part.
    reference_metrics : str or Path, optional
        A ``metrics.json`` to take the errors against instead of the reference level's.
    options : mapping, optional
        Back-end and run options, recorded.

    Raises
    ------
    casesetup.ParameterError
        A level sets a parameter the case does not have.
    ValueError
        Two levels share a name, or ``reference``/``base`` is not a level.
    """
    case = Path(case).resolve()
    root = Path(directory).resolve()
    names = [level.name for level in levels]
    if len(set(names)) != len(names):
        raise ValueError(f"level names repeat: {', '.join(names)}")
    for role, name in (("reference", reference), ("base", base)):
        if name is not None and name not in names:
            raise ValueError(f"{role} level {name!r} is not one of {', '.join(names)}")
    for level in levels:
        check_parameter_names(case, level.parameters)
    (root / LEVELS_DIR).mkdir(parents=True, exist_ok=True)
    for level in levels:
        if level.unavailable is not None:
            continue
        dest = root / LEVELS_DIR / level.name
        if not dest.exists():
            clone_case(case, dest)
            set_parameters(dest, level.parameters)
        else:
            _check_planned(dest, level)
    study = Study(
        kind=kind,
        case=str(case),
        directory=str(root),
        reference=reference,
        base=base,
        levels=list(levels),
        commands={k: list(v) for k, v in commands.items()},
        window=None if window is None else [float(t) for t in window],
        reference_metrics=None if reference_metrics is None else str(reference_metrics),
        created=datetime.now(UTC).isoformat(timespec="seconds"),
        options=dict(options or {}),
    )
    write_study(study)
    return study


def _check_planned(dest: Path, level: Level) -> None:
    params = load_parameters(dest)
    for name, value in level.parameters.items():
        have = params.get(name)
        if _normal(have) != _normal(value):
            raise ValueError(
                f"{dest}: exists with {name} = {have!r}, planned {value!r}; "
                "remove the level directory to replan it"
            )


def _normal(value: Any) -> Any:
    if isinstance(value, (list, tuple)):
        return [_normal(v) for v in value]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return value
    return float(f"{float(value):.12g}")
