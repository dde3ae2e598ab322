"""Seed 000's linear contact family against closed forms (docs/seed000.md section 2).

Two balls (liggghts_inputs/mortarAggregate/verification/in.pairContact) of different
radius and ball modulus: ball stiffness k = pi E r / 2, contact stiffness the two in
series, K = k1 k2 / (k1 + k2) (seed 000 eqs. 3, 4), dashpot eta = 2 beta sqrt(m_eff K).

- Series stiffness: a bonded pair released from an overlap oscillates with the period
  2 pi sqrt(m_eff / K) (undamped).
- Restitution of the linear spring-dashpot (eq. 1), normal impact: with the dashpot's
  attraction kept (no_tension off) e = exp(-pi zeta / sqrt(1 - zeta^2)); with the slip
  model's no-tension (the scene's setting) the contact ends where the force vanishes,
  at omega t* = pi - atan2(2 zeta s, 1 - 2 zeta^2) (s = sqrt(1 - zeta^2), time in units
  of the damped frequency), and e = exp(-zeta omega0 t*) |cos(omega t*) - (zeta/s)
  sin(omega t*)| (Schwager & Poeschel 2007, Granular Matter 9, 465: the linear dashpot
  without attraction).
- Slip (eq. 5): a pressed pair sheared at constant speed carries K_s s, then slides at
  mu |Fn|; with an intact contact bond it does not slide, and the bond breaks at its
  shear strength S_t A (A = pi min(R)^2), after which it slides.
- Tension: a bonded pair pulled apart carries tension past touching until S_n A, then
  no force.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from seed000_support import INPUTS, liggghts, thermo

PAIR = INPUTS / "verification" / "in.pairContact"
D1, D2 = 0.006, 0.010
DENSITY = 2200.0
E1, E2 = 5.0e8, 2.0e9
SHEAR1, SHEAR2 = 0.4, 0.3
R1, R2 = D1 / 2, D2 / 2
M1, M2 = DENSITY * math.pi / 6 * D1**3, DENSITY * math.pi / 6 * D2**3
K1, K2 = math.pi * E1 * R1 / 2, math.pi * E2 * R2 / 2
KN = K1 * K2 / (K1 + K2)
KS = SHEAR1 * K1 * SHEAR2 * K2 / (SHEAR1 * K1 + SHEAR2 * K2)
MEFF = M1 * M2 / (M1 + M2)
OMEGA = math.sqrt(KN / MEFF)
AREA = math.pi * R1**2
DELTA0 = 1.0e-5

BASE: dict[str, object] = {
    "timeStep": 2 * math.pi / OMEGA / 400,
    "nSteps": 1000,
    "d1": D1,
    "d2": D2,
    "density": DENSITY,
    "E1": E1,
    "E2": E2,
    "shearRatio1": SHEAR1,
    "shearRatio2": SHEAR2,
    "betaN": 0.0,
    "betaT": 0.0,
    "friction": 0.5,
    "cohesion": "off",
    "noTension": "on",
    "formation": 0,
    "strengthN": 1e7,  # unbreakable here: 280 N
    "strengthS": 1e7,
    "gainK": 0.0,
    "gainS": 0.0,
    "acceleratorTime": 1.0,
    "x2": R1 + R2 - DELTA0,
    "y2": 0.0,
    "vx1": 0.0,
    "vy1": 0.0,
    "vx2": 0.0,
    "vy2": 0.0,
    "held": 0,
}
BONDED = {"cohesion": "contact_bond", "formation": 1}


def pair(tmp_path: Path, **overrides: object) -> dict[str, np.ndarray]:
    return thermo(liggghts(PAIR, {**BASE, **overrides}, tmp_path))


def crossings(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Times where y changes sign, linearly interpolated."""
    k = np.nonzero(np.sign(y[:-1]) * np.sign(y[1:]) < 0)[0]
    return t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])


def test_series_stiffness_period(tmp_path: Path) -> None:
    col = pair(tmp_path, nSteps=1300, **BONDED)
    overlap = R1 + R2 - col["v_distance"]
    zeros = crossings(col["time"], overlap)
    assert len(zeros) >= 6  # three periods, through tension: the bond holds
    period = 2 * np.mean(np.diff(zeros))
    # Velocity Verlet at 400 steps per period: phase error (omega dt)^2 / 24 = 1e-5;
    # interpolated crossings: below 1e-5 too (measured: 1e-5). The softer ball alone
    # (k1) would be 7 % off, so 1e-3 tells the series law apart.
    assert period == pytest.approx(2 * math.pi / OMEGA, rel=1e-3)
    assert (col["v_bondState"][2:] == 1).all()


def restitution(col: dict[str, np.ndarray]) -> float:
    before = 1.0  # closing speed: vx1 - vx2 = 0.5 - (-0.5)
    return (col["v_out_vx2"][-1] - col["v_out_vx1"][-1]) / before


