"""The DPMFoam twin of the shotcrete scene (scripts/benchmark_dpmfoam.py) is a valid case.

No timing is asserted (the benchmark measures ratios within one run). Checked:

- the Hertzian spring-dashpot without damping returns the impact speed exactly
  (restitution 1: the undamped contact conserves energy; tolerance 1e-6, the ODE
  integration's), and the damping found for the case's restitution gives it back
  (to 1e-6, the root finder's tolerance);
- ``contacts/cohesionModel off`` reaches LIGGGHTS as the word ``off`` (foamlib reads the
  word as the switch False; LIGGGHTS needs ``cohesion off``);
- on the quick mesh of the scene, the case builder writes dictionaries that
  ``foamDictionary -expand`` reads, and DPMFoam runs its first steps on them, injecting
  through the inlet, to a clean end (a few seconds; the test adds ~15 s).
"""

from __future__ import annotations

import subprocess

import pytest
from benchmark_dpmfoam import (
    clone_scene,
    hertz_restitution,
    prepare_scene,
    tsuji_alpha,
    write_dpmfoam_case,
)
from casesetup import load_parameters
from casesetup.liggghts_variables import variable_lines
from conftest import CASES, run


def test_undamped_hertz_contact_is_elastic():
    assert hertz_restitution(0.0) == pytest.approx(1.0, abs=1e-6)


def test_damping_reproduces_the_case_restitution():
    e = float(load_parameters(CASES / "shotcrete").get("contacts/particleParticle/restitution"))
    assert hertz_restitution(tsuji_alpha(e)) == pytest.approx(e, abs=1e-6)


def test_cohesion_off_is_a_word_for_liggghts(tmp_path):
    case = clone_scene(tmp_path / "scene", "quick", 0.01, "off")
    params = load_parameters(case)
    assert params.word("contacts/cohesionModel", ("paste", "bond", "off")) == "off"
    assert "variable contacts_cohesionModel index off" in variable_lines(params)


def test_dpmfoam_case_runs(tmp_path):
    end = 1e-5  # three CFD steps from the first step 3.125e-6 s
    meshed = clone_scene(tmp_path / "scene", "quick", end, "off")
    prepare_scene(meshed)
    case = tmp_path / "dpm"
    write_dpmfoam_case(meshed, case)
    dictionaries = [
        "system/controlDict",
        "system/fvSchemes",
        "system/fvSolution",
        "constant/kinematicCloudProperties",
        "constant/transportProperties",
        "constant/turbulenceProperties.air",
        *(f"0/{f}" for f in ("U.air", "p", "k.air", "epsilon.air", "nut.air")),
    ]
    for name in dictionaries:
        run(["foamDictionary", "-expand", name], case)
    proc = subprocess.run(["DPMFoam"], cwd=case, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    assert proc.stdout.rstrip().endswith("End")
    assert "Selecting particle force model WenYuDrag" in proc.stdout or "WenYuDrag" in proc.stdout
    assert "pairSpringSliderDashpot" in proc.stdout
