"""Rebound ratio and rebound speeds from scripted arrivals and departures.

The same scripted history is given twice: as the DEM's own events (kinds 7, 8, 10) and,
for the fallback, as first wall contacts (kind 6) plus particle snapshots. Both must
give the ratio computed by hand from the masses.
"""

from __future__ import annotations

import numpy as np
import pytest
from support import write_events, write_snapshot

from postprocessing.events import DOCUMENTED_KINDS, find_event_files, read_events
from postprocessing.rebound import (
    first_wall_impacts,
    from_contacts_and_snapshots,
    from_events,
    has_rebound_events,
    rebound_metrics,
)
from postprocessing.snapshots import read_snapshot

WALL, ZONE, DENSITY = 1.2, 0.1, 2100.0
CLASSES = (0.004, 0.006, 0.008, 0.010, 0.012)

# Ten 4 mm particles (ids 1-10) and ten 12 mm (ids 11-20) arrive at t = 0.10-0.29 s;
# 3 small (1, 2, 3) and 1 large (11) rebound. By mass, with m ~ d^3:
#   R_4mm = 3/10, R_12mm = 1/10, R = (3*4^3 + 1*12^3) / (10*4^3 + 10*12^3) = 1920/17920.
EXPECTED_TOTAL = (3 * 4**3 + 12**3) / (10 * 4**3 + 10 * 12**3)
ARRIVALS = {pid: 0.10 + 0.01 * (pid - 1) for pid in range(1, 21)}
DIAMETER = {pid: 0.004 if pid <= 10 else 0.012 for pid in range(1, 21)}
REBOUNDS = {1: 0.15, 2: 0.25, 3: 0.35, 11: 0.35}


def test_rebound_ratio_from_the_dems_events(tmp_path) -> None:
    rows = [
        {"kind": "arrived", "idI": p, "time": t, "diameterI": DIAMETER[p], "x": WALL, "y": -0.1}
        for p, t in ARRIVALS.items()
    ]
    rows += [{"kind": "arrived", "idI": 1, "time": 0.3, "diameterI": 0.004}]  # counted once
    rows += [
        {"kind": "rebounded", "idI": p, "time": t, "diameterI": DIAMETER[p]}
        for p, t in REBOUNDS.items()
    ]
    speeds = dict(zip(REBOUNDS, (8, 10, 12, 6), strict=True))
    rows += [
        {
            "kind": "reboundPlaneCrossing",
            "idI": p,
            "time": t + 0.01,
            "vx": -speeds[p],
            "value1": 0.1,
            "diameterI": DIAMETER[p],
        }
        for p, t in REBOUNDS.items()
    ]
    rows += [
        {"kind": "reboundPlaneCrossing", "idI": 1, "time": 0.2, "vx": -3, "vy": 4, "value1": 0.2}
    ]
    write_events(tmp_path, rows)
    events = read_events(find_event_files(tmp_path), progress=False)
    assert has_rebound_events(events)
    record = from_events(events)
    edges = np.array([0.0, 0.2, 0.3, 0.4])
    metrics = rebound_metrics(record, CLASSES, DENSITY, edges)
    assert metrics.ratio == pytest.approx(EXPECTED_TOTAL, rel=1e-6)
    assert metrics.class_ratio[0] == pytest.approx(0.3, rel=1e-6)
    assert metrics.class_ratio[4] == pytest.approx(0.1, rel=1e-6)
    assert metrics.class_ratio[1] is None
    mass_4mm = DENSITY * np.pi * 0.004**3 / 6
    assert metrics.arrived_mass == pytest.approx(10 * mass_4mm * (1 + 27), rel=1e-6)
    # Cumulative: by 0.2 s, ids 1-10 (small) and 11 (large) arrived, id 1 rebounded.
    assert metrics.cumulative_ratio[0] == pytest.approx(4**3 / (10 * 4**3 + 12**3), rel=1e-6)
    assert metrics.cumulative_ratio[-1] == pytest.approx(EXPECTED_TOTAL, rel=1e-6)
    near, far = record.crossings
    assert near.distance == 0.1 and sorted(near.speed.tolist()) == [6, 8, 10, 12]
    assert far.speed.tolist() == [5.0]
    assert record.arrived_y.mean() == pytest.approx(-0.1)