@pytest.mark.parametrize("zeta", [0.1, 0.3, 0.6])
def test_restitution_linear_dashpot(tmp_path: Path, zeta: float) -> None:
    dt = math.pi / OMEGA / 1000
    overrides = {
        "timeStep": dt,
        "nSteps": 1400,
        "betaN": zeta,
        "x2": R1 + R2 + 0.5 * dt,  # touch after one step
        "vx1": 0.5,
        "vx2": -0.5,
    }
    classic = restitution(pair(tmp_path / "attract", noTension="off", **overrides))
    clamped = restitution(pair(tmp_path / "clamped", **overrides))

    s = math.sqrt(1 - zeta**2)
    expected = math.exp(-math.pi * zeta / s)
    wt = math.pi - math.atan2(2 * zeta * s, 1 - 2 * zeta**2)
    expected_clamped = math.exp(-zeta * wt / s) * abs(math.cos(wt) - zeta / s * math.sin(wt))
    # The dashpot sees the half-step velocity of velocity Verlet: a first-order error of
    # order zeta omega dt = zeta pi / 1000 < 2e-3 in e; the clamped end of contact is
    # found to one step, (omega dt)^2 ~ 1e-5. Tolerance 0.5 % (measured: <= 0.17 %).
    assert classic == pytest.approx(expected, rel=5e-3)
    assert clamped == pytest.approx(expected_clamped, rel=5e-3)
    assert clamped > classic  # no attraction at the end of the contact


SHEAR_SPEED = 0.1  # [m/s]: 1e-8 m per step; slip after ~1300 steps
SHEAR = {
    "held": 1,
    "x2": 0.0,
    "y2": R1 + R2 - DELTA0,
    "vx2": SHEAR_SPEED,
    "timeStep": 1.0e-7,
}


def forces(col: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Offset s, normal force (> 0 compressive) and tangential force magnitude on ball 2,
    in the pair's frame (ball 1 at the origin)."""
    s = SHEAR_SPEED * col["time"]
    y = SHEAR["y2"]
    d = np.hypot(s, y)
    en = np.stack([s / d, y / d])
    f = np.stack([col["v_out_fx2"], col["v_out_fy2"]])
    fn = (f * en).sum(axis=0)
    ft = np.abs(f[0] * en[1] - f[1] * en[0])
    return s, fn, ft


def test_slip_at_coulomb_limit(tmp_path: Path) -> None:
    col = pair(tmp_path, nSteps=3000, **SHEAR)
    s, fn, ft = forces(col)
    mu = BASE["friction"]
    onset = int(np.argmax(ft >= mu * fn * (1 - 1e-9)))
    assert 1000 < onset < 2000
    # Before slip: the series tangent stiffness; the geometry turns the pair by s / d
    # < 4e-3 rad over the run (turning the spring, asinh(s/d) d - s ~ (s/d)^2 s / 6),
    # and the normal force changes by < 1 %: K_s s holds to 1e-3.
    k = np.arange(5, onset)
    assert ft[k] == pytest.approx(KS * s[k], rel=1e-3)
    # From the onset on: sliding at exactly mu |Fn| (the spring is set to the limit).
    assert ft[onset:] == pytest.approx(mu * fn[onset:], rel=1e-9)


def test_no_slip_while_bonded_then_shear_breakage(tmp_path: Path) -> None:
    mu = BASE["friction"]
    fn0 = KN * DELTA0
    strength = 3 * mu * fn0 / AREA  # breaks at three times the Coulomb limit
    col = pair(tmp_path, nSteps=6000, strengthS=strength, **SHEAR, **BONDED)
    s, fn, ft = forces(col)
    state = col["v_bondState"]
    intact = state == 1
    assert intact[2:100].all()
    broken_at = np.argmax(state == 2)
    assert broken_at > 0 and (state[broken_at:] == 2).all()
    # Bonded: no slip, the spring grows past mu |Fn| to the strength.
    assert ft[:broken_at].max() > 2.9 * mu * fn0
    k = np.arange(5, broken_at)
    assert ft[k] == pytest.approx(KS * s[k], rel=2e-3)
    # Breakage at S_t A, to one step's increment K_s v dt (1.5e-3 of it here).
    increment = KS * SHEAR_SPEED * SHEAR["timeStep"]
    assert abs(ft[:broken_at].max() - strength * AREA) <= increment * 1.01
    # Broken: sliding at the Coulomb limit from the next step on.
    assert ft[broken_at + 1 :] == pytest.approx(mu * fn[broken_at + 1 :], rel=1e-9)


def test_tensile_breakage(tmp_path: Path) -> None:
    strength = 2.0e4  # [Pa]: S_n A = 0.57 N, K_n 2e6 N/m: 0.28 um of tension
    dt, speed = 1.0e-7, 0.01
    steps = round((DELTA0 + 2 * strength * AREA / KN) / (speed * dt))
    col = pair(
        tmp_path,
        held=1,
        x2=0.0,
        y2=R1 + R2 - DELTA0,
        vy2=speed,
        timeStep=dt,
        nSteps=steps,
        strengthN=strength,
        **BONDED,
    )
    gap = col["v_distance"] - (R1 + R2)
    force = col["v_out_fy2"]  # > 0: pushed away (compression), < 0: pulled back (tension)
    # Before breakage the spring follows the separation, K_n (delta0 - v t), also in
    # tension past touching (gap > 0).
    tension = force < 0
    assert (gap[tension] > 0).any()
    broken = np.nonzero(col["v_bondState"] != 1)[0]
    first = broken[broken > 2][0]
    k = np.arange(2, first)
    assert force[k] == pytest.approx(-KN * gap[k], rel=1e-6, abs=1e-9)
    assert abs(-force[:first].min() - strength * AREA) <= KN * speed * dt * 1.01
    # Broken and separated: no force.
    assert (force[first + 1 :] == 0).all()
