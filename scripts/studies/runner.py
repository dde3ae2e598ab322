"""Running one level of a study in its directory: prepare, Allrun, report, ``level.json``.

`run_level` is what every back-end runs, once per level: the local back-end calls it in
turn, a job array runs ``python -m studies run-level STUDY_DIR --index I`` in each task
(``jobs.txt`` lists them). It writes ``levels/<name>/level.json`` (atomically) with the
outcome:

- ``finished``: the Allrun ended with status 0 and the report was written;
- ``refused``: the Allrun refused the case before compute: its ``runCheck`` (``python -m
  casesetup check``) ended it with status `EXIT_REFUSED`, or a check step's
  ``log.<step>.failed`` is one of `CHECK_STEPS`; ``message`` holds the ``error:`` lines;
- ``failed``: any other step failed (``failedStep``, ``message``: its last lines);
- ``reportFailed``: the run finished but its report did not;
- ``unavailable``: the level cannot run with this tree (``message`` says why).

The wall time of a level is the elapsed time of its Allrun measured here (``elapsed``,
what a user waits for); a preparation (the steady air of a frozen-air level, once per
mesh) is timed apart (``prepareElapsed``). ``loadBefore``/``loadAfter`` are the 1-minute
load averages, to say what else was running.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from casesetup import load_parameters, set_parameters

from studies.plan import Level, Study, clone_case, load_study

LEVEL_FILE = "level.json"
# An Allrun whose `runCheck` (scripts/RunFunctions) refused the case exits with this.
EXIT_REFUSED = 2
STUDY_LOG = "log.study"

# Allrun steps that check the case before any compute (their log names): a failure of
# one of them is a refusal, not a failed run.
CHECK_STEPS = (
    "casesetup",
    "demVariables",
    "timestepGuard",
    "checkTimestep",
    "couplingCheck",
    "check",
)

# Fields of a steady air solution that a frozen-air level starts from.
STEADY_AIR_FIELDS = ("U", "p", "k", "epsilon", "nut")
# Sections of caseParameters a steady-air run copies from its level (same mesh and air).
STEADY_AIR_SECTIONS = ("geometry", "mesh", "air")

ROOT = Path(__file__).resolve().parents[2]


@dataclass(frozen=True)
class LevelResult:
    """What `run_level` recorded in ``level.json``."""

    name: str
    status: str
    data: dict[str, Any]


def read_level_result(level_dir: Path) -> dict[str, Any] | None:
    """``level.json`` of a level directory, or None if the level has not been run."""
    path = level_dir / LEVEL_FILE
    if not path.is_file():
        return None
    return json.loads(path.read_text())


def _write_result(level_dir: Path, data: dict[str, Any]) -> None:
    from postprocessing.atomic import write_atomically

    level_dir.mkdir(parents=True, exist_ok=True)
    write_atomically(level_dir / LEVEL_FILE, json.dumps(data, indent=2) + "\n")


def run_environment() -> dict[str, str]:
    """The environment of a level's run: this one, with ``SHOTCRETE_ROOT`` set."""
    env = dict(os.environ)
    env.setdefault("SHOTCRETE_ROOT", str(ROOT))
    return env


def _failed_step(level_dir: Path) -> tuple[str | None, str]:
    """The step whose log ends in ``.failed``, and its error lines (or last lines)."""
    failed = sorted(level_dir.glob("log.*.failed"))
    if not failed:
        return None, ""
    step = failed[0].name[len("log.") : -len(".failed")]
    lines = failed[0].read_text(errors="replace").splitlines()
    errors = [line for line in lines if line.startswith("error:")]
    return step, "\n".join(errors or lines[-15:])


def prepare_steady_air(level_dir: Path, allrun: list[str]) -> Path:
    """Give a frozen-air level its air: a steady solution of cases/nozzleAir on its mesh.

    ``cases/nozzleAir`` (the air alone, same geometry and shared air dictionaries) is
    cloned into ``<level>/steadyAir``, its ``geometry``, ``mesh`` and ``air`` parameters
    set to the level's, ``cfd/mode`` steady, and run with the level's command. Its mesh
    (``constant/polyMesh``, the DEM walls ``constant/geometry``) and its latest fields
    `STEADY_AIR_FIELDS` then become the level's mesh and ``0/`` fields, and the level's
    ``log.mesh`` records that, so its Allrun does not mesh again (the fields belong to
    this mesh, cell by cell).

    Raises
    ------
    RuntimeError
        The steady run failed (its failed step and lines are in the message).
    """
    air_dir = level_dir / "steadyAir"
    level_params = load_parameters(level_dir)
    if not air_dir.exists():
        clone_case(ROOT / "cases" / "nozzleAir", air_dir)
        air_params = load_parameters(air_dir)
        entries = {
            name: value
            for name, value in level_params.flat()
            if name.split("/")[0] in STEADY_AIR_SECTIONS and air_params.has(name)
        }
        entries["cfd/mode"] = "steady"
        set_parameters(air_dir, entries)
    with (air_dir / STUDY_LOG).open("a") as log:
        proc = subprocess.run(
            allrun, cwd=air_dir, stdout=log, stderr=subprocess.STDOUT, env=run_environment()
        )
    if proc.returncode != 0:
        step, message = _failed_step(air_dir)
        raise RuntimeError(f"{air_dir}: steady air failed in step {step}: {message}")
    times = sorted(
        (p for p in air_dir.iterdir() if p.is_dir() and _is_time(p.name) and float(p.name) > 0),
        key=lambda p: float(p.name),
    )
    if not times:
        raise RuntimeError(f"{air_dir}: the steady air run wrote no solution")
    latest = times[-1]
    for name in ("polyMesh", "geometry"):
        target = level_dir / "constant" / name
        if target.exists():
            shutil.rmtree(target)
        shutil.copytree(air_dir / "constant" / name, target)
    for name in STEADY_AIR_FIELDS:
        shutil.copyfile(latest / name, level_dir / "0" / name)
    (level_dir / "log.mesh").write_text(
        f"mesh and 0/{{{','.join(STEADY_AIR_FIELDS)}}} copied from the steady air solution "
        f"{latest} (python -m studies, frozen-air level)\n"
    )
    return latest


