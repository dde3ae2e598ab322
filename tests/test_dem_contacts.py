"""The project's LIGGGHTS contact law against the closed-form theory of single impacts.

Each test runs a real LIGGGHTS impact (liggghts_inputs/contacts/in.sphere{Sphere,Wall}:
the same `gran model hertz tangential history rolling_friction epsd2` as the shotcrete
scene) and compares with theory:

- Hertz normal impact (Johnson 1985, section 11.4): peak force, largest overlap and
  contact duration, for the benchmark materials of Chung & Ooi (2011, Granular Matter
  13:643, tests 1 and 2) and for the shotcrete aggregate (SPEC section 3).
- Restitution: LIGGGHTS's Hertz damping, gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*) with
  beta = ln e / sqrt(ln^2 e + pi^2), gives a rebound speed ratio of exactly e in the
  time-continuous limit when the small attraction at the end of the contact is kept
  (no limitForce), as LIGGGHTS does by default.
- Oblique impact in the sliding regime (Maw, Barber & Fawcett 1976; Chung & Ooi test 4):
  Coulomb friction slides over the whole contact when tan(theta) > 7/2 mu (1 + e); then
  v_t' = v_t - mu (1 + e) v_n and omega' = 5 mu (1 + e) v_n / (2 R).

The step is chosen as a fixed number of steps per theoretical contact duration, and
each tolerance follows from the error that step leaves (given in each test).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from casesetup import contact_theory as ct
from casesetup.surfaces import square
from conftest import ROOT, run

INPUTS = ROOT / "liggghts_inputs" / "contacts"

# Chung & Ooi (2011) Table 1 (tests 1, 2, 4). Their "rigid" plane is a wall 1000 times
# stiffer than the sphere; theory uses the effective modulus of the pair, so the wall's
# small compliance is accounted for, not neglected.
GLASS = {"youngsModulus": 4.8e10, "poissonsRatio": 0.20, "density": 2800.0}
LIMESTONE = {"youngsModulus": 2.0e10, "poissonsRatio": 0.25, "density": 2500.0}
MAGNESIUM_ALLOY = {"youngsModulus": 4.0e10, "poissonsRatio": 0.35, "density": 1800.0}
# Chung & Ooi Table 1 gives nu = 0.30 for the aluminium alloy (an earlier version of this
# file had 0.33, the handbook value of pure aluminium).
ALUMINIUM_ALLOY = {"youngsModulus": 7.0e10, "poissonsRatio": 0.30, "density": 2699.0}
ALUMINA = {"youngsModulus": 3.8e11, "poissonsRatio": 0.23, "density": 4000.0}
# The shotcrete aggregate and steel (SPEC section 3; E = 2 G (1 + nu)).
AGGREGATE = {"youngsModulus": 5.2e7, "poissonsRatio": 0.3, "density": 2100.0}
STEEL = {"wallYoungsModulus": 2.16e9, "wallPoissonsRatio": 0.35}


def rigid_wall(material: dict[str, float]) -> dict[str, float]:
    return {
        "wallYoungsModulus": 1000 * material["youngsModulus"],
        "wallPoissonsRatio": material["poissonsRatio"],
    }


def liggghts(tmp_path: Path, script: str, **variables: float | str | Path) -> np.ndarray:
    """Run one impact input; return its per-step history (one row per step)."""
    out = tmp_path / f"history_{len(list(tmp_path.glob('history_*')))}.txt"
    cmd = ["liggghts", "-in", str(INPUTS / script), "-log", "none", "-echo", "none"]
    for name, value in {**variables, "outFile": out}.items():
        cmd += ["-var", name, str(value)]
    run(cmd, tmp_path)
    return np.loadtxt(out, comments="#", ndmin=2)


def sphere_sphere(
    tmp_path: Path,
    material: dict,
    radius: float,
    speed: float,
    restitution: float,
    steps_per_contact: int,
    phase: float = 0.0,
) -> np.ndarray:
    """Two equal spheres approaching at relative speed ``speed``."""
    e_eff = ct.effective_modulus(
        material["youngsModulus"],
        material["poissonsRatio"],
        material["youngsModulus"],
        material["poissonsRatio"],
    )
    mass = ct.sphere_mass(2 * radius, material["density"])
    t_c = ct.hertz_contact_time(mass / 2, radius / 2, e_eff, speed)
    dt = t_c / steps_per_contact
    return liggghts(
        tmp_path,
        "in.sphereSphere",
        **material,
        radius=radius,
        speed=speed,
        restitution=restitution,
        timeStep=dt,
        nSteps=int(2.5 * steps_per_contact),
        phase=phase,
    )


def sphere_wall(
    tmp_path: Path,
    material: dict,
    wall: dict,
    radius: float,
    normal_speed: float,
    restitution: float,
    steps_per_contact: int,
    tangential_speed: float = 0.0,
    friction: float = 0.5,
    rolling_friction: float = 0.0,
    phase: float = 0.0,
) -> np.ndarray:
    """A sphere hitting a plane STL wall."""
    e_eff = ct.effective_modulus(
        material["youngsModulus"],
        material["poissonsRatio"],
        wall["wallYoungsModulus"],
        wall["wallPoissonsRatio"],
    )
    mass = ct.sphere_mass(2 * radius, material["density"])
    t_c = ct.hertz_contact_time(mass, radius, e_eff, normal_speed)
    dt = t_c / steps_per_contact
    n_steps = int(2.5 * steps_per_contact)
    wall_file = tmp_path / "wall.stl"
    square(wall_file, "x", 0.0, 4 * radius + abs(tangential_speed) * dt * n_steps)
    return liggghts(
        tmp_path,
        "in.sphereWall",
        **material,
        **wall,
        radius=radius,
        normalSpeed=normal_speed,
        tangentialSpeed=tangential_speed,
        restitution=restitution,
        friction=friction,
        rollingFriction=rolling_friction,
        timeStep=dt,
        nSteps=n_steps,
        phase=phase,
        wallFile=wall_file,
    )


def contact_duration(history: np.ndarray) -> float:
    """Time between the overlap's zero crossings, each located by linear interpolation."""
    t, overlap = history[:, 0], history[:, 1]
    inside = np.flatnonzero(overlap > 0)
    first, last = inside[0], inside[-1]
    assert first > 0 and last < len(t) - 1, "the contact must start and end inside the run"

    def crossing(i: int, j: int) -> float:
        return t[i] + (t[j] - t[i]) * overlap[i] / (overlap[i] - overlap[j])

    return crossing(last, last + 1) - crossing(first - 1, first)


