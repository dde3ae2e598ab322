"""Air-jet metrics of a finished OpenFOAM run: axis, exit, near-wall zone, Mach, symmetry.

Reads the written fields of a run (air alone, ``cases/nozzleAir`` and ``cases/freeJet``,
or the coupled scene) with VTK's OpenFOAM reader (pyvista) and the boundary fluxes with
foamlib, and writes them as CSV and JSON under ``CASE/postProcessing/air/<time>/``.
Every metric is defined in the docstring of :class:`AirMetrics`; the coordinates are
those of SPEC section 1 (nozzle axis +x, exit plane x = 0, sprayed wall x = L_w).

Command line::

    python -m postprocessing.air check CASE     # refuse bad air/cfd parameters
    python -m postprocessing.air metrics CASE [--time T]
    python -m postprocessing.air supply CASE    # constant/airSupply: rho U_in A_inlet
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import re
import sys
import tempfile
from collections.abc import Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from casesetup import CaseParameters, ParameterError, load_parameters
from casesetup.nozzle import NozzleGeometry, nozzle_geometry
from casesetup.scene import Scene

from postprocessing.atomic import write_atomically
from postprocessing.errors import CorruptInputError, MissingInputError, RunDirectoryError

if TYPE_CHECKING:
    import pyvista as pv

OUTPUT_DIR = "postProcessing/air"
NEAR_WALL_DISTANCE = 0.1  # [m] the near-wall zone of SPEC section 6 (seed 001 Fig. 11)
EXIT_OFFSET = 1e-4  # [m] exit samples lie this far upstream of the exit plane
SYMMETRY_STATIONS = 20
SYMMETRY_RADII = 10
JET_SAMPLE_SLOPE = 0.2  # symmetry radii reach D3/2 + 0.2 x: about twice the half-width
CENTRELINE_POINTS = 401
PROFILE_POINTS = 81
MACH_WARNING = 0.3  # beyond it the incompressible density error ~M^2/2 exceeds 4 %

# Patch types whose faces are not part of the domain's boundary (no flow through them).
_CONSTRAINT_PATCHES = (
    "processor",
    "processorCyclic",
    "wedge",
    "empty",
    "symmetry",
    "symmetryPlane",
    "cyclic",
    "cyclicAMI",
)
_NUMBER = re.compile(r"[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")
_TIME_NAME = re.compile(r"^[0-9]+(\.[0-9]*)?([eE][+-]?[0-9]+)?$")


# --- scene ------------------------------------------------------------------------------


@dataclass(frozen=True)
class AirScene:
    """The geometry and air properties the metrics need, from ``caseParameters``.

    Attributes
    ----------
    scene : str
        ``scene/type``: full (nozzle, jet, sprayed wall) or freeJet (no wall).
    nozzle : NozzleGeometry
        The nozzle's inner profile, read and checked as the mesh reads it
        (``casesetup.nozzle.nozzle_geometry``; no wall thickness: only the inside is sampled).
    domain_end : float
        x where the domain ends downstream: the sprayed wall L_w (full) or
        ``geometry/freeJetLength`` (freeJet) [m].
    lateral_extent : float
        Half-width (full) or radius (freeJet) of the jet domain [m].
    wall : casesetup.scene.Scene or None
        The sprayed wall and its near-wall rule (full); None for the free jet.
    density, speed_of_sound : float
        ``air/density`` [kg/m3] and ``air/speedOfSound`` [m/s].
    """

    scene: str
    nozzle: NozzleGeometry
    domain_end: float
    lateral_extent: float
    wall: Scene | None
    density: float
    speed_of_sound: float


def air_scene(params: CaseParameters) -> AirScene:
    """Read :class:`AirScene` from a case's parameters (each value checked > 0)."""
    scene = params.word("scene/type", ("full", "freeJet"))
    nozzle = nozzle_geometry(params, need_wall=False)
    wall = None
    if scene == "full":
        wall = Scene(nozzle=nozzle, wall_distance=params.scalar("geometry/wallDistance", gt=0))
        end = wall.wall_distance
        lateral = params.scalar("geometry/domainHalfWidth", gt=0)
    else:
        end = params.scalar("geometry/freeJetLength", gt=0)
        lateral = params.scalar("geometry/freeJetRadius", gt=0)
    return AirScene(
        scene=scene,
        nozzle=nozzle,
        domain_end=end,
        lateral_extent=lateral,
        wall=wall,
        density=params.scalar("air/density", gt=0),
        speed_of_sound=params.scalar("air/speedOfSound", gt=0),
    )


# --- parameter check --------------------------------------------------------------------