def _fallback_run(tmp_path):
    """Snapshots every 0.05 s of the scripted history, and kind-6 contacts only."""
    kinds = {k: v for k, v in DOCUMENTED_KINDS.items() if v <= 6 or v == 9}
    rows = [
        {
            "kind": "firstSprayedWallContact",
            "idI": p,
            "time": t,
            "diameterI": DIAMETER[p],
            "x": WALL,
            "y": -0.12,
        }
        for p, t in ARRIVALS.items()
    ]
    # id 3 leaves the domain (kind 9) between two snapshots, id 11 after the last one.
    rows += [
        {"kind": "leftDomain", "idI": 3, "time": 0.33, "diameterI": 0.004},
        {"kind": "leftDomain", "idI": 11, "time": 0.47, "diameterI": 0.012},
    ]
    write_events(tmp_path / "DEM/post/events", rows, kinds=kinds)
    snaps = []
    for step, t in enumerate(np.round(np.arange(0.05, 0.46, 0.05), 10)):
        ids, pos, vel, bonds = [], [], [], []
        for p, ta in ARRIVALS.items():
            if p == 3 and t > 0.33:
                continue
            if t < ta:  # flying in
                x = WALL - 20.0 * (ta - t)
                (
                    ids.append(p),
                    pos.append([max(x, 0.0), 0, 0]),
                    vel.append([20, 0, 0]),
                    bonds.append(0),
                )
            elif p in (1, 2) and t >= REBOUNDS[p] - 0.04:  # flying back beyond the zone
                (
                    ids.append(p),
                    pos.append([WALL - 0.25, 0, 0]),
                    vel.append([-5, 0, 0]),
                    bonds.append(0),
                )
            else:  # at the wall: bonded, except the rebounders before they leave
                ids.append(p), pos.append([WALL - 0.01, 0, 0]), vel.append([0, 0, 0])
                bonds.append(0 if p in (1, 2, 3, 11) else 1)
        d = [DIAMETER[p] for p in ids]
        snaps.append(
            read_snapshot(
                write_snapshot(tmp_path / "DEM/post", step, t, pos, vel, d, ids=ids, n_bonds=bonds)
            )
        )
    return read_events(find_event_files(tmp_path / "DEM/post/events"), progress=False), snaps


def test_rebound_ratio_fallback_from_contacts_and_snapshots(tmp_path) -> None:
    events, snaps = _fallback_run(tmp_path)
    assert not has_rebound_events(events)
    record = from_contacts_and_snapshots(events, snaps, WALL, ZONE)
    assert record.source == "snapshots"
    assert sorted(record.rebounded_id.tolist()) == [1, 2, 3, 11]
    metrics = rebound_metrics(record, CLASSES, DENSITY, np.array([0.0, 0.5]))
    assert metrics.ratio == pytest.approx(EXPECTED_TOTAL, rel=1e-6)
    # Rebound times are known to the snapshot interval (0.05 s) or the leftDomain event.
    times = dict(zip(record.rebounded_id.tolist(), record.rebounded_time.tolist(), strict=True))
    assert times[1] == pytest.approx(0.15) and times[2] == pytest.approx(0.25)
    assert times[3] == pytest.approx(0.33) and times[11] == pytest.approx(0.47)
    # Rebound speed at 0.1 and 0.2 m: the first snapshot beyond the plane moving away.
    near, far = record.crossings
    assert sorted(near.ids.tolist()) == [1, 2] and set(near.speed.tolist()) == {5.0}
    assert sorted(far.ids.tolist()) == [1, 2]


def test_first_wall_impacts_marked_stuck_or_rebounded(tmp_path) -> None:
    """Each particle's earliest sprayed-wall contact (kind 3), with its normal speed;
    rebounded iff it has a rebounded event (kind 8) after it. Particle 1 hits twice (the
    first at 9 m/s counts), rebounds; 2 sticks; 3 rebounded before touching the wall (a
    deposit impact) and then sticks on the wall: stuck."""
    rows = [
        {"kind": "particleSprayedWall", "idI": 1, "time": 0.10, "value1": 9.0, "diameterI": 0.004},
        {"kind": "particleSprayedWall", "idI": 1, "time": 0.20, "value1": 2.0, "diameterI": 0.004},
        {"kind": "particleSprayedWall", "idI": 2, "time": 0.11, "value1": 5.0, "diameterI": 0.012},
        {"kind": "particleSprayedWall", "idI": 3, "time": 0.30, "value1": 1.0, "diameterI": 0.008},
        {"kind": "rebounded", "idI": 1, "time": 0.12},
        {"kind": "rebounded", "idI": 3, "time": 0.25},
        {"kind": "particleParticle", "idI": 4, "idJ": 5, "time": 0.1, "value1": 3.0},
    ]
    write_events(tmp_path, rows)
    impacts = first_wall_impacts(read_events(find_event_files(tmp_path), progress=False))
    order = np.argsort(impacts.ids)
    assert impacts.ids[order].tolist() == [1, 2, 3]
    assert impacts.normal_speed[order].tolist() == [9.0, 5.0, 1.0]
    assert impacts.diameter[order] == pytest.approx([0.004, 0.012, 0.008])
    assert impacts.rebounded[order].tolist() == [True, False, False]