HERTZ_CASES = {
    # name: (material, radius [m], relative normal speed [m/s])
    "glass (Chung-Ooi test 1)": (GLASS, 0.010, 20.0),
    "limestone (Chung-Ooi test 1)": (LIMESTONE, 0.010, 20.0),
    "4 mm aggregate at 25 m/s": (AGGREGATE, 0.002, 25.0),
}


def assert_hertz(h: np.ndarray, m_eff: float, r_eff: float, e_eff: float, speed: float) -> None:
    """Peak force, maximum overlap and duration of the elastic contact history ``h``
    within 0.1 % of Hertz's closed forms for m*, R*, E* and the impact speed."""
    expected = {
        "peak force": ct.hertz_peak_force(m_eff, r_eff, e_eff, speed),
        "max overlap": ct.hertz_max_overlap(m_eff, r_eff, e_eff, speed),
        "duration": ct.hertz_contact_time(m_eff, r_eff, e_eff, speed),
    }
    measured = {
        "peak force": h[:, 2].max(),
        "max overlap": h[:, 1].max(),
        "duration": contact_duration(h),
    }
    for name, value in measured.items():
        assert value == pytest.approx(expected[name], rel=1e-3), name


@pytest.mark.parametrize("case", HERTZ_CASES)
def test_hertz_sphere_sphere(tmp_path: Path, case: str) -> None:
    """Elastic head-on impact of equal spheres: F_max, delta_max, t_c vs Hertz.

    200 steps per contact: velocity Verlet's error is O((pi/N)^2) ~ 2.5e-4 in overlap and
    force, the sampled peak misses the true one by at most (pi/N)^2/8 ~ 3e-5, and the
    interpolated zero crossings are exact to O(dt^2) (measured: 2e-5 on all three).
    0.1 % is above these and far below what a wrong effective radius, mass or modulus
    would give (> 4 %).
    """
    material, radius, speed = HERTZ_CASES[case]
    h = sphere_sphere(tmp_path, material, radius, speed, restitution=1.0, steps_per_contact=200)
    m_eff = ct.sphere_mass(2 * radius, material["density"]) / 2
    e_eff = material["youngsModulus"] / (2 * (1 - material["poissonsRatio"] ** 2))
    r_eff = radius / 2
    assert_hertz(h, m_eff, r_eff, e_eff, speed)


