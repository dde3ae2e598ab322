"""The scene object (casesetup.scene): the geometry every consumer asks.

Closed forms: the inlet is at x = -(L1 + L2 + L3) and has area pi D1^2 / 4; the mean exit
speed over the inlet's is (D1/D3)^2 (continuity); "within d of the wall" is x >= L_w - d,
the boundary included. Exact up to round-off (rel 1e-12).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from casesetup import load_parameters
from casesetup.scene import Scene, scene_from_parameters
from support import CASES


@pytest.fixture(scope="module")
def scene() -> Scene:
    return scene_from_parameters(load_parameters(CASES / "shotcrete"))


def test_scene_reads_the_nozzle_and_wall(scene: Scene) -> None:
    params = load_parameters(CASES / "shotcrete")
    g = {
        k: params.scalar(f"geometry/{k}")
        for k in (
            "mixingLength",
            "contractionLength",
            "accelerationLength",
            "mixingDiameter",
            "outletDiameter",
            "wallDistance",
        )
    }
    assert scene.wall_distance == g["wallDistance"]
    length = g["mixingLength"] + g["contractionLength"] + g["accelerationLength"]
    assert scene.inlet_x == pytest.approx(-length, rel=1e-12)
    assert scene.nozzle.inlet_area == pytest.approx(math.pi * g["mixingDiameter"] ** 2 / 4)
    ratio = (g["mixingDiameter"] / g["outletDiameter"]) ** 2
    assert scene.nozzle.area_ratio == pytest.approx(ratio, rel=1e-12)
    assert scene.jet_axis == (1.0, 0.0, 0.0) and scene.wall_normal == (-1.0, 0.0, 0.0)
    assert scene.exit_x == 0.0


def test_near_wall_rule(scene: Scene) -> None:
    d = 0.1
    start = scene.wall_distance - d
    x = np.array([0.0, start - 1e-9, start, scene.wall_distance])
    assert scene.near_wall_start(d) == start
    assert scene.near_wall(x, d).tolist() == [False, False, True, True]
    assert scene.distance_to_wall(x)[-1] == 0.0
