"""The DEM slump test (cases/slumpTest, casesetup.slump).

The measurement is checked on particle sets whose slump and spread are known by
construction; the scene's geometry and derived variables against the cone's closed
form; the quick level runs end to end from its Allrun and must conserve its particles,
come to rest, stay on the floor and spread no narrower than the cone's base. The
paper's 121 mm / 267 mm are for the full level's comparison (docs/dem_verification.md),
not a test target.
"""

from __future__ import annotations

import json
import math
import os

import meshio
import numpy as np
import pytest
from casesetup import load_parameters
from casesetup.errors import ParameterError
from casesetup.slump import SlumpScene, derived_variables, slump_scene
from conftest import run
from foamlib import FoamFile

from postprocessing.slump import measure, read_dump

SCENE = SlumpScene(
    level="full",
    scale=1.0,
    top_radius=0.05,
    bottom_radius=0.1,
    height=0.3,
    lift_speed=0.1,
    floor_half_width=1.0,
    overfill=0.3,
)


def test_measure_known_pile() -> None:
    """A ring of floor particles, a column on the axis and one straggler.

    100 spheres of r = 5 mm on the floor at rho = 0.15 m: every outer edge is at
    0.155 m, so the spread is 0.31 m; a straggler at rho = 0.6 m is beyond the 95th
    percentile (it changes spreadMax only); a column of 10 spheres on the axis has its
    top at 0.2 m: height 0.2 m; the filled cone's top particle reached 0.303 m: slump
    0.103 m. Spheres off the floor do not count for the spread.
    """
    r = 0.005
    angle = np.linspace(0, 2 * np.pi, 100, endpoint=False)
    ring = np.column_stack([0.15 * np.cos(angle), np.full(100, r), 0.15 * np.sin(angle)])
    column = np.column_stack([np.zeros(10), r + 2 * r * np.arange(10) + 0.1, np.zeros(10)])
    column[:, 1] -= column[-1, 1] + r - 0.2  # top of the column at exactly 0.2 m
    straggler = np.array([[0.6, r, 0.0]])
    xyz = np.vstack([ring, column, straggler])
    radius = np.full(len(xyz), r)
    filled_y = np.linspace(r, 0.303 - r, len(xyz))
    ones, zeros = np.ones(len(xyz)), np.zeros(len(xyz))
    result = measure(SCENE, filled_y, radius, *xyz.T, radius, ones, zeros)
    assert result.filledHeight == pytest.approx(0.303)
    assert result.height == pytest.approx(0.2)
    assert result.slump == pytest.approx(0.103)
    assert result.spread == pytest.approx(0.31)
    assert result.spreadMax == pytest.approx(2 * 0.605)
    assert result.relativeSpread == pytest.approx(0.31 / 0.2)
    assert result.particles == 111
    assert result.particlesLost == 0
    assert result.filledMassFractions == {"10": 1.0}
    assert result.filledPackingFraction == pytest.approx(
        111 * 4 / 3 * math.pi * r**3 / (math.pi * 0.3 * (0.05**2 + 0.05 * 0.1 + 0.1**2) / 3)
    )


def test_scene_at_levels(case_copy) -> None:
    """Quick level: every cone length x 0.4, particles unchanged; the cone's volume."""
    case = case_copy("slumpTest")
    params = load_parameters(case)
    quick = slump_scene(params)
    assert (quick.top_radius, quick.bottom_radius, quick.height) == pytest.approx(
        (0.02, 0.04, 0.12)
    )
    assert quick.volume == pytest.approx(math.pi * 0.12 / 12 * (0.04**2 + 0.04 * 0.08 + 0.08**2))
    variables = derived_variables(params)
    lift_speed = params.scalar("slump/levels/quick/liftSpeed")
    dt = params.scalar("dem/timeStep")
    assert variables["slumpCone_liftSteps"] == round(0.12 / lift_speed / dt)
    # Froude scaling of the times: sqrt(0.4) of the full level's.
    flow_time = params.scalar("slump/flowTime")
    assert variables["slumpCone_flowSteps"] == round(math.sqrt(0.4) * flow_time / dt)
    with FoamFile(case / "caseParameters") as f:
        f["slump"]["level"] = "full"
    full = slump_scene(load_parameters(case))
    assert (full.top_radius, full.bottom_radius, full.height) == pytest.approx((0.05, 0.1, 0.3))


