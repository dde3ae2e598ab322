"""The air supply of a coupled run: the inlet holds alpha U, whatever solids enter with it.

cases/shotcrete at the quick level (the inlet condition acts face by face, whatever the
mesh; quick keeps the test at ~1 min) through its Allrun (cfdDemFoam + LIGGGHTS), with a
dense particle inlet: twice SPEC's mass rate (9.5 kg/s) inserted at a solid fraction
of 0.5, so the void fraction at the inlet faces falls to ~0.7 within 8 ms. SPEC
section 2: the compressor fixes the air supply, so the inlet's superficial velocity
alpha U stays air/inletVelocity and the air mass flow rho sum(alpha_f phi) stays the
air-only value rho U_in A_inlet (A_inlet the meshed inlet area: the air-only run with
a fixed U_in has exactly this flow). Checked:

- the inlet is dense: mean void fraction on the inlet faces <= 0.8 at the end, so an
  inlet holding U instead of alpha U would carry >= 20 % less air (the interstitial
  flux phi then reads >= 1.25 times the supply);
- the inlet air mass flow of the report (rho alpha_f phi from the written fields) and
  of the solver log (the air_massFlowInlet monitor, every step) is within 1 % of the
  air-only value (the issue's bound; the superficialVelocityInlet condition makes it
  exact up to the 10 printed digits);
- the air mass balance closes: in - out - rho d/dt integral(alpha dV) within 0.5 % of
  the inflow (the issue's bound; continuity is solved to the pressure tolerance). The
  fluid volume falls by one particle's volume whenever a particle's centre crosses
  into the mesh, so its rate at one step is a few tenths to ~2 % of the inflow and of
  either sign; differentiated like the solver's backward scheme it closes the balance
  to ~1e-6 (measured);
- in one-way coupling the air ignores the particles: alpha_f = 1 in the continuity
  equation and at the inlet, so U = U_in there and the flow is the same.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from casesetup import load_parameters
from conftest import CASES, copy_case, run, set_parameters
from foamlib import FoamFile

from postprocessing.air import air_metrics, patch_fluid_fractions

END_TIME = 0.008  # [s]
DENSE = {"particles/massRate": 9.5, "particles/maxInletSolidFraction": 0.5}
_LOGGED = re.compile(r"sum\(inlet\) of alphaPhi = (\S+)")


@pytest.fixture(scope="module", params=["twoWay", "oneWay"])
def coupled(request, tmp_path_factory):
    case = copy_case(CASES / "shotcrete", tmp_path_factory.mktemp(request.param))
    end = END_TIME if request.param == "twoWay" else END_TIME / 2
    set_parameters(
        case,
        {
            "mesh/level": "quick",
            "run/endTime": end,
            "run/writeInterval": end / 2,
            "cfdDem/mode": request.param,
            **DENSE,
        },
    )
    run(["./Allrun"], case, timeout=1800)
    return request.param, case


def inlet_area(case) -> float:
    """The meshed inlet area, sum of |S_f| over the inlet patch (polyMesh, foamlib)."""
    poly = case / "constant" / "polyMesh"
    boundary = {str(n): e for n, e in FoamFile(poly / "boundary")[None]}
    points = np.asarray(FoamFile(poly / "points")[None], dtype=float)
    faces = FoamFile(poly / "faces")[None]
    start, n = int(boundary["inlet"]["startFace"]), int(boundary["inlet"]["nFaces"])
    return sum(
        float(np.linalg.norm(0.5 * np.cross(points[f], np.roll(points[f], -1, axis=0)).sum(0)))
        for f in faces[start : start + n]
    )


def test_inlet_holds_the_air_supply(coupled) -> None:
    mode, case = coupled
    metrics = air_metrics(case)
    params = load_parameters(case)
    supply = params.scalar("air/density") * params.scalar("air/inletVelocity") * inlet_area(case)

    assert metrics.inlet_mass_flow == pytest.approx(supply, rel=0.01)
    logged = [-float(v) for v in _LOGGED.findall((case / "log.cfdDemFoam").read_text())]
    assert len(logged) > 20
    np.testing.assert_allclose(logged, supply, rtol=0.01)
    if mode == "twoWay":
        alpha = patch_fluid_fractions(case, metrics.time, "voidFraction")["inlet"]
        assert alpha.mean() <= 0.8, alpha.mean()
        assert metrics.fluid_fraction == "voidFraction"
        assert metrics.air_storage_rate is not None
    else:
        assert metrics.fluid_fraction is None


def test_air_mass_balance_closes(coupled) -> None:
    _, case = coupled
    metrics = air_metrics(case)
    assert abs(metrics.mass_imbalance) < 0.005
