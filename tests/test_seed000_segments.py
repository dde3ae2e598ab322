"""Shooting segments and the pressure-to-velocity rule of seed 000's scene.

- Velocity: v = 25 m/s + 40 m/s per MPa (p - 0.35 MPa) (SPEC section 4's assumed fit):
  21 / 25 / 29 m/s at 0.25 / 0.35 / 0.45 MPa; a pressure giving v <= 0 is refused.
- Segments (casesetup.shooting.particles): the cumulative mass of each kind follows its
  share of Q rho_c to half a particle, so n segments carry Q rho_c n dt_s to within
  (m_max,mortar + m_max,aggregate) / 2, i.e. 0.48 % over the quick level's 25 segments
  and 1.2 % over 10 (bound; the test asserts the bound and 1 % measured over 10 and
  more); the aggregate's mass share is G / (C + W + S + G) to the same accuracy; no two
  balls of a segment overlap, every ball is inside the nozzle volume, every speed is v
  and every direction within the spread half-angle.
- In LIGGGHTS (a short scene, wall at 0.3 m): each segment is read once the previous one
  has left the nozzle volume (no particle in it at any insertion, DEM/post/shooting/
  segments.dat), the mass in the domain is the segments' mass until the first particle
  reaches the wall, and its rate over 10 segments is Q rho_c within 1 %; the report's
  shooting section of that run accounts for the inserted and the arrived mass.
"""

from __future__ import annotations

import json
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from casesetup import load_parameters, set_parameters
from casesetup.errors import ParameterError
from casesetup.shooting.mix import mix_from_parameters
from casesetup.shooting.particles import SegmentGenerator
from casesetup.shooting.plan import shooting_plan, shooting_velocity
from conftest import CASES, copy_case, run

CASE = CASES / "mortarAggregateShooting"
GENERATED = ("DEM/post", "DEM/shooting", "DEM/capture", "DEM/contactTables.lmp", "sweeps")


def fresh_case(tmp_path: Path) -> Path:
    """A copy of the case without anything a local run may have left in it."""
    case = copy_case(CASE, tmp_path)
    for generated in GENERATED:
        path = case / generated
        if path.is_dir():
            shutil.rmtree(path)
        path.unlink(missing_ok=True)
    return case


@pytest.mark.parametrize(("pressure", "velocity"), [(0.25e6, 21.0), (0.35e6, 25.0), (0.45e6, 29.0)])
def test_velocity_from_pressure(tmp_path: Path, pressure: float, velocity: float) -> None:
    case = fresh_case(tmp_path)
    set_parameters(case, {"shooting/pressure": pressure})
    assert shooting_velocity(load_parameters(case)) == pytest.approx(velocity, rel=1e-12)


def test_bad_pressure_or_fit_is_refused(tmp_path: Path) -> None:
    case = fresh_case(tmp_path)
    set_parameters(case, {"shooting/pressure": 0.0})
    with pytest.raises(ParameterError, match="shooting/pressure = 0 must be > 0"):
        shooting_velocity(load_parameters(case))
    # a fit that gives no positive speed at the pressure: named with the limit
    set_parameters(case, {"shooting/pressure": 0.1e6, "shooting/velocityFit/slope": 2e-4})
    with pytest.raises(ParameterError, match="gives a velocity -25 m/s"):
        shooting_velocity(load_parameters(case))


def test_segments_mass_rate_and_placement() -> None:
    params = load_parameters(CASE)
    plan = shooting_plan(params)
    mix = mix_from_parameters(params)
    generator = SegmentGenerator(plan, mix, seed=12345)
    mass = {"mortar": 0.0, "aggregate": 0.0}
    previous_exit = None
    half_max = sum(0.5 * max(mix.grading(k).masses()) for k in mass)
    for n in range(1, plan.segments + 1):
        balls = generator.next()
        p = np.array(balls.position)
        v = np.array(balls.velocity)
        r = np.array(balls.diameter) / 2
        for kind, d, rho in zip(balls.kind, balls.diameter, balls.density, strict=True):
            mass[kind] += rho * math.pi / 6 * d**3
        expected = plan.mass_rate * plan.segment_period * n
        total = sum(mass.values())
        assert abs(total - expected) <= half_max * (1 + 1e-9)
        if n >= 10:
            assert total == pytest.approx(expected, rel=0.01)
        assert mass["aggregate"] / total == pytest.approx(
            mix.aggregate_mass_fraction, abs=half_max / total
        )
        # inside the nozzle volume, no overlaps within the segment
        assert (p[:, 0] - r >= -plan.segment_length - 1e-12).all() and (p[:, 0] + r <= 1e-12).all()
        assert (np.hypot(p[:, 1], p[:, 2]) + r <= plan.nozzle_radius + 1e-12).all()
        gap = np.linalg.norm(p[:, None] - p[None], axis=2) - (r[:, None] + r[None])
        assert (gap[~np.eye(len(r), dtype=bool)] >= -1e-12).all()
        speed = np.linalg.norm(v, axis=1)
        assert speed == pytest.approx(plan.velocity, rel=1e-12)
        assert (v[:, 0] / speed >= math.cos(plan.spread) - 1e-12).all()
        # the previous segment has left the nozzle (x >= 0) when this one is generated
        if previous_exit is not None:
            assert previous_exit.min() >= -1e-12
        previous_exit = p[:, 0] - r + v[:, 0] * plan.segment_period
    assert sum(mass.values()) == pytest.approx(
        plan.mass_rate * plan.segment_period * plan.segments, rel=0.005
    )


