"""Particle metrics on synthetic snapshots with known answers (written as real VTK files).

Snapshots are written with VTK's legacy writer and event streams in the documented binary
format (tests/test_postprocessing_formats.py), then read back by the post-processing's own
readers, so the metrics see what a run would give them.
"""

from __future__ import annotations

import numpy as np
import pytest
from support import shotcrete_scene, write_events, write_snapshot

from postprocessing.events import find_event_files, read_events
from postprocessing.particles import (
    FreeJet,
    diffusion_angle,
    first_flight,
    jet_centroid,
    speed_history,
    speed_profile,
    time_to_steady_jet,
)
from postprocessing.sizes import LARGE_PARTICLES, SMALL_PARTICLES
from postprocessing.snapshots import read_snapshot

WALL = 1.2
SCENE = shotcrete_scene(WALL)
FREE_JET = FreeJet(scene=SCENE, near_wall_distance=0.1)
CLASSES = (0.004, 0.006, 0.008, 0.010, 0.012)


def directions(theta, rng):
    """Unit vectors at angles theta to +x, random azimuth."""
    phi = rng.uniform(0, 2 * np.pi, theta.size)
    return np.column_stack(
        [np.cos(theta), np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi)]
    )


def cone_population(alpha, n_inside, n_outside, rng):
    """Exactly n_inside directions at angles <= alpha (the largest = alpha), the rest beyond."""
    inside = np.linspace(alpha / n_inside, alpha, n_inside)
    outside = rng.uniform(1.05 * alpha, 2 * alpha, n_outside)
    return np.concatenate([inside, outside])


def test_cone_of_known_half_angle_gives_that_angle(tmp_path) -> None:
    rng = np.random.default_rng(7)
    alpha, beta = np.radians(6.0), np.radians(3.5)
    small = cone_population(alpha, 1900, 100, rng)  # 95 % inside alpha
    large = cone_population(beta, 950, 50, rng)
    speed = 20.0
    parts = []
    for theta, diameters in ((small, (0.004, 0.006)), (large, (0.010, 0.012))):
        v = speed * directions(theta, rng)
        x = rng.uniform(0.05, 1.05, theta.size)
        d = np.resize(diameters, theta.size)
        parts.append((np.column_stack([x, np.zeros_like(x), np.zeros_like(x)]), v, d))
    # Not in the free jet, or not in either group: must not count, whatever their direction.
    wild = directions(rng.uniform(0.5, 1.4, 300), rng) * speed
    xs = np.concatenate(
        [rng.uniform(-0.3, -0.01, 100), rng.uniform(1.11, 1.19, 100), rng.uniform(0.1, 1.0, 100)]
    )
    d_wild = np.concatenate([np.full(200, 0.004), np.full(100, 0.008)])
    parts.append((np.column_stack([xs, np.zeros(300), np.zeros(300)]), wild, d_wild))
    back = np.column_stack([rng.uniform(0.1, 1.0, 50), np.zeros(50), np.zeros(50)])
    parts.append((back, np.tile([-5.0, 0.5, 0.0], (50, 1)), np.full(50, 0.012)))  # rebounding
    pos, vel, d = (np.concatenate(a) for a in zip(*parts, strict=True))
    # Split over two snapshots: the angle pools them.
    half = len(pos) // 2
    snaps = [
        read_snapshot(write_snapshot(tmp_path, 1, 0.5, pos[:half], vel[:half], d[:half])),
        read_snapshot(write_snapshot(tmp_path, 2, 0.51, pos[half:], vel[half:], d[half:])),
    ]
    small_result = diffusion_angle(snaps, SMALL_PARTICLES, FREE_JET)
    large_result = diffusion_angle(snaps, LARGE_PARTICLES, FREE_JET)
    assert small_result.count == 2000 and large_result.count == 1000
    # float32 velocities in the file: angles good to ~1e-6 rad.
    assert small_result.half_angle == pytest.approx(alpha, abs=1e-5)
    assert small_result.full_angle == pytest.approx(2 * alpha, abs=2e-5)
    assert large_result.half_angle == pytest.approx(beta, abs=1e-5)


