"""Bad input is refused before any compute, naming parameter, value and limit.

Each row of the table is one kind of bad input a user (or an adversary) may give a case:
a copy of the case gets the bad value, its own ``Allrun`` is run, and the test asserts
that the Allrun

- ends with status 2 (a refusal, not a solver failure or a traceback),
- prints the expected message, which names the parameter, the value and the limit,
- left the case exactly as it was: no file added, removed or changed (no log, no mesh).

The refusal comes from ``python -m casesetup check`` (casesetup.check), which every
Allrun calls first. The good cases pass the same check (``test_good_cases_pass``).
"""

from __future__ import annotations

import os
import re
import subprocess
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from conftest import CASES, copy_case, set_parameters
from support import case_files

NAN, INF = float("nan"), float("inf")


@dataclass(frozen=True)
class Bad:
    """One kind of bad input.

    Attributes
    ----------
    kind : str
        What is wrong (the test id).
    case : str
        The case under cases/.
    message : str
        A fragment of the refusal (regular expression): parameter, value, limit.
    entries : dict
        ``section/key`` -> value set in the case's caseParameters.
    text : tuple of (str, str)
        Or a regular-expression replacement in the caseParameters text.
    args : tuple of str
        Arguments of the Allrun.
    """

    kind: str
    case: str
    message: str
    entries: dict = field(default_factory=dict)
    text: tuple[str, str] | None = None
    args: tuple[str, ...] = ()


FIVE = [0.004, 0.006, 0.008, 0.010, 0.012]

