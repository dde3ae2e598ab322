"""Mass flows through the boundary patches (foamlib), the fluid fraction on them, the air
supply ``constant/airSupply`` (rho U_in A_inlet) and the storage rate of a coupled run.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from casesetup import CaseParameters, load_parameters

from postprocessing.atomic import write_atomically
from postprocessing.errors import MissingInputError

if TYPE_CHECKING:
    pass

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
