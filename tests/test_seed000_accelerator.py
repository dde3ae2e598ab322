"""The accelerator (SPEC section 4, assumed form after Puri 1999; seed 000 section 2.2(2)):
an intact contact bond of age t has stiffness K f_k(t) and strength S f_s(t),
f(t) = 1 + a t / (t + t_c).

A bonded pair (in.pairContact: ball 1 held, ball 2 pulled apart at constant speed u from
a small overlap delta0) loads the incremental normal spring: with the bond formed at
t_f = dt, F(t) = K (delta0 - u dt) - K u I(t - t_f), I(s) = s + a_k (s - t_c ln((s +
t_c) / t_c)) = the integral of f_k; it breaks at the first step where -F >= S A f_s(age).
Without the accelerator (a = 0) the same pull gives F = K (delta0 - u t), so the test
also tells the stiffening apart from the plain spring.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from casesetup.shooting.contacts import accelerator
from test_seed000_contacts import AREA, BASE, BONDED, KN, R1, R2, pair

DT = 1.0e-7
SPEED = 0.01
DELTA0 = 1.0e-6
GAIN_K, GAIN_S, TIME_C = 2.0, 3.0, 5.0e-4
STRENGTH = 1.0e6  # [Pa]: S A = 28 N; breaks near 1.5 ms (plain) and 2.2 ms (accelerated)


def integral(s: np.ndarray, gain: float, tc: float) -> np.ndarray:
    return s + gain * (s - tc * np.log((s + tc) / tc))


def test_accelerator_law_matches_python() -> None:
    # the LIGGGHTS law and casesetup's (used by the time-step check) are the same function
    assert accelerator(2.0, 5e-4, 0.0) == 1.0
    assert accelerator(2.0, 5e-4, 5e-4) == pytest.approx(2.0)
    assert accelerator(2.0, 5e-4, 1e9) == pytest.approx(3.0, rel=1e-9)


@pytest.mark.parametrize("gains", [(GAIN_K, GAIN_S), (0.0, 0.0)])
def test_stiffening_and_strengthening_of_a_bond(tmp_path: Path, gains: tuple[float, float]) -> None:
    gain_k, gain_s = gains
    col = pair(
        tmp_path,
        held=1,
        x2=0.0,
        y2=R1 + R2 - DELTA0,
        vy2=SPEED,
        timeStep=DT,
        nSteps=25000,
        strengthN=STRENGTH,
        gainK=gain_k,
        gainS=gain_s,
        acceleratorTime=TIME_C,
        **BONDED,
    )
    t = col["time"]
    force = col["v_out_fy2"]  # > 0 compression, < 0 tension on ball 2
    state = col["v_bondState"]
    # separated when it breaks: the contact ends in the same step (state no longer 1)
    broken = int(np.nonzero((state != 1) & (np.arange(len(state)) > 1))[0][0])
    k = np.arange(2, broken)
    age = t[k] - DT
    expected = KN * (DELTA0 - SPEED * DT) - KN * SPEED * integral(age, gain_k, TIME_C)
    # exact to the rectangle rule of the incremental spring: f changes by < 1e-3 per step
    # relative, so the sum of K f(t_i) u dt differs from the integral by < 1e-3 relative
    assert force[k] == pytest.approx(expected, rel=2e-3, abs=KN * SPEED * DT)
    # breakage: the first step where the tension reaches S A f_s(age)
    age_all = np.maximum(t - DT, 0.0)
    limit = STRENGTH * AREA * (1 + gain_s * age_all / (age_all + TIME_C))
    first = int(
        np.argmax(
            -(KN * (DELTA0 - SPEED * DT) - KN * SPEED * integral(t - DT, gain_k, TIME_C)) >= limit
        )
    )
    assert abs(broken - first) <= 2
    assert abs(force[broken - 1]) == pytest.approx(limit[broken - 1], rel=5e-3)
    if gain_k == 0.0:
        # no accelerator: the plain spring, breaking at S A
        assert -force[:broken].min() == pytest.approx(STRENGTH * AREA, rel=1e-3)
    else:
        # stiffer and stronger than without: it breaks later and at a higher tension
        assert -force[:broken].min() > 1.5 * STRENGTH * AREA
    assert BASE["gainK"] == 0.0  # the other tests run without the accelerator
    assert math.isfinite(force[-1])
