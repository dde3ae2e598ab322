"""Back-ends: how the levels of a study are run.

Every back-end runs `studies.runner.run_level` once per level, in the level's directory;
they differ only in where and when. A back-end gives

- ``allrun_command()``: the command that runs a level's Allrun in its directory;
- ``level_parameters()``: ``caseParameters`` entries it needs (e.g. the subdomains);
- ``run(study, names)``: run those levels (and return when they have ended).

`LocalBackend` runs the levels one after the other on this machine, serially or at np N.
A job-array back-end (SLURM) needs no code here: ``python -m studies ladder CASE
--plan-only`` writes the study and ``jobs.txt`` (one ``python -m studies run-level
STUDY_DIR LEVEL`` line per level; ``run-level STUDY_DIR --index I`` runs line I + 1), an
array job runs one line per task, and ``python -m studies collect STUDY_DIR`` writes the
table once they have ended.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from studies.plan import Study
from studies.runner import LevelResult, run_level


class Backend(Protocol):
    """What `studies.__main__` needs of a back-end."""

    name: str
    np: int

    def allrun_command(self) -> list[str]: ...

    def level_parameters(self) -> dict[str, Any]: ...

    def run(self, study: Study, names: Sequence[str]) -> list[LevelResult]: ...


@dataclass
class LocalBackend:
    """Run the levels one at a time on this machine.

    Attributes
    ----------
    np : int, default: 1
        MPI ranks per run: 1 runs ``./Allrun``; N > 1 runs ``./Allrun -np N``
        (decomposePar into N subdomains, ``mpirun -np N``).
    nice : int, default: 10
        Niceness of the runs (a shared machine; 0 on a dedicated one).
    rerun : bool, default: False
        Run again levels that have already ended.
    """

    np: int = 1
    nice: int = 10
    rerun: bool = False
    name: str = "local"

    def allrun_command(self) -> list[str]:
        """``./Allrun`` (serial) or ``./Allrun -np N``."""
        return ["./Allrun"] if self.np == 1 else ["./Allrun", "-np", str(self.np)]

    def level_parameters(self) -> dict[str, Any]:
        """Nothing: the ranks are an Allrun option, not a parameter."""
        return {}

    def run(self, study: Study, names: Sequence[str]) -> list[LevelResult]:
        """Run ``names`` in turn (each writes its ``level.json``)."""
        results = []
        for name in names:
            result = run_level(study.directory, name, rerun=self.rerun, nice=self.nice)
            print(f"level {name}: {result.status}" + _detail(result), flush=True)
            results.append(result)
        return results


def _detail(result: LevelResult) -> str:
    data = result.data
    if result.status == "finished":
        return f" in {data.get('elapsed', 0.0):.0f} s"
    message = (data.get("message") or "").splitlines()
    return f" ({message[0]})" if message else ""