def check_parameters(case_dir: str | Path) -> list[str]:
    """Check the ``air`` and ``cfd`` parameters of an air run before anything is computed.

    Returns
    -------
    list of str
        Warnings (the expected exit Mach number when incompressibility is doubtful).

    Raises
    ------
    casesetup.ParameterError
        A parameter is missing or outside its limits; the message names it, its value
        and the limit.
    """
    params = load_parameters(case_dir)
    scene = air_scene(params)
    u_in = params.scalar("air/inletVelocity", gt=0)
    params.scalar("air/viscosity", gt=0)
    params.scalar("air/inletTurbulenceIntensity", gt=0, le=0.5)
    params.scalar("air/mixingLengthFactor", gt=0, le=1)
    params.scalar("air/ambientTurbulentKE", gt=0)
    params.scalar("air/ambientDissipationRate", gt=0)
    params.word("air/kEpsilonConstants", ("standard", "roundJet"))
    mode = params.word("cfd/mode", ("steady", "transient"))
    n_procs = params.scalar("cfd/nProcs", ge=1)
    if n_procs != int(n_procs):
        raise ParameterError(
            f"{params.source}: parameter cfd/nProcs = {n_procs:g} must be a whole number"
        )
    if mode == "steady":
        params.scalar("cfd/steady/iterations", ge=1)
        for key in ("residualP", "residualU", "residualTurbulence"):
            params.scalar(f"cfd/steady/{key}", gt=0, lt=1)
        for key in ("relaxationU", "relaxationTurbulence"):
            params.scalar(f"cfd/steady/{key}", gt=0, le=1)
    else:
        end = params.scalar("cfd/transient/endTime", gt=0)
        dt = params.scalar("cfd/transient/deltaT", gt=0, le=end)
        params.scalar("cfd/transient/maxCourant", gt=0, le=10)
        params.scalar("cfd/transient/maxDeltaT", ge=dt)
        params.scalar("cfd/transient/writeInterval", gt=0, le=end)
    mach = u_in * scene.nozzle.area_ratio / params.scalar("air/speedOfSound", gt=0)
    if mach > MACH_WARNING:
        return [
            f"expected mean exit Mach number {mach:.2f} = air/inletVelocity (D1/D3)^2 / "
            f"air/speedOfSound exceeds {MACH_WARNING}: the incompressible model's density "
            f"error is about M^2/2 = {100 * mach**2 / 2:.0f} % there (SPEC section 2)"
        ]
    return []


# --- reading a run ----------------------------------------------------------------------


def solution_times(case_dir: Path) -> list[str]:
    """Written times after 0 that hold ``U``, reconstructed or in ``processor0``, in order."""
    times: list[str] = []
    for root in (case_dir, case_dir / "processor0"):
        if root.is_dir():
            times = [
                p.name
                for p in root.iterdir()
                if _TIME_NAME.match(p.name) and float(p.name) > 0 and (p / "U").is_file()
            ]
        if times:
            break
    return sorted(times, key=float)


def _pick_time(case_dir: Path, time: float | str | None) -> str:
    times = solution_times(case_dir)
    if not times:
        raise RunDirectoryError(case_dir, "no written solution (a time directory after 0 with U)")
    if time is None:
        return times[-1]
    best = min(times, key=lambda name: abs(float(name) - float(time)))
    if not math.isclose(float(best), float(time), rel_tol=1e-9, abs_tol=1e-12):
        raise MissingInputError(case_dir / str(time), f"no written time {time}; have {times}")
    return best


def _is_wedge(mesh: pv.UnstructuredGrid) -> bool:
    """An axisymmetric wedge about the x axis: all points at y >= 0 within a narrow angle.

    (The patch groups that would say so are not always in the boundary file.)
    """
    pts = np.asarray(mesh.points)
    return bool(pts[:, 1].min() >= -1e-9 and _wedge_angle(mesh) < 45.0)


def _wedge_angle(mesh: pv.UnstructuredGrid) -> float:
    """Opening angle [deg] of a wedge mesh about the x axis, from its extreme points."""
    pts = np.asarray(mesh.points)
    angle = np.degrees(np.arctan2(pts[:, 2], pts[:, 1]))
    return float(angle.max() - angle.min())


class FoamFields:
    """The cell and interpolated point fields of one written time of a run.

    Opened with :func:`open_fields`. The case is read through a scratch directory of
    symbolic links, so nothing is written into the run directory.

    Attributes
    ----------
    mesh : pyvista.UnstructuredGrid
        The internal mesh with cell data and cell-to-point interpolated point data.
    time_name : str
    wedge : bool
        The mesh is an axisymmetric wedge: all points at y >= 0, within 45 deg about x.
    wedge_fraction : float
        The fraction of the full circle the mesh covers (1 unless ``wedge``).
    inlet_area : float
        Area of the ``inlet`` patch of the full circle [m2].
    """

    def __init__(
        self, mesh: pv.UnstructuredGrid, time_name: str, wedge: bool, inlet_area: float
    ) -> None:
        self.mesh = mesh
        self.time_name = time_name
        self.wedge = wedge
        self.wedge_fraction = _wedge_angle(mesh) / 360.0 if wedge else 1.0
        self.inlet_area = inlet_area / self.wedge_fraction

    def sample(self, points: np.ndarray, names: tuple[str, ...] = ("U", "p")) -> dict:
        """Linear interpolation of point fields at ``points`` (N x 3); NaN outside the mesh."""
        import pyvista as pv

        probe = pv.PolyData(np.asarray(points, dtype=float)).sample(self.mesh)
        valid = np.asarray(probe["vtkValidPointMask"]).astype(bool)
        out = {}
        for name in names:
            values = np.array(probe[name], dtype=float)
            values[~valid] = np.nan
            out[name] = values
        return out

    def cell_speed(self) -> tuple[np.ndarray, np.ndarray]:
        """Cell centres (N x 3) and |U| of every cell."""
        centres = np.asarray(self.mesh.cell_centers().points)
        speed = np.linalg.norm(np.asarray(self.mesh.cell_data["U"]), axis=1)
        return centres, speed


