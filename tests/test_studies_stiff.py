"""The stiff and extreme suite (`python -m studies stiff`): refusals and the stability verdict.

- Each refusal path, on clones of cases/shotcrete (no compute: `casesetup check` runs
  before any mesh or solver): contacts 100x stiffer at the case's DEM step 3.125e-6 s are
  refused by the time-step guard's Hertz limit, particles 10x smaller (coat and paste
  film too) by its paste-film limit, each message naming the parameter, its value, the
  limit and the step to use (SPEC section 7; closed forms, docs/dem_verification.md:
  Hertz t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5) of two 4 mm particles head on at twice the
  53.2 m/s impact bound, G = 2e9 Pa, nu 0.3: 1.226e-5 s, / 20 = 6.13e-7 s; the film
  dashpot m/c of a 0.4 mm particle on the wall, c = 6 pi mu_p r^2 ln(h_L/h_a) / h_f with
  mu_p 2 Pa s, h_L 0.15 mm, h_a 15 um, h_f 25 um: 5.07e-7 s, x 0.1 = 5.07e-8 s); inlet
  velocity x 2 and x 3 by the exit Mach number
  (0.757 and 1.14 against air/maxExitMach 0.6: M = U_exit / 343 m/s with the mean exit
  speed 75 x 2 (or 3) x (50/38)^2 m/s).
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
from support import write_snapshot

EXIT_SPEED = 75.0 * (0.050 / 0.038) ** 2  # the scene's nozzle exit air speed [m/s]


def studies(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "studies", *args], capture_output=True, text=True, timeout=600
    )


REFUSALS = {
    "stiffContacts": (
        "dem/timeStep = 3.125e-06 s exceeds the Hertz contact particle-particle limit",
        "use dem/timeStep <= 6.13e-07 s",
    ),
    "smallParticles": (
        "dem/timeStep = 3.125e-06 s exceeds the paste film dashpot limit",
        "use dem/timeStep <= 5.06e-08 s",
    ),
    "inletVelocity2x": (
        "parameter air/inletVelocity = 150 m/s gives an exit Mach number of 0.757",
        "above the default limit air/maxExitMach = 0.6: the incompressible air model does "
        "not hold there (SPEC section 2)",
    ),
    "inletVelocity3x": (
        "parameter air/inletVelocity = 225 m/s gives an exit Mach number of 1.14",
        "above the default limit air/maxExitMach = 0.6: the incompressible air model does "
        "not hold there (SPEC section 2)",
    ),
}


def test_each_refusal_path_of_the_suite(tmp_path) -> None:
    case = copy_case(CASES / "shotcrete", tmp_path)
    out = tmp_path / "suite"
    proc = studies("stiff", str(case), "-o", str(out), "--cases", *REFUSALS)
    assert proc.returncode == 0, proc.stderr
    rows = {r["case"]: r for r in json.loads((out / "stiff.json").read_text())["rows"]}
    assert set(rows) == set(REFUSALS)
    for name, (start, end) in REFUSALS.items():
        row, level = rows[name], out / "levels" / name
        assert row["outcome"] == "refused" and row["check"] == "check --run coupled --np 1"
        assert (
            row["message"]
            == f"error: {level / 'caseParameters'}: {start}" + (row["message"].split(start, 1)[1])
        )
        assert row["message"].endswith(end), row["message"]
        # refused before compute: no mesh, no log, no DEM variables
        assert not (level / "constant" / "polyMesh").exists()
        assert not list(level.glob("log.*")) and not (level / "DEM" / "caseParameters.lmp").exists()
    assert (out / "stiff.csv").read_text().count("refused") == len(REFUSALS)


def test_the_checks_are_a_replaceable_list(tmp_path) -> None:
    # The single guard check instead of the one `check`: the same refusal, by it.
    case = copy_case(CASES / "shotcrete", tmp_path)
    out = tmp_path / "suite"
    proc = studies(
        "stiff", str(case), "-o", str(out), "--cases", "stiffContacts", "--check", "check-timestep"
    )
    assert proc.returncode == 0, proc.stderr
    row = json.loads((out / "stiff.json").read_text())["rows"][0]
    assert row["outcome"] == "refused" and row["check"] == "check-timestep"
    assert row["message"].endswith(REFUSALS["stiffContacts"][1])
    assert json.loads((out / "study.json").read_text())["options"]["checks"] == ["check-timestep"]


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
