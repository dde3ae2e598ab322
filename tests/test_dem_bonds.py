"""The bonded contact model (cohesion model bond, SPEC section 4) against closed forms.

Two particles 1 mm apart (within the contact spheres: 2 x 1.5 mm) bond at step 1 with zero
load; one is held (fix freeze), the other moved at constant velocity v by fix move (no
rotation), so the bond's relative motion is exactly the imposed one (in.bondedPair).

- Tension: F = S_n A (k - 1) v dt at step k (A = pi R_B^2, R_B = lambda R), and the bond
  breaks at the first step with S_n (k - 1) v dt >= sigma_max, i.e. at sigma_max A.
- Shear (motion across the bond, distance d0 between centres): the shear spring turns with
  the pair and grows with the tangential part of the motion, |Ft| = S_t A d0
  (asinh(s/d0) - asinh(s1/d0)) for the offset s (s1 at formation), and the normal force
  follows the distance, Fn = S_n A (sqrt(d0^2 + s^2) - sqrt(d0^2 + s1^2)); the bond breaks
  at |Ft| = tau_max A.
- A bonded chain clamped at one end, tip load P (in.bondedCantilever): Euler-Bernoulli
  P L^3 / (3 E I) with E I = k_b d (k_b = S_n J / 2 the bond's bending stiffness, d the
  spacing, L = n d).

Breakage is reported by the bond-broken event with the stresses that broke the bond; the
tolerance of the breakage step is one step (the criterion is checked once per step, and
the equality case may fall either way in floating point), of the stress at breakage one
step's increment.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from test_dem_events import KIND, liggghts, read_events, thermo, write_plane

# SPEC section 3: bond stiffness per area and strengths; contact radius offset 1.5 mm
BOND = {
    "normalStiffness": 1.0e9,
    "tangentialStiffness": 5.0e8,
    "normalStrength": 5.0e5,
    "shearStrength": 5.0e5,
    "radiusMultiplier": 1.0,
    "contactRadiusOffset": 0.0015,
    # undamped springs: the closed forms below are those of the springs alone
    "dampingRatio": 0.0,
}
DIAMETER = 0.008
GAP = 0.001
SPEED = 0.01  # [m/s], 1e-7 m per step
DT = 1.0e-5
AREA = math.pi * (DIAMETER / 2) ** 2


def pull(tmp_path: Path, vx: float, vy: float, **kw) -> tuple[dict, np.ndarray, str]:
    """Run in.bondedPair; return the thermo columns, the bond events and the log."""
    nprocs = kw.pop("nprocs", 1)
    variables = {
        "inputDir": str(Path(__file__).parents[1] / "liggghts_inputs" / "verification"),
        "procsX": nprocs,
        "neighEvery": 1,
        "neighCheck": "yes",
        "timeStep": DT,
        "nSteps": 5200,
        "thermoEvery": 100,
        "eventsPrefix": tmp_path / "events" / "events",
        "diameter": DIAMETER,
        "gap": GAP,
        "vx": vx,
        "vy": vy,
        **BOND,
        **kw,
    }
    log = liggghts("in.bondedPair", variables, tmp_path, nprocs)
    _, records = read_events(tmp_path / "events")
    return thermo(log), records, log


def breakage(records: np.ndarray) -> tuple[int, float, float]:
    """Step, normal and shear stress of the single bond breakage."""
    (formed,) = records[records["kind"] == KIND["bondFormed"]]
    (broken,) = records[records["kind"] == KIND["bondBroken"]]
    assert formed["time"] == pytest.approx(DT)  # bonds at the first step
    assert (broken["idI"], broken["idJ"]) == (1, 2)
    return round(broken["time"] / DT), float(broken["value1"]), float(broken["value2"])


def test_tension_force_and_breakage(tmp_path: Path) -> None:
    columns, records, log = pull(tmp_path, SPEED, 0.0)
    kn = BOND["normalStiffness"] * AREA
    steps = columns["Step"]
    loaded = (steps > 1) & (steps <= 5000)
    expected = kn * (steps[loaded] - 1) * SPEED * DT
    # Exact increments; round-off of up to 5000 sums, far below 1e-9.
    assert columns["f_hold[1]"][loaded] == pytest.approx(expected, rel=1e-9)
    # The same load through compute pair/gran/local (dumpable bond loads).
    assert abs(columns["c_localForce[1]"][loaded]) == pytest.approx(expected, rel=1e-9)
    step, sigma, tau = breakage(records)
    step_expected = 1 + math.ceil(BOND["normalStrength"] / (BOND["normalStiffness"] * SPEED * DT))
    assert abs(step - step_expected) <= 1
    increment = BOND["normalStiffness"] * SPEED * DT
    assert BOND["normalStrength"] <= sigma <= BOND["normalStrength"] + increment * (1 + 1e-6)
    assert tau == 0.0
    # Broken: no load afterwards, and no new bond while the contact spheres still overlap.
    assert columns["f_hold[1]"][steps > step].tolist() == [0.0] * int((steps > step).sum())
    # The spheres never touched: one bond-only encounter (kind 11) from formation to the
    # step before breakage, its peak force the bond's at breakage (float32).
    (coat,) = records[records["kind"] == KIND["coatOnlyParticleParticle"]]
    assert (coat["idI"], coat["idJ"], coat["flags"]) == (1, 2, 0)
    assert coat["value3"] == pytest.approx((step - 1) * DT, abs=1.5 * DT)
    assert coat["value2"] == pytest.approx(BOND["normalStrength"] * AREA, rel=1e-3)
    assert "not located in any whitelist" not in log


def test_shear_breakage(tmp_path: Path) -> None:
    tau_max = 5.0e4  # small enough that the pair turns by 0.011 rad only
    columns, records, _ = pull(tmp_path, 0.0, SPEED, shearStrength=tau_max, nSteps=1200)
    d0 = DIAMETER + GAP
    s1 = SPEED * DT
    kt, kn = BOND["tangentialStiffness"] * AREA, BOND["normalStiffness"] * AREA
    steps = columns["Step"]
    step, sigma, tau = breakage(records)
    loaded = (steps > 1) & (steps < step)
    s = steps[loaded] * SPEED * DT
    ft = kt * d0 * (np.arcsinh(s / d0) - math.asinh(s1 / d0))
    fn = kn * ((d0**2 + s**2) ** 0.5 - (d0**2 + s1**2) ** 0.5)
    force = (columns["f_hold[1]"][loaded] ** 2 + columns["f_hold[2]"][loaded] ** 2) ** 0.5
    # Explicit turning of the spring with the pair: error of order the turn per step
    # relative to the turn so far, below 1e-3 from the 100th step on.
    assert force == pytest.approx((ft**2 + fn**2) ** 0.5, rel=1e-3)
    s_break = d0 * math.sinh(tau_max / (BOND["tangentialStiffness"] * d0)) + s1
    assert abs(step - s_break / (SPEED * DT)) <= 1.5
    increment = BOND["tangentialStiffness"] * SPEED * DT
    assert tau_max <= tau <= tau_max + increment * (1 + 1e-3)
    assert sigma == pytest.approx(
        BOND["normalStiffness"] * ((d0**2 + (step * SPEED * DT) ** 2) ** 0.5 - d0), rel=1e-2
    )


def test_bond_state_survives_reneighbouring(tmp_path: Path) -> None:
    """Neighbour lists rebuilt every step (history handed over 5200 times) change nothing."""
    base, base_records, _ = pull(tmp_path / "checked", SPEED, 0.0)
    every, every_records, log = pull(tmp_path / "every", SPEED, 0.0, neighCheck="no")
    assert "Neighbor list builds = 5200" in log
    assert every["f_hold[1]"].tolist() == base["f_hold[1]"].tolist()
    assert breakage(every_records) == breakage(base_records)


@pytest.mark.parametrize(
    ("vx", "vy", "strength"), [(SPEED, 0.0, {}), (0.0, SPEED, {"shearStrength": 5.0e4})]
)
def test_np2_same_breakage_as_serial(tmp_path: Path, vx: float, vy: float, strength: dict) -> None:
    """The pair straddles the boundary of the two ranks (x = 0): both compute it, both
    keep its history, one writes its events; rebuilt every step to hand it over often."""
    serial, serial_records, _ = pull(tmp_path / "np1", vx, vy, **strength)
    parallel, parallel_records, _ = pull(
        tmp_path / "np2", vx, vy, nprocs=2, neighCheck="no", **strength
    )
    assert breakage(parallel_records) == breakage(serial_records)
    assert parallel["f_hold[1]"].tolist() == serial["f_hold[1]"].tolist()
    # bond formed, bond broken, and the bond-only encounter (the spheres never touched),
    # each written once
    assert len(parallel_records) == len(serial_records) == 3
    coat = [
        r[r["kind"] == KIND["coatOnlyParticleParticle"]] for r in (serial_records, parallel_records)
    ]
    assert len(coat[0]) == len(coat[1]) == 1
    assert coat[0].tolist() == coat[1].tolist()


def test_cantilever_against_euler_bernoulli(tmp_path: Path) -> None:
    n_bonds, tip_force = 10, 1.0e-3
    variables = {
        "inputDir": str(Path(__file__).parents[1] / "liggghts_inputs" / "verification"),
        "nParticles": n_bonds + 1,
        "diameter": DIAMETER,
        "gap": GAP,
        "tipForce": tip_force,
        # about critical damping of the first bending mode (omega_1 ~ 60 rad/s)
        "damping": 0.07,
        "timeStep": DT,
        "nSteps": 30000,
        "thermoEvery": 1000,
        "eventsPrefix": tmp_path / "events" / "events",
        **BOND,
    }
    columns = thermo(liggghts("in.bondedCantilever", variables, tmp_path))
    deflection = -columns["v_tipY"]
    assert abs(deflection[-1] - deflection[-6]) < 1e-6 * deflection[-1], "not at rest"

    r_b = DIAMETER / 2
    k_bend = BOND["normalStiffness"] * math.pi * r_b**4 / 4  # S_n J/2
    k_shear = BOND["tangentialStiffness"] * AREA
    spacing = DIAMETER + GAP
    length = n_bonds * spacing
    euler_bernoulli = tip_force * length**3 / (3 * k_bend * spacing)
    # The chain is rigid particles joined by springs at the contact points; its exact
    # deflection differs from the beam by the discrete joints (-1/(4 n^2) = -0.25 %) and
    # the shear springs (+3 k_b / (k_t d^2 n^2) = +0.20 %). Small deflection: 1.2e-3 L.
    chain = (
        tip_force * spacing**2 / k_bend * (n_bonds**3 / 3 - n_bonds / 12)
        + n_bonds * tip_force / k_shear
    )
    assert deflection[-1] == pytest.approx(euler_bernoulli, rel=1e-2)
    assert deflection[-1] == pytest.approx(chain, rel=1e-4)
    _, records = read_events(tmp_path / "events")
    assert int((records["kind"] == KIND["bondFormed"]).sum()) == n_bonds
    assert int((records["kind"] == KIND["bondBroken"]).sum()) == 0


def test_wall_bond_breaks_at_normal_strength(tmp_path: Path) -> None:
    wall = tmp_path / "wall.stl"
    write_plane(wall, [0.0, -0.05, -0.05], [0, 0, 0.1], [0, 0.1, 0], 2, 2)
    variables = {
        "wallFile": wall,
        "diameter": DIAMETER,
        "gap": GAP,
        "vx": -SPEED,
        "timeStep": DT,
        "nSteps": 5200,
        "thermoEvery": 100,
        "eventsPrefix": tmp_path / "events" / "events",
        **BOND,
    }
    columns = thermo(liggghts("in.bondedWall", variables, tmp_path))
    steps = columns["Step"]
    loaded = (steps > 1) & (steps <= 5000)
    kn = BOND["normalStiffness"] * AREA  # R_B = lambda R for a wall
    assert columns["c_bondForce[1]"][loaded] == pytest.approx(
        kn * (steps[loaded] - 1) * SPEED * DT, rel=1e-9
    )
    _, records = read_events(tmp_path / "events")
    (formed,) = records[records["kind"] == KIND["bondFormed"]]
    (broken,) = records[records["kind"] == KIND["bondBroken"]]
    assert formed["idJ"] == broken["idJ"] == -1
    assert abs(round(broken["time"] / DT) - 5001) <= 1
    increment = BOND["normalStiffness"] * SPEED * DT
    assert (
        BOND["normalStrength"]
        <= broken["value1"]
        <= BOND["normalStrength"] + increment * (1 + 1e-6)
    )
    # The wall is the sprayed wall: bonding to it is arriving.
    assert int((records["kind"] == KIND["arrived"]).sum()) == 1


@pytest.mark.parametrize(
    ("override", "message"),
    [
        (
            {"normalStiffness": -1e9},
            "bondNormalStiffness (types 1 1) = -1e+09 is out of range: it must be > 0",
        ),
        ({"radiusMultiplier": 1.5}, "bondRadiusMultiplier (types 1 1) = 1.5 is out of range"),
        (
            {"contactRadiusOffset": -0.001},
            "contactRadiusOffset (type 1) = -0.001 is out of range: it must be >= 0",
        ),
    ],
)
def test_bad_bond_parameters_refused(tmp_path: Path, override: dict, message: str) -> None:
    with pytest.raises(AssertionError) as failure:
        pull(tmp_path, SPEED, 0.0, **override)
    assert message in str(failure.value)
    log = (tmp_path / "log.liggghts").read_text().splitlines()
    assert not any(line.split()[:1] == ["Step"] for line in log), "refused only after running"


# SPEC section 3 aggregate, for the Hertz-Mindlin part (LIGGGHTS's effective moduli)
YOUNG, POISSON, RESTITUTION, FRICTION = 2 * 2.0e7 * 1.3, 0.3, 0.35, 1.15


def test_friction_does_not_slip_while_bonded(tmp_path: Path) -> None:
    """A bonded pair that also overlaps (0.1 mm) is sheared: until the bond breaks the
    tangential force is the bond's plus the whole Mindlin spring (Johnson 1985, 7.2:
    k_t = 8 G* sqrt(R* delta), G* = E / (4 (2 - nu)(1 + nu)) for equal spheres) plus its
    damping, far above mu Fn; after breakage it slides at mu Fn (Coulomb)."""
    overlap, tau_max = 1.0e-4, 2.0e5
    columns, records, _ = pull(
        tmp_path, 0.0, SPEED, gap=-overlap, shearStrength=tau_max, nSteps=6000
    )
    step, _, _ = breakage(records)
    radius = DIAMETER / 2
    d0 = DIAMETER - overlap
    steps = columns["Step"]
    s = steps * SPEED * DT
    r = np.hypot(d0, s)
    normal = np.stack([-d0 / r, -s / r], axis=1)  # from the moved particle to the held one
    force = np.stack([columns["f_hold[1]"], columns["f_hold[2]"]], axis=1)
    fn = np.sum(force * normal, axis=1)
    ft = np.linalg.norm(force - fn[:, None] * normal, axis=1)

    delta = DIAMETER - r
    r_star = radius / 2
    y_star = YOUNG / (2 * (1 - POISSON**2))
    g_star = YOUNG / (4 * (2 - POISSON) * (1 + POISSON))
    hertz = 4 / 3 * y_star * np.sqrt(r_star) * delta**1.5
    k_t = 8 * g_star * np.sqrt(r_star * delta)
    mass = 2100 * 4 / 3 * math.pi * radius**3  # the held particle is frozen: m* = m
    beta = math.log(RESTITUTION) / math.hypot(math.log(RESTITUTION), math.pi)
    damping = 2 * math.sqrt(5 / 6) * abs(beta) * np.sqrt(k_t * mass) * SPEED * d0 / r
    slide = d0 * np.arcsinh(s / d0)  # tangential part of the motion, turning with the pair
    bond = BOND["tangentialStiffness"] * AREA * slide
    bonded = (steps >= 500) & (steps < step)
    # 1 %: the normal force's small share of the measured tangential direction and the
    # explicit turning of both springs
    assert ft[bonded] == pytest.approx(
        bond[bonded] + k_t[bonded] * slide[bonded] + damping[bonded], rel=1e-2
    )
    late = bonded & (steps >= 2000)  # the Mindlin spring alone is above mu Fn by then
    assert np.all(ft[late] - bond[late] > 2 * FRICTION * hertz[late])
    after = steps > step
    assert ft[after] == pytest.approx(FRICTION * fn[after], rel=1e-6)


def grazing_impact(tmp_path: Path, model: str) -> tuple[np.ndarray, np.ndarray]:
    """Normal and tangential wall force, every step of a grazing impact (1 m/s normal,
    5 m/s tangential, 4 mm aggregate on steel, dt 1e-7 s: 2000 steps of contact)."""
    tmp_path.mkdir()
    wall = tmp_path / "wall.stl"
    write_plane(wall, [0.0, -0.05, -0.02], [0, 0, 0.04], [0, 0.1, 0], 1, 1)
    out = tmp_path / "force.txt"
    variables = {"tangentialModel": model, "wallFile": wall, "normalSpeed": 1.0,
                 "tangentialSpeed": 5.0, "nSteps": 3000, "outFile": out}  # fmt: skip
    liggghts("in.grazingImpact", variables, tmp_path)
    data = np.loadtxt(out, comments="#", ndmin=2)
    fn, ft = -data[:, 1], np.hypot(data[:, 2], data[:, 3])
    touching = (fn != 0) | (ft != 0)
    assert touching.sum() > 1000
    return fn[touching], ft[touching]


def test_coulomb_limit_holds_for_spring_plus_damping(tmp_path: Path) -> None:
    """history/bonded: |Ft| <= mu max(Fn, 0) at every step of a sliding impact (steel:
    mu = 1.0); the stock history model breaks it (docs/dem_verification.md section 1)."""
    fn, ft = grazing_impact(tmp_path / "bonded", "history/bonded")
    assert np.all(ft <= 1.0 * np.maximum(fn, 0.0) * (1 + 1e-9) + 1e-15)
    fn_stock, ft_stock = grazing_impact(tmp_path / "stock", "history")
    assert np.any(ft_stock > 1.0 * np.maximum(fn_stock, 0.0) * 1.01)
    assert ft_stock.sum() / fn_stock.sum() > 1.2 > ft.sum() / fn.sum()


def rotate(tmp_path: Path, axis: tuple[float, float, float], **kw) -> tuple[np.ndarray, str]:
    """Run in.bondedRotation at OMEGA about axis; return the bond events and the log."""
    variables = {
        "inputDir": str(Path(__file__).parents[1] / "liggghts_inputs" / "verification"),
        "timeStep": DT,
        "nSteps": 4000,
        "thermoEvery": 100,
        "eventsPrefix": tmp_path / "events" / "events",
        "diameter": DIAMETER,
        "gap": GAP,
        "ax": axis[0],
        "ay": axis[1],
        "az": axis[2],
        "period": 2 * math.pi / OMEGA,
        **BOND,
        **kw,
    }
    log = liggghts("in.bondedRotation", variables, tmp_path)
    _, records = read_events(tmp_path / "events")
    return records, log


OMEGA = 10.0  # [rad/s]: 1e-4 rad per step, breakage after 1250 and 2500 steps


@pytest.mark.parametrize("mode", ["bending", "twisting"])
def test_bending_and_twisting_breakage(tmp_path: Path, mode: str) -> None:
    """SPEC criteria with the moments alone: one particle turned about its own centre at
    omega, the bond (R_B = R, J = pi R_B^4 / 2) loads its moment by omega dt per step.

    - bending (axis across the bond): Mt = S_n (J/2) theta, sigma = 2 |Mt| R_B / J =
      S_n R_B theta; breaks at theta = sigma_max / (S_n R_B). The contact point also
      moves (crj omega): tau = S_t crj theta = 2.8e5 Pa at breakage, below tau_max;
    - twisting (axis along the bond): Mn = S_t J theta, tau = |Mn| R_B / J = S_t R_B theta;
      breaks at theta = tau_max / (S_t R_B), sigma = 0.

    Tolerance: one step of the breakage, one increment of the stress (as for tension).
    """
    axis = (0.0, 0.0, 1.0) if mode == "bending" else (1.0, 0.0, 0.0)
    records, log = rotate(tmp_path, axis)
    assert "not located in any whitelist" not in log
    step, sigma, tau = breakage(records)
    r_b = BOND["radiusMultiplier"] * DIAMETER / 2
    if mode == "bending":
        per_step = BOND["normalStiffness"] * r_b * OMEGA * DT  # sigma increment
        limit, stress, other = BOND["normalStrength"], sigma, tau
        crj = DIAMETER / 2 + GAP / 2
        other_expected = BOND["tangentialStiffness"] * crj * OMEGA * DT * (step - 1)
        assert other == pytest.approx(other_expected, rel=1e-2)
    else:
        per_step = BOND["tangentialStiffness"] * r_b * OMEGA * DT  # tau increment
        limit, stress, other = BOND["shearStrength"], tau, sigma
        assert other == pytest.approx(0.0, abs=1e-6 * limit)
    assert abs(step - (1 + math.ceil(limit / per_step))) <= 1
    assert limit <= stress <= limit + per_step * (1 + 1e-6)


def test_bond_damping_decay(tmp_path: Path) -> None:
    """A free bonded pair pulled apart by +-F from rest rings about e = F / k_n and decays
    at the closed-form rate of the damped spring, m* e'' = F - k_n e - c_n e', with
    c_n = 2 zeta sqrt(m* k_n) (k_n = S_n A, m* = m / 2):
    e(t) = F/k_n (1 - exp(-zeta w t) (cos w_d t + zeta / sqrt(1 - zeta^2) sin w_d t)),
    w = sqrt(k_n / m*), w_d = w sqrt(1 - zeta^2). The extension stays in [0, 2 F/k_n]: the
    tension-only spring never goes slack.

    ~470 steps per period, velocity Verlet with the dashpot on the step's velocity:
    phase and amplitude errors O((w dt)^2) ~ 2e-4 per period; tolerance 1 % of F/k_n over
    ten periods, and the measured log decrement within 2 % of 2 pi zeta / sqrt(1 - zeta^2)
    (it is the ratio of successive peaks, each found to a step).
    """
    zeta, force, dt = 0.05, 2.5, 1.0e-6
    out = tmp_path / "distance.txt"
    variables = {
        "inputDir": str(Path(__file__).parents[1] / "liggghts_inputs" / "verification"),
        "timeStep": dt,
        "nSteps": 5000,
        "eventsPrefix": tmp_path / "events" / "events",
        "diameter": DIAMETER,
        "gap": GAP,
        "force": force,
        "outFile": out,
        **{**BOND, "dampingRatio": zeta},
    }
    liggghts("in.bondedOscillation", variables, tmp_path)
    data = np.loadtxt(out, comments="#", ndmin=2)
    t, extension = data[:, 0], data[:, 1] - (DIAMETER + GAP)
    mass = 2100 * math.pi * DIAMETER**3 / 6
    m_eff, k_n = mass / 2, BOND["normalStiffness"] * AREA
    omega = math.sqrt(k_n / m_eff)
    omega_d = omega * math.sqrt(1 - zeta**2)
    static = force / k_n
    # the forces act from t = 0; the bond forms at the first step, 1e-4 of the static
    # extension later
    tau = t
    closed = static * (
        1
        - np.exp(-zeta * omega * tau)
        * (np.cos(omega_d * tau) + zeta / math.sqrt(1 - zeta**2) * np.sin(omega_d * tau))
    )
    assert np.max(np.abs(extension - closed)) < 1e-2 * static
    assert extension.min() > -1e-3 * static and extension.max() < 2 * static
    peaks = [
        i
        for i in range(1, len(t) - 1)
        if extension[i] > extension[i - 1] and extension[i] >= extension[i + 1]
    ]
    amplitudes = extension[peaks] - static
    decrement = np.log(amplitudes[:-1] / amplitudes[1:]).mean()
    assert decrement == pytest.approx(2 * math.pi * zeta / math.sqrt(1 - zeta**2), rel=0.02)
    _, records = read_events(tmp_path / "events")
    assert int((records["kind"] == KIND["bondBroken"]).sum()) == 0
