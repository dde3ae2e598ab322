"""The run ledger ``ledger.jsonl`` of a case: one JSON line per event of its runs.

Every attempt of a solver step (a first run, each resume after a kill or a stop at a
checkpoint) appends a ``start`` line and, unless the machine died, an ``end`` line, so
that the outputs of several attempts are documented as one run:

``start``
    ``attempt`` (1, 2, ...), ``step`` (the Allrun step, e.g. ``cfdDemFoam``),
    ``started`` (ISO 8601, UTC), ``resumedFrom`` (checkpoint time [s] or null),
    ``discarded`` (what the attempt removed: outputs of an earlier attempt after that
    checkpoint), ``nProcs``, ``host``, ``slurmJob``, and the provenance:
    ``revision`` (git revision of the project, ``+dirty`` with local changes),
    ``builds`` (the cache keys of the solver and LIGGGHTS builds), ``parameters``
    (SHA-256 of caseParameters, first 16 hex digits).
``end``
    ``attempt``, ``step``, ``ended``, ``status`` (``completed``: end time reached;
    ``checkpointed``: stopped by a signal after a checkpoint; ``failed``), ``exitCode``,
    ``wallTime`` [s], ``reached`` (last checkpoint time [s] or null).

An attempt with a ``start`` and no ``end`` was killed (or is still running).
"""

from __future__ import annotations

import hashlib
import json
import os
import socket
import subprocess
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

LEDGER_NAME = "ledger.jsonl"
# Exit status of a solver stopped at a checkpoint (coupling/src/checkpoint).
STOPPED_STATUS = 75


def _now() -> str:
    return datetime.now(UTC).isoformat(timespec="seconds")


def revision() -> str | None:
    """Git revision of the project tree (``+dirty`` with local changes), or None."""
    root = Path(__file__).resolve().parents[2]
    try:
        out = subprocess.run(
            ["git", "-C", str(root), "describe", "--always", "--dirty=+dirty", "--abbrev=12"],
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None


def provenance(case: Path) -> dict[str, Any]:
    """Revision, build keys and parameter hash of a run of ``case``."""
    params = case / "caseParameters"
    digest = hashlib.sha256(params.read_bytes()).hexdigest()[:16] if params.is_file() else None
    builds = {
        name: Path(os.environ[var]).name
        for name, var in (("solver", "SOLVER_PREFIX"), ("liggghts", "LIGGGHTS_PREFIX"))
        if os.environ.get(var)
    }
    return {"revision": revision(), "builds": builds, "parameters": digest}


def read_ledger(case: Path) -> list[dict[str, Any]]:
    """All events of the case's ledger, in order (empty if it has none)."""
    path = case / LEDGER_NAME
    if not path.is_file():
        return []
    events = []
    for line in path.read_text().splitlines():
        line = line.strip()
        if line:
            try:
                events.append(json.loads(line))
            except json.JSONDecodeError:
                continue  # a line cut by a crash while appending
    return events


def _append(case: Path, event: dict[str, Any]) -> None:
    with (case / LEDGER_NAME).open("a") as handle:
        handle.write(json.dumps(event, sort_keys=False) + "\n")
        handle.flush()
        os.fsync(handle.fileno())


def start_attempt(
    case: Path, step: str, n_procs: int, resumed_from: float | None, discarded: list[str]
) -> int:
    """Append the ``start`` line of a new attempt; return its number."""
    attempt = 1 + sum(1 for e in read_ledger(case) if e.get("event") == "start")
    event = {
        "event": "start",
        "attempt": attempt,
        "step": step,
        "started": _now(),
        "resumedFrom": resumed_from,
        "discarded": discarded,
        "nProcs": n_procs,
        "host": socket.gethostname(),
        "slurmJob": os.environ.get("SLURM_JOB_ID"),
        **provenance(case),
    }
    _append(case, event)
    return attempt


def end_attempt(
    case: Path, step: str, exit_code: int, wall_time: float, reached: float | None
) -> str:
    """Append the ``end`` line of the newest attempt; return its status."""
    starts = [e for e in read_ledger(case) if e.get("event") == "start"]
    attempt = starts[-1]["attempt"] if starts else 0
    status = {0: "completed", STOPPED_STATUS: "checkpointed"}.get(exit_code, "failed")
    _append(
        case,
        {
            "event": "end",
            "attempt": attempt,
            "step": step,
            "ended": _now(),
            "status": status,
            "exitCode": exit_code,
            "wallTime": wall_time,
            "reached": reached,
        },
    )
    return status


def attempts(case: Path) -> list[dict[str, Any]]:
    """One entry per attempt: its ``start`` fields and ``end`` fields (``status``
    ``killed`` when the attempt has no end line)."""
    out: dict[int, dict[str, Any]] = {}
    for event in read_ledger(case):
        n = event.get("attempt")
        if event.get("event") == "start":
            out[n] = {**event, "status": "killed"}
        elif event.get("event") == "end" and n in out:
            out[n].update({k: v for k, v in event.items() if k not in ("event", "attempt")})
    return [out[n] for n in sorted(out)]
