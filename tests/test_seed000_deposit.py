"""Rebound, deposit, build-up thickness, porosity and falling blocks of the shooting scene
on synthetic output steps with known answers (postprocessing.shooting).

Wall balls have ids 1-4 (target_balls = 4), the target surface is x = L = 1.0.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from postprocessing.errors import CorruptInputError
from postprocessing.shooting.deposit import (
    aggregate_fraction,
    deposit_state,
    falling_blocks,
    porosity,
    thickness,
)
from postprocessing.shooting.dumps import read_dump
from postprocessing.shooting.outcome import NEVER, Outcome, deposit_ids, particle_outcome
from postprocessing.shooting.outputs import Frame

L = 1.0
WALL = 4
R = 0.004


def frame(
    time: float,
    particles: dict[int, tuple[int, float, float, float]],
    bonds,
    velocity: dict[int, tuple[float, float, float]] | None = None,
) -> Frame:
    """particles: id -> (type, x, y, z), radius R, mass 1 g (aggregate 2 g); at rest
    unless ``velocity`` gives id -> (vx, vy, vz)."""
    ids = np.array(sorted(particles), dtype=np.int64)
    rows = np.array([particles[i] for i in ids], dtype=float).reshape(-1, 4)
    types = rows[:, 0].astype(np.int64)
    return Frame(
        time=time,
        ids=ids,
        types=types,
        mass=np.where(types == 2, 2e-3, 1e-3),
        radius=np.full(len(ids), R),
        position=rows[:, 1:],
        velocity=np.array([(velocity or {}).get(int(i), (0.0, 0.0, 0.0)) for i in ids]).reshape(
            -1, 3
        ),
        bonds=np.array(bonds, dtype=np.int64).reshape(-1, 2),
    )


def column(first_id: int, y: float, n: int, kind: int = 1) -> dict[int, tuple]:
    """n balls stacked along -x from the surface at (y, 0)."""
    return {first_id + k: (kind, L - R - 2 * R * k, y, 0.0) for k in range(n)}


def chain(wall: int, first_id: int, n: int) -> list[tuple[int, int]]:
    return [(wall, first_id)] + [(first_id + k, first_id + k + 1) for k in range(n - 1)]


def test_deposit_is_what_bonds_join_to_the_wall() -> None:
    particles = {**column(10, 0.0, 3), **column(20, 0.02, 2)}
    # column 10 bonded to wall ball 1; column 20 bonded to itself only
    f = frame(0.0, particles, [*chain(1, 10, 3), (20, 21)])
    assert sorted(deposit_ids(f, WALL)) == [10, 11, 12]


def test_build_up_thickness() -> None:
    # 5 balls stacked at the centre, 2 at 3 cm (outside a 1 cm radius), all bonded
    particles = {**column(10, 0.0, 5), **column(20, 0.03, 2)}
    f = frame(0.0, particles, [*chain(1, 10, 5), *chain(2, 20, 2)])
    state = deposit_state(f, WALL)
    # front of the 5th ball: L - (x - R) = 10 R
    assert thickness(state, L, 0.01, np.array([0.0, 0.0])) == pytest.approx(10 * R, rel=1e-12)
    assert thickness(state, L, 0.01, np.array([0.03, 0.0])) == pytest.approx(4 * R, rel=1e-12)
    assert thickness(state, L, 0.005, np.array([0.015, 0.0])) == 0.0


def test_composition() -> None:
    particles = {**column(10, 0.0, 3, kind=1), **column(20, 0.02, 1, kind=2)}
    state = deposit_state(frame(0.0, particles, [*chain(1, 10, 3), (2, 20)]), WALL)
    assert aggregate_fraction(state) == pytest.approx(2e-3 / 5e-3, rel=1e-12)


def test_porosity_of_a_simple_cubic_packing() -> None:
    # touching balls on a cubic lattice: solid fraction pi / 6 exactly (the region holds
    # ~2e4 cells, so its cut through cells changes the fraction by far less than the
    # sampling error sqrt(n (1 - n) / 2e5) = 0.0011)
    a = 0.001
    g = np.arange(-0.025, 0.0251, a)
    x = np.arange(L - a / 2, L - 0.012, -a)
    xx, yy, zz = np.meshgrid(x, g, g, indexing="ij")
    n = xx.size
    state = Frame(
        0.0,
        np.arange(n),
        np.ones(n, dtype=np.int64),
        np.ones(n),
        np.full(n, a / 2),
        np.column_stack([xx.ravel(), yy.ravel(), zz.ravel()]),
        np.zeros((n, 3)),
        np.empty((0, 2), dtype=np.int64),
    )
    value = porosity(state, L, 0.02, np.array([0.0, 0.0]), 0.01)
    assert value == pytest.approx(1 - math.pi / 6, abs=0.004)  # 3.5 standard errors


def test_falling_block_detection() -> None:
    block = column(10, 0.0, 6)  # 6 bonded balls on wall ball 1
    single = column(30, 0.03, 1)  # one ball on wall ball 2
    held = column(40, -0.03, 3)  # stays
    knocked = column(50, 0.06, 5)  # 5 bonded balls on wall ball 4, hit off at 2 m/s
    everything = {**block, **single, **held, **knocked}
    bonds = [*chain(1, 10, 6), *chain(2, 30, 1), *chain(3, 40, 3), *chain(4, 50, 5)]
    off = ((1, 10), (2, 30), (4, 50))
    falling = {p: (0.0, -0.005, 0.0) for p in block}  # 1 ms of free fall from rest
    falling.update({p: (-2.0, 0.5, 0.0) for p in knocked})
    frames = [
        frame(0.00, everything, bonds),
        frame(0.01, everything, bonds),
        # at 0.02 s the bonds to the wall of the block, the single ball and the group break
        frame(0.02, everything, [b for b in bonds if b not in off], falling),
        frame(0.03, held, chain(3, 40, 3)),
    ]
    masses = {pid: 1e-3 for pid in everything}
    groups, detached = falling_blocks(frames, WALL, 5, masses, rest_speed=0.1)
    assert len(groups) == 2
    by_id = {min(g.ids): g for g in groups}
    weight, hit = by_id[10], by_id[50]
    assert weight.under_weight and not hit.under_weight
    assert weight.time == 0.02 and weight.particles == 6
    assert weight.mass == pytest.approx(6e-3)
    assert weight.speed == pytest.approx(0.005)
    assert sorted(weight.ids) == list(range(10, 16))
    assert hit.speed == pytest.approx(math.hypot(2.0, 0.5)) and hit.particles == 5
    assert detached == pytest.approx(1e-3)
    # under a threshold of 7 particles neither group counts: all is detached mass
    groups, detached = falling_blocks(frames, WALL, 7, masses, rest_speed=0.1)
    assert groups == [] and detached == pytest.approx(12e-3)


def test_rebound_fell_and_undecided() -> None:
    class Run:  # the two attributes particle_outcome reads
        target_balls = WALL

        def __init__(self, frames: list[Frame]) -> None:
            self.frames = frames

    stuck = column(10, 0.0, 1)  # arrives at step 0, bonded from step 1 on
    bouncer = {20: (2, L - 0.05, 0.02, 0.0)}  # aggregate: in the zone at 0-1, gone at 2
    faller = column(30, -0.02, 1)  # deposited at 1, gone at 3
    loose = {40: (1, L - 0.02, 0.04, 0.0)}  # in the zone, never bonded
    frames = [
        frame(0.0, {**stuck, **bouncer, **faller, **loose}, []),
        frame(0.1, {**stuck, **bouncer, **faller, **loose}, [(1, 10), (2, 30)]),
        frame(0.2, {**stuck, **faller, **loose}, [(1, 10), (2, 30)]),
        frame(0.3, {**stuck, **loose}, [(1, 10)]),
        frame(0.4, {**stuck, **bouncer, **loose}, [(1, 10)]),  # the bouncer comes back
    ]
    result: Outcome = particle_outcome(Run(frames))
    index = {int(p): k for k, p in enumerate(result.ids)}
    assert result.rebounded[index[20]] == 2
    assert result.rebounded[index[10]] == NEVER and result.deposited[index[10]] == 1
    assert result.fell[index[30]] == 3 and result.rebounded[index[30]] == NEVER
    assert result.rebounded[index[40]] == NEVER and not result.in_deposit_final[index[40]]
    final = result.final()
    # arrived 1 + 2 + 1 + 1 g; rebounded the aggregate bouncer (2 g), once
    assert final["arrived"] == pytest.approx(5e-3)
    assert final["rebounded"] == pytest.approx(2e-3)
    assert final["reboundRatio"] == pytest.approx(0.4)
    assert final["fell"] == pytest.approx(1e-3)
    assert final["deposited"] == pytest.approx(1e-3)
    assert final["undecided"] == pytest.approx(1e-3)
    # independent trials: sqrt(sum m^2 R (1 - R)) / sum m
    assert final["reboundRatioError"] == pytest.approx(math.sqrt(7e-6 * 0.24) / 5e-3)
    assert result.final("aggregate")["reboundRatio"] == 1.0
    assert result.final("mortar")["reboundRatio"] == 0.0
    ratio = result.rebound_ratio()
    assert ratio[1] == 0.0 and ratio[2] == pytest.approx(0.4)
    by_arrival = result.ratio_by_arrival(np.array([0.0, 0.05, 1.0]))
    assert by_arrival[0] == pytest.approx(0.4) and np.isnan(by_arrival[1])


def test_dump_reader_refuses_a_cut_file(tmp_path: Path) -> None:
    text = (
        "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n"
        "0 1\n0 1\n0 1\nITEM: ATOMS id type x\n1 1 0.5\n2 2 0.25\n"
    )
    good = tmp_path / "zone_100.dump"
    good.write_text(text)
    dump = read_dump(good)
    assert dump.step == 100 and dump["x"].tolist() == [0.5, 0.25]
    cut = tmp_path / "zone_200.dump"
    cut.write_text(text.rsplit("\n", 2)[0] + "\n")
    with pytest.raises(CorruptInputError, match="header says 2 rows"):
        read_dump(cut)
