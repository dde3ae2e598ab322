"""The mesh generator's scenes, meshed for real (gmsh, gmshToFoam, checkMesh) and read back.

Meshes are read with VTK's OpenFOAM reader (pyvista), STL files with meshio and with
LIGGGHTS itself, not with the generator's own code.

Closed forms (casesetup.nozzle): nozzle volume = two cylinders + frustum, inlet area
pi D1^2/4, inner wall area = cylinder mantles + cone mantle. The nozzle's circles are
meshed as N-gons (N = mesh/circumferentialCells / factor: 16 at quick, 32 at coarse),
whose area is k = sin(2 pi/N)/(2 pi/N) times the circle's (0.97450 at 16, 0.99359 at 32);
a frustum of two N-gons holds k times the circular frustum's volume, so the meshed volume
and inlet area must be k times the closed forms to round-off, and within 1 % of the
closed forms themselves from N = 32 on (coarse; quick's 16-gon is 2.55 % short).
"""

from __future__ import annotations

import math
from pathlib import Path

import meshio
import numpy as np
import pytest
import pyvista as pv
from casesetup import load_parameters
from conftest import CASES, ROOT, copy_case, run, set_parameters
from foamlib import FoamFile

from mesh import build_mesh, nozzle_geometry, read_spec
from mesh.foam import write_minimal_case

# Relative; the N-gon identities are exact, but VTK's reader hands out float32 points.
ROUND_OFF = 1e-6
# Faceting costs 1 - k: 2.55 % (area) at N = 16 (quick), 0.64 % at N = 32 (coarse).
CLOSED_FORM = {"quick": 0.026, "coarse": 0.01}
LEVELS = ("quick", "coarse")
# meshio tells ASCII from binary STL by reading a facet count from the header.
pytestmark = pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")
EXPECTED_PATCHES = {
    "full": {"inlet": "patch", "nozzleWall": "wall", "sprayedWall": "wall", "atmosphere": "patch"},
    "nozzle": {"inlet": "patch", "nozzleWall": "wall", "atmosphere": "patch"},
    "freeJet": {
        "inlet": "patch",
        "nozzleWall": "wall",
        "atmosphere": "patch",
        "front": "wedge",
        "back": "wedge",
    },
}


@pytest.fixture(scope="module")
def meshed(tmp_path_factory) -> dict[tuple[str, str], Path]:
    """Every scene at quick and coarse, each in its own copy of cases/shotcrete.

    The full quick mesh is made the way an Allrun does it: ``runApplication -l mesh
    python -m mesh .`` on the case's parameters (with mesh/level quick; the case's
    default is coarse); the others through the Python API.
    """
    cases = {}
    root = tmp_path_factory.mktemp("meshes")
    for scene in EXPECTED_PATCHES:
        for level in LEVELS:
            case = copy_case(CASES / "shotcrete", root, f"{scene}-{level}")
            if (scene, level) == ("full", "quick"):  # the case's own parameters
                set_parameters(case, {"mesh/level": "quick"})
                runner = (
                    f"source {ROOT}/scripts/RunFunctions && runApplication -l mesh python -m mesh ."
                )
                run(["bash", "-c", runner], case)
            else:
                build_mesh(case, level=level, scene=scene)
            (case / "case.foam").touch()
            cases[scene, level] = case
    return cases


def read_foam(case: Path) -> pv.MultiBlock:
    reader = pv.OpenFOAMReader(case / "case.foam")
    reader.enable_all_patch_arrays()
    return reader.read()


def cell_volumes(case: Path) -> tuple[np.ndarray, np.ndarray]:
    """Cell centres and volumes of the internal mesh."""
    internal = read_foam(case)["internalMesh"].compute_cell_sizes(length=False, area=False)
    # |V|: VTK orders a wedge's vertices the other way round from OpenFOAM's prism.
    return np.asarray(internal.cell_centers().points), np.abs(internal["Volume"])


