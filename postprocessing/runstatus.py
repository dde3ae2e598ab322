"""Whether a run is complete: the report's headline and ``--strict`` exit status.

A run is **incomplete** when any of these holds (each gives one reason):

- never run: no solver log, no ledger, no time directory beyond 0 and no DEM output;
- its ledger (``ledger.jsonl``, scripts/runcontrol) ends with an attempt that failed,
  was stopped at a checkpoint, or has no end line (killed, or still running);
- an Allrun step failed (``log.<step>.failed``);
- an OpenFOAM solver's log has no final ``End`` line;
- a DEM output is still named ``.part`` (the DEM did not end cleanly): an event file,
  the mass balance;
- a transient solver's latest time directory is before the end time of
  ``system/controlDict``.

A directory that has complete outputs but neither logs nor a ledger (e.g. outputs
copied from elsewhere) is not called incomplete: nothing says it is.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from postprocessing.runinfo import RunInfo

_END_TIME = re.compile(r"^\s*endTime\s+([0-9.eE+-]+)\s*;", re.M)
_SOLVERS = ("cfdDemFoam", "simpleFoam", "pimpleFoam")
# Transient solvers end at endTime; a steady one may stop earlier on its residuals.
_TRANSIENT = ("cfdDemFoam", "pimpleFoam")


@dataclass(frozen=True)
class RunStatus:
    """Complete or not, and why not.

    Attributes
    ----------
    complete : bool
    reasons : list of str
        Why the run is incomplete (empty when complete).
    attempts : list of dict
        The ledger's attempts (start and end fields), oldest first.
    """

    complete: bool
    reasons: list[str] = field(default_factory=list)
    attempts: list[dict] = field(default_factory=list)

    @property
    def headline(self) -> str:
        """``complete`` or ``INCOMPLETE: reason; reason``."""
        return "complete" if self.complete else "INCOMPLETE: " + "; ".join(self.reasons)


def _ledger_reasons(attempts: list[dict]) -> list[str]:
    if not attempts:
        return []
    last = attempts[-1]
    n, step = last.get("attempt"), last.get("step")
    status = last.get("status")
    if status == "completed":
        return []
    if status == "checkpointed":
        return [
            f"attempt {n} of {step} stopped at the checkpoint t = {last.get('reached')} s "
            "(./Allrun resumes it)"
        ]
    if status == "killed":
        return [
            f"attempt {n} of {step} (started {last.get('started')}) has no end: killed, "
            "or still running"
        ]
    return [f"attempt {n} of {step} failed (exit status {last.get('exitCode')})"]


def _latest_time(case: Path) -> float | None:
    times = []
    for parent in (case, case / "processor0"):
        if parent.is_dir():
            for p in parent.iterdir():
                try:
                    times.append(float(p.name))
                except ValueError:
                    continue
    return max(times) if times else None


def _end_time(case: Path) -> float | None:
    """endTime of system/controlDict (a number, or $/section/key of caseParameters)."""
    control = case / "system" / "controlDict"
    if not control.is_file():
        return None
    text = control.read_text(errors="replace")
    match = _END_TIME.search(text)
    if match:
        return float(match.group(1))
    ref = re.search(r"^\s*endTime\s+\$/(\S+?)\s*;", text, re.M)
    if ref:
        from casesetup import ParameterError, load_parameters

        try:
            return load_parameters(case).scalar(ref.group(1))
        except (ParameterError, FileNotFoundError):
            return None
    return None


def run_status(case: Path, info: RunInfo) -> RunStatus:
    """The completeness of the run in ``case`` (see the module docstring)."""
    from runcontrol.ledger import attempts as ledger_attempts

    attempts = ledger_attempts(case)
    reasons = _ledger_reasons(attempts)
    reasons += [
        f"step {log.step} failed ({log.path.name})" for log in info.logs if log.status == "failed"
    ]
    solver_logs = [log for log in info.logs if log.application in _SOLVERS]
    reasons += [
        f"{log.path.name} has no final End line"
        for log in solver_logs
        if log.status == "incomplete"
    ]
    post = case / "DEM" / "post"
    parts = sorted(post.glob("events/events.*.bin.part"))
    parts += sorted(post.glob("massBalance.dat.part"))
    if parts:
        names = ", ".join(str(p.relative_to(case)) for p in parts)
        reasons.append(f"the DEM did not end cleanly ({names} still .part)")
    latest = _latest_time(case)
    end = _end_time(case)
    has_outputs = (latest is not None and latest > 0) or any(post.glob("particles_*.vtk"))
    transient = any(log.application in _TRANSIENT for log in solver_logs)
    if transient and latest is not None and end is not None and latest < end * (1 - 1e-9):
        reasons.append(f"the latest time directory is t = {latest:g} s of endTime {end:g} s")
    if not attempts and not info.logs and not has_outputs and not parts:
        reasons.append("never run: no log, no ledger, no results")
    # one reason per fact, in order
    unique = list(dict.fromkeys(reasons))
    return RunStatus(complete=not unique, reasons=unique, attempts=attempts)
