"""The DEM slump test's measurement (seed 001 section 3.4): slump and spread of a run.

The cone and its DEM set-up are :mod:`casesetup.slump`. Measured on the final particles
(``measure``):

height
    The highest point of the material, max(y_i + r_i) over all particles (the paper
    measures "the height of the highest point of the concrete").
slump
    ``filledHeight`` minus ``height``, with ``filledHeight`` the same highest point in
    the struck-off cone before lifting: the strike-off keeps the particles whose centre
    is below the cone's top, so the filled material stands up to one radius above it,
    and measuring both heights alike keeps that offset out of the slump.
spread
    The diameter of the material's footprint on the floor: twice the radius about the
    cone axis within which 95 % of the outer edges (rho_i + r_i, rho_i the particle
    centre's distance from the axis) of the floor-layer particles lie. Floor layer: the
    particles whose lowest point is within one smallest radius of the floor. The
    95th percentile ignores the few spheres that roll away from the heap, which a ruler
    laid across a real concrete patty would not count either; ``spreadMax`` (100 %) is
    reported beside it.

Both are also given relative to the cone (slump / height, spread / bottom diameter),
the form in which levels of different scale compare. ``maxSpeed`` and ``speed99`` (99th
percentile) of the particle speeds tell whether the material had come to rest.

Command line::

    python -m postprocessing.slump CASE_DIR   # writes CASE_DIR/slumpResult.json

for cases/slumpTest (a ``slump`` section) and the slump cases of a scene's concrete
(cases/mortarAggregateSlump: ``concrete`` and ``slumpTest``, :mod:`casesetup.shooting.slump`).
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from casesetup import CaseParameters, ParameterError, load_parameters
from casesetup.atomic import write_atomic
from casesetup.slump import SlumpScene, slump_scene

RESULT_FILE = "slumpResult.json"


@dataclass(frozen=True)
class SlumpResult:
    """What the slump test measured; lengths in metres (definitions: module docstring)."""

    level: str
    coneHeight: float
    coneBottomDiameter: float
    particles: int
    particlesLost: int
    mass: float
    filledPackingFraction: float
    filledMassFractions: dict[str, float]
    filledHeight: float
    height: float
    slump: float
    spread: float
    spreadMax: float
    relativeSlump: float
    relativeSpread: float
    maxSpeed: float
    speed99: float


def measure(
    scene: SlumpScene,
    filled_y: np.ndarray,
    filled_radius: np.ndarray,
    x: np.ndarray,
    y: np.ndarray,
    z: np.ndarray,
    radius: np.ndarray,
    mass: np.ndarray,
    speed: np.ndarray,
) -> SlumpResult:
    """Slump and spread of the final particles (axis of the cone: x = z = 0).

    ``filled_y`` and ``filled_radius`` are the heights and radii of the particles in the
    filled, struck-off cone;
    their volume over the cone's gives ``filledPackingFraction``, their mass by diameter
    (in mm) ``filledMassFractions`` (the grading the cone holds); those missing at the
    end (rolled off the floor's edge) are ``particlesLost``.
    """
    if len(x) == 0:
        raise ValueError("no particles to measure")
    height = float(np.max(y + radius))
    filled_height = float(np.max(filled_y + filled_radius))
    floor_layer = y - radius < radius.min()
    filled_volume = 4 / 3 * np.pi * filled_radius**3
    diameters_mm = np.round(2e3 * filled_radius, 3)
    fractions = {
        f"{d:g}": float(filled_volume[diameters_mm == d].sum() / filled_volume.sum())
        for d in np.unique(diameters_mm)
    }
    edges = np.hypot(x, z)[floor_layer] + radius[floor_layer]
    spread = 2 * float(np.percentile(edges, 95))
    return SlumpResult(
        level=scene.level,
        coneHeight=scene.height,
        coneBottomDiameter=2 * scene.bottom_radius,
        particles=len(x),
        particlesLost=len(filled_radius) - len(x),
        mass=float(mass.sum()),
        filledPackingFraction=float(filled_volume.sum()) / scene.volume,
        filledMassFractions=fractions,
        filledHeight=filled_height,
        height=height,
        slump=filled_height - height,
        spread=spread,
        spreadMax=2 * float(edges.max()),
        relativeSlump=(filled_height - height) / scene.height,
        relativeSpread=spread / (2 * scene.bottom_radius),
        maxSpeed=float(speed.max()),
        speed99=float(np.percentile(speed, 99)),
    )


def read_dump(path: Path) -> dict[str, np.ndarray]:
    """Columns of a LIGGGHTS ``write_dump ... custom`` text file, by name."""
    lines = path.read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    names = lines[start].split()[2:]
    data = np.loadtxt(lines[start + 1 :], ndmin=2)
    return {name: data[:, k] for k, name in enumerate(names)}


def report(params: CaseParameters, case: Path) -> SlumpResult:
    """Measure the run's dumps and write ``slumpResult.json`` in the case.

    ``params`` in the layout of cases/slumpTest (a ``slump`` section). Reads
    ``DEM/post/slumpFilled.dump`` (the struck-off cone before lifting) and
    ``DEM/post/slumpFinal.dump`` (the end of the flow).
    """
    post = case / "DEM" / "post"
    filled = read_dump(post / "slumpFilled.dump")
    p = read_dump(post / "slumpFinal.dump")
    speed = np.sqrt(p["vx"] ** 2 + p["vy"] ** 2 + p["vz"] ** 2)
    scene = slump_scene(params)
    result = measure(
        scene, filled["y"], filled["radius"], p["x"], p["y"], p["z"], p["radius"], p["mass"], speed
    )
    write_atomic(case / RESULT_FILE, json.dumps(asdict(result), indent=2) + "\n")
    return result


def scene_parameters(params: CaseParameters) -> CaseParameters:
    """``params`` in the layout `report` reads: as they are (cases/slumpTest), or the
    concrete of a scene's slump case (cases/mortarAggregateSlump) translated."""
    if params.has("slump"):
        return params
    from casesetup.shooting.slump import cone_view, slump_parameters

    return cone_view(slump_parameters(params))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m postprocessing.slump")
    parser.add_argument("case", type=Path)
    args = parser.parse_args(argv)
    try:
        result = report(scene_parameters(load_parameters(args.case)), args.case)
    except (ParameterError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(
        f"slump {result.slump * 1e3:.1f} mm, spread {result.spread * 1e3:.1f} mm "
        f"(cone {result.coneHeight * 1e3:g} mm high, level {result.level}); "
        f"wrote {args.case / RESULT_FILE}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
