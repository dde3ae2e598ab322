"""The smoothing solves at the coupled scene's tolerance leave no spurious solid in single
cells, and conserve the solid volume exactly.

The failure this guards against (docs/coupling.md): a partly converged spreading solve
whose residual was added to the field put spurious solid into single small cells of the
shotcrete nozzle (alpha flickering 0.5 / 0.3, the pressure solve failing), which is why
the former scheme needed an absolute tolerance of 1e-8. Here the fixed cloud of 8 mm
spheres of tests/cases/couplingVoidFraction sits on a mesh graded 10:1 in each direction
towards the middle (cell volumes 1000:1, the smallest cells 1.2 mm, 1/7 of a particle),
where a residual in a small cell is largest as a solid fraction.

Reference: the same step solved to 1e-12, the converged solution of the same discrete
problem. Bound: 5e-3 of the peak solid fraction in every cell (5e-4 in alpha here: a
0.1 % change of the Wen-Yu voidage factor; measured 1.9e-3 at the scene's tolerance
1e-3, cold start). A solve stopped at tolerance 1e-1 must break the bound (measured
0.135: the comparison sees a partly converged solve). The solid volume (integral of
1 - alpha) equals the particle volume to round-off at every tolerance: the smoothing
puts back what an inexact solve misses. A relative tolerance (relTol) is refused: the
initial residual of a warm start measures the change since the last step, not the field.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from casesetup import load_parameters
from conftest import CASES, TEST_CASES, copy_case, run, set_parameters
from foamlib import FoamCase

from postprocessing.coupling_log import read_coupling_log

GRADING = 10  # wall cell / middle cell size, each direction


def scene_tolerance() -> float:
    """The smoothing tolerance of the coupled shotcrete scene."""
    return load_parameters(CASES / "shotcrete").scalar("cfdDem/smoothingTolerance")


def solid_fraction(where: Path, tolerance: float) -> tuple[np.ndarray, np.ndarray, float]:
    """(1 - alpha, cell volumes, particle volume) after one step on the graded mesh."""
    case = copy_case(TEST_CASES / "couplingVoidFraction", where, f"tolerance{tolerance:g}")
    set_parameters(case, {"box/grading": GRADING, "cfdDem/smoothingTolerance": tolerance})
    run(["./Allrun"], case)
    run(["postProcess", "-func", "writeCellVolumes", "-latestTime"], case)
    latest = FoamCase(case)[-1]
    solid = 1 - np.asarray(latest["voidFraction"].internal_field)
    volumes = np.asarray(latest["V"].internal_field)
    n_particles = read_coupling_log(case)["nParticles"][-1]
    d = load_parameters(case).scalar("dem/diameter")
    return solid, volumes, n_particles * math.pi * d**3 / 6


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> tuple[np.ndarray, np.ndarray, float]:
    return solid_fraction(tmp_path_factory.mktemp("reference"), 1e-12)


@pytest.mark.parametrize("tolerance", [scene_tolerance(), 1e-1])
def test_no_spurious_solid_at_the_scene_tolerance(tmp_path, reference, tolerance: float) -> None:
    ref, volumes, particle_volume = reference
    assert volumes.max() / volumes.min() > 900, "the mesh is graded 1000:1 in volume"
    solid, _, _ = solid_fraction(tmp_path, tolerance)
    worst = np.max(np.abs(solid - ref)) / ref.max()
    if tolerance > 1e-2:
        assert worst > 5e-3, "a partly converged solve must be visible"
    else:
        assert worst < 5e-3
    for s in (solid, ref):
        assert np.sum(s * volumes) == pytest.approx(particle_volume, rel=1e-9)


def test_relative_tolerance_refused(case_copy) -> None:
    case = case_copy("couplingVoidFraction", where=TEST_CASES, as_name="relTol")
    fv = case / "system" / "fvSolution"
    text = fv.read_text()
    smoothing = "tolerance $/cfdDem/smoothingTolerance; relTol 0;"
    assert smoothing in text
    fv.write_text(text.replace(smoothing, smoothing.replace("relTol 0", "relTol 1e-4")))
    with pytest.raises(AssertionError, match="relTol must be 0 for the smoothing solves"):
        run(["./Allrun"], case)
