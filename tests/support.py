"""Helpers shared by several test modules: no test module imports another one.

Fixtures stay in ``conftest.py``; the functions and constants more than one test file
uses live here, by job:

- the project's Python packages (as ``pyproject.toml`` packages them);
- writers of the run-output formats (docs/formats.md): particle snapshots and event
  streams, the inputs of every post-processing test;
- a synthetic shotcrete run in those formats, and the report command;
- a box duct case (blockMesh + simpleFoam) whose velocity field is then set by hand;
- a case's files (sizes and hashes), to show that a refused run changed nothing;
- the closed-form free fall of the smoke case's spheres.
"""

from __future__ import annotations

import hashlib
import json
import re
import subprocess
import sys
import tomllib
from collections.abc import Callable
from pathlib import Path

import numpy as np
from casesetup import load_parameters
from casesetup.scene import Scene, scene_from_parameters
from foamlib import FoamFieldFile

ROOT = Path(__file__).resolve().parents[1]
CASES = ROOT / "cases"
TEST_CASES = ROOT / "tests" / "cases"


# --- the Python packages ------------------------------------------------------------------


def python_packages() -> dict[str, Path]:
    """The project's top-level Python packages, as ``pyproject.toml`` packages them.

    Name -> directory, from ``[tool.setuptools.packages.find]`` (``where`` x ``include``):
    the packages ``pip install .`` installs, which are the ones the tests walk.
    """
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())
    find = config["tool"]["setuptools"]["packages"]["find"]
    names = sorted(pattern.rstrip("*") for pattern in find["include"])
    packages = {}
    for where in find["where"]:
        for name in names:
            directory = ROOT / where / name
            if (directory / "__init__.py").is_file():
                packages[name] = directory
    missing = set(names) - set(packages)
    assert not missing, f"pyproject.toml includes packages not found: {sorted(missing)}"
    return packages


# --- run-output formats (docs/formats.md) -------------------------------------------------

# The record layout of docs/formats.md.
RECORD = [
    ["kind", "<u2"], ["flags", "<u2"], ["idI", "<i4"], ["idJ", "<i4"], ["time", "<f8"],
    ["x", "<f4"], ["y", "<f4"], ["z", "<f4"], ["vx", "<f4"], ["vy", "<f4"], ["vz", "<f4"],
    ["diameterI", "<f4"], ["value1", "<f4"], ["value2", "<f4"], ["value3", "<f4"],
]  # fmt: skip
DTYPE = np.dtype([(name, code) for name, code in RECORD])


def shotcrete_scene(wall_distance: float = 1.2) -> Scene:
    """The scene of cases/shotcrete (its nozzle) with the sprayed wall at x = wall_distance."""
    scene = scene_from_parameters(load_parameters(CASES / "shotcrete"))
    return Scene(nozzle=scene.nozzle, wall_distance=wall_distance)


