"""Single-particle drag through the whole coupled solver (cfdDemFoam + LIGGGHTS).

A particle in a column of frozen uniform air. The references are the drag law's own
closed forms, evaluated independently here (Schiller-Naumann at alpha Re with the 0.44
Newton cap: SPEC section 5; in a 1 m^3 cell alpha = 1 - 3e-10, so the Wen-Yu voidage
factor alpha^-1.65 differs from 1 by < 1e-9).

- Terminal velocity: m g' = K(v_t) v_t with g' = g (1 - rho_f/rho_p) (the
  pressure-gradient force in still air is the buoyancy). In the Newton regime
  (Re > 1000) the whole history is closed form: v(t) = v_t tanh(g' t / v_t).
- Slip relaxation in a uniform stream, no gravity, Newton regime:
  ds/dt = -s^2/L with L = 4 rho_p d / (3 C_D rho_f), so s(t) = s0 / (1 + s0 t / L).

Tolerances (SPEC/issue: 1 % and 2 %): the semi-implicit particle drag relaxes the slip
exactly for a K held over one coupling step (1 ms); K changes by ~1e-3 of itself per
step, so the integration error is ~1e-3 relative, well inside both tolerances, while a
wrong exponent, cap or buoyancy term would be off by > 5 %.
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import TEST_CASES, run, set_parameters
from scipy.optimize import brentq

from postprocessing.coupling_log import read_coupling_log

RHO_F = 1.225
MU = 1.7894e-5
RHO_P = 2100.0
G = 9.81


def cd(re: float) -> float:
    return 24.0 / re * (1 + 0.15 * re**0.687) if re < 1000 else 0.44


def terminal_velocity(d: float) -> float:
    g_eff = G * (1 - RHO_F / RHO_P)

    def balance(v: float) -> float:
        re = RHO_F * d * v / MU
        return 0.75 * cd(re) * RHO_F * v**2 / d - RHO_P * g_eff

    return brentq(balance, 1e-6, 200.0, xtol=1e-12)


def tracks(case) -> np.ndarray:
    return np.loadtxt(case / "postProcessing" / "particleTracks" / "0" / "tracks.dat")


def column(case_copy, **values: object):
    case = case_copy("couplingColumn", where=TEST_CASES)
    set_parameters(case, values)
    return case


def test_terminal_velocity_newton_regime(case_copy) -> None:
    d = 0.008
    case = column(case_copy, **{"dem/diameter": d, "cfdDem/endTime": 8})
    run(["./Allrun"], case)
    t, v = tracks(case)[:, 0], tracks(case)[:, 5]
    v_t = terminal_velocity(d)
    assert RHO_F * d * v_t / MU > 1000, "the case must test the Newton cap"
    g_eff = G * (1 - RHO_F / RHO_P)
    expected = v_t * np.tanh(g_eff * t / v_t)
    late = t > 1.0
    assert np.max(np.abs(v[late] / expected[late] - 1)) < 0.01
    assert abs(v[-1] / v_t - 1) < 0.01


def test_terminal_velocity_intermediate_regime(case_copy) -> None:
    d = 0.001
    case = column(case_copy, **{"dem/diameter": d, "cfdDem/endTime": 6})
    run(["./Allrun"], case)
    v_end = tracks(case)[-1, 5]
    v_t = terminal_velocity(d)
    assert 100 < RHO_F * d * v_t / MU < 1000, "the case must test the Schiller-Naumann branch"
    assert abs(v_end / v_t - 1) < 0.01


def test_slip_follows_drag_law_in_uniform_stream(case_copy) -> None:
    d, u0 = 0.012, 50.0
    case = column(
        case_copy,
        **{
            "dem/diameter": d,
            "dem/gravity": [0, 0, 0],
            "air/velocity": u0,
            "cfdDem/endTime": 1.2,
            "column/length": 40,
            "column/cellsAlong": 40,
        },
    )
    run(["./Allrun"], case)
    t, v = tracks(case)[:, 0], tracks(case)[:, 5]
    slip = u0 - v
    length = 4 * RHO_P * d / (3 * 0.44 * RHO_F)
    expected = u0 / (1 + u0 * t / length)
    assert RHO_F * d * slip.min() / MU > 1000, "stay in the Newton regime"
    assert np.max(np.abs(slip / expected - 1)) < 0.02
    assert slip[-1] < 0.55 * u0, "the test must cover a real relaxation"


@pytest.mark.parametrize("scheme", ["semiImplicit", "explicit"])
def test_stiff_drag_semi_implicit_bounded_explicit_refused(case_copy, scheme: str) -> None:
    """0.2 mm particles in a 30 m/s stream with a 0.1 s coupling step.

    Relaxation time m/K = 4 rho_p d / (3 C_D rho_f |s|) = 0.025 s at the start
    (C_D = 0.60, Re = 410), a quarter of the coupling step: drag frozen over the step
    (explicit) overshoots by a factor |1 - dt/tau| = 3 per step and must be refused;
    the semi-implicit drag must keep 0 <= v <= u0 and relax to the stream.
    """
    u0, dt = 30.0, 0.1
    case = column(
        case_copy,
        **{
            "dem/diameter": 2e-4,
            "dem/gravity": [0, 0, 0],
            "dem/nParticles": 5,
            "air/velocity": u0,
            "cfdDem/deltaT": dt,
            "cfdDem/endTime": 1.0,
            "cfdDem/particleDrag": scheme,
            "cfdDem/writeInterval": 1.0,
            "column/length": 60,
            "column/cellsAlong": 60,
        },
    )
    tau0 = 4 * RHO_P * 2e-4 / (3 * cd(RHO_F * 2e-4 * u0 / MU) * RHO_F * u0)
    assert tau0 < dt / 2
    if scheme == "explicit":
        with pytest.raises(AssertionError, match="explicit particle drag is unstable"):
            run(["./Allrun"], case)
        log = (case / "log.cfdDemFoam.failed").read_text()
        assert "Starting time loop" not in log, "refused before the first step"
        return
    run(["./Allrun"], case)
    v = tracks(case)[:, 5]
    assert np.all(np.isfinite(v))
    assert v.min() >= 0 and v.max() <= u0 * (1 + 1e-9)
    assert v[-5:].min() > 0.999 * u0


def test_coupling_interval_lands_on_write_times(case_copy) -> None:
    """The CFD step is always a whole number of DEM steps, write times included.

    The adjustable step grows to maxDeltaT = 7 DEM steps, which does not divide the
    write interval (100 DEM steps): the interval before each write time is shortened in
    whole DEM steps, so that LIGGGHTS's clock equals the air's at every step and every
    write time is reached exactly. (OpenFOAM's own adjustment to the write times used to
    shorten the CFD step after the DEM steps were chosen: 1990 DEM steps in 5 ms.)
    """
    dt_dem = 1e-4
    case = column(
        case_copy,
        **{
            "dem/timeStep": dt_dem,
            "cfdDem/deltaT": dt_dem,
            "cfdDem/adjustTimeStep": True,
            "cfdDem/maxDeltaT": 7 * dt_dem,
            "cfdDem/endTime": 0.05,
            "cfdDem/writeInterval": 0.01,
        },
    )
    run(["./Allrun"], case)
    log = read_coupling_log(case)
    delta_t, n_dem = log["deltaT"], log["nDemSteps"]
    assert np.max(np.abs(delta_t - n_dem * dt_dem)) < 1e-15
    assert n_dem.max() == 7
    assert n_dem.sum() == 500, "DEM steps in 0.05 s"
    assert log["time"][-1] == pytest.approx(0.05, abs=1e-15)
    written = sorted(float(p.name) for p in case.iterdir() if p.name[0].isdigit() and p.is_dir())
    assert written == pytest.approx([0.0, 0.01, 0.02, 0.03, 0.04, 0.05], abs=1e-15)
    rows = [line.split() for line in (case / "log.liggghts").read_text().splitlines()]
    assert ["500"] in [row[:1] for row in rows], "LIGGGHTS reached step 500 = 0.05 s"


def test_write_interval_off_the_dem_steps_refused(case_copy) -> None:
    case = column(
        case_copy,
        **{
            "cfdDem/adjustTimeStep": True,
            "cfdDem/endTime": 0.05,
            "cfdDem/writeInterval": 0.01005,
        },
    )
    with pytest.raises(AssertionError, match="is not a whole multiple of the DEM time step"):
        run(["./Allrun"], case)
