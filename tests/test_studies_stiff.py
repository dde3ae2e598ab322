"""The stiff and extreme suite (`python -m studies stiff`): refusals and the stability verdict.

- Refusal paths, on clones of cases/shotcrete (no compute: the checks run before any mesh
  or solver): contacts 100x stiffer and particles 10x smaller at the case's DEM step
  2.5e-6 s are refused by the time-step guard, whose message names the parameter, its
  value, the limit and the step to use (SPEC section 7). The guard's limits for these
  cases, from its closed forms (docs/dem_verification.md): Hertz contact particle-steel
  t_c / 20 = 5.17e-7 s (stiff) and 3.26e-7 s (0.4 mm particles).
- The verdict of a finished run (`judge`), on outputs written in the real formats with
  known defects: a clean run is stable; a particle faster than 1.5 x the nozzle exit air
  speed, an open mass balance, or a NaN in the coupling log each make it unstable.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import numpy as np
import pytest
from conftest import CASES, copy_case
from studies.stiff import judge
from test_postprocessing_formats import write_snapshot

EXIT_SPEED = 75.0 * (0.050 / 0.038) ** 2  # the scene's nozzle exit air speed [m/s]


def studies(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "studies", *args], capture_output=True, text=True, timeout=600
    )


def test_stiff_and_small_cases_are_refused_before_compute(tmp_path) -> None:
    case = copy_case(CASES / "shotcrete", tmp_path)
    out = tmp_path / "suite"
    proc = studies(
        "stiff", str(case), "-o", str(out), "--cases", "stiffContacts", "smallParticles",
        "--check", "check-coupling", "check-timestep",
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    table = json.loads((out / "stiff.json").read_text())
    rows = {r["case"]: r for r in table["rows"]}
    assert set(rows) == {"stiffContacts", "smallParticles"}
    expected = {"stiffContacts": "5.17e-07", "smallParticles": "3.26e-07"}
    for name, step in expected.items():
        row = rows[name]
        assert row["outcome"] == "refused" and row["check"] == "check-timestep"
        level = out / "levels" / name
        assert row["message"].startswith(f"error: {level / 'caseParameters'}: ")
        assert (
            "dem/timeStep = 2.5e-06 s exceeds the Hertz contact particle-steel limit"
            in (row["message"])
        )
        assert row["message"].endswith(f"use dem/timeStep <= {step} s")
        # refused before compute: no mesh, no solver log
        assert not (level / "constant" / "polyMesh").exists()
        assert not list(level.glob("log.*"))
    plan = json.loads((out / "study.json").read_text())
    assert plan["options"]["checks"] == ["check-coupling", "check-timestep"]
    assert (out / "stiff.csv").read_text().count("refused") == 2


def _finished_run(root, speeds, balance_rows, coupling_value=1.0):
    """A run directory with the scene's parameters, snapshots, balance and coupling log."""
    root.mkdir()
    shutil.copy(CASES / "shotcrete" / "caseParameters", root / "caseParameters")
    post = root / "DEM" / "post"
    for step, speed in enumerate(speeds, start=1):
        pos = np.array([[0.1 * step, 0, 0], [0.2, 0, 0]])
        vel = np.array([[speed, 0, 0], [1.0, 0, 0]])
        write_snapshot(post, step, 0.01 * step, pos, vel, 0.004)
    lines = ["# time insertedMass domainMass leftMass [s kg kg kg]"]
    lines += [" ".join(f"{v:.17g}" for v in row) for row in balance_rows]
    (post / "massBalance.dat").write_text("\n".join(lines) + "\n")
    log = root / "postProcessing" / "cfdDemCoupling" / "0"
    log.mkdir(parents=True)
    (log / "coupling.dat").write_text(f"# t n\n0.01 2 {coupling_value}\n")
    return root


BALANCED = [(0.01, 0.1, 0.08, 0.02), (0.02, 0.2, 0.15, 0.05)]


def test_judge_of_a_clean_run_is_stable(tmp_path) -> None:
    verdict = judge(_finished_run(tmp_path / "run", [20.0, 25.0], BALANCED))
    assert verdict["problems"] == []
    assert verdict["maxSpeed"] == pytest.approx(25.0, rel=1e-6)
    assert verdict["speedBound"] == pytest.approx(1.5 * EXIT_SPEED)
    assert verdict["massBalanceError"] < 1e-12


@pytest.mark.parametrize(
    ("speeds", "balance", "coupling", "problem"),
    [
        ([20.0, 1.6 * EXIT_SPEED], BALANCED, 1.0, "above 1.5 x the nozzle exit air speed"),
        ([20.0], [(0.01, 0.1, 0.08, 0.0199)], 1.0, "mass balance open by up to 0.0001 kg"),
        ([20.0], BALANCED, "nan", "NaN or Inf in the coupling log"),
    ],
)
def test_judge_names_what_makes_a_run_unstable(tmp_path, speeds, balance, coupling, problem):
    verdict = judge(_finished_run(tmp_path / "run", speeds, balance, coupling))
    assert len(verdict["problems"]) == 1 and problem in verdict["problems"][0]
