"""Momentum transfer between air and particles, through the whole coupled solver.

Today's bookkeeping (coupling.dat, test_coupling_packed_bed) compares the force deposited
on the air with its own smoothed integral, which cannot catch a wrong transfer: here the
momentum is counted on both sides independently. A slab of 223 spheres of 1 mm
(tests/cases/couplingMomentum) is launched at v0 = 30 m/s along x through still air in a
box periodic in every direction (cyclic patches, LIGGGHTS `boundary p p p`), no gravity,
no walls: nothing outside the two phases can take x momentum. Air momentum
sum(rho alpha U_x V) from the written fields, particle momentum sum(m v_x) from LIGGGHTS
dumps at the same times. Reference: the launched momentum P0 = N m v0 (closed form),
which their sum must keep while the particles lose most of their speed towards the
common velocity P0 / (M_particles + M_air) (the lower bound of their mean speed).

Tolerance 3e-4 of P0 at every write time. What can move the sum is the coupling's time
discretisation, not the solvers (p and U to 1e-8): the particles relax exactly
(exp(-K dt/m) per DEM step) while the air takes K (v - U_new) dt (backward Euler,
semi-implicit), a mismatch of about (dt/tau)/2 of each step's transfer, at most
0.5 * 2.9e-3 * 0.61 = 8.9e-4 of P0 over this run (dt/tau <= 2.9e-3 at the launch, tau
grows as the slip falls; the semi-implicit air term takes part of it back), and half a
DEM step of drag at the first step (2.9e-5). Measured +7.5e-5 at dt = 5e-4 s and
-1.6e-5 at dt = 2.5e-4 s; one CFD step of drag that only the air takes (the bug this
test found: LIGGGHTS's first set-up reset the particles' coupling data) is 2.9e-3.
Particles are never outside the air mesh (between its neighbour-list rebuilds LIGGGHTS
leaves a centre up to half the skin beyond a periodic boundary; the coupling maps it
back). The np 2 run (processorCyclic patches; all particles start on rank 1, which hung the
first locate while the mesh's tetrahedral decomposition was built lazily, collectively,
by the one rank that searched) keeps the same bound and the same momenta as the serial
run to 1e-5 (one particle is 4.5e-3).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from casesetup import load_parameters
from conftest import TEST_CASES, copy_case, run, set_parameters
from foamlib import FoamCase

from postprocessing.shooting.dumps import read_dump

TOLERANCE = 3e-4


def momentum_history(case: Path) -> dict[float, tuple[float, float]]:
    """Write time -> (air, particle) x momentum [kg m/s]."""
    params = load_parameters(case)
    rho = params.scalar("air/density")
    length, width = params.scalar("box/length"), params.scalar("box/width")
    nx, n = params.scalar("box/cellsAlong"), params.scalar("box/cellsAcross")
    cell_volume = (length / nx) * (width / n) ** 2
    dem_step = params.scalar("dem/timeStep")

    history = {}
    for time in FoamCase(case):
        t = time.time
        if t == 0:
            air = 0.0  # still air
        else:
            u_x = np.asarray(time["U"].internal_field)[:, 0]
            alpha = np.asarray(time["voidFraction"].internal_field)
            air = rho * float(np.sum(alpha * u_x)) * cell_volume
        dump = read_dump(case / "DEM" / f"particles_{round(t / dem_step)}.dump")
        history[t] = (air, float(np.sum(dump["mass"] * dump["vx"])))
    return history


def coupling_log(case: Path) -> np.ndarray:
    return np.loadtxt(case / "postProcessing" / "cfdDemCoupling" / "0" / "coupling.dat")


def launched_momentum(case: Path) -> tuple[float, float, float]:
    """P0 = N m v0, the particles' mass and the air's mass (closed form)."""
    params = load_parameters(case)
    d, rho_p = params.scalar("dem/diameter"), params.scalar("dem/density")
    mass = params.scalar("dem/nParticles") * rho_p * math.pi * d**3 / 6
    volume = params.scalar("box/length") * params.scalar("box/width") ** 2
    air = params.scalar("air/density") * volume
    return mass * params.scalar("dem/launchSpeed"), mass, air


def check_conservation(case: Path) -> dict[float, tuple[float, float]]:
    history = momentum_history(case)
    p0, _, _ = launched_momentum(case)
    assert history[0.0][1] == pytest.approx(p0, rel=1e-10)
    for t, (air, particles) in history.items():
        assert abs(air + particles - p0) / p0 < TOLERANCE, f"t = {t} s"
    outside = coupling_log(case)[:, 4]
    assert outside.max() == 0, "particles outside the air mesh (periodic boundary)"
    return history


@pytest.fixture(scope="module")
def serial(tmp_path_factory) -> Path:
    case = copy_case(TEST_CASES / "couplingMomentum", tmp_path_factory.mktemp("serial"))
    run(["./Allrun"], case)
    return case


def test_air_and_particles_keep_their_momentum(serial: Path) -> None:
    history = check_conservation(serial)
    p0, particle_mass, air_mass = launched_momentum(serial)
    params = load_parameters(serial)
    v0 = params.scalar("dem/launchSpeed")
    common = p0 / (particle_mass + air_mass)

    end = max(history)
    mean_speed = history[end][1] / particle_mass
    # Most of the speed is gone (measured 30 -> 11.7 m/s), never below the common one.
    assert common < mean_speed < 0.45 * v0
    assert history[end][0] > 0.55 * p0, "the air took the particles' momentum"


def test_np2_keeps_the_same_momentum(serial: Path, tmp_path: Path) -> None:
    case = copy_case(TEST_CASES / "couplingMomentum", tmp_path)
    # 0.1 s: the slab starts on rank 1 only (x > 0.1 m), crosses the periodic
    # boundary x = 0.2 m into rank 0 within 3 ms and the processor boundary x = 0.1 m
    # from ~5 ms on.
    set_parameters(case, {"cfdDem/endTime": 0.1})
    run(["./Allrun", "-parallel"], case)
    assert "2 by 1 by 1 MPI processor grid" in (case / "log.liggghts").read_text()
    run(["reconstructPar"], case)
    parallel = check_conservation(case)
    reference = momentum_history(serial)
    for t, (air, particles) in parallel.items():
        p0 = air + particles
        assert abs(air - reference[t][0]) / p0 < 1e-5, f"air, t = {t} s"
        assert abs(particles - reference[t][1]) / p0 < 1e-5, f"particles, t = {t} s"