TABLE = [
    # --- numbers that are not numbers ---
    Bad("NaN restitution", "shotcrete",
        r"contacts/particleParticle/restitution = nan must be a finite number",
        {"contacts/particleParticle/restitution": NAN}),
    Bad("inf in the gravity vector", "shotcrete", r"dem/gravity = \[0, -inf, 0\] must be a finite",
        {"dem/gravity": [0, -INF, 0]}),
    Bad("overflowing literal 1e400", "shotcrete", r"particles/density = inf must be a finite",
        text=(r"density\s+2100;", "density 1e400;")),
    Bad("NaN in the diameters", "shotcrete", r"particles/diameters = \[.*nan.*\] must be a finite",
        {"particles/diameters": [0.004, NAN, 0.008, 0.010, 0.012]}),
    Bad("a word for a number", "shotcrete", r"particles/shearModulus = 'stiff' is not a number",
        {"particles/shearModulus": "stiff"}),
    Bad("missing parameter", "shotcrete", r"parameter particles/massRate is missing",
        text=(r"massRate\s+4\.75;[^\n]*\n", "")),
    Bad("unparsable parameter file", "shotcrete", r"cannot parse parameter file",
        text=(r"massRate\s+4\.75;", "massRate 4.75.3;")),
    # --- physical ranges ---
    Bad("negative friction", "shotcrete", r"contacts/particleSteel/friction = -0\.5 must be >= 0",
        {"contacts/particleSteel/friction": -0.5}),
    Bad("negative rolling friction", "demSpray",
        r"contacts/particleParticle/rollingFriction = -0\.1 must be >= 0",
        {"contacts/particleParticle/rollingFriction": -0.1}),
    Bad("restitution 0", "shotcrete", r"contacts/particleSteel/restitution = 0 must be > 0",
        {"contacts/particleSteel/restitution": 0.0}),
    Bad("restitution above 1", "slumpTest",
        r"contacts/particleParticle/restitution = 1\.5 must be <= 1",
        {"contacts/particleParticle/restitution": 1.5}),
    Bad("Poisson ratio 0.5", "shotcrete", r"particles/poissonsRatio = 0\.5 must be < 0\.5",
        {"particles/poissonsRatio": 0.5}),
    Bad("negative shear modulus", "shotcrete", r"steel/shearModulus = -8e\+08 must be > 0",
        {"steel/shearModulus": -8e8}),
    Bad("zero particle diameter", "shotcrete", r"particles/diameters\[0\] = 0 must be > 0",
        {"particles/diameters": [0.0, 0.006, 0.008, 0.010, 0.012]}),
    Bad("particle larger than the nozzle exit", "shotcrete",
        r"particles/diameters \(largest\) = 0\.04 must be < geometry/outletDiameter = 0\.038",
        {"particles/diameters": [0.004, 0.006, 0.008, 0.010, 0.04]}),
    Bad("mass fractions not summing to 1", "demSpray",
        r"particles/massFractions sums to 0\.886, must be 1",
        {"particles/massFractions": [0.114, 0.243, 0.326, 0.101, 0.102]}),
    Bad("inlet solid fraction above close packing", "shotcrete",
        r"particles/maxInletSolidFraction = 0\.7 must be <= 0\.64",
        {"particles/maxInletSolidFraction": 0.7}),
    Bad("insertion seed not a prime", "shotcrete",
        r"particles/insertionSeed = 86028120 must be a prime number \(LIGGGHTS",
        {"particles/insertionSeed": 86028120}),
    Bad("insertion seed equal to a particle template's", "shotcrete",
        r"particles/insertionSeed = 15485863 must be different from the seeds of the particle "
        r"templates and size distribution \(15485863, 15485867, 32452843",
        {"particles/insertionSeed": 15485863}),
    Bad("insertion seed below 10000", "demSpray", r"particles/insertionSeed = 9973 must be > 10000",
        {"particles/insertionSeed": 9973}),
    Bad("negative bond strength", "shotcrete", r"bonds/normalStrength = -1 must be > 0",
        {"bonds/normalStrength": -1.0}),
    Bad("bond radius multiplier above 1", "shotcrete",
        r"bonds/radiusMultiplier = 1\.5 must be <= 1", {"bonds/radiusMultiplier": 1.5}),
    Bad("negative paste coat", "shotcrete", r"particles/contactRadiusOffset = -0\.001 must be >= 0",
        {"particles/contactRadiusOffset": -0.001}),
    Bad("bondToWall not a switch", "shotcrete", r"bonds/bondToWall = 2 must be a switch",
        {"bonds/bondToWall": 2}),
    # --- times and outputs ---
    Bad("negative endTime", "shotcrete", r"run/endTime = -0\.1 must be > 0",
        {"run/endTime": -0.1}),
    Bad("writeInterval 0", "shotcrete", r"run/writeInterval = 0 must be > 0",
        {"run/writeInterval": 0.0}),
    Bad("writeInterval beyond endTime", "demSpray", r"run/writeInterval = 1 must be <= run/endTime",
        {"run/writeInterval": 1.0}),
    Bad("negative DEM step", "shotcrete", r"dem/timeStep = -2\.5e-06 must be > 0",
        {"dem/timeStep": -2.5e-6}),
    Bad("DEM step above the guard's limit", "shotcrete",
        r"dem/timeStep = 1e-05 s exceeds the Hertz contact .* use dem/timeStep <= ",
        {"dem/timeStep": 1e-5, "cfdDem/deltaT": 1e-5}),
    Bad("impact speed below the insertion speed", "demSpray",
        r"timestepGuard/maxImpactSpeed = 1 must be >= the insertion velocity 3\.84",
        {"timestepGuard/maxImpactSpeed": 1.0}),
    Bad("CFD step not a whole number of DEM steps", "shotcrete",
        r"cfdDem/deltaT = 3e-06 s must be a whole multiple of dem/timeStep",
        {"cfdDem/deltaT": 3e-6}),
    Bad("void fraction bound above 1", "shotcrete", r"cfdDem/minVoidFraction = 1\.5 must be < 1",
        {"cfdDem/minVoidFraction": 1.5}),
    # --- words ---
    Bad("unknown drag model", "shotcrete", r"cfdDem/dragModel = Stokes must be one of WenYuA",
        {"cfdDem/dragModel": "Stokes"}),
    Bad("unknown coupling mode", "shotcrete", r"cfdDem/mode = threeWay must be one of twoWay",
        {"cfdDem/mode": "threeWay"}),
    Bad("unknown particle drag scheme", "shotcrete",
        r"cfdDem/particleDrag = implicit must be one of semiImplicit",
        {"cfdDem/particleDrag": "implicit"}),
    Bad("unknown coupling force", "shotcrete", r"cfdDem/forces = .*lift.* must be a list of",
        {"cfdDem/forces": ["lift"]}),
    Bad("unknown particle locator", "shotcrete", r"cfdDem/locate = guess must be one of walk",
        {"cfdDem/locate": "guess"}),
    Bad("unknown scene", "shotcrete", r"scene/type = room must be one of full",
        {"scene/type": "room"}),
    Bad("unknown mesh level", "nozzleAir", r"mesh/level = superfine must be one of quick",
        {"mesh/level": "superfine"}),
    Bad("unknown k-epsilon constants", "nozzleAir",
        r"air/kEpsilonConstants = RNG must be one of standard", {"air/kEpsilonConstants": "RNG"}),
    Bad("unknown slump level", "slumpTest", r"slump/level = huge must be one of quick, full",
        {"slump/level": "huge"}),
    # --- air ---
    Bad("400 m/s inlet, exit Mach ~2", "shotcrete",
        r"air/inletVelocity = 400 m/s gives an exit Mach number of 2\.02 .* above the default "
        r"limit air/maxExitMach = 0\.6", {"air/inletVelocity": 400}),
    Bad("turbulence intensity as a percentage", "nozzleAir",
        r"air/inletTurbulenceIntensity = 4\.2 must be <= 0\.5",
        {"air/inletTurbulenceIntensity": 4.2}),
    # --- geometry, mesh and ranks ---
    Bad("particle outside the box", "freeFall",
        r"dem/particle1/position \(x\) = 0\.5 must be within \+-\(domain/halfWidth",
        {"dem/particle1/position": [0.5, 0.02, 0.0]}),
    Bad("zero cells", "freeFall", r"domain/cells = 0 must be >= 1", {"domain/cells": 0}),
    Bad("fractional cell count", "nozzleAir",
        r"mesh/circumferentialCells = 63\.5 must be a whole number",
        {"mesh/circumferentialCells": 63.5}),
    Bad("outlet wider than the mixing section", "nozzleAir",
        r"geometry/outletDiameter = 0\.06 must be <= geometry/mixingDiameter",
        {"geometry/outletDiameter": 0.06}),
    Bad("nProcs 0", "nozzleAir", r"cfd/nProcs = 0 must be >= 1", {"cfd/nProcs": 0}),
    Bad("-np 0", "freeFall", r"-np 0 must be >= 1", args=("-np", "0")),
    Bad("more ranks than cores", "freeFall", r"-np 4096 must be <= \d+ \((cores|SLURM)",
        args=("-np", "4096")),
    Bad("fill fraction above close packing", "slumpTest",
        r"slump/fillFractions\[1\] = 0\.8 must be <= 0\.64", {"slump/fillFractions": [0.35, 0.8]}),
]  # fmt: skip


