"""The paste contact (cohesion model paste, SPEC section 4) against its closed forms.

Single normal impacts of the five aggregate sizes (SPEC section 3) on the steel wall and
on a resting deposited particle (held fixed: the deposit behind it is much heavier), all
in one LIGGGHTS run (liggghts_inputs/contacts/in.pasteImpacts, lanes far apart):

- capture: the law's sticking speed (casesetup.contact_theory.paste_sticking_speed: the
  film's approach and exit in closed form around the plain contact's restitution) is
  bracketed within 5 %: every particle at 0.95 of it stays, every one at 1.05 leaves;
- no energy from the paste: every rebound is no faster than the same impact with
  cohesion off, and the seed 001 bond (cohesion bond, tension-only and damped) does not
  return more than the plain contact either.

A deposit on a vertical wall (in.pasteDeposit): a particle resting on the wall presses on
it with the adhesion F_a, so it holds under gravity while m g <= mu_r F_a (the rolling
resistance mu_r R F_n of epsd2 binds before friction mu F_n, mu_r < mu) and rolls down
when above; under a ceiling it comes off when m g > F_a.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from casesetup import contact_theory as ct
from casesetup.surfaces import square
from conftest import ROOT, run

INPUTS = ROOT / "liggghts_inputs" / "contacts"
DIAMETERS = (0.004, 0.006, 0.008, 0.010, 0.012)  # SPEC section 3
DENSITY = 2100.0
RESTITUTION = 0.35
# The paste of cases/shotcrete (caseParameters paste section); the yield stress is a
# round value of the calibrated order (docs/dem_verification.md section 4).
PASTE = {
    "pasteViscosity": 2.0,
    "pasteYieldStress": 500.0,
    "pasteRoughness": 1.5e-4,
    "pasteFilmRange": 2.5e-4,
    "coatThickness": 1.5e-3,
}
# 1e-7 s: a particle crosses the film range in at least 125 steps at 20 m/s, so the
# film's impulse (counted in whole steps) is within 1 % of c h_f; the fastest Hertz
# contact (4 mm on steel, 20 m/s) lasts ~950 steps, restitution error < 0.1 %.
DT = 1.0e-7
LANE = 0.05  # lane spacing [m], far beyond any contact range
TARGET_X = -0.06  # centre of the deposited particles [m]; the wall is x = 0


@dataclass(frozen=True)
class Impact:
    target: str  # "wall" or "particle"
    diameter: float
    speed: float  # normal speed at the edge of the film range [m/s]


def sticking_speed(target: str, diameter: float, paste: dict = PASTE) -> float:
    """The closed-form sticking speed of a size on a target."""
    radius = diameter / 2
    mass = ct.sphere_mass(diameter, DENSITY)
    # wall: R* = R, one coat; deposited particle of the same size: R* = R/2, two coats;
    # the deposit does not move, m* = m
    r_eff, layer = (
        (radius, paste["coatThickness"])
        if target == "wall"
        else (radius / 2, 2 * paste["coatThickness"])
    )
    damping = ct.film_damping(
        paste["pasteViscosity"], r_eff, layer, paste["pasteRoughness"], paste["pasteFilmRange"]
    )
    adhesion = ct.paste_adhesion(paste["pasteYieldStress"], r_eff, layer)
    return ct.paste_sticking_speed(mass, damping, adhesion, paste["pasteFilmRange"], RESTITUTION)


def run_impacts(tmp_path: Path, model: str, impacts: list[Impact], paste: dict = PASTE) -> dict:
    """Run every impact in its own lane; return the final state by lane (id order)."""
    tmp_path.mkdir(parents=True, exist_ok=True)
    film = paste["pasteFilmRange"]
    lines, n_side = [], math.ceil(math.sqrt(len(impacts)))
    assert (n_side / 2 + 1) * LANE < 0.25, "lanes beyond the box of in.pasteImpacts"
    for k, imp in enumerate(impacts):
        y = (k % n_side - n_side / 2 + 1 / 3) * LANE  # off the wall's diagonal y = z
        z = (k // n_side - n_side / 2) * LANE
        r = imp.diameter / 2
        start = film + 1.5 * imp.speed * DT  # just outside the film range
        x = -(r + start) if imp.target == "wall" else TARGET_X - (2 * r + start)
        lines += [
            f"create_atoms 1 single {float(x)!r} {float(y)!r} {float(z)!r} units box",
            f"set atom {2 * k + 1} diameter {imp.diameter!r} density {DENSITY!r}"
            f" vx {float(imp.speed)!r}",
        ]
        # a target in every lane keeps ids in step; far from the projectile on the wall
        tx = TARGET_X if imp.target == "particle" else -0.15
        lines += [
            f"create_atoms 2 single {tx!r} {float(y)!r} {float(z)!r} units box",
            f"set atom {2 * k + 2} diameter {imp.diameter!r} density {DENSITY!r}",
        ]
    particles = tmp_path / "particles.lmp"
    particles.write_text("\n".join(lines) + "\n")
    wall = tmp_path / "wall.stl"
    square(wall, "x", 0.0, 0.25)
    out = tmp_path / "final.dump"
    duration = max(4 * film / imp.speed for imp in impacts) + 2.0e-3
    variables = {
        "cohesionModel": model,
        "particlesFile": particles,
        "wallFile": wall,
        "outFile": out,
        "timeStep": DT,
        "nSteps": round(duration / DT),
        "restitution": RESTITUTION,
        "bondDampingRatio": 1.0,
        **paste,
    }
    cmd = ["liggghts", "-in", str(INPUTS / "in.pasteImpacts"), "-log", "none", "-echo", "none"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    run(cmd, tmp_path)
    lines = out.read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    data = np.loadtxt(lines[start + 1 :], ndmin=2)
    projectiles = data[data[:, 1] == 1]
    radius, x, vx = projectiles[:, 2], projectiles[:, 3], projectiles[:, 6]
    surface = np.array(
        [0.0 if imp.target == "wall" else TARGET_X - imp.diameter / 2 for imp in impacts]
    )
    gap = surface - (x + radius)
    return {"gap": gap, "vx": vx, "speed": np.linalg.norm(projectiles[:, 6:9], axis=1)}


def cases(factors: tuple[float, ...]) -> list[Impact]:
    return [
        Impact(target, d, f * sticking_speed(target, d))
        for target in ("wall", "particle")
        for d in DIAMETERS
        for f in factors
    ]


FACTORS = (0.95, 1.05, 1.5, 3.0)


@pytest.fixture(scope="module")
def impact_runs(tmp_path_factory) -> tuple[list[Impact], dict, dict]:
    tmp = tmp_path_factory.mktemp("paste")
    impacts = cases(FACTORS)
    return (
        impacts,
        run_impacts(tmp / "paste", "paste", impacts),
        run_impacts(tmp / "plain", "off", impacts),
    )


def test_sticking_speed_within_5_percent(impact_runs) -> None:
    """0.95 v_stick stays in the film, 1.05 v_stick leaves it, for every size and target.

    The closed form neglects the adhesion's impulse during the plain contact (F_a t_c,
    below 1 % of m* v1 here) and the step counts (film impulse within 1 %, restitution
    within 0.1 % at this step): 5 % is above both, and what SPEC asks.
    """
    impacts, paste, _ = impact_runs
    film = PASTE["pasteFilmRange"]
    for k, imp in enumerate(impacts):
        factor = imp.speed / sticking_speed(imp.target, imp.diameter)
        stuck = paste["gap"][k] < film
        label = f"{imp.diameter * 1e3:g} mm on {imp.target} at {factor:.2f} v_stick"
        if factor < 1:
            assert stuck, f"{label} rebounded"
        else:
            assert not stuck, f"{label} stuck"
            assert paste["vx"][k] < 0, label


def test_no_rebound_faster_than_without_paste(impact_runs) -> None:
    """The paste never returns energy: every leaving speed is at most the plain one (the
    film dashpot only dissipates; the adhesion returns on the way out less than it gave)."""
    impacts, paste, plain = impact_runs
    assert np.all(plain["vx"] < 0), "every plain impact rebounds"
    assert np.all(paste["speed"] <= plain["speed"] * (1 + 1e-9))
    # and the paste takes a real part of it above the sticking speed: at 1.5 v_stick the
    # closed-form exit speed e v1 - (film loss) is well below e v0
    for k, imp in enumerate(impacts):
        if abs(imp.speed / sticking_speed(imp.target, imp.diameter) - 1.5) < 1e-9:
            assert paste["speed"][k] < 0.8 * plain["speed"][k]


def test_seed_bond_returns_no_energy(tmp_path: Path) -> None:
    """The seed 001 bond (Table 2, coat 1.5 mm) formed when the coats touch: once bonded,
    tension-only and damped, no impact leaves faster than without it (the former
    undamped bond gave an effective restitution 0.75-0.92 at 10 m/s against 0.35)."""
    impacts = [
        Impact(target, d, v)
        for target in ("wall", "particle")
        for d in DIAMETERS
        for v in (3.0, 10.0, 20.0)
    ]
    # the bond forms across the coat gap: start outside it (the film range is the coat here)
    coat = {**PASTE, "pasteFilmRange": 2 * PASTE["coatThickness"] + 1e-4}
    bonded = run_impacts(tmp_path / "bond", "bond", impacts, coat)
    plain = run_impacts(tmp_path / "plain", "off", impacts, coat)
    assert np.all(bonded["speed"] <= plain["speed"] * (1 + 1e-9))


# --- particles resting on walls (in.wallParticles) --------------------------------------

AGGREGATE_E, STEEL_E = 5.2e7, 2.16e9
ROLLING_FRICTION, WALL_FRICTION = 0.15, 1.0


def write_materials(path: Path, yield_stress: list[float], paste: dict = PASTE, **overrides) -> int:
    """Material tables for len(yield_stress) aggregate types and one steel wall type (the
    last): paste between each aggregate type and the wall with its own yield stress, none
    between aggregate types. Returns the number of types."""
    n = len(yield_stress) + 1
    rolling = overrides.get("rollingFriction", ROLLING_FRICTION)

    def pair_table(name: str, value) -> str:
        rows = [" ".join(repr(float(value(a, b))) for b in range(n)) for a in range(n)]
        return f"fix {name} all property/global {name} peratomtypepair {n} " + "  ".join(rows)

    def wall_pair(a: int, b: int) -> bool:
        return (a == n - 1) != (b == n - 1)

    def sigma(a: int, b: int) -> float:
        return yield_stress[min(a, b)] if wall_pair(a, b) else 0.0

    lines = [
        "fix youngsModulus all property/global youngsModulus peratomtype "
        + " ".join([repr(AGGREGATE_E)] * (n - 1) + [repr(STEEL_E)]),
        "fix poissonsRatio all property/global poissonsRatio peratomtype "
        + " ".join(["0.3"] * (n - 1) + ["0.35"]),
        pair_table("coefficientRestitution", lambda a, b: RESTITUTION),
        pair_table("coefficientFriction", lambda a, b: WALL_FRICTION if wall_pair(a, b) else 1.15),
        pair_table("coefficientRollingFriction", lambda a, b: rolling),
        pair_table("pasteContact", lambda a, b: 1.0 if wall_pair(a, b) else 0.0),
        pair_table("pasteViscosity", lambda a, b: paste["pasteViscosity"]),
        pair_table("pasteYieldStress", sigma),
        pair_table("pasteRoughness", lambda a, b: paste["pasteRoughness"]),
        pair_table("pasteFilmRange", lambda a, b: paste["pasteFilmRange"]),
        "fix contactRadiusOffset all property/global contactRadiusOffset peratomtype "
        + " ".join([repr(paste["coatThickness"])] * (n - 1) + ["0"]),
        "fix sprayedWallX all property/global sprayedWallX scalar 0.0",
        "fix bondingZone all property/global bondingZone scalar 10.0",
    ]
    path.write_text("\n".join(lines) + "\n")
    return n


def run_on_walls(
    tmp_path: Path,
    n_types: int,
    particles: list[str],
    walls,
    model: str,
    duration: float,
    dt: float,
    box: tuple[float, ...],
) -> dict[str, np.ndarray]:
    """Run in.wallParticles in box (xlo xhi ylo yhi zlo zhi); return x, y, z, vx, ... of
    each particle at every dump."""
    from test_dem_events import write_stl

    (tmp_path / "particles.lmp").write_text("\n".join(particles) + "\n")
    write_stl(tmp_path / "walls.stl", *walls)
    out = tmp_path / "state.dump"
    n_steps = round(duration / dt)
    variables = {
        "nTypes": n_types,
        "materialsFile": tmp_path / "materials.lmp",
        "particlesFile": tmp_path / "particles.lmp",
        "wallFile": tmp_path / "walls.stl",
        "cohesionModel": model,
        "timeStep": dt,
        "nSteps": n_steps,
        "dumpEvery": n_steps // 20,
        "outFile": out,
        **dict(zip(("xlo", "xhi", "ylo", "yhi", "zlo", "zhi"), box, strict=True)),
    }
    cmd = ["liggghts", "-in", str(INPUTS / "in.wallParticles"), "-log", "none", "-echo", "none"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    run(cmd, tmp_path)
    lines = out.read_text().splitlines()
    times = [
        int(lines[i + 1]) * dt for i, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP")
    ]
    starts = [i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")]
    names = lines[starts[0]].split()[2:]
    count = int(lines[lines.index("ITEM: NUMBER OF ATOMS") + 1])
    frames = np.array([np.loadtxt(lines[s + 1 : s + 1 + count], ndmin=2) for s in starts])
    data = {name: frames[:, :, k] for k, name in enumerate(names)}
    data["time"] = np.array(times)
    return data


def test_deposit_holds_and_detaches(tmp_path: Path) -> None:
    """Each size resting on a vertical steel wall and under a steel ceiling, with the
    yield stress at 1.1 and 0.9 of the value at which its own load equals the paste's
    strength. A particle at rest in contact is pressed on by F_a = 2 pi sigma_y R h_L
    (Hertz carries F_a, minus its weight under the ceiling):

    - vertical wall, load m g along the wall: it holds while m g <= mu_r F_a (the rolling
      resistance of epsd2, mu_r R F_n, binds before friction mu F_n: mu_r = 0.15 < mu =
      1); above, it rolls down at a = 5/7 (g - mu_r F_a / m) (rolling without slip
      against the limit torque);
    - ceiling, load m g away from the wall: it holds while m g <= F_a; above, it leaves
      the contact and the paste bridge yields at the viscous rate (m g - F_a) / c of the
      film dashpot (a Bingham bridge loaded beyond its yield strength).

    Every particle starts at rest at its Hertz overlap under that load. Held: after the
    loading of its springs in the first 50 ms (an initial slip of 1.4-8.6 um measured),
    moved < 0.1 um in the last 50 ms (measured < 2 nm); rolling: acceleration of
    the last half within 2 %; yielding bridge: speed within 2 % (it settles on it in
    m/c < 0.5 ms; the step error of the dashpot is c dt / m < 1 %).
    """
    g = 9.81
    film, layer = PASTE["pasteFilmRange"], PASTE["coatThickness"]
    e_star = ct.effective_modulus(AGGREGATE_E, 0.3, STEEL_E, 0.35)
    groups = [("wall", 1.1), ("wall", 0.9), ("ceiling", 1.1), ("ceiling", 0.9)]
    sigmas, particles, expected = [], [], []
    for group, (place, factor) in enumerate(groups):
        for k, d in enumerate(DIAMETERS):
            r, mass = d / 2, ct.sphere_mass(d, DENSITY)
            strength_per_sigma = (
                2 * math.pi * r * layer * (ROLLING_FRICTION if place == "wall" else 1.0)
            )
            sigmas.append(factor * mass * g / strength_per_sigma)
            adhesion = 2 * math.pi * sigmas[-1] * r * layer
            load = adhesion if place == "wall" else max(adhesion - mass * g, 0.0)
            overlap = (3 * load / (4 * e_star * math.sqrt(r))) ** (2 / 3)
            atom = len(sigmas)
            lane = -0.047 + 0.025 * k  # off the mesh edges at z = 0
            if place == "wall":  # wall x = 0, particle on its -x side, gravity along it
                xyz = (-(r - overlap), 0.05 - 0.1 * group, lane)
                expected.append(5 / 7 * (g - ROLLING_FRICTION * adhesion / mass))
            else:  # ceiling y = 0.1, particle below it, off the mesh edges (x = 0.06)
                xyz = (0.04 + 0.04 * (group - 2), 0.1 - (r - overlap), lane)
                damping = ct.film_damping(
                    PASTE["pasteViscosity"], r, layer, PASTE["pasteRoughness"], film
                )
                expected.append((mass * g - adhesion) / damping)
            particles += [
                f"create_atoms {atom} single {xyz[0]!r} {xyz[1]!r} {xyz[2]!r} units box",
                f"set atom {atom} diameter {d!r} density {DENSITY!r}",
            ]
    n_types = write_materials(tmp_path / "materials.lmp", sigmas)
    from test_dem_events import plane

    walls = [
        plane([0.0, -0.08, -0.07], [0, 0.16, 0], [0, 0, 0.14], 2, 2),  # x = 0
        plane([0.02, 0.1, -0.07], [0, 0, 0.14], [0.08, 0, 0], 2, 2),  # y = 0.1
    ]
    box = (-0.02, 0.11, -0.1, 0.12, -0.08, 0.08)
    state = run_on_walls(tmp_path, n_types, particles, walls, "paste", 0.1, 2e-6, box)
    y, vy, t = state["y"], state["vy"], state["time"]
    for k, closed_form in enumerate(expected):
        place, factor = groups[k // 5]
        label = f"{DIAMETERS[k % 5] * 1e3:g} mm on the {place} at {factor} x its strength"
        if factor > 1:
            middle = len(t) // 2
            settling, later = abs(y[middle, k] - y[0, k]), abs(y[-1, k] - y[middle, k])
            assert settling < 2e-5 and later < 1e-7, f"{label} moved {settling:.3g} + {later:.3g} m"
        elif place == "wall":
            half = t >= t[-1] / 2
            curve = np.polyfit(t[half], y[half, k], 2)
            assert -2 * curve[0] == pytest.approx(closed_form, rel=0.02), label
        else:
            assert -vy[-1, k] == pytest.approx(closed_form, rel=0.02), label