@contextlib.contextmanager
def open_fields(case_dir: str | Path, time: float | str | None = None) -> Iterator[FoamFields]:
    """Read the fields of one written time (default: the latest) of a run.

    Raises
    ------
    RunDirectoryError
        No written solution.
    MissingInputError
        The requested time was not written.
    CorruptInputError
        VTK's reader could not read the mesh, U or the inlet patch at that time.
    """
    import pyvista as pv

    case_dir = Path(case_dir).resolve()
    time_name = _pick_time(case_dir, time)
    with tempfile.TemporaryDirectory(prefix="air-foam-") as scratch:
        root = Path(scratch)
        for entry in case_dir.iterdir():
            if not entry.name.startswith("."):
                os.symlink(entry, root / entry.name)
        (root / "case.foam").touch()
        reader = pv.POpenFOAMReader(str(root / "case.foam"))
        if not (case_dir / time_name).is_dir():
            reader.case_type = "decomposed"
        reader.set_active_time_value(float(time_name))
        reader.disable_all_patch_arrays()
        reader.enable_patch_array("internalMesh")
        reader.enable_patch_array("patch/inlet")
        with pv.VtkErrorCatcher(send_to_logging=False) as caught:
            blocks = reader.read()
        names = blocks.keys()  # MultiBlock's `in` tests blocks, not names
        mesh = blocks["internalMesh"] if "internalMesh" in names else None
        if caught.error_events or mesh is None or "U" not in mesh.point_data:
            raise CorruptInputError(
                case_dir / time_name / "U", "VTK's OpenFOAM reader could not read U"
            )
        boundary = blocks["boundary"] if "boundary" in names else None
        patches = boundary.keys() if boundary is not None else []
        inlet = boundary["inlet"] if "inlet" in patches else None
        if inlet is None or inlet.n_cells == 0:
            raise CorruptInputError(case_dir / "constant/polyMesh/boundary", "no inlet patch")
        area = float(inlet.compute_cell_sizes(length=False, volume=False)["Area"].sum())
        yield FoamFields(mesh, time_name, _is_wedge(mesh), area)