def allrun(case: Path, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    env.pop("NP", None)
    env.pop("SHOTCRETE_OVERSUBSCRIBE", None)
    return subprocess.run(
        ["./Allrun", *args], cwd=case, capture_output=True, text=True, timeout=120, env=env
    )


def make_bad(bad: Bad, tmp_path: Path) -> Path:
    case = copy_case(CASES / bad.case, tmp_path)
    if bad.entries:
        set_parameters(case, bad.entries)
    if bad.text:
        params = case / "caseParameters"
        text, n = re.subn(bad.text[0], bad.text[1], params.read_text(), count=1)
        assert n == 1, f"pattern {bad.text[0]} not in {params}"
        params.write_text(text)
    return case


@pytest.mark.parametrize("bad", TABLE, ids=[b.kind for b in TABLE])
def test_bad_input_refused_before_compute(bad: Bad, tmp_path: Path) -> None:
    case = make_bad(bad, tmp_path)
    before = case_files(case)
    proc = allrun(case, *bad.args)
    assert proc.returncode == 2, f"rc {proc.returncode}\n{proc.stdout}\n{proc.stderr}"
    assert re.search(bad.message, proc.stderr), proc.stderr
    assert "Traceback" not in proc.stderr
    assert case_files(case) == before, "the refused Allrun changed the case"


def test_table_has_enough_kinds() -> None:
    assert len({b.kind for b in TABLE}) >= 30


@pytest.mark.parametrize("name", ["shotcrete", "freeFall", "demSpray", "slumpTest", "nozzleAir"])
def test_good_cases_pass(name: str) -> None:
    """The shipped cases pass the check of their own kind (no write, nothing run)."""
    kinds = {"shotcrete": "coupled", "freeFall": "smoke", "demSpray": "demOnly",
             "slumpTest": "slump", "nozzleAir": "air"}  # fmt: skip
    proc = subprocess.run(
        ["python", "-m", "casesetup", "check", str(CASES / name), "--run", kinds[name]],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    assert "parameters ok" in proc.stdout


def _make_read_only(path: Path) -> None:
    path.chmod(0o555)
    try:
        with tempfile.TemporaryFile(dir=path):
            writable = True
    except OSError:
        writable = False
    if writable:  # root ignores modes: the immutable attribute stops root too (ext4)
        subprocess.run(["chattr", "+i", str(path)], capture_output=True)


def test_read_only_case_refused(tmp_path: Path) -> None:
    case = copy_case(CASES / "shotcrete", tmp_path)
    before = case_files(case)
    _make_read_only(case)
    try:
        try:
            with tempfile.TemporaryFile(dir=case):
                pytest.skip("this filesystem cannot make a directory read-only for root")
        except OSError:
            pass
        proc = allrun(case)
    finally:
        subprocess.run(["chattr", "-i", str(case)], capture_output=True)
        case.chmod(0o755)
    assert proc.returncode == 2, proc.stderr
    assert re.search(r"case directory .* is not writable", proc.stderr), proc.stderr
    assert case_files(case) == before
