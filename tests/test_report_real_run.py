"""The report on real runs of the solvers, at their quick levels.

- `test_report_of_a_real_air_run`: cases/nozzleAir (air only) through its Allrun, then
  the report: the air section for real, every particle section skipped with its reason.
- the report on the smallest coupled run is in tests/test_coupling_shotcrete.py, which
  runs that case once for all its checks.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from conftest import run
from support import html_references, run_cli

from postprocessing.sections import SECTIONS


def report_of_real_run(case: Path, sections: list[str]) -> dict:
    """Run the case's Allrun, then the report; check every expected section and file."""
    run(["./Allrun"], case, timeout=1500)
    proc = run_cli("report", str(case))
    assert proc.returncode == 0, proc.stderr
    report = case / "report"
    metrics = json.loads((report / "metrics.json").read_text())
    assert metrics["sections"] == ["run", *sections], metrics["skipped"]
    assert metrics["run"]["solvers"]["OpenFOAM"].startswith("OPENFOAM=1912")
    assert metrics["run"]["wallTime"] is not None and metrics["run"]["nProcs"] >= 1
    refs = html_references(report / "index.html")
    assert refs and all((report / r).is_file() for r in refs)
    return metrics


def test_report_of_a_real_air_run(case_copy) -> None:
    case = case_copy("nozzleAir")
    # 100 SIMPLE iterations of the quick mesh (~15 s): a real, unconverged solution is
    # all the report needs; convergence is the air case's own test.
    params = case / "caseParameters"
    text = re.sub(r"iterations\s+\d+;", "iterations      100;", params.read_text(), count=1)
    params.write_text(text)
    metrics = report_of_real_run(case, ["air"])
    # an air-only run: every section but the air's says why it cannot be computed
    assert set(metrics["skipped"]) == {name for name, _ in SECTIONS} - {"air"}
    air = metrics["air"]
    assert air["max_mach"] > 0 and air["exit_centre_velocity"] > 0