def patch_faces(case: Path, patch: str) -> tuple[np.ndarray, np.ndarray]:
    """Face centres and areas of one patch."""
    faces = read_foam(case)["boundary"][patch].compute_cell_sizes(length=False, volume=False)
    return np.asarray(faces.cell_centers().points), np.abs(faces["Area"])


def radius(points: np.ndarray) -> np.ndarray:
    return np.hypot(points[:, 1], points[:, 2])


def ngon_ratio(case: Path, level: str) -> float:
    n = read_spec(load_parameters(case), level=level).sizes.circumferential_cells
    return math.sin(2 * math.pi / n) / (2 * math.pi / n)


def inner_wall(centres: np.ndarray, case: Path) -> np.ndarray:
    """Mask of nozzle-wall faces on the inner surface (not the outside or the annulus)."""
    nozzle = nozzle_geometry(load_parameters(case))
    inside = radius(centres) < nozzle.inner_radius(centres[:, 0]) + nozzle.wall_thickness / 2
    return inside & (centres[:, 0] < -1e-9)


@pytest.mark.parametrize("level", LEVELS)
@pytest.mark.parametrize("scene", ["nozzle", "full"])
def test_nozzle_volume_and_inlet_area(meshed, scene: str, level: str) -> None:
    case = meshed[scene, level]
    nozzle = nozzle_geometry(load_parameters(case))
    k = ngon_ratio(case, level)
    centres, volumes = cell_volumes(case)
    inside = (centres[:, 0] < 0) & (radius(centres) < nozzle.inner_radius(centres[:, 0]) + 1e-3)
    volume = volumes[inside].sum()
    assert volume == pytest.approx(k * nozzle.internal_volume, rel=ROUND_OFF)
    assert volume == pytest.approx(nozzle.internal_volume, rel=CLOSED_FORM[level])
    _, inlet = patch_faces(case, "inlet")
    assert inlet.sum() == pytest.approx(k * nozzle.inlet_area, rel=ROUND_OFF)
    assert inlet.sum() == pytest.approx(nozzle.inlet_area, rel=CLOSED_FORM[level])


@pytest.mark.parametrize("level", LEVELS)
def test_full_domain_volume(meshed, level: str) -> None:
    """Box minus the nozzle body's outer envelope inside the box, plus the nozzle's inside."""
    case = meshed["full", level]
    params = load_parameters(case)
    nozzle = nozzle_geometry(params)
    behind, half, wall = (
        params.scalar(f"geometry/{k}")
        for k in ("domainBehindExit", "domainHalfWidth", "wallDistance")
    )
    x = np.linspace(-behind, 0, 200001)
    envelope = np.trapezoid(math.pi * nozzle.outer_radius(x) ** 2, x)
    expected = (behind + wall) * (2 * half) ** 2 - envelope + nozzle.internal_volume
    # The faceted nozzle body is 0.6-2 % off its own ~6e-4 m3: < 1e-5 of the box.
    _, volumes = cell_volumes(case)
    assert volumes.sum() == pytest.approx(expected, rel=1e-5)


@pytest.mark.parametrize("scene", list(EXPECTED_PATCHES))
def test_patch_names_types_and_checkmesh(meshed, scene: str) -> None:
    for level in LEVELS:
        case = meshed[scene, level]
        boundary = FoamFile(case / "constant/polyMesh/boundary")[None]
        assert {name: entry["type"] for name, entry in boundary} == EXPECTED_PATCHES[scene]
        assert all(entry["nFaces"] > 0 for _, entry in boundary)
        # checkMesh again, by itself, on the mesh as installed in the case.
        write_minimal_case(case)
        out = run(["checkMesh", "-case", str(case)], case).stdout
        assert "\nMesh OK.\n" in out
        log = (case / "log.mesh").read_text()
        for figure in ("cells ", "gmsh ", "checkMesh: Mesh OK.", "max non-orthogonality"):
            assert figure in log, figure


