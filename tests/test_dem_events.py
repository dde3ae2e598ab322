"""Collision events written by the DEM itself (fix collision/events, surface model events).

A scripted sequence (liggghts_inputs/verification/in.collisionSequence, no gravity, lanes
that never meet) has a known number of impacts of each kind; the event stream must hold
exactly those, once each, serially and at np 2 (one pair meets across the boundary between
the two ranks, one particle slides across it on a wall), also when the neighbour lists are
rebuilt every other step (contact history handed over during every contact). The lanes and why each
gives its count are described in the input. Free flight without gravity or drag keeps the
speeds exact until the impact, so impact speeds are checked to float32 round-off (the
record stores float32: relative 1e-6).

A second scene (in.depositArrival) grows a deposit: a particle bonds to the sprayed wall,
the next bonds to it; each arrives (kind 7) and the bonds are reported (kind 4).

This module also holds the small readers the other DEM test modules use.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import meshio
import numpy as np
import pytest
from conftest import ROOT, run
from support import documented_kinds

INPUTS = ROOT / "liggghts_inputs" / "verification"

# Kind name -> number, from docs/formats.md; every header the DEM writes must declare
# exactly these (its own table: coupling/liggghts/src/collision_event_kinds.h).
KIND = documented_kinds()
FLAG_OPEN = 1


def liggghts(input_name: str, variables: dict[str, object], cwd: Path, nprocs: int = 1) -> str:
    """Run a verification input with LIGGGHTS (mpirun for nprocs > 1); return its log."""
    cwd.mkdir(parents=True, exist_ok=True)
    cmd = ["liggghts", "-in", str(INPUTS / input_name), "-log", "log.liggghts"]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), *cmd]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    run(cmd, cwd)
    return (cwd / "log.liggghts").read_text()


def thermo(log: str) -> dict[str, np.ndarray]:
    """Columns of the thermo output of the last run in a LIGGGHTS log, named as in the
    thermo_style custom line (LIGGGHTS shortens the names in its header)."""
    lines = log.splitlines()
    style = [line.split() for line in lines if line.startswith("thermo_style")][-1]
    names = ["Step" if name == "step" else name for name in style[2:]]
    start = max(i for i, line in enumerate(lines) if line.split()[:1] == ["Step"])
    rows = []
    for line in lines[start + 1 :]:
        if line.startswith("Loop time"):
            break
        rows.append([float(v) for v in line.split()])
    data = np.array(rows)
    return {name: data[:, k] for k, name in enumerate(names)}


def read_events(directory: Path, prefix: str = "events") -> tuple[list[dict], np.ndarray]:
    """Headers and records of every rank's finished event file (no .part may be left)."""
    assert not list(directory.glob(f"{prefix}.*.bin.part")), "event file not finished"
    paths = sorted(directory.glob(f"{prefix}.*.bin"))
    headers, parts = [], []
    for path in paths:
        raw = path.read_bytes()
        end = raw.index(b"\n")
        header = json.loads(raw[:end])
        dtype = np.dtype([(name, code) for name, code in header["record"]])
        body = raw[end + 1 :]
        assert len(body) % dtype.itemsize == 0, f"{path.name}: partial record"
        headers.append(header)
        parts.append(np.frombuffer(body, dtype=dtype))
    assert paths and len(paths) == headers[0]["nRanks"]
    assert sorted(h["rank"] for h in headers) == list(range(len(paths)))
    assert all(h["kinds"] == {str(k): name for name, k in KIND.items()} for h in headers)
    return headers, np.concatenate(parts)


def counts(records: np.ndarray) -> dict[str, int]:
    """Number of records of each kind (kinds absent from the stream count 0)."""
    return {name: int(np.sum(records["kind"] == k)) for name, k in KIND.items()}


def plane(origin, u, v, nu: int, nv: int) -> tuple[np.ndarray, np.ndarray]:
    """Points and triangles of the rectangle origin + a u + b v (a, b in [0, 1]) split
    into nu x nv squares of two triangles each; the normal is u x v."""
    origin, u, v = (np.asarray(a, dtype=float) for a in (origin, u, v))
    points = np.array(
        [origin + a / nu * u + b / nv * v for a in range(nu + 1) for b in range(nv + 1)]
    )
    triangles = []
    for a in range(nu):
        for b in range(nv):
            p, q, r, s = (
                a * (nv + 1) + b,
                (a + 1) * (nv + 1) + b,
                (a + 1) * (nv + 1) + b + 1,
                a * (nv + 1) + b + 1,
            )
            triangles += [(p, q, r), (p, r, s)]
    return points, np.array(triangles)


def write_stl(path: Path, *planes: tuple[np.ndarray, np.ndarray]) -> None:
    """One ASCII STL surface of several planes (see `plane`)."""
    points, cells, offset = [], [], 0
    for p, t in planes:
        points.append(p)
        cells.append(t + offset)
        offset += len(p)
    mesh = meshio.Mesh(np.vstack(points), [("triangle", np.vstack(cells))])
    meshio.write(path, mesh, file_format="stl", binary=False)


