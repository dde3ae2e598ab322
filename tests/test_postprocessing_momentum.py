"""Momentum budget on a known air field (real OpenFOAM output) and known particles.

The box duct of tests/test_report_air.py (blockMesh + 3 simpleFoam iterations), whose U is
replaced by U_x = U0 (1 + a x) and given a void fraction alpha = 0.8: the plane x = X
cuts one layer of cells, each carrying its cell-centre value, so
J_a = rho alpha (U0 (1 + a x_c))^2 A and m_a = rho alpha U0 (1 + a x_c) A exactly, x_c the
centre of the cut layer and A the duct's cross-section (tolerance 1e-6: the 10-digit ASCII
field; VTK's points are float32). Particles in a snapshot: J_p = sum m v_x^2 / D over
the slab, by hand.
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import run
from support import HALF, SLOPE, U0, linear_flow_duct, shotcrete_scene, write_snapshot

from postprocessing.momentum import momentum_budget
from postprocessing.particles import FreeJet
from postprocessing.rundata import ReportOptions, RunData
from postprocessing.sections.momentum_section import momentum_section
from postprocessing.snapshots import read_snapshot

RHO_AIR, RHO_P, ALPHA = 1.225, 2100.0, 0.8
X0, X1, CELLS = -0.37, 1.2, 79  # the duct's x range and cells along it
# VTK's reader needs the header's object name.
VOID_FRACTION = """FoamFile { version 2.0; format ascii; class volScalarField;
                   object voidFraction; }
dimensions [0 0 0 0 0 0 0];
internalField uniform 0.8;
boundaryField { inlet { type zeroGradient; } atmosphere { type zeroGradient; }
                sides { type zeroGradient; } }
"""


@pytest.fixture(scope="module")
def duct(tmp_path_factory):
    case = linear_flow_duct(tmp_path_factory.mktemp("momentum") / "box", run)
    (case / "3" / "voidFraction").write_text(VOID_FRACTION)
    return case


def cell_centre(x: float) -> float:
    dx = (X1 - X0) / CELLS
    return X0 + (np.floor((x - X0) / dx) + 0.5) * dx


def test_air_and_particle_fluxes_through_planes(duct, tmp_path) -> None:
    d = 0.008
    m = RHO_P * np.pi * d**3 / 6
    pos = np.array([[0.39, 0, 0], [0.41, 0.01, 0], [0.45, 0, 0], [0.79, 0, 0]])
    vel = np.array([[12.0, 1, 0], [-5.0, 0, 0], [30.0, 0, 0], [20.0, 0, 0]])
    snap = read_snapshot(write_snapshot(tmp_path, 1, 3.0, pos, vel, d))
    planes = [0.4, 0.8]
    budget = momentum_budget(
        duct,
        planes,
        RHO_AIR,
        ["3"],
        [snap, snap],
        RHO_P,
        FreeJet(shotcrete_scene(1.2), 0.1),
        slab=0.05,
    )
    area = (2 * HALF) ** 2
    for k, x in enumerate(planes):
        u = U0 * (1 + SLOPE * cell_centre(x))
        j_air, m_air = budget.air_mean(k)
        assert j_air == pytest.approx(RHO_AIR * ALPHA * u**2 * area, rel=1e-6)
        assert m_air == pytest.approx(RHO_AIR * ALPHA * u * area, rel=1e-6)
        assert budget.air[k][0].area == pytest.approx(area, rel=1e-6)  # float32 points
    # slab 0.375-0.425: the particles at 0.39 and 0.41 (0.45 is outside); the mean of
    # two equal snapshots is one snapshot's value.
    near = budget.particles[0]
    assert near.momentum_flux == pytest.approx(m * (12.0**2 + 5.0**2) / 0.05, rel=1e-6)
    assert near.mass_flow == pytest.approx(m * (12.0 - 5.0) / 0.05, rel=1e-6)
    assert near.jet_momentum_flux == pytest.approx(m * 12.0**2 / 0.05, rel=1e-6)
    assert near.samples == 4
    assert budget.particles[1].momentum_flux == pytest.approx(m * 20.0**2 / 0.05, rel=1e-6)


def test_momentum_section_reads_the_window(duct) -> None:
    write_snapshot(duct / "DEM" / "post", 1, 3.0, [[0.4, 0, 0]], [[10.0, 0, 0]], 0.01)
    run_data = RunData(duct, ReportOptions(renders=False, progress=False))
    section = momentum_section(run_data, duct)
    metrics = section.metrics
    assert metrics["airTimes"] == [3.0] and metrics["snapshots"] == 1
    assert [p["x"] for p in metrics["planes"]] == pytest.approx([0.01, 0.4, 0.8, 1.1])
    row = metrics["planes"][1]
    u = U0 * (1 + SLOPE * cell_centre(0.4))
    m = RHO_P * np.pi * 0.01**3 / 6
    assert row["particleToAirMomentumFlux"] == pytest.approx(
        (m * 100.0 / 0.05) / (RHO_AIR * ALPHA * u**2 * (2 * HALF) ** 2), rel=1e-6
    )
    assert (duct / "momentum_budget.csv").is_file() and (duct / "momentum_budget.png").is_file()
