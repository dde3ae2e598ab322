"""Mesh a case: parameters -> gmsh -> gmshToFoam -> checkMesh -> polyMesh, STL and log.

Everything is built in a temporary directory inside the case and moved into place only
when checkMesh passed, so a refused or failed run leaves an existing mesh untouched.
"""

from __future__ import annotations

import math
import os
import shutil
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from casesetup import load_parameters
from casesetup.mesh_spec import MeshSpec, read_spec

from mesh import foam
from mesh.courant import (
    REGULAR_TETRAHEDRON,
    CourantCell,
    CourantMinimum,
    courant_hot_spots,
    courant_lengths,
    jet_minima,
)
from mesh.errors import MeshError
from mesh.generate import GmshOutput, run_gmsh
from mesh.stitch import stitch_split_faces
from mesh.stl import facet_areas, write_stl

STL_FILES = ("nozzleWall", "sprayedWall", "inlet")  # every STL this tool may write
LOG_NAME = "log.mesh"


@dataclass(frozen=True)
class MeshResult:
    """Outcome of one successful mesh run.

    Attributes
    ----------
    case : Path
        The case directory.
    spec : MeshSpec
        What was meshed (scene, level, sizes).
    cells : int
        Number of OpenFOAM cells.
    gmsh_seconds, foam_seconds, total_seconds : float
        Wall time of gmsh (model, mesh, output), of gmshToFoam + patch types +
        checkMesh, and of the whole run.
    check : foam.CheckMeshReport
        checkMesh's verdict and figures.
    stl_files : tuple of Path
        The STL files written.
    courant : tuple of mesh.courant.CourantMinimum
        Smallest isotropic and axial Courant lengths downstream of the exit (x > 0);
        None in the nozzle scene, which ends at the exit.
    hot_spots : tuple
        (cells, reference): the cells of the modelled jet's largest Courant number
        (``mesh.courant.courant_hot_spots``) and the smallest Courant length of the
        nozzle's acceleration section; None in the nozzle scene.
    log : str
        The text of ``log.mesh``.
    """

    case: Path
    spec: MeshSpec
    cells: int
    gmsh_seconds: float
    foam_seconds: float
    total_seconds: float
    check: foam.CheckMeshReport
    stl_files: tuple[Path, ...]
    courant: tuple[CourantMinimum, CourantMinimum] | None
    hot_spots: tuple[list[CourantCell], float] | None
    log: str


def _sizes_line(spec: MeshSpec) -> str:
    s = spec.sizes
    parts = [f"nozzle {1e3 * s.nozzle:g} mm"]
    if spec.scene != "nozzle":
        parts.append(f"jet {1e3 * s.jet:g} mm, transition {s.transition_length:g} m")
    if spec.free_jet is None:
        parts.append(f"{s.circumferential_cells} cells around the nozzle")
    else:
        fj = spec.free_jet
        parts.append(
            f"jet cone r <= D3/2 + {fj.cone_slope:g} x with cells "
            f"max({1e3 * s.nozzle:g} mm, {spec.factor * fj.size_slope:g} x), "
            f"wedge {fj.wedge_angle:g} deg"
        )
    return "sizes: " + ", ".join(parts)


def _nozzle_volume_line(spec: MeshSpec, report: foam.CheckMeshReport) -> str:
    """Meshed against closed-form volume inside the nozzle (a wedge holds sin(a)/2pi)."""
    exact = spec.nozzle.internal_volume
    what = "nozzle volume"
    if spec.free_jet is not None:
        angle = math.radians(spec.free_jet.wedge_angle)
        exact *= math.sin(angle) / (2 * math.pi)
        what += f" (wedge of {spec.free_jet.wedge_angle:g} deg)"
    mesh = report.zone_volumes["nozzle"]
    return (
        f"{what}: mesh {mesh:.6g} m3, closed form {exact:.6g} m3 "
        f"({100 * (mesh / exact - 1):+.2f} %)"
    )


