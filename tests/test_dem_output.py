"""DEM outputs of the project's LIGGGHTS styles: particle snapshots and precompiled models.

- dump particles/vtk writes docs/formats.md's snapshot: pyvista (VTK's legacy reader) reads
  it, with the TIME/STEP field data and the six point arrays, and it holds what a plain
  LIGGGHTS `dump custom` of the same steps holds (float32 precision: relative 1e-7), plus
  the intact bonds per particle (in.depositArrival: particle 1 bonded to the wall and to
  particle 2). The post-processing's readers accept the snapshots and the event stream.
  meshio 5.3 reads no legacy POLYDATA at all (only UNSTRUCTURED_GRID and the structured
  kinds), so meshio is not among the readers checked.
- Every contact-model combination of coupling/liggghts/style_contact_model_user.whitelist,
  used by the pair style and the wall, runs without LIGGGHTS's "not located in any
  whitelist" warning, i.e. on the precompiled path; a combination that is not listed
  shows the warning (the check can fail).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import pyvista as pv
from conftest import ROOT
from test_dem_events import liggghts, write_plane

WHITELIST = ROOT / "coupling" / "liggghts" / "style_contact_model_user.whitelist"
NOT_WHITELISTED = "not located in any whitelist"

# LIGGGHTS identifiers of the whitelist -> input-script names
NAMES = {
    "HERTZ": "hertz",
    "TANGENTIAL_HISTORY": "history",
    "TANGENTIAL_HISTORY_BONDED": "history/bonded",
    "COHESION_OFF": None,
    "COHESION_BOND": "bond",
    "COHESION_PASTE": "paste",
    "COHESION_SJKR": "sjkr",
    "ROLLING_EPSD2": "epsd2",
    "SURFACE_DEFAULT": "default",
    "SURFACE_EVENTS": "events",
    # seed 000's linear family (docs/seed000.md)
    "HOOKE_SERIES": "hooke/series",
    "TANGENTIAL_HISTORY_SERIES": "history/series",
    "COHESION_CONTACT_BOND": "contact_bond",
    "ROLLING_OFF": "off",
}
# Cohesion models that bond particles only: the wall takes the same model without them.
PAIR_ONLY = {"COHESION_CONTACT_BOND"}


def model_words(normal: str, tangential: str, cohesion: str, rolling: str, surface: str) -> str:
    words = f"model {NAMES[normal]} tangential {NAMES[tangential]}"
    if NAMES[cohesion]:
        words += f" cohesion {NAMES[cohesion]}"
    return words + f" rolling_friction {NAMES[rolling]} surface {NAMES[surface]}"


def whitelisted() -> list[tuple[str, ...]]:
    combos = []
    for line in WHITELIST.read_text().splitlines():
        match = re.fullmatch(r"\s*GRAN_MODEL\(([^)]*)\)\s*", line)
        if match:
            combos.append(tuple(word.strip() for word in match.group(1).split(",")))
    return combos


@pytest.mark.parametrize(
    "combo",
    [
        *whitelisted(),
        ("HERTZ", "TANGENTIAL_HISTORY", "COHESION_SJKR", "ROLLING_EPSD2", "SURFACE_DEFAULT"),
    ],
    ids=lambda combo: "-".join(NAMES[c] or "off" for c in combo).replace("/", "_"),
)
def test_combination_is_precompiled(tmp_path: Path, combo: tuple[str, ...]) -> None:
    if any(name not in NAMES for name in combo):
        pytest.fail(f"whitelist combination {combo} has names this test does not know")
    floor = tmp_path / "floor.stl"
    write_plane(floor, [-0.04, 0, -0.04], [0, 0, 0.08], [0.08, 0, 0], 2, 2)
    words = model_words(*combo)
    normal, tangential, cohesion, rolling, surface = combo
    wall_cohesion = "COHESION_OFF" if cohesion in PAIR_ONLY else cohesion
    variables = {
        "wallFile": floor,
        "pairModel": words,
        "wallModel": model_words(normal, tangential, wall_cohesion, rolling, surface),
        "eventsPrefix": tmp_path / "ev",
    }
    log = liggghts("in.modelCombination", variables, tmp_path)
    listed = combo in whitelisted()
    assert (NOT_WHITELISTED not in log) == listed, (
        f"{words}: precompiled {NOT_WHITELISTED not in log}"
    )


def read_reference(path: Path) -> dict[int, dict[str, np.ndarray]]:
    """dump custom (id type radius x y z vx vy vz omegax omegay omegaz), step -> columns."""
    blocks, lines = {}, path.read_text().splitlines()
    for k, line in enumerate(lines):
        if line.startswith("ITEM: TIMESTEP"):
            step, n = int(lines[k + 1]), int(lines[k + 3])
            data = np.loadtxt(lines[k + 9 : k + 9 + n], ndmin=2)
            blocks[step] = {
                "id": data[:, 0],
                "type": data[:, 1],
                "diameter": 2 * data[:, 2],
                "x": data[:, 3:6],
                "v": data[:, 6:9],
                "omega": data[:, 9:12],
            }
    return blocks


def test_snapshots_match_dump_and_carry_bonds(tmp_path: Path) -> None:
    wall = tmp_path / "sprayedWall.stl"
    write_plane(wall, [0.02, -0.04, -0.04], [0, 0, 0.08], [0, 0.08, 0], 4, 4)
    post = tmp_path / "DEM" / "post"
    variables = {
        "sprayedWallFile": wall,
        "eventsPrefix": post / "events" / "events",
        "snapshotPattern": post / "particles_*.vtk",
        "snapshotEvery": 5000,
        "nSteps": 10000,
        "dumpFile": tmp_path / "reference.dump",
    }
    liggghts("in.depositArrival", variables, tmp_path)
    names = sorted(p.name for p in post.glob("particles_*"))
    assert names == [f"particles_{step:010d}.vtk" for step in (0, 5000, 10000)]  # no .part left

    reference = read_reference(tmp_path / "reference.dump")
    for step, ref in reference.items():
        snap = pv.read(post / f"particles_{step:010d}.vtk")
        assert isinstance(snap, pv.PolyData) and snap.n_verts == snap.n_points == 3
        assert int(snap.field_data["STEP"][0]) == step
        assert float(snap.field_data["TIME"][0]) == pytest.approx(step * 1e-5, rel=1e-12)
        assert np.array_equal(snap["id"], ref["id"]) and np.array_equal(snap["type"], ref["type"])
        assert snap.points == pytest.approx(ref["x"], rel=1e-7, abs=1e-12)
        assert snap["diameter"] == pytest.approx(ref["diameter"], rel=1e-7)
        assert snap["velocity"] == pytest.approx(ref["v"], rel=1e-7, abs=1e-12)
        assert snap["angularVelocity"] == pytest.approx(ref["omega"], rel=1e-7, abs=1e-12)
    # Bonds: 1-wall at step 1, 1-2 at 0.068 s (tests/test_dem_events.py); 3 never bonds.
    assert pv.read(post / "particles_0000005000.vtk")["nBonds"].tolist() == [1, 0, 0]
    assert pv.read(post / "particles_0000010000.vtk")["nBonds"].tolist() == [2, 1, 0]

    from postprocessing.events import find_event_files, read_events
    from postprocessing.snapshots import find_snapshots, read_snapshot

    complete, incomplete = find_snapshots(post)
    assert len(complete) == 3 and not incomplete
    last = read_snapshot(complete[-1])
    assert last.step == 10000 and last.n_bonds.tolist() == [2, 1, 0]
    stream = read_events(find_event_files(post / "events"), progress=False)
    assert not stream.incomplete
    assert len(stream.of_kind("bondFormed")) == 2 and len(stream.of_kind("arrived")) == 2
