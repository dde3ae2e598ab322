"""Rebound ratio and rebound speeds from scripted arrivals and departures.

The scripted history is given as the DEM's own events (kinds 7, 8, 10); it must give the
ratio computed by hand from the masses, and the rebound speeds at the planes the stream's
header declares.
"""

from __future__ import annotations

import numpy as np
import pytest
from support import write_events

from postprocessing.events import find_event_files, read_events
from postprocessing.rebound import first_wall_impacts, from_events, rebound_metrics

WALL, DENSITY = 1.2, 2100.0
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


def test_rebound_planes_come_from_the_header(tmp_path) -> None:
    # A DEM run with one plane at 0.05 m (fix collision/events rebound_planes 1 0.05).
    rows = [{"kind": "reboundPlaneCrossing", "idI": 4, "time": 0.2, "vx": -2.0, "value1": 0.05}]
    write_events(tmp_path, rows, rebound_planes=(0.05,))
    record = from_events(read_events(find_event_files(tmp_path), progress=False))
    (plane,) = record.crossings
    assert plane.distance == 0.05 and plane.ids.tolist() == [4] and plane.speed.tolist() == [2.0]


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