def test_too_narrow_cone_refused(case_copy) -> None:
    case = case_copy("slumpTest")
    with FoamFile(case / "caseParameters") as f:
        f["slump"]["levels"]["quick"]["scale"] = 0.3  # top 30 mm < 3 x 12 mm
    with pytest.raises(ParameterError, match="narrower than 3 largest particles"):
        slump_scene(load_parameters(case))


def test_quick_slump_from_allrun(case_copy) -> None:
    """The quick level end to end: Allrun, then the invariants of the result.

    - every particle of the struck-off cone is still on the floor, but for a few (at
      most 1 %) that roll beyond its edge, 0.36 m from the cone (with rolling friction
      0.15 a sphere rolling at 1 m/s decelerates by 5/7 mu_r g ~ 1 m/s^2 and stops
      after ~0.5 m, so a few of the fastest can);
    - at rest: 95 % of the particles slower than 1 mm/s (a free fall of 0.05 um); at
      most 2 % faster than 0.01 m/s (a free fall of 5 um; 17 of 1368 at 6.8e-6 s), all
      of them in the heap's lowest layers (bottom within 12 mm, one largest diameter,
      of the floor: its toe still creeping, or single spheres rolling away), none
      faster than 0.1 m/s (rolling friction stops that within 0.1 m);
    - none sunk into the floor by more than the Hertz overlap under the pile's weight
      (< 0.1 mm, see test_liggghts_drop.py);
    - 0 < slump < cone height, and spread >= the cone's bottom diameter: the base layer
      of a frictional pile cannot retreat under the cone's rim.
    """
    case = case_copy("slumpTest")
    # Once bonded, a step costs 3 to 4.5 times more (docs/dem_verification.md section 4),
    # too long for the suite: the test runs the same scene with the bonds off; the bonded
    # result is measured by hand.
    with FoamFile(case / "caseParameters") as f:
        f["slump"]["bonded"] = False
    run(["./Allrun"], case, timeout=1200)
    result = json.loads((case / "slumpResult.json").read_text())
    filled = read_dump(case / "DEM" / "post" / "slumpFilled.dump")
    final = read_dump(case / "DEM" / "post" / "slumpFinal.dump")
    assert result["level"] == "quick"
    assert result["particles"] == len(final["id"])
    assert result["particlesLost"] == len(filled["id"]) - len(final["id"])
    assert result["particlesLost"] <= 0.01 * len(filled["id"])
    assert result["mass"] == pytest.approx(final["mass"].sum(), rel=1e-12)
    speed = np.sqrt(final["vx"] ** 2 + final["vy"] ** 2 + final["vz"] ** 2)
    assert result["speed99"] == pytest.approx(np.percentile(speed, 99), rel=1e-12)
    assert np.percentile(speed, 95) < 1e-3 and result["maxSpeed"] < 0.1
    moving = speed > 0.01
    assert moving.mean() <= 0.02
    assert np.all(final["y"][moving] - final["radius"][moving] < 0.012)
    assert np.min(final["y"] - final["radius"]) > -1e-4
    assert 0 < result["slump"] < result["coneHeight"]
    assert result["spread"] >= result["coneBottomDiameter"]
    # The cone was filled: random packings of frictional spheres lie near random loose
    # packing (~0.55) and below random close packing (0.64); the cone's wall and struck
    # top loosen the outer layer of particles, hence 0.5 as the lower bound.
    assert 0.5 < result["filledPackingFraction"] < 0.64
    # ... with the paper's grading: packing at random must not favour a size (a fill
    # pushed past jamming keeps the large particles, inserted first, and loses small ones).
    params = load_parameters(case)
    diameters = params.vector("particles/diameters", 5)
    for d, fraction in zip(diameters, params.vector("particles/massFractions", 5), strict=True):
        assert result["filledMassFractions"][f"{d * 1e3:g}"] == pytest.approx(fraction, abs=0.02)
    cone = meshio.read(case / "constant" / "geometry" / "cone.stl").points
    assert cone[:, 1].max() == pytest.approx(0.12)
    assert os.access(case / "Allclean", os.X_OK)