def _is_time(name: str) -> bool:
    try:
        float(name)
    except ValueError:
        return False
    return True


def _start_over(level_dir: Path) -> None:
    """Remove a level's results before it is run again, with the case's own ``Allclean``
    (it removes the study's log of the earlier run too; ``Allrun -fresh`` would remove it
    while the run writes to it). A case without one is run again over its results."""
    clean = level_dir / "Allclean"
    if clean.is_file():
        subprocess.run([str(clean)], cwd=level_dir, check=True, capture_output=True)


def run_level(
    study_dir: str | Path,
    name: str,
    rerun: bool = False,
    nice: int = 0,
    report: bool = True,
) -> LevelResult:
    """Run one level of a study and record its outcome in ``level.json``.

    Parameters
    ----------
    study_dir : str or Path
    name : str
        The level.
    rerun : bool, default: False
        Run again a level that has a ``level.json``, from the start (`_start_over`: the
        Allrun would otherwise refuse results made from other inputs, or skip them).
    nice : int, default: 0
        Niceness of the run (``nice -n``).
    report : bool, default: True
        Write the level's report after a finished run (with the study's window).

    Returns
    -------
    LevelResult
    """
    study = load_study(study_dir)
    level = study.level(name)
    level_dir = study.level_dir(name)
    if level.unavailable is not None:
        data = {"name": name, "status": "unavailable", "message": level.unavailable}
        _write_result(level_dir, data)
        return LevelResult(name, "unavailable", data)
    done = read_level_result(level_dir)
    if done is not None and not rerun and done.get("status") != "running":
        return LevelResult(name, done["status"], done)
    command = study.commands[name]
    if done is not None and rerun:
        _start_over(level_dir)
    prefix = ["nice", "-n", str(nice)] if nice else []
    data: dict[str, Any] = {
        "name": name,
        "status": "running",
        "command": command,
        "started": datetime.now(UTC).isoformat(timespec="seconds"),
        "host": os.uname().nodename,
        "loadBefore": os.getloadavg()[0],
    }
    _write_result(level_dir, data)
    try:
        if level.prepare == "steadyAir":
            start = time.perf_counter()
            data["steadyAir"] = str(prepare_steady_air(level_dir, prefix + command))
            data["prepareElapsed"] = time.perf_counter() - start
        start = time.perf_counter()
        log_path = level_dir / STUDY_LOG
        offset = log_path.stat().st_size if log_path.exists() else 0
        with log_path.open("a") as log:
            proc = subprocess.run(
                prefix + command,
                cwd=level_dir,
                stdout=log,
                stderr=subprocess.STDOUT,
                env=run_environment(),
            )
        data["elapsed"] = time.perf_counter() - start
        data["returncode"] = proc.returncode
    except RuntimeError as exc:
        data.update(status="failed", failedStep="steadyAir", message=str(exc))
        _write_result(level_dir, data)
        return LevelResult(name, "failed", data)
    data["loadAfter"] = os.getloadavg()[0]
    data["ended"] = datetime.now(UTC).isoformat(timespec="seconds")
    if proc.returncode != 0:
        step, message = _failed_step(level_dir)
        output = log_path.read_text(errors="replace")[offset:].splitlines()
        errors = [line for line in output if line.startswith("error:")]
        if step is None and proc.returncode == EXIT_REFUSED and errors:
            step, message = "check", "\n".join(errors)
        data["failedStep"] = step
        data["message"] = message or "\n".join(output[-15:])
        data["status"] = "refused" if step in CHECK_STEPS else "failed"
    elif report:
        data.update(_report(level_dir, study))
    else:
        data["status"] = "finished"
    _write_result(level_dir, data)
    return LevelResult(name, data["status"], data)


def report_command(level_dir: Path, window: list[float] | None) -> list[str]:
    """The report of a level: no renders (the study needs the metrics), the study's window."""
    cmd = [sys.executable, "-m", "postprocessing", "report", str(level_dir), "--no-renders"]
    if window is not None:
        cmd += ["--window", *(f"{t:.12g}" for t in window)]
    return cmd


def _report(level_dir: Path, study: Study) -> dict[str, Any]:
    proc = subprocess.run(
        report_command(level_dir, study.window),
        capture_output=True,
        text=True,
        env=run_environment(),
    )
    if proc.returncode != 0:
        return {"status": "reportFailed", "message": proc.stderr.strip()}
    return {"status": "finished", "report": proc.stdout.strip()}


def level_by_index(study: Study, index: int) -> Level:
    """The level of line ``index`` (0-based) of ``jobs.txt``: the runnable levels in order."""
    runnable = [level for level in study.levels if level.unavailable is None]
    if not 0 <= index < len(runnable):
        raise IndexError(
            f"{study.directory}: index {index} outside 0..{len(runnable) - 1} "
            f"({len(runnable)} runnable levels)"
        )
    return runnable[index]
