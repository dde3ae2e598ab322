"""The slump calibration of seed 000's contact bonds (casesetup.shooting.slump,
scripts/seed000_slump.py, docs/seed000.md section 3).

- Parameters: the slump case takes the scene's concrete (mix, gradings, contacts, bond
  strengths) from concrete/scene, its own sections override entry by entry, the level's
  ballModulusScale multiplies both ball moduli, the accelerator is off; a missing scene
  is refused with the parameter's name.
- Calibration rule: the strength at the target relative slump by linear interpolation in
  log S between the bracketing runs, and the full-size strength S x H_full / H (closed
  form on synthetic rows).
- The script on a tiny cone (0.2 scale, 6 mm balls only, short times: ~200 particles)
  writes the curve (JSON, CSV, PNG) from one shared fill; with bonds of 100 kPa, each
  holding S pi r^2 = 2.8 N, more than 5 times the weight of the whole pile (0.4 N), the
  cone's material stands as it was filled (slump below one particle radius); with
  10 Pa bonds it slumps by more than 5 radii (it is then nearly a dry granular pile).
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import pytest
from casesetup import load_parameters, set_parameters
from casesetup.errors import ParameterError
from casesetup.shooting.contacts import check_time_step as check_time_step_scene
from casesetup.shooting.mix import mix_from_parameters
from casesetup.shooting.slump import check_time_step, slump_parameters
from conftest import CASES, copy_case
from seed000_slump import calibrate
from seed000_slump import main as slump_sweep

CASE = CASES / "mortarAggregateSlump"
SCENE = CASES / "mortarAggregateShooting"


def fresh_case(tmp_path: Path) -> Path:
    case = copy_case(CASE, tmp_path)
    for generated in ("DEM", "constant", "sweeps", "slumpResult.json"):
        path = case / generated
        if path.is_dir():
            shutil.rmtree(path)
        path.unlink(missing_ok=True)
    set_parameters(case, {"concrete/scene": str(SCENE)})
    return case


def test_scene_concrete_merged(tmp_path: Path) -> None:
    case = fresh_case(tmp_path)
    scene = load_parameters(SCENE)
    merged = slump_parameters(load_parameters(case))
    scale = merged.scalar("slumpTest/levels/quick/ballModulusScale")
    for kind in ("mortar", "aggregate"):
        assert merged.scalar(f"{kind}/ballModulus") == pytest.approx(
            scale * scene.scalar(f"{kind}/ballModulus"), rel=1e-12
        )
        assert merged.get(f"{kind}/diameters") == scene.get(f"{kind}/diameters")
    assert merged.scalar("contactBond/shearStrength") == scene.scalar("contactBond/shearStrength")
    assert merged.scalar("accelerator/stiffnessGain") == 0.0
    assert merged.scalar("accelerator/strengthGain") == 0.0
    assert merged.scalar("dem/timeStep") == merged.scalar("slumpTest/levels/quick/timeStep")
    assert check_time_step(merged).ok
    # the case's own section overrides the scene's, entry by entry
    text = (case / "caseParameters").read_text()
    (case / "caseParameters").write_text(text + "\ncontactBond { shearStrength 1234; }\n")
    merged = slump_parameters(load_parameters(case))
    assert merged.scalar("contactBond/shearStrength") == 1234
    assert merged.scalar("contactBond/normalStrength") == scene.scalar("contactBond/normalStrength")


def test_missing_scene_refused(tmp_path: Path) -> None:
    case = fresh_case(tmp_path)
    set_parameters(case, {"concrete/scene": str(tmp_path / "nowhere")})
    with pytest.raises(ParameterError, match="concrete/scene"):
        slump_parameters(load_parameters(case))


def test_calibration_interpolates_in_log_strength() -> None:
    rows = [
        {"normalStrength": s, "shearStrength": s, "relativeSlump": r, "coneHeight": 0.135}
        for s, r in ((100.0, 0.6), (1000.0, 0.5), (10000.0, 0.1))
    ]
    rows.append({"normalStrength": 500.0, "shearStrength": 1000.0, "relativeSlump": 0.0})
    result = calibrate(rows, target=0.4)
    # between 1000 (0.5) and 10000 (0.1): a quarter of the way in log S
    assert result["bracket"] == [1000.0, 10000.0]
    assert result["strengthAtLevel"] == pytest.approx(10 ** (3 + 0.25), rel=1e-12)
    assert result["strengthFullSize"] == pytest.approx(10**3.25 * 0.30 / 0.135, rel=1e-12)
    assert calibrate(rows, target=0.9) is None


def test_curve_on_a_tiny_cone(tmp_path: Path) -> None:
    case = fresh_case(tmp_path)
    text = (case / "caseParameters").read_text()
    # 6 mm balls only (the 0.2 scale cone's 20 mm top takes three), short times
    (case / "caseParameters").write_text(
        text
        + "\nmortar { diameters (0.006); massFractions (1); }\n"
        + "aggregate { diameters (0.006); massFractions (1); }\n"
    )
    set_parameters(
        case,
        {
            "slumpTest/levels/quick/scale": 0.2,
            # soft balls for a long step (the invariants below hold at any stiffness:
            # they compare the bonds with the weight); the 6 mm aggregate ball is stiffer
            # than the 8 mm one it replaces
            "slumpTest/levels/quick/ballModulusScale": 0.04,
            "slumpTest/levels/quick/timeStep": 6e-6,
            "slumpTest/passTime": 0.2,
            "slumpTest/settleTime": 0.06,
            "slumpTest/flowTime": 0.3,
        },
    )
    out = tmp_path / "curve.json"
    work = tmp_path / "work"
    strengths = ["10", "1e5"]
    args = ["--case", str(case), "--work", str(work), "--out", str(out), "--strength", *strengths]
    assert slump_sweep(args) == 0
    curve = json.loads(out.read_text())
    assert out.with_suffix(".csv").is_file() and out.with_suffix(".png").is_file()
    weak, strong = curve["runs"]
    assert (weak["normalStrength"], strong["normalStrength"]) == (10.0, 1e5)
    assert weak["particles"] == strong["particles"] > 100  # one shared fill
    r = 0.003
    # 100 kPa over pi r^2 = 2.8 N per bond against the pile's weight
    assert strong["mass"] * 9.81 < 2.8 / 5
    assert strong["slump"] < r
    assert weak["slump"] > 5 * r
    assert curve["calibration"] is None or math.isfinite(curve["calibration"]["strengthAtLevel"])


def test_bonded_coordination_limit(tmp_path: Path) -> None:
    """A ball held by Z bonded dashpots: omega_Z dt <= 2 (sqrt(1 + zeta_Z^2) - zeta_Z),
    omega_Z = sqrt(Z) omega0, zeta_Z = sqrt(Z) beta_n (central differences on
    m x'' + Z c x' + Z K x = 0). Closed form for the 6 mm mortar pair of the scene, and
    the overdamped beta_n = 3 that exploded in the settled slump fill is refused."""
    case = copy_case(SCENE, tmp_path)
    set_parameters(case, {"accelerator/stiffnessGain": 0.0})  # no stiffening by the end
    params = load_parameters(case)
    check = check_time_step_scene(params)
    e, r = params.scalar("mortar/ballModulus"), 0.003
    rho = mix_from_parameters(params).mortar_density
    k = (math.pi / 2 * e * r) / 2  # two equal balls in series
    m_eff = rho * 4 / 3 * math.pi * r**3 / 2
    z, beta = (
        params.scalar("dem/bondedCoordination"),
        params.scalar("contacts/mortarMortar/dampingRatio"),
    )
    zeta = math.sqrt(z) * beta
    limit = 2 * (math.sqrt(1 + zeta**2) - zeta) / (math.sqrt(z) * math.sqrt(k / m_eff))
    assert check.damped.damping_step == pytest.approx(limit, rel=1e-9)
    assert check.ok
    for pair in ("mortarMortar", "mortarAggregate", "mortarWall"):
        set_parameters(case, {f"contacts/{pair}/dampingRatio": 3})
    assert not check_time_step_scene(load_parameters(case)).ok