def probe_history(case_dir: str | Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Velocity history of the ``air_probes`` function object (cases/common/air).

    Returns
    -------
    times : (T,) array
    locations : (P, 3) array
        The probe points.
    velocity : (T, P, 3) array
        U at each probe and time; restarts append, so times may repeat.

    Raises
    ------
    MissingInputError
        The run wrote no probe output.
    """
    files = sorted(
        Path(case_dir).glob("postProcessing/air_probes/*/U"), key=lambda p: float(p.parent.name)
    )
    if not files:
        raise MissingInputError(Path(case_dir) / "postProcessing/air_probes", "no probe output")
    locations: list[list[float]] = []
    times: list[float] = []
    rows: list[list[float]] = []
    for path in files:
        for line in path.read_text().splitlines():
            numbers = [float(v) for v in _NUMBER.findall(line)]
            if line.startswith("# Probe") and path == files[0]:
                locations.append(numbers[1:4])  # "# Probe <index> (x y z)"
            elif line and not line.startswith("#"):
                times.append(numbers[0])
                rows.append(numbers[1:])
    velocity = np.array(rows).reshape(len(times), len(locations), 3)
    return np.array(times), np.array(locations), velocity


# --- mass flows ---------------------------------------------------------------------------

FLUID_FRACTION = "voidFraction"  # cfdDemFoam's fluid volume fraction (two-way coupling)
FLUID_VOLUME_MONITOR = "postProcessing/air_fluidVolume"  # cases/common/air coupled monitor


@dataclass(frozen=True)
class PatchFlow:
    """Air mass flows through one boundary patch [kg/s], rho alpha_f phi_f over its faces.

    phi_f is the face volume flux of the velocity U and alpha_f the face fluid fraction
    of the continuity equation d(alpha)/dt + div(alpha_f phi) = 0: the void fraction in
    a two-way coupled run, 1 otherwise. ``inflow`` sums the faces where air enters,
    ``outflow`` those where it leaves (both >= 0).
    """

    patch: str
    inflow: float
    outflow: float


def _face_values(value: object) -> np.ndarray:
    """A patch field's face values as an array.

    A patch with no faces on a processor, written in binary, reads back from foamlib
    as ``("nonuniform", 0)``: it has no values.
    """
    if isinstance(value, tuple) and value == ("nonuniform", 0):
        return np.zeros(0)
    return np.atleast_1d(np.asarray(value, dtype=float))


def fluid_fraction_field(
    params: CaseParameters, case_dir: str | Path, time_name: str
) -> str | None:
    """The field whose face values weight the air's flux at a written time.

    ``voidFraction`` in a two-way coupled run (``cfdDem/mode twoWay``, which writes it
    with every time); None (alpha = 1) for the air alone (no such field written) and
    for one-way or frozen-air coupling, whose air equations ignore the particles.
    """
    if not params.has("cfdDem/mode"):
        return None
    if params.word("cfdDem/mode", ("twoWay", "oneWay", "frozenAir")) != "twoWay":
        return None
    case_dir = Path(case_dir)
    written = any(
        (root / time_name / FLUID_FRACTION).is_file()
        for root in (case_dir, case_dir / "processor0")
    )
    return FLUID_FRACTION if written else None


def patch_fluid_fractions(root: Path, time_name: str, fraction: str) -> dict[str, np.ndarray]:
    """Face values of the fluid fraction on every patch of one (processor) directory.

    A patch entry with a ``value`` gives them; otherwise (zeroGradient, as cfdDemFoam
    writes it) each face takes its owner cell's value, as OpenFOAM evaluates it.
    """
    from foamlib import FoamFieldFile, FoamFile

    path = root / time_name / fraction
    if not path.is_file():
        raise MissingInputError(path, f"no {fraction}: cannot weight the face fluxes")
    field = FoamFieldFile(path)
    internal = field.internal_field
    owner = boundary = None
    out: dict[str, np.ndarray] = {}
    for patch, entries in field.boundary_field.items():
        if "value" in entries:
            out[str(patch)] = _face_values(entries["value"])
            continue
        if boundary is None:
            mesh = root / "constant" / "polyMesh"
            boundary = {str(n): e for n, e in FoamFile(mesh / "boundary")[None]}
            owner = np.asarray(FoamFile(mesh / "owner")[None], dtype=np.int64)
        start, n = int(boundary[str(patch)]["startFace"]), int(boundary[str(patch)]["nFaces"])
        cells = owner[start : start + n]
        if np.ndim(internal) == 0:
            out[str(patch)] = np.full(n, float(internal))
        else:
            out[str(patch)] = np.asarray(internal, dtype=float)[cells]
    return out


def patch_flows(
    case_dir: str | Path, time_name: str, density: float, fraction: str | None = None
) -> list[PatchFlow]:
    """Per-patch air mass flows of a written time, rho alpha_f phi_f (:class:`PatchFlow`).

    ``phi`` is read reconstructed or per processor, a volume flux times ``density`` (an
    incompressible solver's) or a mass flux as it is (a compressible solver's, whose
    alpha_f is 1); ``fraction`` names the fluid-fraction field
    (``fluid_fraction_field``), None for alpha = 1.

    Raises
    ------
    MissingInputError
        ``phi`` (or the fraction field) was not written at that time.
    """
    from foamlib import FoamFieldFile

    case_dir = Path(case_dir)
    roots = [case_dir] if (case_dir / time_name).is_dir() else sorted(case_dir.glob("processor*"))
    sums: dict[str, list[float]] = {}
    for root in roots:
        path = root / time_name / "phi"
        if not path.is_file():
            raise MissingInputError(path, "no face fluxes phi: cannot compute mass flows")
        alpha = patch_fluid_fractions(root, time_name, fraction) if fraction else {}
        phi = FoamFieldFile(path)
        # A compressible solver's phi is a mass flux [kg/s] already.
        scale = 1.0 if float(getattr(phi.dimensions, "mass", 0)) == 1 else density
        for patch, entries in phi.boundary_field.items():
            if entries.get("type") in _CONSTRAINT_PATCHES or "value" not in entries:
                continue
            flux = _face_values(entries["value"])
            if fraction:
                flux = flux * alpha[str(patch)]
            flow = sums.setdefault(str(patch), [0.0, 0.0])
            flow[0] += -scale * float(flux[flux < 0].sum())
            flow[1] += scale * float(flux[flux > 0].sum())
    return [PatchFlow(patch, inflow, outflow) for patch, (inflow, outflow) in sums.items()]


def patch_names(case_dir: str | Path) -> list[str]:
    """The boundary patches of a run's mesh (reconstructed, else processor0's); [] if none."""
    from foamlib import FoamFile

    for root in (Path(case_dir), Path(case_dir) / "processor0"):
        boundary = root / "constant" / "polyMesh" / "boundary"
        if boundary.is_file():
            return [str(name) for name, _ in FoamFile(boundary)[None]]
    return []


def patch_area(case_dir: str | Path, patch: str) -> float:
    """Meshed area of a patch, sum of |S_f| over its faces (``constant/polyMesh``) [m2].

    The air-only mass flow of a fixed inlet velocity U_in is rho U_in times the inlet's
    meshed area (an N-gon, docs/mesh.md), the flow a compressible run is given.
    """
    from foamlib import FoamFile

    poly = Path(case_dir) / "constant" / "polyMesh"
    boundary = {str(n): e for n, e in FoamFile(poly / "boundary")[None]}
    if patch not in boundary:
        raise MissingInputError(poly / "boundary", f"no patch {patch}")
    points = np.asarray(FoamFile(poly / "points")[None], dtype=float)
    faces = FoamFile(poly / "faces")[None]
    start, n = int(boundary[patch]["startFace"]), int(boundary[patch]["nFaces"])
    area = 0.0
    for face in faces[start : start + n]:
        p = points[np.asarray(face)]
        area += float(np.linalg.norm(0.5 * np.cross(p, np.roll(p, -1, axis=0)).sum(axis=0)))
    return area


SUPPLY_FILE = "constant/airSupply"


def write_air_supply(case_dir: str | Path) -> float:
    """Write ``constant/airSupply``: the air mass flow rho U_in A_inlet [kg/s].

    One dictionary entry, ``air_supplyMassFlowRate``, for a case whose inlet fixes the
    mass flow (cases/nozzleAirCompressible); A_inlet is the meshed inlet area.
    """
    case_dir = Path(case_dir)
    params = load_parameters(case_dir)
    flow = (
        params.scalar("air/density", gt=0)
        * params.scalar("air/inletVelocity", gt=0)
        * patch_area(case_dir, "inlet")
    )
    write_atomically(
        case_dir / SUPPLY_FILE,
        "FoamFile { version 2.0; format ascii; class dictionary; object airSupply; }\n"
        "// rho U_in A_inlet: air/density x air/inletVelocity x the meshed inlet area\n"
        f"air_supplyMassFlowRate {flow!r};\n",
    )
    return flow


def air_storage_rate(case_dir: str | Path, time_name: str, density: float) -> float | None:
    """Rate of change of the air mass in the domain at a written time [kg/s].

    rho d/dt of the fluid volume integral(alpha dV), from the coupled run's monitor
    ``air_fluidVolume`` (every step), differentiated as the solver's backward scheme
    does (second order, variable steps; first order at the second step). None when the
    monitor is missing or has no step before the time: the volume is then taken constant.
    """
    files = sorted(
        Path(case_dir).glob(f"{FLUID_VOLUME_MONITOR}/*/volFieldValue.dat"),
        key=lambda p: float(p.parent.name),
    )
    rows = []
    for path in files:
        for line in path.read_text().splitlines():
            if line and not line.startswith("#"):
                numbers = [float(v) for v in _NUMBER.findall(line)]
                rows.append(numbers[:2])
    if not rows:
        return None
    data = np.array(rows)
    t = float(time_name)
    upto = data[data[:, 0] <= t * (1 + 1e-12) + 1e-15]
    if len(upto) < 2 or not math.isclose(upto[-1, 0], t, rel_tol=1e-9, abs_tol=1e-12):
        return None
    (t2, v2), (t1, v1) = upto[-2], upto[-1]
    dt = t1 - t2
    if len(upto) == 2:
        return density * (v1 - v2) / dt
    t3, v3 = upto[-3]
    dt0 = t2 - t3
    c = 1 + dt / (dt + dt0)
    c00 = dt * dt / (dt0 * (dt + dt0))
    return density * (c * v1 - (c + c00) * v2 + c00 * v3) / dt


# --- metrics ----------------------------------------------------------------------------


@dataclass(frozen=True)
class AirMetrics:
    """Air-jet metrics of one written time of a run.

    Coordinates: x along the nozzle axis (exit plane x = 0, nozzle inlet x = x_in,
    sprayed wall x = L_w), r the distance from the axis; U the air velocity, |U| its
    magnitude (speed), u = U_x its axial component. Point values are interpolated
    linearly from the cell-to-point field of VTK's OpenFOAM reader.

    - exit_centre_velocity: |U| at (-1e-4 m, 0, 0), just inside the exit plane [m/s].
    - exit_mean_velocity: inlet air volume flow / (pi D3^2 / 4) [m/s].
    - inlet_mean_velocity: inlet air volume flow / inlet patch area [m/s]: the mean
      superficial velocity alpha U at the inlet (U itself for the air alone).
    - near_wall_axis_velocity: |U| on the axis at x = L_w - d_w, where the jet enters
      the near-wall zone of depth d_w (default 0.1 m) [m/s]; None without a sprayed wall.
    - near_wall_max_velocity: the largest cell |U| with L_w - d_w <= x [m/s]; None
      without a sprayed wall.
    - max_velocity, max_velocity_location: the largest cell |U| and its cell centre.
    - max_mach: max_velocity / air/speedOfSound (the incompressible model's density
      error is about max_mach^2 / 2).
    - plane_symmetry_error: max over the symmetry stations of |U|(x, y=+r, z=0) -
      |U|(x, y=-r, z=0), absolute, divided by exit_centre_velocity: mirror symmetry in
      the plane z = 0 (seed 001 Fig. 5). plane_symmetry_rms: the same, root mean square.
    - axial_symmetry_error: max over the stations of (max - min) of |U| over the four
      directions +y, -y, +z, -z at the same (x, r), divided by exit_centre_velocity.
      Symmetry stations: 20 values of x evenly spaced over [x_in + 0.01, x_end - 0.01]
      (x_end = L_w, or the free-jet length), at each 10 radii r = (j/10) R(x), j = 1..10,
      R = 0.9 times the passage radius inside the nozzle and D3/2 + 0.2 x in the jet
      (about twice the jet half-width), capped at 0.9 times the domain's lateral extent.
      Pairs with a point outside the mesh are skipped. None on a wedge (axisymmetric)
      mesh, which is symmetric by construction.
    - inlet_mass_flow: air entering through ``inlet``; entrained_mass_flow: entering
      through every other patch (``atmosphere``); outflow_mass_flow: leaving through all
      patches [kg/s]; each the sum of rho alpha_f phi_f over the faces (:class:`PatchFlow`;
      fluid_fraction names the field of alpha_f, None for alpha = 1).
    - air_storage_rate: rho d/dt of the air volume in the domain, integral(alpha dV)
      (:func:`air_storage_rate`; None for the air alone, where it is 0) [kg/s]: in a
      two-way coupled run the particles entering the domain displace air.
    - mass_imbalance: (in - out - air_storage_rate) / in, in = inlet + entrained [1].
    - centreline: x, |U|, u and the static gauge pressure [Pa] (rho p_k of an incompressible
      run, p - air/ambientPressure of a compressible one) at 401 points
      from x_in to x_end on the axis; exit_profile: r (signed, along y at z = 0, and
      along z at y = 0), |U| and u at 81 points across the exit, 1e-4 m upstream of it.
    """

    case: str
    time: str
    scene: str
    exit_centre_velocity: float
    exit_mean_velocity: float
    inlet_mean_velocity: float
    near_wall_distance: float
    near_wall_axis_velocity: float | None
    near_wall_max_velocity: float | None
    max_velocity: float
    max_velocity_location: tuple[float, float, float]
    speed_of_sound: float
    max_mach: float
    plane_symmetry_error: float | None
    plane_symmetry_rms: float | None
    axial_symmetry_error: float | None
    inlet_mass_flow: float
    entrained_mass_flow: float
    outflow_mass_flow: float
    fluid_fraction: str | None
    air_storage_rate: float | None
    mass_imbalance: float
    patch_flows: list[PatchFlow] = field(repr=False)
    centreline: dict[str, list[float]] = field(repr=False)
    exit_profile: dict[str, list[float]] = field(repr=False)

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dictionary (profiles as lists, NaN as None)."""
        return _json_safe(asdict(self))


