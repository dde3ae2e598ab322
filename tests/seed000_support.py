"""Helpers of the seed-000 tests: run a LIGGGHTS input, read its thermo columns."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from conftest import run

INPUTS = Path(__file__).resolve().parents[1] / "liggghts_inputs" / "mortarAggregate"


def liggghts(input_path: Path, variables: dict[str, object], cwd: Path) -> str:
    """Run ``input_path`` with LIGGGHTS (serial) in ``cwd``; return its log."""
    cwd.mkdir(parents=True, exist_ok=True)
    cmd = ["liggghts", "-in", str(input_path), "-log", "log.liggghts", "-screen", "none"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    run(cmd, cwd)
    return (cwd / "log.liggghts").read_text()


def thermo(log: str) -> dict[str, np.ndarray]:
    """Columns of the last run's thermo output, named as in its thermo_style line."""
    lines = log.splitlines()
    style = [line.split() for line in lines if line.startswith("thermo_style")][-1]
    names = ["Step" if name == "step" else name for name in style[2:]]
    start = max(i for i, line in enumerate(lines) if line.split()[:1] == ["Step"])
    rows = []
    for line in lines[start + 1 :]:
        if line.startswith("Loop time"):
            break
        rows.append([float(v) for v in line.split()])
    data = np.array(rows)
    return {name: data[:, k] for k, name in enumerate(names)}
