"""Checkpoints of a coupled run, and what a resume from one discards.

A checkpoint of time T (coupling/src/checkpoint/demCheckpoint.H) is the time directory
T (every ``processor*/T`` of a parallel run), the DEM restart ``DEM/restart/<T>.restart``
and ``T/uniform/couplingState``, written last, which names the restart and ends with
``complete yes;``. Only a time with all of them counts.

Resuming from T removes what an earlier attempt wrote after T (it is computed again,
and would otherwise be mixed with the new attempt's outputs): later time directories,
later DEM restarts, particle snapshots after T's DEM step, rows of
``DEM/post/massBalance.dat`` after T, ``postProcessing/<name>/<start>`` directories of
attempts that started after T. The event files are cut back by the DEM itself (fix
collision/events keeps each rank's file position in the restart). Every removal is
listed for the run ledger.
"""

from __future__ import annotations

import re
import shutil
from dataclasses import dataclass
from pathlib import Path

from casesetup.atomic import write_atomic

STATE = Path("uniform") / "couplingState"
_ENTRY = re.compile(r"^\s*(\w+)\s+([^;]+);", re.M)
_TIME_NAME = re.compile(r"^[0-9][0-9.eE+-]*$")
# Time names are written with 8 significant digits (controlDict timePrecision).
_SAME_TIME = 1e-9


@dataclass(frozen=True)
class Checkpoint:
    """One complete checkpoint.

    Attributes
    ----------
    name : str
        The time directory's name.
    time : float
        [s]
    dem_restart : Path
    dem_step : int
    n_procs : int
    """

    name: str
    time: float
    dem_restart: Path
    dem_step: int
    n_procs: int


def _time(name: str) -> float | None:
    if not _TIME_NAME.match(name):
        return None
    try:
        return float(name)
    except ValueError:
        return None


def time_dirs(parent: Path) -> list[tuple[float, Path]]:
    """Time directories of ``parent`` (a case or a processor directory), by time."""
    if not parent.is_dir():
        return []
    out = [(t, p) for p in parent.iterdir() if p.is_dir() and (t := _time(p.name)) is not None]
    return sorted(out, key=lambda item: item[0])


def _later(t: float, than: float) -> bool:
    return t > than + _SAME_TIME * max(1.0, abs(than))


def processor_dirs(case: Path) -> list[Path]:
    """``processor<N>`` directories of a decomposed case, by N."""
    dirs = [p for p in case.glob("processor*") if p.is_dir() and p.name[9:].isdigit()]
    return sorted(dirs, key=lambda p: int(p.name[9:]))


def _state(path: Path) -> dict[str, str] | None:
    if not path.is_file():
        return None
    entries = {k: v.strip().strip('"') for k, v in _ENTRY.findall(path.read_text(errors="replace"))}
    return entries if entries.get("complete") == "yes" else None


def checkpoints(case: Path) -> list[Checkpoint]:
    """The complete checkpoints of the case, oldest first."""
    procs = processor_dirs(case)
    candidates = {name: t for t, p in time_dirs(case) if t > 0 for name in [p.name]}
    for proc in procs:
        for t, p in time_dirs(proc):
            if t > 0:
                candidates.setdefault(p.name, t)
    out = []
    for name, t in sorted(candidates.items(), key=lambda item: item[1]):
        state = _state(case / name / STATE)
        if state is None and procs:
            state = _state(procs[0] / name / STATE)
        if state is None:
            continue
        n = int(state.get("nProcs", "1"))
        if n > 1 and any(_state(case / f"processor{k}" / name / STATE) is None for k in range(n)):
            continue
        restart = case / "DEM" / "restart" / state.get("demRestart", "")
        if not restart.is_file():
            continue
        out.append(Checkpoint(name, t, restart, int(float(state.get("demStep", "0"))), n))
    return out


def latest(case: Path) -> Checkpoint | None:
    """The newest complete checkpoint, or None."""
    found = checkpoints(case)
    return found[-1] if found else None


def _remove(path: Path, case: Path, removed: list[str]) -> None:
    if path.is_dir():
        shutil.rmtree(path)
    else:
        path.unlink()
    removed.append(str(path.relative_to(case)))


def _cut_mass_balance(case: Path, after: float, removed: list[str]) -> None:
    post = case / "DEM" / "post"
    done, part = post / "massBalance.dat", post / "massBalance.dat.part"
    if done.is_file() and not part.is_file():
        done.rename(part)  # the run goes on: not complete any more
    if not part.is_file():
        return
    kept, cut = [], 0
    for line in part.read_text().splitlines(keepends=True):
        fields = line.split()
        try:
            late = bool(fields) and not line.startswith("#") and _later(float(fields[0]), after)
        except ValueError:
            late = False
        if late:
            cut += 1
        else:
            kept.append(line)
    if cut:
        write_atomic(part, "".join(kept))
        removed.append(f"{part.relative_to(case)}: {cut} rows after t = {after:g} s")


def prepare_resume(case: Path, checkpoint: Checkpoint) -> list[str]:
    """Remove what was written after ``checkpoint``; return what was removed."""
    removed: list[str] = []
    t = checkpoint.time
    for parent in [case, *processor_dirs(case)]:
        for time, path in time_dirs(parent):
            if _later(time, t):
                _remove(path, case, removed)
    restarts = case / "DEM" / "restart"
    if restarts.is_dir():
        for path in sorted(restarts.iterdir()):
            stem = path.name.removesuffix(".part").removesuffix(".restart")
            late = (time := _time(stem)) is not None and _later(time, t)
            if path.name.endswith(".part") or late:
                _remove(path, case, removed)
    post = case / "DEM" / "post"
    if post.is_dir():
        for path in sorted(post.glob("particles_*.vtk*")):
            digits = path.name.removeprefix("particles_").split(".")[0]
            late = digits.isdigit() and int(digits) > checkpoint.dem_step
            if path.name.endswith(".part") or late:
                _remove(path, case, removed)
    _cut_mass_balance(case, t, removed)
    for fo in sorted((case / "postProcessing").glob("*")):
        for time, path in time_dirs(fo):
            if _later(time, t):
                _remove(path, case, removed)
    return removed


def clear_attempt(case: Path) -> list[str]:
    """Remove the outputs of a solver attempt that left no checkpoint (a fresh start)."""
    removed: list[str] = []
    for parent in [case, *processor_dirs(case)]:
        for time, path in time_dirs(parent):
            if time > 0:
                _remove(path, case, removed)
    for rel in ("DEM/post", "DEM/restart", "postProcessing"):
        if (case / rel).exists():
            _remove(case / rel, case, removed)
    return removed