def test_first_flight_jet_through_a_rebound_cloud_gives_the_cone_angle(tmp_path) -> None:
    # A jet cone of half-angle alpha (exactly 95 % of its directions within alpha), and a
    # cloud of particles that have arrived at the wall and rebounded, in the same zone:
    # half fly back (v_x < 0), half have been turned back towards the wall by the air
    # (v_x > 0) at 25-80 deg to the axis. The DEM's `arrived` events (kind 7) say who
    # has touched the wall. Some jet particles arrive only after the snapshot: they are
    # still on their first flight at its time.
    rng = np.random.default_rng(21)
    alpha, t_snap, speed = np.radians(6.0), 0.5, 20.0
    jet_theta = cone_population(alpha, 1900, 100, rng)
    n_jet, n_back, n_turned = jet_theta.size, 600, 900
    v_jet = speed * directions(jet_theta, rng)
    back = directions(rng.uniform(np.radians(100), np.pi, n_back), rng) * 6.0
    turned = directions(rng.uniform(np.radians(25), np.radians(80), n_turned), rng) * 8.0
    vel = np.concatenate([v_jet, back, turned])
    n = vel.shape[0]
    x = rng.uniform(0.05, 1.05, n)
    pos = np.column_stack([x, rng.normal(0, 0.02, n), rng.normal(0, 0.02, n)])
    ids = np.arange(1, n + 1)
    snap = read_snapshot(write_snapshot(tmp_path, 1, t_snap, pos, vel, 0.004, ids=ids))
    rebounders = ids[n_jet:]
    late = ids[:200]  # jet particles that will arrive after the snapshot
    rows = [{"kind": "arrived", "idI": i, "time": t_snap - 0.05, "x": WALL} for i in rebounders]
    rows += [{"kind": "arrived", "idI": i, "time": t_snap + 0.02, "x": WALL} for i in late]
    # A second arrival-kind event of a rebounder later on: only the first one counts.
    rows += [{"kind": "arrived", "idI": int(rebounders[0]), "time": t_snap + 0.1, "x": WALL}]
    write_events(tmp_path / "events", sorted(rows, key=lambda r: r["time"]))
    events = read_events(find_event_files(tmp_path / "events"), progress=False)

    flight = first_flight(events, SCENE, 0.1)
    assert flight is not None and flight.source == "arrived"
    result = diffusion_angle([snap], SMALL_PARTICLES, flight)
    assert result.count == n_jet and result.population == "firstFlight"
    # float32 velocities in the file: angles good to ~1e-6 rad.
    assert result.half_angle == pytest.approx(alpha, abs=1e-5)
    assert result.full_angle == pytest.approx(2 * alpha, abs=2e-5)

    # The definition before first flight (free jet, v_x > 0) pools the turned-back
    # rebounders with the jet: 900 of its 2900 directions lie at 25-80 deg, so its 95 %
    # angle lies among them, far above the cone's.
    pooled = diffusion_angle([snap], SMALL_PARTICLES, FREE_JET)
    assert pooled.count == n_jet + n_turned
    assert np.degrees(pooled.half_angle) > 60.0


def test_first_flight_falls_back_to_first_wall_contact_events(tmp_path) -> None:
    # A stream without kind 7 (arrived) but with kind 6 (first sprayed-wall contact).
    kinds = {"particleSprayedWall": 3, "firstSprayedWallContact": 6}
    write_events(
        tmp_path,
        [{"kind": 6, "idI": 5, "time": 0.2}, {"kind": 6, "idI": 3, "time": 0.1}],
        kinds=kinds,
    )
    events = read_events(find_event_files(tmp_path), progress=False)
    flight = first_flight(events, SCENE, 0.1)
    assert flight.source == "firstSprayedWallContact"
    pos = np.column_stack([np.full(6, 0.5), np.zeros(6), np.zeros(6)])
    vel = np.tile([10.0, 0.0, 0.0], (6, 1))
    snap = read_snapshot(write_snapshot(tmp_path, 1, 0.15, pos, vel, 0.004))
    # ids 1..6: 3 arrived at 0.1 (before 0.15), 5 arrives at 0.2 (after)
    assert flight.mask(snap).tolist() == [True, True, False, True, True, True]
    no_arrivals = read_events(
        [write_events(tmp_path / "b", [], kinds={"particleParticle": 1})], progress=False
    )
    assert first_flight(no_arrivals, SCENE, 0.1) is None


