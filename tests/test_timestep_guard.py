"""The DEM time-step guard (casesetup.timestep_guard, python -m casesetup check-timestep).

References: the Rayleigh time of LIGGGHTS's own estimate (fix check/timestep/gran, an
independent implementation of the same formula); the Hertz contact time as measured in a
LIGGGHTS impact (which tests/test_dem_contacts.py verifies against Johnson's closed
form); and the restitution error per steps-per-contact measured there, which is what the
guard's stepsPerContact promises (at most 3.5 % at 20 steps, e = 0.35).
"""

from __future__ import annotations

import math
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from casesetup import contact_theory as ct
from casesetup import load_parameters
from casesetup.errors import ParameterError
from casesetup.timestep_guard import TimestepError, check_timestep, timestep_limits
from conftest import CASES, ROOT, run
from foamlib import FoamFile
from scipy.optimize import brentq
from test_dem_contacts import AGGREGATE, STEEL, contact_duration, sphere_sphere, sphere_wall

PAPER_STEP = 1e-5  # seed 001 Table 2


@pytest.fixture
def shotcrete(tmp_path: Path) -> Path:
    """A copy of the shotcrete case's parameter file, in a case directory of its own."""
    case = tmp_path / "case"
    case.mkdir()
    shutil.copy(CASES / "shotcrete" / "caseParameters", case)
    return case


def set_parameters(case: Path, **entries: float | str) -> None:
    """Set ``section/key`` entries (given as ``section__key``) of the case's parameters."""
    with FoamFile(case / "caseParameters") as f:
        for name, value in entries.items():
            section, key = name.split("__")
            f[section][key] = value


def check_cli(case: Path, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "casesetup", "check-timestep", str(case), *extra],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )


def test_rayleigh_time_matches_liggghts(shotcrete: Path, tmp_path: Path) -> None:
    """Rayleigh time of the 4 mm aggregate: guard = LIGGGHTS's check/timestep/gran.

    Same formula in two implementations: agreement to 1e-9 relative (print precision).
    By hand: pi 0.002 sqrt(2100 / 2e7) / (0.1631 0.3 + 0.8766) = 6.956e-5 s.
    """
    check = timestep_limits(load_parameters(shotcrete))
    rayleigh = next(lim for lim in check.limits if lim.criterion == "Rayleigh time")
    assert rayleigh.reference_time == pytest.approx(6.956e-5, rel=1e-4)
    proc = run(
        [
            "liggghts",
            "-in",
            str(ROOT / "liggghts_inputs/contacts/in.timestepCheck"),
            "-log",
            "none",
            "-var",
            "radius",
            "0.002",
            "-var",
            "density",
            str(AGGREGATE["density"]),
            "-var",
            "youngsModulus",
            str(AGGREGATE["youngsModulus"]),
            "-var",
            "poissonsRatio",
            str(AGGREGATE["poissonsRatio"]),
            "-var",
            "timeStep",
            str(PAPER_STEP),
        ],
        tmp_path,
    )
    fraction = float(re.search(r"RAYLEIGH_FRACTION (\S+)", proc.stdout).group(1))
    assert PAPER_STEP / fraction == pytest.approx(rayleigh.reference_time, rel=1e-9)


def test_hertz_times_match_liggghts_impacts(shotcrete: Path, tmp_path: Path) -> None:
    """The guard's contact times are the durations LIGGGHTS produces at that speed
    (particle-steel at the speed, particle-particle at twice it).

    The impacts run at 200 steps per contact (duration error 1.3e-5, see
    test_dem_contacts); 0.1 % tolerance.
    """
    set_parameters(shotcrete, timestepGuard__maxImpactSpeed=25.0)
    check = timestep_limits(load_parameters(shotcrete))
    limits = {lim.criterion: lim for lim in check.limits}
    pp_speed = limits["Hertz contact particle-particle"].impact_speed
    assert pp_speed == 50.0, "two particles meet at twice the speed of one"
    pp = sphere_sphere(tmp_path, AGGREGATE, 0.002, pp_speed, 1.0, 200)
    ps = sphere_wall(tmp_path, AGGREGATE, STEEL, 0.002, 25.0, 1.0, 200)
    assert contact_duration(pp) == pytest.approx(
        limits["Hertz contact particle-particle"].reference_time, rel=1e-3
    )
    assert contact_duration(ps) == pytest.approx(
        limits["Hertz contact particle-steel"].reference_time, rel=1e-3
    )