def _courant_line(spec: MeshSpec, courant: tuple[CourantMinimum, CourantMinimum] | None) -> str:
    """Where the time step of a transient run is set: the jet just downstream of the exit."""
    if courant is None:
        return "Courant lengths: no cells downstream of the exit"
    iso, axial = courant
    h = spec.sizes.nozzle
    return (
        "Courant lengths downstream of the exit: "
        f"min 2V/sum|Sf| {1e3 * iso.length:.3g} mm at x {iso.x:.4f} m, r {iso.r:.4f} m "
        f"({iso.length / (REGULAR_TETRAHEDRON * h):.2f} of a regular tetrahedron of the "
        f"nozzle size, {iso.length / h:.3f} of the nozzle size); "
        f"min 2V/sum|Sf.x| {1e3 * axial.length:.3g} mm at x {axial.x:.4f} m, r {axial.r:.4f} m "
        f"({axial.length / h:.3f} of the nozzle size)"
    )


_SHAPES = {4: "tetrahedron", 5: "prism"}


def _hot_spot_lines(hot_spots: tuple[list[CourantCell], float] | None) -> list[str]:
    """Which cells set the time step, for the modelled jet (mesh.courant)."""
    if hot_spots is None:
        return []
    cells, reference = hot_spots
    lines = [
        "Courant number of a modelled jet (U_0 at the exit, k-epsilon round-jet decay; "
        "Co = U_0 dt / L): the nozzle's acceleration section has L = "
        f"{1e3 * reference:.3g} mm; the cells of smallest L:"
    ]
    for c in cells:
        shape = _SHAPES.get(c.faces, f"polyhedron ({c.faces} faces, a stitched prism)")
        lines.append(
            f"  L {1e3 * c.length:.3g} mm ({c.length / reference:.2f} of the nozzle's) "
            f"at x {c.x:.4f} m, r {c.r:.4f} m: {shape}, h_x {1e3 * c.axial_length:.3g} mm, "
            f"|U| / U_0 {c.speed:.2f}"
        )
    return lines


def _summary(
    spec: MeshSpec,
    case: Path,
    out: GmshOutput,
    report: foam.CheckMeshReport,
    types: dict[str, str],
    foam_seconds: float,
    total: float,
    courant: tuple[CourantMinimum, CourantMinimum] | None,
    hot_spots: tuple[list[CourantCell], float] | None,
) -> str:
    q = report.quality
    lines = [
        f"python -m mesh: case {case}, scene {spec.scene}, level {spec.level} "
        f"(factor {spec.factor:g})",
        _sizes_line(spec),
        f"gmsh {out.seconds:.1f} s: "
        + ", ".join(f"{n} {name}" for name, n in out.elements.items()),
        f"gmshToFoam + checkMesh {foam_seconds:.1f} s",
        f"cells {report.cells}: " + ", ".join(f"{n} {t}" for t, n in report.cell_types.items()),
        "patches: "
        + ", ".join(f"{name} ({types[name]}, {n} faces)" for name, n in report.patches.items()),
        f"checkMesh: {report.verdict}",
        f"quality: max non-orthogonality {q['maxNonOrthogonality']:g} deg "
        f"(average {q['averageNonOrthogonality']:g}), max skewness {q['maxSkewness']:g}, "
        f"max aspect ratio {q['maxAspectRatio']:g}",
        f"volumes: total {q['totalVolume']:.6g} m3, cells {q['minVolume']:.3g} to "
        f"{q['maxVolume']:.3g} m3; "
        + ", ".join(f"zone {z} {v:.6g} m3" for z, v in report.zone_volumes.items()),
        _nozzle_volume_line(spec, report),
        _courant_line(spec, courant),
        *_hot_spot_lines(hot_spots),
    ]
    for name, facets in out.stl.items():
        lines.append(
            f"STL constant/geometry/{name}.stl: {len(facets)} facets, "
            f"area {facet_areas(facets).sum():.6g} m2"
        )
    lines += [f"gmsh {w}" for w in out.warnings]
    lines.append(f"total {total:.1f} s")
    return "\n".join(lines) + "\n"


