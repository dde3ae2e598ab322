"""Collision counts from a known event file (kinds 1-3 and 11-13 of docs/formats.md)."""

from __future__ import annotations

import numpy as np
import pytest
from support import EVENT_KINDS, shotcrete_scene, write_events

from postprocessing.collisions import collision_metrics
from postprocessing.events import find_event_files, read_events

WALL = 1.2
SCENE = shotcrete_scene(WALL)


def test_known_event_file_gives_known_counts(tmp_path) -> None:
    rows = []
    # Particle-particle: 4 near the wall (x >= 1.1), 6 in the jet; peak forces 1..10 mN.
    for i in range(10):
        x = 1.15 if i < 4 else 0.5
        rows.append(
            {
                "kind": "particleParticle",
                "idI": i,
                "idJ": i + 100,
                "time": 0.05 + 0.1 * i,
                "x": x,
                "value1": 2.0,
                "value2": 1e-3 * (i + 1),
                "value3": 1e-4,
            }
        )
    # Particle-nozzle wall: 3, all inside the nozzle; one still open at the end.
    for i in range(3):
        rows.append(
            {
                "kind": "particleNozzleWall",
                "idI": 20 + i,
                "time": 0.01 * (i + 1),
                "x": -0.2,
                "value2": 5e-3,
                "flags": 1 if i == 2 else 0,
            }
        )
    # Particle-sprayed wall: 78, at the wall plane, every 0.01 s.
    for i in range(78):
        rows.append(
            {
                "kind": "particleSprayedWall",
                "idI": 200 + i,
                "time": 0.15 + 0.01 * i,
                "x": WALL - 0.002,
                "value2": 0.02,
            }
        )
    # Events of other kinds do not count as collisions; coat-only encounters (the paste or
    # a bond acted, the bodies did not touch) are counted apart: 2 pairs (one near the
    # wall), 1 on the sprayed wall.
    rows += [
        {"kind": "bondFormed", "idI": 1, "time": 0.3, "x": 1.19},
        {"kind": "arrived", "idI": 1, "time": 0.3, "x": 1.19},
        {"kind": "coatOnlyParticleParticle", "idI": 5, "idJ": 6, "time": 0.4, "x": 1.15},
        {"kind": "coatOnlyParticleParticle", "idI": 7, "idJ": 8, "time": 0.4, "x": 0.6},
        {"kind": "coatOnlySprayedWall", "idI": 9, "time": 0.5, "x": WALL},
    ]
    # Two ranks, records split between them.
    write_events(tmp_path, rows[::2], rank=0, n_ranks=2)
    write_events(tmp_path, rows[1::2], rank=1, n_ranks=2)
    events = read_events(find_event_files(tmp_path), progress=False)
    edges = np.linspace(0.0, 1.0, 11)
    m = collision_metrics(events, SCENE, 0.1, edges)
    assert m.counts == {"particleParticle": 10, "particleNozzleWall": 3, "particleSprayedWall": 78}
    assert m.near_wall_counts == {
        "particleParticle": 4,
        "particleNozzleWall": 0,
        "particleSprayedWall": 78,
    }
    assert m.wall_to_particle_ratio == pytest.approx(78 / 4)
    assert m.open_at_end["particleNozzleWall"] == 1
    assert m.per_bin["particleParticle"].tolist() == [1] * 10
    assert m.near_wall_per_bin["particleParticle"].tolist() == [1, 1, 1, 1, 0, 0, 0, 0, 0, 0]
    assert m.per_bin["particleSprayedWall"].sum() == 78
    assert m.per_bin["particleNozzleWall"].tolist() == [3] + [0] * 9
    pp = m.peak_force["particleParticle"]
    assert pp.max == pytest.approx(1e-2) and pp.median == pytest.approx(5.5e-3)
    assert m.force_histogram["particleSprayedWall"].sum() == 78
    assert m.force_histogram["particleParticle"].sum() == 10
    assert m.coat_counts == {
        "coatOnlyParticleParticle": 2,
        "coatOnlyNozzleWall": 0,
        "coatOnlySprayedWall": 1,
    }
    assert m.coat_near_wall_counts == {
        "coatOnlyParticleParticle": 1,
        "coatOnlyNozzleWall": 0,
        "coatOnlySprayedWall": 1,
    }


def test_stream_without_coat_kinds_has_no_coat_counts(tmp_path) -> None:
    """A stream written before kinds 11-13 existed: no coat counts (not zeros)."""
    old_kinds = {name: k for name, k in EVENT_KINDS.items() if k <= 10}
    write_events(
        tmp_path, [{"kind": "particleSprayedWall", "time": 0.1, "x": WALL}], kinds=old_kinds
    )
    events = read_events(find_event_files(tmp_path), progress=False)
    m = collision_metrics(events, SCENE, 0.1, np.array([0.0, 1.0]))
    assert m.coat_counts is None and m.coat_near_wall_counts is None


def test_no_particle_collisions_near_the_wall_gives_no_ratio(tmp_path) -> None:
    write_events(tmp_path, [{"kind": "particleSprayedWall", "time": 0.1, "x": WALL}])
    events = read_events(find_event_files(tmp_path), progress=False)
    m = collision_metrics(events, SCENE, 0.1, np.array([0.0, 1.0]))
    assert m.wall_to_particle_ratio is None
    assert m.peak_force["particleParticle"].count == 0


def test_repeated_open_records_of_one_contact_count_once(tmp_path) -> None:
    """Streams written before the tail fix repeat an open contact once per coupling step.

    One resting wall contact written open 5 times (growing duration), one pair contact
    written open 3 times and then closed, one contact open once: 3 contacts, the closed
    record and the longest open durations kept (postprocessing.events docstring).
    """
    rows = [
        {
            "kind": "particleSprayedWall",
            "idI": 1,
            "time": 0.1,
            "x": 1.19,
            "flags": 1,
            "value3": 1e-4 * (k + 1),
        }
        for k in range(5)
    ]
    rows += [
        {
            "kind": "particleParticle",
            "idI": 2,
            "idJ": 3,
            "time": 0.12,
            "x": 1.15,
            "flags": 1,
            "value3": 1e-4 * (k + 1),
        }
        for k in range(3)
    ]
    rows.append(
        {
            "kind": "particleParticle",
            "idI": 2,
            "idJ": 3,
            "time": 0.12,
            "x": 1.15,
            "flags": 0,
            "value3": 5e-4,
        }
    )
    rows.append(
        {
            "kind": "particleParticle",
            "idI": 4,
            "idJ": 5,
            "time": 0.13,
            "x": 1.15,
            "flags": 1,
            "value3": 2e-4,
        }
    )
    events = read_events(find_event_files(write_events(tmp_path / "events", rows).parent))
    records = events.records
    assert len(records) == 3
    wall = records[records["kind"] == EVENT_KINDS["particleSprayedWall"]]
    assert wall["value3"].tolist() == pytest.approx([5e-4])
    pair = records[(records["idI"] == 2)]
    assert pair["flags"].tolist() == [0] and pair["value3"].tolist() == pytest.approx([5e-4])