def write_snapshot(
    post_dir: Path,
    step: int,
    time: float,
    position,
    velocity,
    diameter,
    ids=None,
    n_bonds=None,
    binary: bool = True,
    version: int = 42,
) -> Path:
    """Write ``particles_<step>.vtk`` as legacy VTK POLYDATA (one vertex per particle)."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkIOLegacy import vtkPolyDataWriter

    position = np.asarray(position, dtype=np.float64).reshape(-1, 3)
    n = len(position)
    arrays = {
        "id": np.arange(1, n + 1) if ids is None else ids,
        "type": np.ones(n),
        "diameter": np.broadcast_to(np.asarray(diameter, np.float32), (n,)),
        "velocity": np.asarray(velocity, np.float32).reshape(n, 3),
        "angularVelocity": np.zeros((n, 3)),
        "nBonds": np.zeros(n) if n_bonds is None else n_bonds,
    }
    types = {"id": np.int32, "type": np.int32, "nBonds": np.int32}
    poly = vtkPolyData()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(position, deep=True))
    poly.SetPoints(points)
    vertices = vtkCellArray()
    for i in range(n):
        vertices.InsertNextCell(1, [i])
    poly.SetVerts(vertices)
    for name, values in arrays.items():
        array = numpy_to_vtk(
            np.ascontiguousarray(values, dtype=types.get(name, np.float32)), deep=True
        )
        array.SetName(name)
        poly.GetPointData().AddArray(array)
    for name, value, dtype in (("TIME", time, np.float64), ("STEP", step, np.int32)):
        array = numpy_to_vtk(np.array([value], dtype=dtype), deep=True)
        array.SetName(name)
        poly.GetFieldData().AddArray(array)
    post_dir.mkdir(parents=True, exist_ok=True)
    path = post_dir / f"particles_{step:010d}.vtk"
    writer = vtkPolyDataWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(poly)
    writer.SetFileVersion(version)
    if binary:
        writer.SetFileTypeToBinary()
    else:
        writer.SetFileTypeToASCII()
    assert writer.Write() == 1
    return path


def documented_kinds() -> dict[str, int]:
    """Event kind name -> number, from the kind table of docs/formats.md (the contract the
    DEM's own table, coupling/liggghts/src/collision_event_kinds.h, must match)."""
    text = (ROOT / "docs" / "formats.md").read_text()
    rows = re.findall(r"^\| (\d+) \| (\w+) \|", text, flags=re.MULTILINE)
    return {name: int(number) for number, name in rows}


EVENT_KINDS = documented_kinds()


def event_records(rows: list[dict]) -> np.ndarray:
    """Records of the documented dtype; missing fields are 0 (idJ -1)."""
    records = np.zeros(len(rows), dtype=DTYPE)
    records["idJ"] = -1
    for i, row in enumerate(rows):
        for key, value in row.items():
            if key == "kind" and isinstance(value, str):
                value = EVENT_KINDS[value]
            records[i][key] = value
    return records


def write_events(
    events_dir: Path,
    rows: list[dict],
    rank: int = 0,
    n_ranks: int = 1,
    part: bool = False,
    kinds: dict[str, int] | None = None,
    tail: bytes = b"",
    rebound_planes: tuple[float, ...] = (0.1, 0.2),
) -> Path:
    """Write ``events.<rank>.bin`` (or ``.bin.part``): JSON header line + packed records,
    as the DEM does (``liggghts_inputs/shotcrete/output.lmp``'s rebound planes)."""
    kinds = EVENT_KINDS if kinds is None else kinds
    header = {
        "format": "shotcrete-events",
        "version": 1,
        "rank": rank,
        "nRanks": n_ranks,
        "record": RECORD,
        "kinds": {str(number): name for name, number in kinds.items()},
        "reboundPlanes": list(rebound_planes),
    }
    events_dir.mkdir(parents=True, exist_ok=True)
    path = events_dir / f"events.{rank}.bin{'.part' if part else ''}"
    with path.open("wb") as handle:
        handle.write(json.dumps(header).encode() + b"\n")
        handle.write(event_records(rows).tobytes())
        handle.write(tail)
    return path


# --- a synthetic shotcrete run and the report command -------------------------------------
#
# `synthetic_run` scripts a shotcrete jet kinematically (no solver): particles of the five
# size classes leave the nozzle at class speeds inside a cone, drop under gravity, arrive
# at the wall, 30 % of them (by count, in every class) fly back and the rest bond to the
# wall. It writes the snapshots and the DEM's event stream such a run would write.

CLASSES = (0.004, 0.006, 0.008, 0.010, 0.012)
SPEEDS = (25.0, 23.0, 21.0, 20.0, 19.0)  # class speeds [m/s]
HALF_ANGLE = np.radians(4.0)
G = 9.81


def synthetic_run(root: Path, wall_distance: float = 1.2, end: float = 0.3) -> Path:
    """Write a run directory with caseParameters, snapshots every 0.02 s and events."""
    root.mkdir(parents=True)
    params = (CASES / "shotcrete" / "caseParameters").read_text()
    params = re.sub(r"wallDistance\s+[0-9.]+;", f"wallDistance {wall_distance};", params)
    (root / "caseParameters").write_text(params)
    rng = np.random.default_rng(11)
    n = round(5000 * end)  # 5000 particles a second leave the nozzle
    ids = np.arange(1, n + 1)
    t0 = np.linspace(0.0, end, n, endpoint=False)  # leave the exit x = 0 at t0
    cls = ids % len(CLASSES)
    d = np.array(CLASSES)[cls]
    speed = np.array(SPEEDS)[cls]
    theta = np.arccos(1 - rng.random(n) * (1 - np.cos(HALF_ANGLE)))
    phi = rng.uniform(0, 2 * np.pi, n)
    v0 = speed[:, None] * np.column_stack(
        [np.cos(theta), np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi)]
    )
    t_arrive = t0 + wall_distance / v0[:, 0]
    rebounds = (ids // len(CLASSES)) % 10 < 3  # 30 % of each class
    back = 5.0  # speed flying back [m/s]

    def state(t):
        live = t0 <= t
        pos = np.zeros((n, 3))
        vel = np.zeros((n, 3))
        tau = t - t0
        pos[:] = v0 * tau[:, None]
        pos[:, 1] -= 0.5 * G * tau**2
        vel[:] = v0
        vel[:, 1] -= G * tau
        hit = live & (t >= t_arrive)
        ta = t_arrive - t0
        y_hit = v0[:, 1] * ta - 0.5 * G * ta**2
        z_hit = v0[:, 2] * ta
        after = t - t_arrive
        stay = hit & ~rebounds
        pos[stay] = np.column_stack(
            [np.full(stay.sum(), wall_distance) - d[stay] / 2, y_hit[stay], z_hit[stay]]
        )
        vel[stay] = 0.0
        fly = hit & rebounds
        pos[fly] = np.column_stack(
            [wall_distance - d[fly] / 2 - back * after[fly], y_hit[fly], z_hit[fly]]
        )
        vel[fly] = [-back, 0.0, 0.0]
        bonds = np.where(stay, 1, 0)
        return live, pos, vel, bonds, y_hit, z_hit

    post = root / "DEM" / "post"
    for step, t in enumerate(np.round(np.arange(0.02, end + 1e-9, 0.02), 10), start=1):
        live, pos, vel, bonds, _, _ = state(t)
        write_snapshot(
            post, step * 2000, t, pos[live], vel[live], d[live], ids=ids[live], n_bonds=bonds[live]
        )

    _, _, _, _, y_hit, z_hit = state(end)
    rows = []
    arrived = t_arrive <= end
    for i in np.flatnonzero(arrived):
        common = {
            "idI": ids[i],
            "time": t_arrive[i],
            "x": wall_distance,
            "y": y_hit[i],
            "z": z_hit[i],
            "diameterI": d[i],
            "vx": v0[i, 0],
        }
        rows.append({**common, "kind": "particleSprayedWall", "value1": v0[i, 0], "value2": 0.05})
        rows.append({**common, "kind": "firstSprayedWallContact"})
        rows.append({**common, "kind": "arrived"})
        if rebounds[i]:
            # Leaving the 0.1 m zone is the rebound; crossings at 0.1 and 0.2 m give speeds.
            for dist in (0.1, 0.2):
                crossing = {**common, "time": t_arrive[i] + dist / back, "vx": -back}
                if crossing["time"] <= end:
                    rows.append({**crossing, "kind": "reboundPlaneCrossing", "value1": dist})
                    if dist == 0.1:
                        rows.append({**crossing, "kind": "rebounded"})
        else:
            rows.append({**common, "kind": "bondFormed"})
    # Particle-particle collisions: 5 near the wall, 20 in the jet; nozzle contacts: 30.
    for j in range(25):
        x = wall_distance - 0.05 if j < 5 else 0.3
        rows.append(
            {
                "kind": "particleParticle",
                "idI": j + 1,
                "idJ": j + 2,
                "time": 0.01 * (j + 1),
                "x": x,
                "value1": 1.0,
                "value2": 2e-3,
            }
        )
    for j in range(30):
        rows.append(
            {
                "kind": "particleNozzleWall",
                "idI": j + 1,
                "time": 0.005 * j,
                "x": -0.1,
                "value2": 1e-3,
            }
        )
    rows.sort(key=lambda r: r["time"])
    write_events(post / "events", rows[::2], rank=0, n_ranks=2)
    write_events(post / "events", rows[1::2], rank=1, n_ranks=2)
    return root


def run_cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "postprocessing", *args], capture_output=True, text=True, timeout=600
    )