def write_plane(path: Path, origin, u, v, nu: int, nv: int) -> None:
    """A single plane as ASCII STL (see `plane`)."""
    write_stl(path, plane(origin, u, v, nu, nv))


def write_meshes(directory: Path) -> dict[str, Path]:
    """Walls of in.collisionSequence: sprayed wall x = 0.08 (1 cm triangles), nozzle wall
    = plane x = -0.08 plus a floor y = -0.05 (1 cm triangles)."""
    sprayed, nozzle = directory / "sprayedWall.stl", directory / "nozzleWall.stl"
    write_plane(sprayed, [0.08, -0.06, -0.1], [0, 0.12, 0], [0, 0, 0.2], 12, 20)
    write_stl(
        nozzle,
        plane([-0.08, -0.06, -0.1], [0, 0.12, 0], [0, 0, 0.2], 6, 10),
        plane([-0.09, -0.05, -0.1], [0.16, 0, 0], [0, 0, 0.2], 16, 20),
    )
    return {"sprayedWallFile": sprayed, "nozzleWallFile": nozzle}


# in.collisionSequence: lanes A..H
EXPECTED = {
    "particleParticle": 3,  # C, D, E
    "particleNozzleWall": 2,  # B, G
    "particleSprayedWall": 2,  # A, F
    "bondFormed": 0,
    "bondBroken": 0,
    "firstSprayedWallContact": 2,  # A, F
    "arrived": 2,  # A, F
    "rebounded": 1,  # A
    "leftDomain": 1,  # H
    "reboundPlaneCrossing": 2,  # A at 0.01 and 0.02
    "coatOnlyParticleParticle": 0,  # no cohesion model
    "coatOnlyNozzleWall": 0,
    "coatOnlySprayedWall": 0,
}


@pytest.mark.parametrize(
    ("nprocs", "rebuild_every"), [(1, 0), (2, 0), (2, 2)], ids=["np1", "np2", "np2-rebuild"]
)
def test_scripted_sequence_counted_exactly(tmp_path: Path, nprocs: int, rebuild_every: int) -> None:
    # rebuild_every: also rebuild the neighbour lists every so many steps (history handed
    # over during every contact); 0: only when particles have moved half the skin
    variables = {
        **write_meshes(tmp_path),
        "procsX": nprocs,
        "neighEvery": rebuild_every or 1,
        "neighCheck": "no" if rebuild_every else "yes",
        "eventsPrefix": tmp_path / "events" / "events",
        "nSteps": 5000,
    }
    log = liggghts("in.collisionSequence", variables, tmp_path, nprocs)
    headers, records = read_events(tmp_path / "events")
    assert headers[0]["nRanks"] == nprocs
    assert all(h["reboundPlanes"] == [0.01, 0.02] for h in headers)  # rebound_planes 2 0.01 0.02
    assert counts(records) == EXPECTED

    # Nothing is written twice (pairs seen by two ranks, history handed over).
    keys = {(int(r["kind"]), int(r["idI"]), int(r["idJ"]), float(r["time"])) for r in records}
    assert len(keys) == len(records)

    by_kind = {name: records[records["kind"] == k] for name, k in KIND.items()}
    # The two sliders (F: id 9 on the sprayed wall, G: id 10 on the floor, which crosses
    # the rank boundary) are one contact each, open at the end, from step 1 for the whole run.
    open_ = records[(records["flags"] & FLAG_OPEN) != 0]
    assert sorted(int(i) for i in open_["idI"]) == [9, 10]
    assert np.allclose(open_["value3"], 0.05, rtol=1e-6)
    assert np.allclose(open_["value2"], 0.05, rtol=1e-3)  # pressing force, at rest in normal

    # A (id 1) hits the sprayed wall at its free-flight speed, on the wall plane.
    (a,) = by_kind["particleSprayedWall"][by_kind["particleSprayedWall"]["idI"] == 1]
    assert a["value1"] == pytest.approx(2.0, rel=1e-6)
    assert a["x"] == pytest.approx(0.08, rel=1e-6)
    assert a["value2"] > 0 and a["value3"] > 0 and a["flags"] == 0
    # C (ids 3, 4) meets across x = 0: written once, from the smaller id, v_I - v_J.
    (c,) = by_kind["particleParticle"][by_kind["particleParticle"]["idI"] == 3]
    assert c["idJ"] == 4 and c["value1"] == pytest.approx(2.0, rel=1e-6)
    assert (c["vx"], c["vy"], c["vz"]) == pytest.approx((2.0, 0.0, 0.0), abs=1e-6)
    # A rebounds through both planes moving away from the wall.
    crossings = by_kind["reboundPlaneCrossing"]
    assert sorted(crossings["value1"].round(6)) == [0.01, 0.02]
    assert np.all(crossings["vx"] < 0) and np.all(crossings["idI"] == 1)
    assert by_kind["leftDomain"]["idI"].tolist() == [11]
    assert "not located in any whitelist" not in log