WALL_CASES = {
    # name: (material, wall, radius [m], normal speed [m/s])
    "aluminium alloy (Chung-Ooi test 2)": (ALUMINIUM_ALLOY, rigid_wall(ALUMINIUM_ALLOY), 0.10, 0.2),
    "magnesium alloy (Chung-Ooi test 2)": (MAGNESIUM_ALLOY, rigid_wall(MAGNESIUM_ALLOY), 0.10, 0.2),
    "4 mm aggregate on steel at 25 m/s": (AGGREGATE, STEEL, 0.002, 25.0),
}


@pytest.mark.parametrize("case", WALL_CASES)
def test_hertz_sphere_wall(tmp_path: Path, case: str) -> None:
    """Elastic normal impact on a plane STL wall: F_max, delta_max, t_c vs Hertz.

    Against a wall R* = R and m* = m. Tolerance as for sphere-sphere (200 steps per
    contact, 0.1 %).
    """
    material, wall, radius, speed = WALL_CASES[case]
    h = sphere_wall(tmp_path, material, wall, radius, speed, restitution=1.0, steps_per_contact=200)
    m_eff = ct.sphere_mass(2 * radius, material["density"])
    e_eff = ct.effective_modulus(
        material["youngsModulus"],
        material["poissonsRatio"],
        wall["wallYoungsModulus"],
        wall["wallPoissonsRatio"],
    )
    assert_hertz(h, m_eff, radius, e_eff, speed)


RESTITUTION = (0.1, 0.35, 0.6, 0.9)


@pytest.mark.parametrize("target", ["sphere", "wall"])
def test_restitution(tmp_path: Path, target: str) -> None:
    """Rebound speed ratio vs the input coefficient, aggregate on aggregate and on steel.

    The damping force jumps at contact onset, so the rebound error is first order in the
    step, and largest at low e: measured over six onset phases at N = 1000 steps per
    contact, at most 0.26 % at e = 0.1 and 0.05 % at e = 0.35 (docs/dem_verification.md).
    Two phases are run here; 0.5 % (0.0018 at e = 0.35) is twice the worst measured
    error and far below the differences between the papers' materials.
    """
    for e in RESTITUTION:
        for phase in (0.0, 0.5):
            if target == "sphere":
                h = sphere_sphere(tmp_path, AGGREGATE, 0.002, 10.0, e, 1000, phase=phase)
                ratio = (h[-1, 4] - h[-1, 3]) / 10.0
            else:
                h = sphere_wall(tmp_path, AGGREGATE, STEEL, 0.002, 10.0, e, 1000, phase=phase)
                ratio = -h[-1, 3] / 10.0
            assert h[-1, 2] == 0.0, "the contact must be over"
            assert ratio == pytest.approx(e, rel=5e-3), f"e = {e}, phase {phase}"


OBLIQUE_ANGLES = (45.0, 60.0, 75.0)  # degrees from the wall normal


@pytest.mark.parametrize("angle", OBLIQUE_ANGLES)
def test_oblique_sliding(tmp_path: Path, angle: float) -> None:
    """Chung-Ooi test 4: alumina sphere, R 2.5 mm, 3.9 m/s, mu 0.092, e 0.98, rigid plane.

    Gross sliding needs tan(theta) > 7/2 mu (1 + e) = 0.638 (theta > 32.5 deg); the
    angles tested are well above. Rigid-body Coulomb theory then gives the tangential
    rebound and the spin, up to the short stick phase at onset while the Mindlin spring
    loads, and the attraction at the end of the damped contact (|F_n| enters the Coulomb
    limit: +0.03 % of the impulse at e = 0.98). Measured: tangential rebound within
    2e-5 of v_t, spin within 0.09 % (45 deg) and 0.04 % (75 deg). Tolerance: 0.2 % of
    v_t and 0.5 % of the spin, while a friction law off by a tenth, or a wrong lever arm,
    is off by 10 % or more. Rolling friction is off: it is not part of the theory.
    """
    speed, radius, mu, e = 3.9, 0.0025, 0.092, 0.98
    vn, vt = speed * math.cos(math.radians(angle)), speed * math.sin(math.radians(angle))
    assert math.tan(math.radians(angle)) > 3.5 * mu * (1 + e)
    h = sphere_wall(
        tmp_path,
        ALUMINA,
        rigid_wall(ALUMINA),
        radius,
        vn,
        e,
        300,
        tangential_speed=vt,
        friction=mu,
        rolling_friction=0.0,
    )
    assert h[-1, 2] == 0.0, "the contact must be over"
    # Normal rebound from the restitution model (first-order step error, 300 steps).
    assert -h[-1, 3] / vn == pytest.approx(e, rel=3e-3)
    vt_theory = vt - mu * (1 + e) * vn
    spin_theory = 5 * mu * (1 + e) * vn / (2 * radius)
    # The sphere moves along +y on a wall normal to +x: the friction spins it about -z.
    assert h[-1, 4] == pytest.approx(vt_theory, abs=2e-3 * vt)
    assert -h[-1, 5] == pytest.approx(spin_theory, rel=5e-3)