def test_cell_count_grows_with_level(meshed) -> None:
    """Halving every size (factor 4 -> 2) multiplies the cells by 2 to 2^dim.

    The nozzle scene is all prisms: its axial layers times the triangles of one
    O-grid cross-section, 2 ((N/4)^2 + N n_ring) for N cells around and n_ring = N/16
    across each ring block, so it grows 8-fold exactly where every count doubles.
    """
    cells = {key: len(cell_volumes(case)[1]) for key, case in meshed.items()}
    for scene, dim in (("full", 3), ("freeJet", 2)):
        ratio = cells[scene, "coarse"] / cells[scene, "quick"]
        assert 2 <= ratio <= 2**dim, (scene, ratio)
    params = load_parameters(meshed["nozzle", "quick"])
    lengths = [
        params.scalar(f"geometry/{k}")
        for k in ("mixingLength", "contractionLength", "accelerationLength")
    ]
    for level in LEVELS:
        sizes = read_spec(params, level=level, scene="nozzle").sizes
        layers = sum(math.ceil(length / sizes.nozzle - 1e-9) for length in lengths)
        n = sizes.circumferential_cells
        triangles = 2 * ((n // 4) ** 2 + n * max(1, round(n / 16)))
        assert cells["nozzle", level] == layers * triangles, level


def test_scenes_mesh_only_what_they_use(meshed) -> None:
    params = load_parameters(meshed["full", "quick"])
    nozzle = nozzle_geometry(params)
    centres, _ = cell_volumes(meshed["nozzle", "quick"])
    assert centres[:, 0].min() > nozzle.inlet_x and centres[:, 0].max() < 0
    assert radius(centres).max() < nozzle.mixing_diameter / 2
    centres, _ = cell_volumes(meshed["full", "quick"])
    assert centres[:, 0].max() < params.scalar("geometry/wallDistance")
    assert np.abs(centres[:, 1:]).max() < params.scalar("geometry/domainHalfWidth")
    geometry = {
        s: sorted(p.name for p in (meshed[s, "quick"] / "constant/geometry").glob("*"))
        for s in EXPECTED_PATCHES
    }
    assert geometry["full"] == ["inlet.stl", "nozzleWall.stl", "sprayedWall.stl"]
    assert geometry["nozzle"] == ["inlet.stl", "nozzleWall.stl"]
    assert geometry["freeJet"] == []


def read_stl(case: Path, name: str) -> np.ndarray:
    """Facets (n, 3, 3) of constant/geometry/<name>.stl."""
    stl = meshio.read(case / "constant" / "geometry" / f"{name}.stl")
    return stl.points[stl.cells_dict["triangle"]]


def normals(facets: np.ndarray) -> np.ndarray:
    """Facet normals by the right-hand rule, times twice the facet area."""
    return np.cross(facets[:, 1] - facets[:, 0], facets[:, 2] - facets[:, 0])


# The STL facets are the CFD patch faces (quads split in two); they differ only by the
# 7 significant digits of the ASCII STL and VTK's float32 points: < 1e-5 in area.
STL_DIGITS = 1e-5


@pytest.mark.parametrize("level", LEVELS)
def test_stl_walls_match_cfd_patches(meshed, level: str) -> None:
    case = meshed["full", level]
    params = load_parameters(case)
    nozzle = nozzle_geometry(params)
    facets = read_stl(case, "nozzleWall")
    centres = facets.mean(axis=1)
    inner = inner_wall(centres, case)
    stl_inner = 0.5 * np.linalg.norm(normals(facets[inner]), axis=1).sum()
    cfd_centres, cfd_areas = patch_faces(case, "nozzleWall")
    cfd_inner = cfd_areas[inner_wall(cfd_centres, case)].sum()
    assert stl_inner == pytest.approx(cfd_inner, rel=STL_DIGITS)
    assert stl_inner == pytest.approx(nozzle.inner_wall_area, rel=CLOSED_FORM[level])
    assert 0.5 * np.linalg.norm(normals(facets), axis=1).sum() == pytest.approx(
        cfd_areas.sum(), rel=STL_DIGITS
    )
    # Metres, and only the part of the body inside the jet domain (x >= -domainBehindExit).
    outside = ~inner
    assert facets[..., 0].min() == pytest.approx(nozzle.inlet_x, abs=1e-6)
    assert facets[..., 0].max() == pytest.approx(0.0, abs=1e-6)
    assert centres[outside, 0].min() > -params.scalar("geometry/domainBehindExit")
    assert (
        radius(facets.reshape(-1, 3)).max()
        <= nozzle.mixing_diameter / 2 + nozzle.wall_thickness + 1e-6
    )

    wall = read_stl(case, "sprayedWall")
    distance, half = (
        params.scalar("geometry/wallDistance"),
        params.scalar("geometry/domainHalfWidth"),
    )
    np.testing.assert_allclose(wall[..., 0], distance, atol=1e-6)
    assert np.abs(wall[..., 1:]).max() == pytest.approx(half, abs=1e-6)
    assert 0.5 * np.linalg.norm(normals(wall), axis=1).sum() == pytest.approx(
        (2 * half) ** 2, rel=STL_DIGITS
    )

    inlet = read_stl(case, "inlet")
    np.testing.assert_allclose(inlet[..., 0], nozzle.inlet_x, atol=1e-6)
    area = 0.5 * np.linalg.norm(normals(inlet), axis=1).sum()
    assert area == pytest.approx(ngon_ratio(case, level) * nozzle.inlet_area, rel=STL_DIGITS)


def test_stl_normals_point_into_the_fluid(meshed) -> None:
    """Each facet faces the air, and neighbours agree (every shared edge is run both ways)."""
    case = meshed["full", "quick"]
    facets = read_stl(case, "nozzleWall")
    centres, n = facets.mean(axis=1), normals(facets)
    radial = np.einsum("ij,ij->i", n[:, 1:], centres[:, 1:] / radius(centres)[:, None])
    inner = inner_wall(centres, case)
    annulus = np.abs(centres[:, 0]) < 1e-6
    outer = ~inner & ~annulus
    assert (radial[inner] < 0).all() and (radial[outer] > 0).all() and (n[annulus, 0] > 0).all()
    assert (normals(read_stl(case, "sprayedWall"))[:, 0] < 0).all()
    assert (normals(read_stl(case, "inlet"))[:, 0] > 0).all()

    _, index = np.unique(facets.reshape(-1, 3).round(9), axis=0, return_inverse=True)
    triangles = index.reshape(-1, 3)
    directed = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    edges = {tuple(e) for e in directed}
    assert len(edges) == len(directed), "an edge is run twice the same way: normals flip"
    shared = sum((b, a) in edges for a, b in edges)
    assert shared > 0.9 * len(edges)  # nearly every edge has its opposite (open rims aside)


def test_liggghts_reads_the_stl_walls(meshed, tmp_path: Path) -> None:
    case = meshed["full", "quick"]
    for name in ("nozzleWall", "sprayedWall", "inlet"):
        stl = case / "constant" / "geometry" / f"{name}.stl"
        script = tmp_path / f"in.{name}"
        script.write_text(
            "atom_style granular\natom_modify map array sort 0 0.0\nboundary f f f\n"
            "units si\nregion domain block -0.5 1.5 -0.6 0.6 -0.6 0.6 units box\n"
            f"create_box 1 domain\nfix wall all mesh/surface file {stl} type 1\nrun 0\n"
        )
        out = run(["liggghts", "-in", str(script), "-log", "none"], tmp_path).stdout
        facets = len(read_stl(case, name))
        assert f"mesh wall containing {facets} triangle(s) successful" in out


# Round jet: half-velocity radius r_1/2 = S x with S = 0.094 (Pope, Turbulent Flows,
# 2000, section 5.1; k-epsilon spreads faster, so this is the narrower case).
SPREADING_RATE = 0.094


@pytest.mark.parametrize("level", LEVELS)
def test_free_jet_wedge_extent_and_axis_resolution(meshed, level: str) -> None:
    case = meshed["freeJet", level]
    params = load_parameters(case)
    spec = read_spec(params, level=level, scene="freeJet")
    internal = read_foam(case)["internalMesh"]
    points = np.asarray(internal.points)
    assert points[:, 0].max() == pytest.approx(
        params.scalar("geometry/freeJetLength"), rel=ROUND_OFF
    )
    assert points[:, 0].min() == pytest.approx(spec.nozzle.inlet_x, rel=ROUND_OFF)
    assert radius(points).max() == pytest.approx(
        params.scalar("geometry/freeJetRadius"), rel=ROUND_OFF
    )
    # One cell thick: every point off the axis lies on one of the planes at +-angle/2.
    off_axis = radius(points) > 1e-6
    half = np.degrees(np.abs(np.arctan2(points[off_axis, 2], points[off_axis, 1])))
    np.testing.assert_allclose(half, params.scalar("mesh/wedgeAngle") / 2, atol=1e-6)

    # Cells across the half-velocity radius at x/D3 = 20, 40, 60: the sizing law promises
    # S / (factor * freeJetSizeSlope) (10 at medium); at least 80 % of it.
    promised = SPREADING_RATE / (spec.factor * spec.free_jet.size_slope)
    d3 = spec.nozzle.outlet_diameter
    for x_over_d in (20, 40, 60):
        x = x_over_d * d3
        cut = internal.slice(normal="x", origin=(x, 0, 0))
        across = np.sum(radius(np.asarray(cut.cell_centers().points)) < SPREADING_RATE * x)
        assert across >= 0.8 * promised, (x_over_d, across, promised)


def courant_lengths_from_poly_mesh(case: Path) -> tuple[np.ndarray, np.ndarray]:
    """Cell centres (approximate) and h_Co = 2 V / sum_f |S_f| of every cell.

    Read with foamlib from constant/polyMesh, not with the generator's mesh.courant. The
    area vector of a polygon is 0.5 sum_i p_i x p_(i+1); V = sum_f S_f . x_f / 3 over
    the cell's outward faces (divergence theorem, any point x_f of a planar face).
    """
    mesh = case / "constant" / "polyMesh"
    points = np.asarray(FoamFile(mesh / "points")[None], dtype=float)
    faces = FoamFile(mesh / "faces")[None]
    owner = np.asarray(FoamFile(mesh / "owner")[None], dtype=np.int64)
    neighbour = np.asarray(FoamFile(mesh / "neighbour")[None], dtype=np.int64)
    area = np.zeros((len(faces), 3))
    centre = np.zeros((len(faces), 3))
    sizes = np.array([len(f) for f in faces])
    for n in np.unique(sizes):
        which = np.flatnonzero(sizes == n)
        p = points[np.array([faces[i] for i in which])]  # (m, n, 3)
        area[which] = 0.5 * np.cross(p, np.roll(p, -1, axis=1)).sum(axis=1)
        centre[which] = p.mean(axis=1)
    n_cells = max(owner.max(), neighbour.max()) + 1
    n_internal = len(neighbour)
    flux = np.einsum("ij,ij->i", area, centre) / 3
    volume = np.bincount(owner, flux, n_cells) - np.bincount(neighbour, flux[:n_internal], n_cells)
    magnitude = np.linalg.norm(area, axis=1)
    total = np.bincount(owner, magnitude, n_cells) + np.bincount(
        neighbour, magnitude[:n_internal], n_cells
    )
    cells = np.concatenate([owner, neighbour])
    count = np.bincount(cells, minlength=n_cells)
    centres = (
        np.stack(
            [
                np.bincount(cells, np.concatenate([centre[:, k], centre[:n_internal, k]]))
                for k in range(3)
            ],
            axis=1,
        )
        / count[:, None]
    )
    return centres, 2 * volume / total


# Courant number of a cell: Co = 0.5 dt sum_f |phi_f| / V <= |U| dt / h_Co, since
# |phi_f| <= |U| |S_f|. A regular tetrahedron of edge a has h_Co = a sqrt(6) / 18
# (0.136 a): the best cell the jet domain's tetrahedra of the nozzle cell size h can be.
# Downstream of the exit plane the air leaves the nozzle at ~130 m/s; no cell there may
# be more than 4 times below that regular tetrahedron, i.e. cut the time step of a
# transient run below a quarter of what cells of the nozzle size allow. The slivers
# glued to the exit face (before the jet core, docs/mesh.md) were at 0.15 at quick and
# set dt ~ 5e-6 s at maxCo 2; the nozzle's own prisms, crossed along their length,
# are at 0.28 (quick).
COURANT_BOUND = 0.25


@pytest.mark.parametrize("level", LEVELS)
def test_no_slivers_downstream_of_the_exit(meshed, level: str) -> None:
    case = meshed["full", level]
    h = read_spec(load_parameters(case), level=level, scene="full").sizes.nozzle
    centres, h_co = courant_lengths_from_poly_mesh(case)
    _, volumes = cell_volumes(case)
    assert h_co.size == volumes.size and (h_co > 0).all()
    jet = centres[:, 0] > 0
    regular = math.sqrt(6) / 18 * h
    ratio = h_co[jet].min() / regular
    assert ratio >= COURANT_BOUND, (level, h_co[jet].min(), ratio)


# Where the air leaves at the exit speed U_0, along x (the potential core: the cone
# r < R3 (1 - x / (5 D3)) of a round jet, whose axis velocity starts to fall near
# x = 5 D3; Pope 2000, section 5.1), a cell's Courant number is U_0 dt / h_x with
# h_x = 2 V / sum_f |S_f . e_x|. The nozzle's acceleration section, crossed by the same
# air along its prisms, has h_x = its cell length: a jet cell well below it would set the
# time step by its shape (before this bound, the widening core's first prisms had 0.68 of
# it at quick: their sides slope across the air). 0.9 allows the measured 0.95 (coarse).
POTENTIAL_CORE_COURANT = 0.9


@pytest.mark.parametrize("level", LEVELS)
def test_jet_cells_do_not_set_the_time_step(meshed, level: str) -> None:
    case = meshed["full", level]
    spec = read_spec(load_parameters(case), level=level, scene="full")
    mesh = case / "constant" / "polyMesh"
    points = np.asarray(FoamFile(mesh / "points")[None], dtype=float)
    faces = FoamFile(mesh / "faces")[None]
    owner = np.asarray(FoamFile(mesh / "owner")[None], dtype=np.int64)
    neighbour = np.asarray(FoamFile(mesh / "neighbour")[None], dtype=np.int64)
    area_x = np.array(
        [0.5 * np.cross(points[f], np.roll(points[f], -1, axis=0)).sum(0)[0] for f in faces]
    )
    centres, h_co = courant_lengths_from_poly_mesh(case)
    n_cells = len(h_co)
    n_internal = len(neighbour)
    projected = np.bincount(owner, np.abs(area_x), n_cells) + np.bincount(
        neighbour, np.abs(area_x[:n_internal]), n_cells
    )
    _, volumes = cell_volumes(case)
    h_x = 2 * volumes / projected
    nozzle, d3 = spec.nozzle, spec.nozzle.outlet_diameter
    x, r = centres[:, 0], radius(centres)
    core = (x > 0) & (r < d3 / 2 * (1 - x / (5 * d3)))
    acceleration = (x < 0) & (x > -nozzle.acceleration_length) & (r < d3 / 2)
    cell_length = nozzle.acceleration_length / math.ceil(
        nozzle.acceleration_length / spec.sizes.nozzle - 1e-9
    )
    assert h_x[acceleration].max() == pytest.approx(cell_length, rel=1e-3)
    assert h_x[core].min() >= POTENTIAL_CORE_COURANT * cell_length, (level, h_x[core].min())
