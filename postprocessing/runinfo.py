"""What ran: solver versions, number of processes and wall time, from the run's logs.

Allrun steps write ``log.<step>`` (``log.<step>.running`` while running,
``log.<step>.failed`` after a failure: scripts/RunFunctions). OpenFOAM applications print
a banner (``Build``, ``Exec``, ``nProcs``) and ``ExecutionTime = .. s  ClockTime = .. s``
each step; LIGGGHTS prints its version on its first line and ``Loop time of .. on N
procs`` after each run.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

_FOAM_BUILD = re.compile(r"^Build\s*:\s*(.+?)\s*$", re.M)
_FOAM_EXEC = re.compile(r"^Exec\s*:\s*(\S+)", re.M)
_FOAM_NPROCS = re.compile(r"^nProcs\s*:\s*(\d+)", re.M)
_FOAM_CLOCK = re.compile(r"ClockTime\s*=\s*([0-9.eE+-]+)\s*s")
_FOAM_END = re.compile(r"^End\s*$", re.M)
_LIGGGHTS_VERSION = re.compile(r"LIGGGHTS \(Version (LIGGGHTS-\S+ [0-9.]+)")
_LIGGGHTS_PROCS = re.compile(r"Loop time of \S+ on (\d+) procs")
_LIGGGHTS_WALL = re.compile(r"Total wall time: (\d+):(\d+):(\d+)")


@dataclass(frozen=True)
class LogInfo:
    """What one log says.

    Attributes
    ----------
    path : Path
    step : str
        The Allrun step (``log.<step>``).
    status : str
        ``finished``, ``running`` (``.running``) or ``failed`` (``.failed``).
    application : str or None
        OpenFOAM ``Exec`` name, or ``liggghts``.
    openfoam_build : str or None
    liggghts_version : str or None
    n_procs : int or None
    wall_time : float or None
        OpenFOAM's last ``ClockTime`` or LIGGGHTS's ``Total wall time`` [s].
    """

    path: Path
    step: str
    status: str
    application: str | None
    openfoam_build: str | None
    liggghts_version: str | None
    n_procs: int | None
    wall_time: float | None


def read_log(path: Path) -> LogInfo:
    """Read the versions, process count, wall time and status of one log."""
    name = path.name.removeprefix("log.")
    status = "finished"
    for suffix in ("running", "failed"):
        if name.endswith("." + suffix):
            name, status = name.removesuffix("." + suffix), suffix
    text = path.read_text(errors="replace")
    build = _FOAM_BUILD.search(text)
    exec_ = _FOAM_EXEC.search(text)
    nprocs = _FOAM_NPROCS.search(text)
    clocks = _FOAM_CLOCK.findall(text)
    liggghts = _LIGGGHTS_VERSION.search(text)
    loop_procs = _LIGGGHTS_PROCS.findall(text)
    wall = _LIGGGHTS_WALL.search(text)
    n_procs = int(nprocs.group(1)) if nprocs else (int(loop_procs[-1]) if loop_procs else None)
    wall_time = None
    if clocks:
        wall_time = float(clocks[-1])
    elif wall:
        h, m, s = (int(g) for g in wall.groups())
        wall_time = float(3600 * h + 60 * m + s)
    if build and status == "finished" and not _FOAM_END.search(text):
        status = "incomplete"
    application = exec_.group(1) if exec_ else ("liggghts" if liggghts else None)
    return LogInfo(
        path=path,
        step=name,
        status=status,
        application=application,
        openfoam_build=build.group(1) if build else None,
        liggghts_version=liggghts.group(1) if liggghts else None,
        n_procs=n_procs,
        wall_time=wall_time,
    )


@dataclass(frozen=True)
class RunInfo:
    """Summary of a run's logs.

    Attributes
    ----------
    logs : tuple of LogInfo
    solvers : dict of str to str
        ``OpenFOAM`` and ``LIGGGHTS`` versions as the logs print them.
    n_procs : int or None
        Largest process count of any log.
    wall_time : float or None
        Sum of the wall times of the logs that report one [s] (OpenFOAM applications:
        last ``ClockTime``, whole seconds; LIGGGHTS alone: ``Total wall time``).
    """

    logs: tuple[LogInfo, ...]
    solvers: dict[str, str]
    n_procs: int | None
    wall_time: float | None


def run_info(case_dir: Path) -> RunInfo:
    """Solver versions, process count and wall time of a run, from its ``log.*`` files.

    Versions: OpenFOAM's ``Build`` line and LIGGGHTS's ``LIGGGHTS (Version ...)`` line,
    the first log that has each. np: the largest ``nProcs`` (OpenFOAM banner) or
    ``Loop time of .. on N procs`` (LIGGGHTS) of any log. Wall time: the sum over the logs
    of OpenFOAM's last ``ClockTime`` (whole seconds) or LIGGGHTS's ``Total wall time``;
    steps that print neither (mesh generation, Python set-up) are not in it. A log still
    named ``.running`` or ``.failed``, or an OpenFOAM log without its final ``End``, has
    that status.

    Parameters
    ----------
    case_dir : Path

    Returns
    -------
    RunInfo
    """
    logs = tuple(read_log(p) for p in sorted(case_dir.glob("log.*")) if p.is_file())
    solvers: dict[str, str] = {}
    for log in logs:
        if log.openfoam_build:
            solvers.setdefault("OpenFOAM", log.openfoam_build)
        if log.liggghts_version:
            solvers.setdefault("LIGGGHTS", log.liggghts_version)
    procs = [log.n_procs for log in logs if log.n_procs is not None]
    times = [log.wall_time for log in logs if log.wall_time is not None]
    return RunInfo(
        logs=logs,
        solvers=solvers,
        n_procs=max(procs) if procs else None,
        wall_time=float(sum(times)) if times else None,
    )