def test_oblique_sliding_damped(tmp_path: Path) -> None:
    """The shotcrete aggregate grazing steel (85 deg, e 0.35, mu 1.0) obeys Coulomb.

    tan(85 deg) = 11.4 > 7/2 mu (1 + e) = 4.7: sliding throughout, so the friction
    impulse is mu times the impulse of the compressive normal force,
    mu sum(max(F_n, 0)) dt, taken from the run itself (the damped contact ends with a
    small attraction, which carries no friction in the project's law). 1000 steps per
    contact; tolerance 3 %, for the stick phase at onset (Chung-Ooi cases: < 0.1 %).
    """
    speed, radius, mu, e, angle = 10.0, 0.002, 1.0, 0.35, 85.0
    vn, vt = speed * math.cos(math.radians(angle)), speed * math.sin(math.radians(angle))
    h = sphere_wall(
        tmp_path,
        AGGREGATE,
        STEEL,
        radius,
        vn,
        e,
        1000,
        tangential_speed=vt,
        friction=mu,
        rolling_friction=0.0,
    )
    mass = ct.sphere_mass(2 * radius, AGGREGATE["density"])
    dt = h[1, 0] - h[0, 0]
    coulomb = mu * np.clip(h[:, 2], 0.0, None).sum() * dt / mass  # per unit mass
    assert vt - h[-1, 4] == pytest.approx(coulomb, rel=0.03)


def test_rolling_resistance_deceleration(tmp_path: Path) -> None:
    """A sphere rolling on a steel floor under gravity slows at the closed-form rate of
    the rolling-resistance torque (epsd2, at its limit mu_r R F_n with F_n = m g):
    m a = -F_t, I alpha = F_t R - mu_r R m g, a = alpha R, I = 2/5 m R^2
    => a = -5/7 mu_r g (1.051 m/s^2 for mu_r = 0.15, SPEC section 3), for every size.

    The torque spring (k_r = k_t R^2) winds up to the limit within microseconds and the
    contact rolls without slip (the friction needed, 2/7 mu_r m g, is far below mu m g);
    the deceleration is fitted over 0.05-0.2 s (the contact's own period under m g is
    ~10 ms, 2000 steps of 5 us). Tolerance 1 %: a rolling law off by its
    effective radius or by the 2/7 of the rotational inertia is off by 40 % or more.
    """
    from test_dem_events import plane
    from test_dem_paste import DENSITY, DIAMETERS, run_on_walls, write_materials

    mu_r, g, v0 = 0.15, 9.81, 1.0
    n_types = write_materials(tmp_path / "materials.lmp", [0.0], rollingFriction=mu_r)
    e_star = ct.effective_modulus(AGGREGATE["youngsModulus"], 0.3, STEEL["wallYoungsModulus"], 0.35)
    particles = []
    for k, d in enumerate(DIAMETERS):
        r = d / 2
        weight = ct.sphere_mass(d, DENSITY) * g
        overlap = (3 * weight / (4 * e_star * math.sqrt(r))) ** (2 / 3)  # Hertz under m g
        particles += [
            f"create_atoms 1 single -0.25 {r - overlap!r} {-0.037 + 0.02 * k!r} units box",
            f"set atom {k + 1} diameter {d!r} density {DENSITY!r} vx {v0!r} omegaz {-v0 / r!r}",
        ]
    floor = plane([-0.3, 0.0, -0.06], [0, 0, 0.12], [0.33, 0, 0], 2, 2)  # y = 0, normal +y
    box = (-0.3, 0.03, -0.01, 0.02, -0.06, 0.06)
    state = run_on_walls(tmp_path, n_types, particles, [floor], "off", 0.2, 5e-6, box)
    t, vx = state["time"], state["vx"]
    late = t >= 0.05
    for k, d in enumerate(DIAMETERS):
        slope = np.polyfit(t[late], vx[late, k], 1)[0]
        assert -slope == pytest.approx(5 / 7 * mu_r * g, rel=0.01), f"{d * 1e3:g} mm"
