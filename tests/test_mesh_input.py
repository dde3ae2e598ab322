"""Bad geometry is refused before meshing, and a refused or failed run leaves the case alone.

Each case runs the real command line (``python -m mesh CASE``) on a copy of
cases/shotcrete whose caseParameters has one bad value; it must exit with status 2 and
one ``error: ...`` line naming the parameter, the value and the limit, and change no
file of the case.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import CASES, copy_case
from foamlib import FoamFile

from mesh import build_mesh

BAD_INPUT = {
    "zero nozzle cells": ("mesh/nozzleCellSize", 0, "full", "mesh/nozzleCellSize = 0 must be > 0"),
    "negative jet cells": (
        "mesh/jetCellSize",
        -0.02,
        "freeJet",
        "mesh/jetCellSize = -0.02 must be > 0",
    ),
    "far field finer than the nozzle": (
        "mesh/farFieldCellSize",
        0.002,
        "full",
        "mesh/farFieldCellSize = 0.002 must be >= mesh/nozzleCellSize = 0.003",
    ),
    "sizes growing faster than the distance": (
        "mesh/cellGrowthRate",
        1.5,
        "full",
        "mesh/cellGrowthRate = 1.5 must be <= 1",
    ),
    "too few cells around the nozzle": (
        "mesh/circumferentialCells",
        6,
        "nozzle",
        "mesh/circumferentialCells = 6 must be >= 8",
    ),
    # the factor of the case's level (cases/shotcrete: coarse)
    "zero level factor": ("mesh/levelFactors/coarse", 0, "full", "coarse = 0 must be > 0"),
    "zero wall thickness": (
        "geometry/wallThickness",
        0,
        "full",
        "geometry/wallThickness = 0 must be > 0",
    ),
    "negative section length": (
        "geometry/mixingLength",
        -0.12,
        "nozzle",
        "geometry/mixingLength = -0.12 must be > 0",
    ),
    "outlet wider than inlet": (
        "geometry/outletDiameter",
        0.06,
        "nozzle",
        "geometry/outletDiameter = 0.06 must be <= geometry/mixingDiameter = 0.05",
    ),
    "wall behind the exit": (
        "geometry/wallDistance",
        -0.2,
        "full",
        "geometry/wallDistance = -0.2 must be > 0",
    ),
    "wall in the exit plane": (
        "geometry/wallDistance",
        0,
        "full",
        "geometry/wallDistance = 0 must be > 0",
    ),
    "particle wider than the outlet": (
        "particles/diameters",
        [0.004, 0.012, 0.04],
        "nozzle",
        "particles/diameters (largest) = 0.04 must be < geometry/outletDiameter = 0.038",
    ),
    "domain behind the inlet": (
        "geometry/domainBehindExit",
        0.5,
        "full",
        "geometry/domainBehindExit = 0.5 must be < the nozzle length L1 + L2 + L3 = 0.37",
    ),
    "narrowing jet core": (
        "mesh/jetCoreSlope",
        -0.1,
        "full",
        "mesh/jetCoreSlope = -0.1 must be >= 0",
    ),
    # (D3/2 + t)(1 + slope L_w / (D3/2)) < half width: slope < (0.5 / 0.024 - 1) 0.019 / 1.2.
    "jet core wider than the box": (
        "mesh/jetCoreSlope",
        0.4,
        "full",
        "mesh/jetCoreSlope = 0.4 must be < 0.314028",
    ),
    "free-jet cone outside the domain": (
        "mesh/freeJetConeSlope",
        0.6,
        "freeJet",
        "mesh/freeJetConeSlope = 0.6 must be < 0.49366",
    ),
}


def set_parameter(case: Path, name: str, value: object) -> None:
    with FoamFile(case / "caseParameters") as params:
        *sections, key = name.split("/")
        node = params
        for section in sections:
            node = node[section]
        node[key] = value


def mesh_cli(case: Path, *args: str, env: dict[str, str] | None = None):
    return subprocess.run(
        [sys.executable, "-m", "mesh", str(case), *args],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )


def fingerprint(case: Path) -> dict[str, str]:
    """Hash of every file of the case but its (edited) parameters, hidden ones included."""
    return {
        str(p.relative_to(case)): hashlib.sha256(p.read_bytes()).hexdigest() if p.is_file() else ""
        for p in sorted(case.rglob("*"))
        if p.name != "caseParameters"
    }


@pytest.mark.parametrize("bad", list(BAD_INPUT), ids=list(BAD_INPUT))
def test_bad_input_is_refused_before_meshing(tmp_path: Path, bad: str) -> None:
    name, value, scene, message = BAD_INPUT[bad]
    case = copy_case(CASES / "shotcrete", tmp_path)
    set_parameter(case, name, value)
    before = fingerprint(case)
    proc = mesh_cli(case, "--scene", scene)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    assert message in lines[0]
    assert proc.stdout == ""
    assert fingerprint(case) == before
    assert not (case / "constant/polyMesh").exists() and not (case / "log.mesh").exists()


def test_refused_and_failed_runs_keep_the_existing_mesh(tmp_path: Path) -> None:
    case = copy_case(CASES / "shotcrete", tmp_path)
    build_mesh(case, scene="nozzle")
    before = fingerprint(case)
    assert "constant/polyMesh/faces" in before
    assert not any(name.startswith(".") for name in before)

    set_parameter(case, "geometry/outletDiameter", 0.06)
    assert mesh_cli(case).returncode == 2
    assert fingerprint(case) == before

    # A run that fails after gmsh (no gmshToFoam on the PATH) must not install anything.
    set_parameter(case, "geometry/outletDiameter", 0.038)
    path = os.pathsep.join(
        p for p in os.environ["PATH"].split(os.pathsep) if not Path(p, "gmshToFoam").exists()
    )
    proc = mesh_cli(case, env={**os.environ, "PATH": path})
    assert proc.returncode == 1 and "gmshToFoam not found" in proc.stderr, proc.stderr
    assert fingerprint(case) == before


def test_switching_scene_removes_stale_walls(tmp_path: Path) -> None:
    case = copy_case(CASES / "shotcrete", tmp_path)
    set_parameter(case, "mesh/level", "quick")  # the walls, not the cells, are checked
    build_mesh(case, scene="full")
    assert (case / "constant/geometry/sprayedWall.stl").is_file()
    build_mesh(case, scene="nozzle")
    assert sorted(p.name for p in (case / "constant/geometry").iterdir()) == [
        "inlet.stl",
        "nozzleWall.stl",
    ]
