"""Honest reruns: a changed input is never half-applied (scripts/RunFunctions).

Each Allrun step records what it was made from (parameters, input files, builds, the step
before it). On the smoke case (cases/freeFall: two spheres falling in frozen air, ~5 s):

- a rerun with nothing changed runs nothing;
- after a failed run, a changed gravity reaches every step: OpenFOAM and LIGGGHTS both
  use the new value. Before these records, the Allrun skipped the DEM variables step
  whose log existed, so LIGGGHTS kept g = 9.81 while OpenFOAM read g = 1.62. Checked
  against the closed-form free fall with the new g: velocity Verlet is exact for a
  constant force, so the positions match to round-off (tests/test_solver_skeleton.py);
  with the old g they would be off by (9.81 - 1.62) t^2 / 2 = 2 mm at t = 0.025 s;
- a changed gravity after a run that has results is refused before anything runs,
  naming the parameter and both values, and leaves the case as it was; ``-fresh`` starts
  over with the new value.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
from conftest import set_parameters
from support import ROUND_OFF, case_files, free_fall, read_tracks

BROKEN_COMMAND = "fix broken all no/such/style\n"


def allrun(case: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(["./Allrun", *args], cwd=case, capture_output=True, text=True)


def assert_free_fall(case: Path, g: float) -> None:
    assert f"variable dem_gravity equal {g}" in (case / "DEM/caseParameters.lmp").read_text()
    tracks = read_tracks(case)
    x_exact, _ = free_fall(case, tracks[:, 0], tracks[:, 1])
    assert np.abs(tracks[:, 2:5] - x_exact).max() < ROUND_OFF


def test_unchanged_rerun_runs_nothing(case_copy) -> None:
    case = case_copy("freeFall")
    assert allrun(case).returncode == 0
    before = case_files(case)
    proc = allrun(case)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.count("up to date") == 3, proc.stdout
    assert "Running" not in proc.stdout
    assert case_files(case) == before


def test_changed_gravity_after_failed_run_reaches_every_step(case_copy) -> None:
    case = case_copy("freeFall")
    dem_input = case / "DEM" / "in.liggghts"
    good = dem_input.read_text()
    dem_input.write_text(good + BROKEN_COMMAND)
    failed = allrun(case)
    assert failed.returncode != 0
    assert "no/such/style" in failed.stderr, "the LIGGGHTS error line is printed"
    assert (case / "log.cfdDemFoam.failed").is_file()

    dem_input.write_text(good)
    set_parameters(case, {"dem/gravity": 1.62})
    proc = allrun(case)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "casesetup: inputs changed" in proc.stdout, "the DEM variables are written again"
    assert "blockMesh: up to date" in proc.stdout, "the mesh does not depend on gravity"
    assert_free_fall(case, 1.62)


def test_changed_gravity_after_run_with_results_refused(case_copy) -> None:
    case = case_copy("freeFall")
    assert allrun(case).returncode == 0
    set_parameters(case, {"dem/gravity": 1.62})
    before = case_files(case)
    proc = allrun(case)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert "cfdDemFoam already has results (times 0.025 0.05)" in proc.stderr
    assert "parameter dem/gravity: 9.81 -> 1.62" in proc.stderr
    assert case_files(case) == before, "a refused rerun changes nothing"

    fresh = allrun(case, "-fresh")
    assert fresh.returncode == 0, fresh.stdout + fresh.stderr
    assert_free_fall(case, 1.62)