def test_stiff_material_refused_at_paper_step(shotcrete: Path, tmp_path: Path) -> None:
    """100x stiffer aggregate: refused at the paper's 1e-5 s, accepted at the proposed step.

    At the proposed step the binding contact (two smallest particles at the highest
    expected impact speed) has >= 20 steps, so LIGGGHTS's rebound ratio must be within
    the 3.5 % measured for 20 steps per contact (e = 0.35).
    """
    params = load_parameters(shotcrete)
    g = params.scalar("particles/shearModulus")
    set_parameters(shotcrete, particles__shearModulus=100 * g, dem__timeStep=PAPER_STEP)

    refused = check_cli(shotcrete)
    assert refused.returncode == 3, refused.stdout + refused.stderr
    message = refused.stderr
    assert "dem/timeStep = 1e-05 s" in message
    assert "timestepGuard/stepsPerContact = 20" in message
    proposed = float(re.search(r"use dem/timeStep <= (\S+) s", message).group(1))
    with pytest.raises(TimestepError, match="Hertz contact particle-particle"):
        check_timestep(load_parameters(shotcrete))

    accepted = check_cli(shotcrete, "--time-step", repr(proposed))
    assert accepted.returncode == 0, accepted.stdout + accepted.stderr
    set_parameters(shotcrete, dem__timeStep=proposed)
    check = check_timestep(load_parameters(shotcrete))
    # Each particle limit alone refuses the paper's step (100 x G: T_R / 10, t_c / 6.3).
    particle_limits = [lim for lim in check.limits if lim.criterion != "bond oscillation"]
    assert all(lim.max_step < PAPER_STEP for lim in particle_limits)

    stiff = {**AGGREGATE, "youngsModulus": 100 * AGGREGATE["youngsModulus"]}
    binding = check.binding
    speed = binding.impact_speed
    steps = binding.reference_time / proposed
    assert steps >= 20
    h = sphere_sphere(tmp_path, stiff, 0.002, speed, 0.35, steps)
    assert h[-1, 2] == 0.0, "the contact must be over"
    assert (h[-1, 4] - h[-1, 3]) / speed == pytest.approx(0.35, rel=0.035)


def test_paper_material_at_paper_step(shotcrete: Path) -> None:
    """The paper's own step resolves a 4 mm contact at 25 m/s in about 9 steps: refused.

    This is the guard's verdict on seed 001's settings, not a tuning target: at 9 steps
    the rebound ratio errs by up to ~9 % (docs/dem_verification.md). Two 4 mm particles
    meeting at 50 m/s bind (8.99 steps; on steel at 25 m/s: 9.08). The message names the
    limit; the proposed step is accepted.
    """
    set_parameters(shotcrete, timestepGuard__maxImpactSpeed=25.0)
    check = timestep_limits(load_parameters(shotcrete), PAPER_STEP)
    assert not check.ok
    limits = {lim.criterion: lim for lim in check.limits}
    assert check.binding.criterion == "Hertz contact particle-particle"
    assert check.binding.reference_time / PAPER_STEP == pytest.approx(8.995, rel=1e-3)
    steel = limits["Hertz contact particle-steel"]
    assert steel.reference_time / PAPER_STEP == pytest.approx(9.08, rel=1e-3)
    assert timestep_limits(load_parameters(shotcrete), check.proposed_step).ok


def test_auto_impact_speed_is_the_drag_limited_bound(shotcrete: Path) -> None:
    """``auto``: the 4 mm particle in air at 1.224 x the mean exit speed over the path.

    Closed form in the Newton regime (C_D = 0.44, Re > 1e3 all along: slip 110-155 m/s,
    Re ~ 3e4): v dv/ds = k (u - v)^2 with k = 3 rho_f C_D / (4 rho_p d) integrates to
    u/w - u/w0 + ln(w/w0) = k s for the slip w = u - v (Schlichting's 1/7 profile peak
    (8 x 15)/(2 x 49) for u). The guard's RK4 agrees to 1e-6; the fall adds sqrt(2 g H);
    particle-particle contacts are checked at twice the speed.
    """
    params = load_parameters(shotcrete)
    check = timestep_limits(params)
    u = 120 / 98 * 75 * (50 / 38) ** 2
    d, v_in = 0.004, 4.75 / (2100 * math.pi * 0.05**2 / 4 * 0.3)
    s = 0.12 + 0.10 + 0.15 + 1.2
    k = 3 * 1.225 * 0.44 / (4 * 2100 * d)
    w0 = u - v_in
    w = brentq(lambda w: u / w - u / w0 + math.log(w / w0) - k * s, 1.0, w0)
    fall = math.sqrt(2 * 9.81 * 1.0)
    assert check.max_impact_speed == pytest.approx(u - w + fall, rel=1e-6)
    limits = {lim.criterion: lim for lim in check.limits}
    assert limits["Hertz contact particle-particle"].impact_speed == 2 * check.max_impact_speed
    assert limits["Hertz contact particle-steel"].impact_speed == check.max_impact_speed