def _install(work: Path, case: Path, written: list[str]) -> None:
    """Move the new polyMesh, STL files and log into ``case``."""
    constant = case / "constant"
    constant.mkdir(exist_ok=True)
    target = constant / "polyMesh"
    if target.exists():
        target.rename(work / "previous.polyMesh")
    (work / "constant" / "polyMesh").rename(target)
    geometry = constant / "geometry"
    geometry.mkdir(exist_ok=True)
    for name in STL_FILES:
        dst = geometry / f"{name}.stl"
        if name in written:
            os.replace(work / "constant" / "geometry" / f"{name}.stl", dst)
        else:
            dst.unlink(missing_ok=True)  # left from another scene: it would not match
    os.replace(work / LOG_NAME, case / LOG_NAME)


def build_mesh(
    case_dir: str | Path, level: str | None = None, scene: str | None = None
) -> MeshResult:
    """Mesh the case in ``case_dir`` from its ``caseParameters``.

    Parameters
    ----------
    case_dir : str or Path
        Case directory holding ``caseParameters``.
    level : str, optional
        ``quick``, ``coarse``, ``medium`` or ``fine``; default ``mesh/level``.
    scene : str, optional
        ``full``, ``nozzle`` or ``freeJet``; default ``scene/type``.

    Returns
    -------
    MeshResult

    Raises
    ------
    casesetup.ParameterError
        Bad input, before anything is meshed.
    MeshError
        gmsh, gmshToFoam or checkMesh failed; the case is left as it was.
    """
    start = time.perf_counter()
    case = Path(case_dir).resolve()
    spec = read_spec(load_parameters(case), level=level, scene=scene)
    work = Path(tempfile.mkdtemp(prefix=".mesh-", dir=case))
    try:
        out = run_gmsh(spec, work / "mesh.msh")
        foam_start = time.perf_counter()
        foam.write_minimal_case(work)
        foam.gmsh_to_foam(work, work / "mesh.msh")
        stitch_split_faces(work / "constant" / "polyMesh")
        types = {name: out.model.patch_type(name) for name in out.model.patches}
        foam.set_patch_types(work, {n: t for n, t in types.items() if t != "patch"})
        report = foam.check_mesh(work)
        foam_seconds = time.perf_counter() - foam_start
        if set(report.patches) != set(types):
            raise MeshError(
                f"patches {sorted(report.patches)} differ from the model's {sorted(types)}"
            )
        if not report.ok:
            raise MeshError(f"checkMesh: {report.verdict}\n{report.text}")
        for name, facets in out.stl.items():
            write_stl(work / "constant" / "geometry" / f"{name}.stl", facets)
        courant = hot_spots = None
        if spec.scene != "nozzle":
            lengths = courant_lengths(work / "constant" / "polyMesh")
            courant = jet_minima(lengths)
            hot_spots = courant_hot_spots(lengths, spec.nozzle)
        total = time.perf_counter() - start
        log = _summary(spec, case, out, report, types, foam_seconds, total, courant, hot_spots)
        log += "\n---------------- checkMesh ----------------\n" + report.text
        (work / LOG_NAME).write_text(log)
        _install(work, case, list(out.stl))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    geometry = case / "constant" / "geometry"
    return MeshResult(
        case=case,
        spec=spec,
        cells=report.cells,
        gmsh_seconds=out.seconds,
        foam_seconds=foam_seconds,
        total_seconds=total,
        check=report,
        stl_files=tuple(geometry / f"{name}.stl" for name in out.stl),
        courant=courant,
        hot_spots=hot_spots,
        log=log,
    )
