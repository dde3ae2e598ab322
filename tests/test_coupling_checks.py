"""Bad coupling settings are refused before any compute, naming parameter, value, limit.

Runs `python -m casesetup check-coupling` on copies of the shotcrete scene's parameter
file with one value changed each; the good file must pass. Nothing is meshed or run.
"""

from __future__ import annotations

import shutil
import subprocess
import sys

import pytest
from conftest import CASES, set_parameters

BAD = [
    ({"cfdDem/deltaT": 3e-6}, "cfdDem/deltaT = 3e-06 s must be a whole multiple of dem/timeStep"),
    ({"cfdDem/maxDeltaT": 1.1e-5}, "cfdDem/maxDeltaT = 1.1e-05 s must be a whole multiple"),
    # 3200.32 DEM steps of 3.125e-6 s (0.01005 would be a whole 3216)
    ({"run/writeInterval": 0.010001}, "run/writeInterval = 0.010001 s must be a whole multiple"),
    ({"cfdDem/maxCo": 6}, "cfdDem/maxCo = 6 must be < 5"),
    ({"cfdDem/minVoidFraction": 1.0}, "cfdDem/minVoidFraction = 1 must be < 1"),
    (
        {"cfdDem/smoothingLength": 0.006, "mesh/level": "medium"},
        "cfdDem/smoothingLength = 0.006 m must be >= the largest particle diameter 0.012 m",
    ),
    ({"cfdDem/deltaT": 1e-3, "cfdDem/maxDeltaT": 1e-3}, "gives a Courant number of ~"),
]


def check(case) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "casesetup", "check-coupling", str(case)],
        capture_output=True,
        text=True,
    )


def copy_parameters(tmp_path):
    case = tmp_path / "case"
    case.mkdir()
    shutil.copy(CASES / "shotcrete" / "caseParameters", case)
    return case


def test_shotcrete_settings_pass(tmp_path) -> None:
    proc = check(copy_parameters(tmp_path))
    assert proc.returncode == 0, proc.stderr
    assert "DEM steps in the first CFD step" in proc.stdout


@pytest.mark.parametrize(("values", "message"), BAD, ids=[m[:30] for _, m in BAD])
def test_bad_coupling_settings_refused(tmp_path, values, message) -> None:
    case = copy_parameters(tmp_path)
    set_parameters(case, values)
    proc = check(case)
    assert proc.returncode == 2
    assert message in proc.stderr
    assert list(case.iterdir()) == [case / "caseParameters"], "nothing written"
