"""The smoothed void fraction does not depend on the mesh once cells are below the
particle size (SPEC section 5).

The same fixed cloud of 201 spheres of 8 mm (same LIGGGHTS seed) is put on two meshes
of 5 mm and 3 mm cells; the solver writes voidFraction after one step. Reference: the
solid fraction s = 1 - alpha on the other mesh, trilinearly interpolated to the coarse
cell centres. The tolerance is stated on s, not on alpha: s is what the particles
deposit and the smoothing spreads, and alpha = 1 - s near 1 hides a mesh-dependent
kernel (the one-pass kernel below differs by 15 % of the peak s between the meshes, only
2.5 % in alpha). Tolerance 5 % of the peak solid fraction, in every cell, with the
case's smoothing length of three particle diameters. Why 5 %: what the solid fraction
feeds is the drag's voidage factor alpha^-1.65 (Wen-Yu), which changes by 1.65 ds/alpha:
at this cloud's peak (s = 0.106, alpha = 0.894) 5 % of s is ds = 0.0053, a 1.0 % change
of the drag, the tolerance of the single-particle drag tests (test_coupling_single_particle).
Measured 1.7 % of the peak (ds = 0.0018; peaks 0.1056 on both meshes), two implicit passes
of L^2/2: the one-pass kernel of 3-D diffusion is singular at the particle,
e^(-r/L)/(4 pi L^2 r), and its value in the particle's cell grows as 1/h (15 % here,
docs/coupling.md). With a length of one diameter the comparison must fail (a check that
the test can fail; measured 18.7 %, ds = 0.063); without spreading
(smoothing none) the solver must refuse the run, since the raw solid volume of an 8 mm
sphere is 2-20 times a 3-5 mm cell. The total solid volume (integral of 1 - alpha) must
equal the particle volume on both meshes (conservative smoothing, unclipped here), to
round-off (the smoothing corrects what its inexact solves miss).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from casesetup import load_parameters
from conftest import TEST_CASES, run, set_parameters
from foamlib import FoamCase
from scipy.interpolate import RegularGridInterpolator


def void_fraction(case) -> np.ndarray:
    params = load_parameters(case)
    n = int(params.scalar("box/cells"))
    alpha = np.asarray(FoamCase(case)[-1]["voidFraction"].internal_field)
    # blockMesh numbers cells x fastest, then y, then z
    return alpha.reshape(n, n, n).transpose(2, 1, 0)


def centres(size: float, n: int) -> np.ndarray:
    return (np.arange(n) + 0.5) * size / n


def run_on_mesh(case_copy, cells: int, **values: object):
    name = f"mesh{cells}_" + "_".join(str(v) for v in values.values())
    case = case_copy("couplingVoidFraction", where=TEST_CASES, as_name=name)
    set_parameters(case, {"box/cells": cells, **values})
    run(["./Allrun"], case)
    return case


def test_no_smoothing_refused_when_cells_below_particles(case_copy) -> None:
    with pytest.raises(AssertionError, match="smoothing length 0 m is below one particle"):
        run_on_mesh(case_copy, 24, **{"cfdDem/smoothing": "none"})


@pytest.mark.parametrize("length_in_diameters", [3, 1])
def test_void_fraction_mesh_independent(case_copy, length_in_diameters: int) -> None:
    values = {"cfdDem/smoothingLength": 0.008 * length_in_diameters}
    coarse = run_on_mesh(case_copy, 24, **values)
    fine = run_on_mesh(case_copy, 40, **values)
    size = load_parameters(coarse).scalar("box/size")
    assert load_parameters(coarse).scalar("dem/diameter") == 0.008

    a_coarse, a_fine = void_fraction(coarse), void_fraction(fine)
    s_coarse, s_fine = 1 - a_coarse, 1 - a_fine
    xf = centres(size, 40)
    interp = RegularGridInterpolator((xf, xf, xf), s_fine, bounds_error=False, fill_value=None)
    xc = centres(size, 24)
    grid = np.stack(np.meshgrid(xc, xc, xc, indexing="ij"), axis=-1).reshape(-1, 3)
    s_fine_on_coarse = interp(grid).reshape(24, 24, 24)
    worst = np.max(np.abs(s_fine_on_coarse - s_coarse)) / s_coarse.max()

    if length_in_diameters == 1:
        assert worst > 0.05, "a one-diameter kernel should still depend on the mesh"
        return
    assert worst < 0.05

    d = load_parameters(coarse).scalar("dem/diameter")
    log = np.loadtxt(coarse / "postProcessing" / "cfdDemCoupling" / "0" / "coupling.dat", ndmin=2)
    particle_volume = log[-1, 1] * math.pi * d**3 / 6
    for case, alpha, n in ((coarse, a_coarse, 24), (fine, a_fine, 40)):
        solid_volume = np.sum(1 - alpha) * (size / n) ** 3
        assert solid_volume == pytest.approx(particle_volume, rel=1e-9), case.name