def test_segments_in_liggghts(tmp_path: Path) -> None:
    case = fresh_case(tmp_path)
    set_parameters(
        case,
        {
            "shooting/distance": 0.3,
            "run/levels/quick/shootingTime": 0.04,
            "run/levels/quick/settleTime": 0.0,
        },
    )
    run(["python", "-m", "casesetup", "dem-variables", "."], case)
    run(["python", "-m", "casesetup.shooting", "prepare", "."], case)
    inputs = Path(__file__).resolve().parents[1] / "liggghts_inputs" / "mortarAggregate"
    run(
        [
            "liggghts",
            "-in",
            str(inputs / "in.shooting"),
            "-log",
            "log.liggghts",
            "-screen",
            "none",
            "-var",
            "caseDir",
            str(case),
        ],
        case,
    )
    manifest = json.loads((case / "DEM/shooting/segments.json").read_text())
    segments = manifest["segments"]
    assert len(segments) == 10
    post = case / "DEM/post/shooting"
    inserted = np.loadtxt(post / "segments.dat", comments="#", ndmin=2)
    assert inserted[:, 1].tolist() == [s["step"] for s in segments]
    assert (inserted[:, 2] == 0).all()  # nothing left in the nozzle volume
    balance = np.loadtxt(post / "massBalance.dat", comments="#", ndmin=2)
    params = load_parameters(case)
    dt = params.scalar("dem/timeStep")
    plan = shooting_plan(params)
    first_arrival = (0.3 - 2 * plan.target_ball_diameter) / plan.velocity
    steps = np.array([s["step"] for s in segments])
    cumulative = np.cumsum([sum(s["mass"].values()) for s in segments])
    particles = np.cumsum([s["particles"] for s in segments])
    for t, mass, count in balance:
        if t >= first_arrival:
            break
        k = np.searchsorted(steps, round(t / dt), side="right")
        assert count == particles[k - 1]
        assert mass == pytest.approx(cumulative[k - 1], rel=1e-6)  # dump precision
    rate = cumulative[-1] / (10 * plan.segment_period)
    assert rate == pytest.approx(plan.mass_rate, rel=0.01)

    # the report reads the run: its shooting section accounts for every gram
    run(["python", "-m", "postprocessing", "report", "."], case)
    metrics = json.loads((case / "report" / "metrics.json").read_text())
    assert "shooting" in metrics["sections"]
    shot = metrics["shooting"]
    assert sum(shot["insertedMass"].values()) == pytest.approx(cumulative[-1], rel=1e-12)
    assert shot["massLeft"] == pytest.approx(cumulative[-1] - balance[-1, 1], abs=1e-9)
    final = shot["final"]["total"]
    assert 0 < final["arrived"] <= cumulative[-1] * (1 + 1e-5)  # dumps: 6 digits
    parts = final["rebounded"] + final["deposited"] + final["fell"] + final["undecided"]
    assert parts == pytest.approx(final["arrived"], rel=1e-9)
    assert 0.0 <= shot["reboundRatio"]["total"] <= 1.0


def test_prepare_refuses_an_unsafe_step(tmp_path: Path) -> None:
    case = fresh_case(tmp_path)
    set_parameters(case, {"dem/timeStep": 5e-6})
    proc = subprocess.run(
        ["python", "-m", "casesetup.shooting", "prepare", "."],
        cwd=case,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 3
    assert "dem/timeStep" in proc.stderr
    assert not (case / "DEM/shooting").exists()
