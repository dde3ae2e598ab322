"""Helpers of the seed-000 tests: run a LIGGGHTS input (its thermo columns are read by
test_dem_events.thermo)."""

from __future__ import annotations

from pathlib import Path

from conftest import run
from test_dem_events import thermo as thermo

INPUTS = Path(__file__).resolve().parents[1] / "liggghts_inputs" / "mortarAggregate"


def liggghts(input_path: Path, variables: dict[str, object], cwd: Path) -> str:
    """Run ``input_path`` with LIGGGHTS (serial) in ``cwd``; return its log."""
    cwd.mkdir(parents=True, exist_ok=True)
    cmd = ["liggghts", "-in", str(input_path), "-log", "log.liggghts", "-screen", "none"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    run(cmd, cwd)
    return (cwd / "log.liggghts").read_text()