def test_insertion_faster_than_the_air_refused(shotcrete: Path) -> None:
    """massRate 1000 kg/s needs v_in = 808 m/s to keep the inlet solid fraction at 0.3:
    the bound starts there (drag only slows a particle faster than the air), and the
    case's step is refused with the step that resolves an 812 m/s impact."""
    set_parameters(shotcrete, particles__massRate=1000.0)
    check = timestep_limits(load_parameters(shotcrete))
    v_in = 1000 / (2100 * math.pi * 0.05**2 / 4 * 0.3)
    assert check.max_impact_speed == pytest.approx(v_in + math.sqrt(2 * 9.81), rel=1e-9)
    with pytest.raises(TimestepError, match="Hertz contact particle-particle"):
        check_timestep(load_parameters(shotcrete))


def test_bond_limit(shotcrete: Path) -> None:
    """Bond of two 4 mm particles: the fastest mode is shear with rolling, 7 k_t / m.

    With 100 x S_n and S_t the bond binds: dt <= 2 pi / sqrt(7 S_t A / m) / 20.
    """
    params = load_parameters(shotcrete)
    s_n = params.scalar("bonds/normalStiffness")
    s_t = params.scalar("bonds/shearStiffness")
    set_parameters(shotcrete, bonds__normalStiffness=100 * s_n, bonds__shearStiffness=100 * s_t)
    check = timestep_limits(load_parameters(shotcrete))
    assert check.binding.criterion == "bond oscillation"
    mass = ct.sphere_mass(0.004, 2100)
    omega = math.sqrt(7 * 100 * s_t * math.pi * 0.002**2 / mass)
    assert check.safe_step == pytest.approx(2 * math.pi / omega / 20, rel=1e-12)


def test_missing_guard_parameters_named(shotcrete: Path) -> None:
    text = (shotcrete / "caseParameters").read_text()
    start = text.index("timestepGuard\n{")
    end = text.index("}", start) + 1
    (shotcrete / "caseParameters").write_text(text[:start] + text[end:])
    with pytest.raises(ParameterError, match="timestepGuard/rayleighFraction is missing"):
        timestep_limits(load_parameters(shotcrete))
    proc = check_cli(shotcrete)
    assert proc.returncode == 2
    assert "timestepGuard/rayleighFraction" in proc.stderr


def test_paste_film_limit(shotcrete: Path) -> None:
    """The paste's film dashpot (contacts/cohesionModel paste): dt <= filmFraction m*/c.

    The shortest relaxation time is that of the 4 mm particle on the sprayed wall,
    m/c with c = 6 pi mu_p R^2 ln(h_L/h_a)/h_f (R* = R, one coat; two free 4 mm
    particles have m*/c 1.5 times longer). Not binding with the case's values; with a
    10 times more viscous paste it binds, at exactly 0.1 m/c.
    """
    params = load_parameters(shotcrete)
    check = timestep_limits(params)
    (film,) = [limit for limit in check.limits if limit.criterion == "paste film dashpot"]
    mass = ct.sphere_mass(0.004, 2100)
    damping = ct.film_damping(
        params.scalar("paste/plasticViscosity"),
        0.002,
        params.scalar("particles/contactRadiusOffset"),
        params.scalar("paste/roughness"),
        params.scalar("paste/filmRange"),
    )
    assert film.reference_time == pytest.approx(mass / damping, rel=1e-12)
    assert check.ok and check.binding is not film
    set_parameters(shotcrete, paste__plasticViscosity=10 * params.scalar("paste/plasticViscosity"))
    stiff = timestep_limits(load_parameters(shotcrete))
    assert stiff.binding.criterion == "paste film dashpot"
    assert stiff.safe_step == pytest.approx(0.1 * mass / (10 * damping), rel=1e-12)
    set_parameters(shotcrete, contacts__cohesionModel="bond")
    bond = timestep_limits(load_parameters(shotcrete))
    assert "paste film dashpot" not in [limit.criterion for limit in bond.limits]