def _json_safe(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_json_safe(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _speed(u: np.ndarray) -> np.ndarray:
    return np.linalg.norm(u, axis=1)


def _kinematic_pressure(case_dir: Path, time_name: str) -> bool:
    """Whether p is kinematic (m2/s2, incompressible solvers) rather than in Pa."""
    from foamlib import FoamFieldFile

    for root in (case_dir, case_dir / "processor0"):
        path = root / time_name / "p"
        if path.is_file():
            dims = FoamFieldFile(path).dimensions
            return float(getattr(dims, "mass", 0)) == 0
    raise MissingInputError(case_dir / time_name / "p", "no pressure field p")


def _symmetry(
    fields: FoamFields, scene: AirScene, u_ref: float
) -> tuple[float | None, float | None, float | None]:
    if fields.wedge:
        return None, None, None
    x_end = scene.domain_end
    xs = np.linspace(scene.nozzle.inlet_x + 0.01, x_end - 0.01, SYMMETRY_STATIONS)
    fractions = np.arange(1, SYMMETRY_RADII + 1) / SYMMETRY_RADII
    cap = 0.9 * scene.lateral_extent
    radius = np.where(
        xs < 0,
        0.9 * scene.nozzle.inner_radius(np.minimum(xs, 0)),
        np.minimum(scene.nozzle.outlet_diameter / 2 + JET_SAMPLE_SLOPE * np.maximum(xs, 0), cap),
    )
    x = np.repeat(xs, SYMMETRY_RADII)
    r = (radius[:, None] * fractions[None, :]).ravel()
    zero = np.zeros_like(r)
    directions = [(r, zero), (-r, zero), (zero, r), (zero, -r)]
    speeds = np.stack([_speed(fields.sample(np.c_[x, y, z], ("U",))["U"]) for y, z in directions])
    mirror = np.abs(speeds[0] - speeds[1])
    mirror = mirror[np.isfinite(mirror)]
    spread = np.nanmax(speeds, axis=0) - np.nanmin(speeds, axis=0)
    spread = spread[np.all(np.isfinite(speeds), axis=0)]
    if mirror.size == 0 or spread.size == 0:
        return None, None, None
    return (
        float(mirror.max() / u_ref),
        float(np.sqrt(np.mean(mirror**2)) / u_ref),
        float(spread.max() / u_ref),
    )


def air_metrics(
    case_dir: str | Path,
    time: float | str | None = None,
    near_wall_distance: float = NEAR_WALL_DISTANCE,
) -> AirMetrics:
    """Compute :class:`AirMetrics` of a run at one written time (default: the latest).

    Parameters
    ----------
    case_dir : str or Path
        The run directory (``caseParameters``, mesh, written times, reconstructed or
        decomposed).
    time : float or str, optional
        A written time; default the latest one after 0.
    near_wall_distance : float, default: 0.1
        d_w [m], depth of the near-wall zone in front of the sprayed wall.

    Raises
    ------
    casesetup.ParameterError
        A parameter the metrics need is missing or invalid.
    postprocessing.PostprocessingError
        No written solution, the time is missing, or a field cannot be read.
    """
    case_dir = Path(case_dir).resolve()
    if not case_dir.is_dir():
        raise RunDirectoryError(case_dir, "not a directory")
    params = load_parameters(case_dir)
    scene = air_scene(params)
    with open_fields(case_dir, time) as fields:
        time_name = fields.time_name
        kinematic = _kinematic_pressure(case_dir, time_name)
        p_scale = scene.density if kinematic else 1.0
        # A compressible run's p is absolute: the gauge pressure is p - ambient.
        p_offset = 0.0
        if not kinematic and params.has("air/ambientPressure"):
            p_offset = params.scalar("air/ambientPressure", gt=0)

        x_axis = np.linspace(scene.nozzle.inlet_x, scene.domain_end, CENTRELINE_POINTS)
        axis = fields.sample(np.c_[x_axis, np.zeros((x_axis.size, 2))])
        u_exit = float(_speed(fields.sample(np.array([[-EXIT_OFFSET, 0.0, 0.0]]))["U"])[0])
        if not np.isfinite(u_exit):
            raise CorruptInputError(case_dir / time_name / "U", "exit centre outside the mesh")

        r_exit = np.linspace(-1, 1, PROFILE_POINTS) * scene.nozzle.outlet_diameter / 2
        zero = np.zeros_like(r_exit)
        along_y = fields.sample(np.c_[zero - EXIT_OFFSET, r_exit, zero], ("U",))["U"]
        along_z = (
            fields.sample(np.c_[zero - EXIT_OFFSET, zero, r_exit], ("U",))["U"]
            if not fields.wedge
            else np.full_like(along_y, np.nan)
        )

        centres, speed = fields.cell_speed()
        i_max = int(np.argmax(speed))
        near_axis = near_max = None
        if scene.wall is not None:
            x_zone = scene.wall.near_wall_start(near_wall_distance)
            zone_point = np.array([[x_zone, 0.0, 0.0]])
            near_axis = float(_speed(fields.sample(zone_point, ("U",))["U"])[0])
            in_zone = centres[:, 0] >= x_zone
            near_max = float(speed[in_zone].max()) if in_zone.any() else None

        plane_max, plane_rms, axial_max = _symmetry(fields, scene, u_exit)
        inlet_area = fields.inlet_area
        wedge_fraction = fields.wedge_fraction

    fraction = fluid_fraction_field(params, case_dir, time_name)
    flows = patch_flows(case_dir, time_name, scene.density, fraction)
    storage = air_storage_rate(case_dir, time_name, scene.density) if fraction else None
    scale = 1.0 / wedge_fraction  # a wedge carries that fraction of the full jet
    flows = [PatchFlow(f.patch, f.inflow * scale, f.outflow * scale) for f in flows]
    inlet_flow = sum(f.inflow for f in flows if f.patch == "inlet")
    entrained = sum(f.inflow for f in flows if f.patch != "inlet")
    outflow = sum(f.outflow for f in flows)
    total_in = inlet_flow + entrained
    volume_in = inlet_flow / scene.density

    return AirMetrics(
        case=str(case_dir),
        time=time_name,
        scene=scene.scene,
        exit_centre_velocity=u_exit,
        exit_mean_velocity=volume_in / scene.nozzle.outlet_area,
        inlet_mean_velocity=volume_in / inlet_area,
        near_wall_distance=near_wall_distance,
        near_wall_axis_velocity=near_axis,
        near_wall_max_velocity=near_max,
        max_velocity=float(speed[i_max]),
        max_velocity_location=tuple(float(c) for c in centres[i_max]),
        speed_of_sound=scene.speed_of_sound,
        max_mach=float(speed[i_max] / scene.speed_of_sound),
        plane_symmetry_error=plane_max,
        plane_symmetry_rms=plane_rms,
        axial_symmetry_error=axial_max,
        inlet_mass_flow=inlet_flow,
        entrained_mass_flow=entrained,
        outflow_mass_flow=outflow,
        fluid_fraction=fraction,
        air_storage_rate=storage,
        mass_imbalance=(total_in - outflow - (storage or 0.0)) / total_in
        if total_in > 0
        else math.nan,
        patch_flows=flows,
        centreline={
            "x": x_axis.tolist(),
            "speed": _speed(axis["U"]).tolist(),
            "axialVelocity": axis["U"][:, 0].tolist(),
            "staticPressure": (p_scale * axis["p"] - p_offset).tolist(),
        },
        exit_profile={
            "r": r_exit.tolist(),
            "speedAlongY": _speed(along_y).tolist(),
            "axialVelocityAlongY": along_y[:, 0].tolist(),
            "speedAlongZ": _speed(along_z).tolist(),
            "axialVelocityAlongZ": along_z[:, 0].tolist(),
        },
    )


# --- output -----------------------------------------------------------------------------


def csv_text(columns: dict[str, list[float]]) -> str:
    """Columns of equal length as CSV text with a header line; NaN as an empty field."""
    names = list(columns)
    rows = zip(*(columns[n] for n in names), strict=True)
    lines = [",".join(names)]
    lines += [",".join("" if not math.isfinite(v) else f"{v:.10g}" for v in row) for row in rows]
    return "\n".join(lines) + "\n"


def write_air_metrics(metrics: AirMetrics, directory: str | Path | None = None) -> list[Path]:
    """Write ``airMetrics.json``, ``centreline.csv`` and ``exitProfile.csv``.

    The default directory is ``CASE/postProcessing/air/<time>/``. Each file is written
    atomically (:mod:`postprocessing.atomic`).
    """
    out = Path(directory) if directory else Path(metrics.case) / OUTPUT_DIR / metrics.time
    files = {
        out / "airMetrics.json": json.dumps(metrics.to_dict(), indent=2, allow_nan=False) + "\n",
        out / "centreline.csv": csv_text(
            {
                "x [m]": metrics.centreline["x"],
                "|U| [m/s]": metrics.centreline["speed"],
                "Ux [m/s]": metrics.centreline["axialVelocity"],
                "p [Pa]": metrics.centreline["staticPressure"],
            }
        ),
        out / "exitProfile.csv": csv_text(
            {
                "r [m]": metrics.exit_profile["r"],
                "|U| along y [m/s]": metrics.exit_profile["speedAlongY"],
                "Ux along y [m/s]": metrics.exit_profile["axialVelocityAlongY"],
                "|U| along z [m/s]": metrics.exit_profile["speedAlongZ"],
                "Ux along z [m/s]": metrics.exit_profile["axialVelocityAlongZ"],
            }
        ),
    }
    for path, text in files.items():
        write_atomically(path, text)
    return list(files)


def summary(metrics: AirMetrics) -> str:
    """A few lines for a terminal or a log."""

    def fmt(value: float | None, unit: str = "", digits: int = 4) -> str:
        return "n/a" if value is None else f"{value:.{digits}g} {unit}".strip()

    total_in = metrics.inlet_mass_flow + metrics.entrained_mass_flow
    return "\n".join(
        [
            f"air metrics of {metrics.case} at time {metrics.time} ({metrics.scene} scene)",
            f"  exit centre velocity      {fmt(metrics.exit_centre_velocity, 'm/s')}",
            f"  exit mean velocity        {fmt(metrics.exit_mean_velocity, 'm/s')}",
            f"  inlet mean velocity       {fmt(metrics.inlet_mean_velocity, 'm/s')}",
            f"  near-wall axis velocity   {fmt(metrics.near_wall_axis_velocity, 'm/s')}",
            f"  near-wall max velocity    {fmt(metrics.near_wall_max_velocity, 'm/s')}",
            f"  max Mach number           {fmt(metrics.max_mach)}",
            f"  symmetry error (z=0, max) {fmt(metrics.plane_symmetry_error)}",
            f"  symmetry error (axial)    {fmt(metrics.axial_symmetry_error)}",
            f"  mass flow in / out        {fmt(total_in, 'kg/s')}"
            f" / {fmt(metrics.outflow_mass_flow, 'kg/s')}",
            f"  air storage rate          {fmt(metrics.air_storage_rate, 'kg/s')}",
            f"  mass imbalance            {fmt(metrics.mass_imbalance)}",
        ]
    )


# --- command line -----------------------------------------------------------------------


def main(argv: list[str] | None = None) -> int:
    """Command line; returns the exit status (1 with a one-line message on bad input)."""
    from postprocessing.errors import PostprocessingError

    parser = argparse.ArgumentParser(prog="python -m postprocessing.air", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    check = commands.add_parser("check", help="check the air and cfd parameters of a case")
    check.add_argument("case", type=Path)
    metrics = commands.add_parser("metrics", help="write postProcessing/air/<time>/")
    metrics.add_argument("case", type=Path)
    metrics.add_argument("--time", help="written time (default: the latest)")
    metrics.add_argument(
        "--near-wall-distance", type=float, default=NEAR_WALL_DISTANCE, help="d_w [m]"
    )
    supply = commands.add_parser("supply", help=f"write {SUPPLY_FILE}: rho U_in A_inlet")
    supply.add_argument("case", type=Path)
    args = parser.parse_args(argv)
    try:
        if args.command == "check":
            for warning in check_parameters(args.case):
                print(f"warning: {warning}")
            print(f"{args.case}: air and cfd parameters OK")
        elif args.command == "supply":
            flow = write_air_supply(args.case)
            print(f"{args.case / SUPPLY_FILE}: air_supplyMassFlowRate {flow:.10g} kg/s")
        else:
            result = air_metrics(args.case, args.time, args.near_wall_distance)
            paths = write_air_metrics(result)
            print(summary(result))
            print(f"  written: {', '.join(str(p) for p in paths)}")
    except (ParameterError, PostprocessingError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