def html_references(index: Path) -> list[str]:
    return re.findall(r'(?:src|href)="([^"#]+)"', index.read_text())


# --- a box duct with a velocity field set by hand (tests/test_report_air.py) --------------

U0 = 10.0  # inlet velocity [m/s]
SLOPE = 0.5  # a [1/m]
HALF = 0.05  # duct half-width [m]

_HEADER = (
    "FoamFile {{ version 2.0; format ascii; class {cls}; object {name}; }}\n"
    '#include "$FOAM_CASE/caseParameters"\n'
)
_FILES = {
    "system/controlDict": (
        "dictionary",
        """
application simpleFoam; startFrom startTime; startTime 0; stopAt endTime;
endTime $/box/iterations; deltaT 1; writeControl timeStep; writeInterval $/box/iterations;
writeFormat ascii; writePrecision 10; runTimeModifiable false;
""",
    ),
    "system/fvSchemes": (
        "dictionary",
        """
ddtSchemes { default steadyState; } gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) bounded Gauss linearUpwind grad(U);
             div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""",
    ),
    "system/fvSolution": (
        "dictionary",
        """
solvers { p { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }
          U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-10; relTol 0; } }
SIMPLE { nNonOrthogonalCorrectors 0; consistent yes; }
relaxationFactors { equations { U 0.9; ".*" 0.9; } fields { p 1; } }
""",
    ),
    # blockMesh takes a top-level "geometry" for its own: the parameters go under "case".
    "system/blockMeshDict": (
        "dictionary",
        """
x0 #eval{ -($[/case/geometry/mixingLength] + $[/case/geometry/contractionLength]
            + $[/case/geometry/accelerationLength]) };
x1 $/case/geometry/wallDistance; h $/case/geometry/domainHalfWidth;
mh #eval{ -$[/case/geometry/domainHalfWidth] };
vertices ( ($x0 $mh $mh) ($x1 $mh $mh) ($x1 $h $mh) ($x0 $h $mh)
           ($x0 $mh $h) ($x1 $mh $h) ($x1 $h $h) ($x0 $h $h) );
blocks ( hex (0 1 2 3 4 5 6 7) ($/case/box/cellsX $/case/box/cellsYZ $/case/box/cellsYZ)
         simpleGrading (1 1 1) );
boundary ( inlet { type patch; faces ((0 4 7 3)); }
           atmosphere { type patch; faces ((1 2 6 5)); }
           sides { type patch; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); } );
""",
    ),
    "constant/transportProperties": (
        "dictionary",
        """
transportModel Newtonian; nu #eval{ $[/air/viscosity] / $[/air/density] };
""",
    ),
    "constant/turbulenceProperties": ("dictionary", "simulationType laminar;\n"),
    "0/U": (
        "volVectorField",
        """
dimensions [0 1 -1 0 0 0 0]; internalField uniform ($/air/inletVelocity 0 0);
boundaryField { inlet { type fixedValue; value uniform ($/air/inletVelocity 0 0); }
                atmosphere { type zeroGradient; } sides { type slip; } }
""",
    ),
    "0/p": (
        "volScalarField",
        """
dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;
boundaryField { inlet { type zeroGradient; } atmosphere { type fixedValue; value uniform 0; }
                sides { type zeroGradient; } }
""",
    ),
}