def test_xy_projection_of_planar_fans(tmp_path) -> None:
    # A fan of directions in the XY plane (v_z = 0) at signed angles up to +-alpha
    # (95 % within alpha): projected and 3-D angles are the same, alpha. A fan in the XZ
    # plane (v_y = 0): every projection on XY lies on the axis (0), the 3-D angle is alpha.
    rng = np.random.default_rng(4)
    alpha = np.radians(8.0)
    theta = cone_population(alpha, 950, 50, rng)
    sign = np.where(rng.random(theta.size) < 0.5, -1.0, 1.0)
    fan = np.column_stack([np.cos(theta), sign * np.sin(theta), np.zeros(theta.size)])
    vel = 12.0 * np.concatenate([fan, fan[:, [0, 2, 1]]])  # XY fan (small), XZ fan (large)
    d = np.concatenate([np.full(theta.size, 0.006), np.full(theta.size, 0.012)])
    x = rng.uniform(0.1, 1.0, d.size)
    pos = np.column_stack([x, np.zeros_like(x), np.zeros_like(x)])
    snap = read_snapshot(write_snapshot(tmp_path, 1, 0.3, pos, vel, d))
    xy_fan = diffusion_angle([snap], SMALL_PARTICLES, FREE_JET)
    xz_fan = diffusion_angle([snap], LARGE_PARTICLES, FREE_JET)
    assert xy_fan.half_angle == pytest.approx(alpha, abs=1e-5)
    assert xy_fan.half_angle_xy == pytest.approx(alpha, abs=1e-5)
    assert xy_fan.full_angle_xy == pytest.approx(2 * alpha, abs=2e-5)
    assert xz_fan.half_angle == pytest.approx(alpha, abs=1e-5)
    assert xz_fan.half_angle_xy == pytest.approx(0.0, abs=1e-6)
    assert xz_fan.count_xy == theta.size and xz_fan.backward == 0


def test_uniform_cap_gives_its_95_percent_quantile(tmp_path) -> None:
    # Directions uniform on a spherical cap of half-angle a: cos(theta) is uniform on
    # [cos a, 1], so the 95 % half-angle is arccos(1 - 0.95 (1 - cos a)).
    rng = np.random.default_rng(3)
    a = np.radians(10.0)
    n = 40000
    theta = np.arccos(1 - rng.random(n) * (1 - np.cos(a)))
    v = 15.0 * directions(theta, rng)
    pos = np.column_stack([rng.uniform(0.1, 1.0, n), np.zeros(n), np.zeros(n)])
    snap = read_snapshot(write_snapshot(tmp_path, 1, 0.4, pos, v, 0.006))
    result = diffusion_angle([snap], SMALL_PARTICLES, FREE_JET)
    expected = np.arccos(1 - 0.95 * (1 - np.cos(a)))
    # Sampling error of a quantile: sqrt(p(1-p)/n) / pdf ~ 0.03 deg here; 0.1 deg allowed.
    assert np.degrees(result.half_angle) == pytest.approx(np.degrees(expected), abs=0.1)


def test_speed_history_by_size_class(tmp_path) -> None:
    d = [0.004, 0.004, 0.012, 0.012, 0.012, 0.0081]  # the last fits the 8 mm class
    v = [[3, 4, 0], [0, 0, 10], [1, 0, 0], [2, 0, 0], [0, 3, 0], [0, 0, -7]]
    snap = read_snapshot(write_snapshot(tmp_path, 1, 0.1, np.zeros((6, 3)), v, d))
    history = speed_history([snap], CLASSES)
    assert history.mean[0, 0] == pytest.approx(7.5) and history.peak[0, 0] == pytest.approx(10.0)
    assert history.mean[4, 0] == pytest.approx(2.0) and history.peak[4, 0] == pytest.approx(3.0)
    assert history.mean[2, 0] == pytest.approx(7.0)
    assert history.count[:, 0].tolist() == [2, 0, 1, 0, 3]
    assert np.isnan(history.mean[1, 0])


def test_speed_profile_bins_incoming_particles_along_x(tmp_path) -> None:
    x = np.array([-0.05, 0.05, 0.15, 0.15, 0.55, 0.55])
    v = np.array([[5, 0, 0], [10, 0, 0], [12, 0, 0], [16, 0, 0], [-30, 0, 0], [20, 0, 0]])
    pos = np.column_stack([x, np.zeros(6), np.zeros(6)])
    snap = read_snapshot(write_snapshot(tmp_path, 1, 0.2, pos, v, 0.004))
    profile = speed_profile([snap], CLASSES, FREE_JET, 0.1)
    assert profile.edges[0] == pytest.approx(-0.1) and profile.edges[-1] == pytest.approx(WALL)
    mean = profile.mean[0]
    assert mean[0] == pytest.approx(5) and mean[1] == pytest.approx(10)
    assert mean[2] == pytest.approx(14) and profile.peak[0, 2] == pytest.approx(16)
    assert mean[6] == pytest.approx(20)  # the particle flying back (v_x < 0) is left out
    assert profile.count[0].sum() == 5