def test_deposit_arrival_and_bond_events(tmp_path: Path) -> None:
    wall = tmp_path / "sprayedWall.stl"
    write_plane(wall, [0.02, -0.04, -0.04], [0, 0, 0.08], [0, 0.08, 0], 4, 4)
    variables = {
        "sprayedWallFile": wall,
        "eventsPrefix": tmp_path / "events" / "events",
        "snapshotPattern": tmp_path / "post" / "particles_*.vtk",
        "snapshotEvery": 5000,
        "nSteps": 10000,
        "dumpFile": tmp_path / "post" / "reference.dump",
    }
    liggghts("in.depositArrival", variables, tmp_path)
    _, records = read_events(tmp_path / "events")
    got = counts(records)
    assert got["bondFormed"] == 2 and got["arrived"] == 2
    # the tension-only bonds let particle 2 touch particle 1 and press it on the wall;
    # nothing breaks or rebounds
    touches = {"particleParticle": 1, "particleSprayedWall": 1, "firstSprayedWallContact": 1}
    assert {kind: got[kind] for kind in touches} == touches
    assert sum(got.values()) == 4 + 3, got
    formed = records[records["kind"] == KIND["bondFormed"]]
    wall_bond, pair_bond = sorted(formed, key=lambda r: r["idJ"])
    assert (wall_bond["idI"], wall_bond["idJ"], wall_bond["time"]) == (1, -1, pytest.approx(1e-5))
    assert wall_bond["x"] == pytest.approx(0.02, rel=1e-6)  # on the wall
    assert (pair_bond["idI"], pair_bond["idJ"]) == (1, 2)
    # Particle 2 arrives when it bonds to the deposited particle 1: its contact sphere
    # reaches particle 1's after (0.045 - 0.008 - 0.003) m at 0.5 m/s.
    arrived = records[records["kind"] == KIND["arrived"]]
    assert sorted(arrived["idI"].tolist()) == [1, 2]
    (second,) = arrived[arrived["idI"] == 2]
    assert second["time"] == pytest.approx(0.034 / 0.5, abs=2e-5)
    assert second["time"] == pair_bond["time"]


def test_coat_only_encounters(tmp_path: Path) -> None:
    """in.coatEncounters: the paste acts without the bodies touching (kinds 11 and 13),
    and a film encounter that holds a contact is no coat-only one: on the wall, and
    between two particles meeting head-on, whose contact's steps the paste does not
    report beyond the first (the film steps after it continue the encounter).

    Durations from the geometry (the film acts while the gap is below h_f = 0.25 mm; the
    1e-5 Pa s film bends the paths by < 1 nm): the pass at 8.1 mm between centres lasts
    2 sqrt(8.25^2 - 8.1^2) mm / (1 m/s) = 3.13 ms; the slide with its centre 4.1 mm from
    the 20 mm wide wall lasts (20 + 2 sqrt(4.25^2 - 4.1^2)) mm / (1 m/s) = 22.24 ms (it
    leaves the film 1.12 mm beyond each edge). Tolerance: a step of 1 us plus the
    half-step path by which the film is reached early (|v_n| dt / 2), 0.1 %.
    """
    wall = tmp_path / "sprayedWall.stl"
    write_plane(wall, [0.02, -0.01, -0.01], [0, 0, 0.04], [0, 0.02, 0], 2, 2)
    variables = {"sprayedWallFile": wall, "eventsPrefix": tmp_path / "events" / "events",
                 "nSteps": 30000}  # fmt: skip
    log = liggghts("in.coatEncounters", variables, tmp_path)
    _, records = read_events(tmp_path / "events")
    got = counts(records)
    expected = {"coatOnlyParticleParticle": 1, "coatOnlySprayedWall": 1, "particleSprayedWall": 1,
                "firstSprayedWallContact": 1, "arrived": 1, "particleParticle": 1}  # fmt: skip
    assert {k: v for k, v in got.items() if v} == expected
    (pair,) = records[records["kind"] == KIND["coatOnlyParticleParticle"]]
    assert (pair["idI"], pair["idJ"], pair["flags"]) == (1, 2, 0)
    assert pair["value3"] == pytest.approx(2 * math.sqrt(8.25**2 - 8.1**2) * 1e-3, rel=1e-3)
    assert pair["x"] == pytest.approx(0.00405, abs=2e-5)  # middle of the gap at onset, ...
    assert pair["y"] == pytest.approx(-0.0008, abs=1e-4)  # ... half-way to id 2's centre
    (slide,) = records[records["kind"] == KIND["coatOnlySprayedWall"]]
    assert (slide["idI"], slide["idJ"], slide["flags"]) == (3, -1, 0)
    slide_time = (20 + 2 * math.sqrt(4.25**2 - 4.1**2)) * 1e-3
    assert slide["value3"] == pytest.approx(slide_time, rel=1e-3)
    assert slide["x"] == pytest.approx(0.02, rel=1e-6)  # on the wall
    (touch,) = records[records["kind"] == KIND["particleSprayedWall"]]
    assert touch["idI"] == 4
    (head_on,) = records[records["kind"] == KIND["particleParticle"]]
    assert (head_on["idI"], head_on["idJ"], head_on["flags"]) == (5, 6, 0)
    assert head_on["value1"] == pytest.approx(2.0, rel=1e-3)  # the film barely slows them
    assert "not located in any whitelist" not in log