def box_duct(root: Path) -> Path:
    """A straight duct from the nozzle inlet plane to the wall plane, plug flow U0."""
    (root / "system").mkdir(parents=True)
    (root / "constant").mkdir()
    (root / "0").mkdir()
    params = (CASES / "shotcrete" / "caseParameters").read_text()
    params = re.sub(r"domainHalfWidth\s+[0-9.]+;", f"domainHalfWidth {HALF};", params)
    params = re.sub(r"inletVelocity\s+[0-9.]+;", f"inletVelocity {U0};", params)
    # 79 cells (0.0199 m) from x = -0.37 to 1.2; 4 across, so the axis is a vertex line.
    params += "\nbox { cellsX 79; cellsYZ 4; iterations 3; }\n"
    (root / "caseParameters").write_text(params)
    for name, (cls, body) in _FILES.items():
        header = _HEADER.format(cls=cls, name=Path(name).name)
        if name == "system/blockMeshDict":
            header = header.replace("#include", "case { #include").rstrip() + " }\n"
        (root / name).write_text(header + body)
    return root


def linear_flow_duct(root: Path, run: Callable[[list[str], Path], object]) -> Path:
    """`box_duct` after blockMesh and 3 simpleFoam iterations, its U at time 3 replaced by
    the known field U_x = U0 (1 + SLOPE x); ``run`` is conftest's command runner."""
    case = box_duct(root)
    for command in (["blockMesh"], ["simpleFoam"]):
        run(command, case)
    run(["postProcess", "-func", "writeCellCentres", "-latestTime"], case)
    latest = case / "3"
    centres = np.asarray(FoamFieldFile(latest / "C").internal_field)
    field = np.zeros_like(centres)
    field[:, 0] = U0 * (1 + SLOPE * centres[:, 0])
    FoamFieldFile(latest / "U").internal_field = field
    return case


# --- a case's files -----------------------------------------------------------------------


def case_files(case: Path) -> dict[str, tuple[int, str]]:
    """Every file of the case: size and content hash."""
    out = {}
    for path in sorted(case.rglob("*")):
        if path.is_file():
            out[str(path.relative_to(case))] = (
                path.stat().st_size,
                hashlib.sha256(path.read_bytes()).hexdigest(),
            )
        else:
            out[str(path.relative_to(case))] = (-1, "dir")
    return out


# --- free fall of the smoke case's spheres (tests/test_solver_skeleton.py) ----------------

ROUND_OFF = 1e-12  # [m], see tests/test_solver_skeleton.py's docstring


def read_tracks(case: Path) -> np.ndarray:
    return np.loadtxt(case / "postProcessing" / "particleTracks" / "0" / "tracks.dat")


def free_fall(case: Path, t: np.ndarray, pid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    params = load_parameters(case)
    g = np.array([0.0, -params.scalar("dem/gravity"), 0.0])
    x0 = np.array([params.vector(f"dem/particle{int(i)}/position") for i in pid])
    v0 = np.array([params.vector(f"dem/particle{int(i)}/velocity") for i in pid])
    tt = t[:, None]
    return x0 + v0 * tt + 0.5 * g * tt**2, v0 + g * tt