def test_headline_speed_profile_leaves_out_arrived_particles(tmp_path) -> None:
    # Two 4 mm particles in the bin 0.5-0.6 m: one incoming at 20 m/s, one that arrived
    # before the snapshot and is carried towards the wall again at 4 m/s by the air, and
    # one incoming particle knocked backwards (v_x < 0) at 10 m/s in bin 0.3-0.4 m.
    pos = np.array([[0.55, 0, 0], [0.55, 0, 0], [0.35, 0, 0]])
    vel = np.array([[20.0, 0, 0], [4.0, 0, 0], [-10.0, 0, 0]])
    snap = read_snapshot(write_snapshot(tmp_path, 1, 0.4, pos, vel, 0.004))
    write_events(tmp_path / "events", [{"kind": "arrived", "idI": 2, "time": 0.3}])
    events = read_events(find_event_files(tmp_path / "events"), progress=False)
    profile = speed_profile([snap], CLASSES, first_flight(events, SCENE, 0.1), 0.1)
    assert profile.mean[0, 5] == pytest.approx(20.0) and profile.count[0, 5] == 1
    assert profile.mean[0, 3] == pytest.approx(10.0)
    assert np.nanmax(profile.mean[0]) == pytest.approx(20.0)  # the headline speed
    pooled = speed_profile([snap], CLASSES, FREE_JET, 0.1)  # v_x > 0: the rebounder counts
    assert pooled.mean[0, 5] == pytest.approx(12.0) and np.isnan(pooled.mean[0, 3])


def _jet_snapshot(tmp_path, step, t, n, speed):
    pos = np.column_stack([np.linspace(0.05, 1.0, n), np.zeros(n), np.zeros(n)])
    vel = np.tile([speed, 0.0, 0.0], (n, 1))
    return read_snapshot(write_snapshot(tmp_path, step, t, pos, vel, 0.006))


def test_time_to_steady_jet_is_when_count_and_speed_settle(tmp_path) -> None:
    times = np.round(np.arange(0.05, 0.9, 0.05), 10)
    snaps = [
        _jet_snapshot(tmp_path, i, t, 10 if t < 0.3 else 100, 20.0) for i, t in enumerate(times)
    ]
    assert time_to_steady_jet(snaps, FREE_JET).time == pytest.approx(0.3)


def test_filling_or_accelerating_jet_is_not_steady(tmp_path) -> None:
    times = np.arange(1, 11) * 0.02
    filling = [_jet_snapshot(tmp_path / "a", i, t, 20 * i + 20, 20.0) for i, t in enumerate(times)]
    # Slow growth (4 % per snapshot) stays inside the 10 % band over short tails: the
    # trend test must catch it.
    slow = [_jet_snapshot(tmp_path / "b", i, t, 100, 20.0 * 1.04**i) for i, t in enumerate(times)]
    assert time_to_steady_jet(filling, FREE_JET).time is None
    assert time_to_steady_jet(slow, FREE_JET).time is None


def test_centroid_line_of_a_parabolic_jet_gives_its_deflection(tmp_path) -> None:
    drop = 0.15  # y = -drop (x / L_w)^2
    rng = np.random.default_rng(5)
    x = rng.uniform(0.0, 1.1, 5000)
    pos = np.column_stack([x, -drop * (x / WALL) ** 2, rng.normal(0, 0.01, x.size)])
    vel = np.tile([20.0, -1.0, 0.0], (x.size, 1))
    snap = read_snapshot(write_snapshot(tmp_path, 1, 0.5, pos, vel, 0.010))
    line = jet_centroid([snap], FREE_JET, 0.05)
    # Bin means of a parabola sit k w^2 / 12 = 2e-5 m off it (k = drop / L_w^2, w = 0.05).
    assert line.deflection == pytest.approx(drop, abs=1e-4)
    assert line.count.sum() == x.size
