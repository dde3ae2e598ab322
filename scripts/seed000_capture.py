"""Capture of mortar on the bare target wall, against the contact-bond strength: a diagnostic.

This script measures one behaviour of the scene's model: balls of each mortar class,
placed just in front of the bare target wall of CASE (far enough apart not to meet), are
shot at it at SPEED in the scene's spread of directions; after 3 ms a ball is *captured*
when it holds an intact contact bond to a wall ball. For each strength S (normal =
shear) the captured fraction per class is printed and written to
``CASE/DEM/capture/capture.json``.

It is a diagnostic, not a calibration, and sets no parameter: the bond strengths are
calibrated on the mix's slump (seed 000 Table 1, ``scripts/seed000_slump.py``,
docs/seed000.md section 3). Seed 000 says that at the start of shooting only mortar
remains on the target (section 1), a result of the paper, which the developers' guide
forbids tuning to; the table shows what strength an impact needs against what the slump
gives.

    python scripts/seed000_capture.py CASE [--speed V] [--strengths S ...] [--repeats N]

CASE must be prepared (``python -m casesetup dem-variables CASE`` and ``python -m
casesetup.shooting prepare CASE``). Default speed: 1.2 x the velocity fit at 0.45 MPa.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
from casesetup import load_parameters
from casesetup.shooting.contacts import contact_tables
from casesetup.shooting.mix import mix_from_parameters
from casesetup.shooting.particles import Balls, data_file
from casesetup.shooting.plan import shooting_plan

from postprocessing.atomic import write_atomically
from postprocessing.shooting.dumps import INTACT, read_dump

ROOT = Path(__file__).resolve().parents[1]
INPUT = ROOT / "liggghts_inputs" / "mortarAggregate" / "in.capture"
TEST_TIME = 3.0e-3  # [s]: ~100 contact times, the overdamped approach has settled
TARGET_TYPE = 3


def test_balls(case: Path, speed: float, seed: int) -> tuple[Balls, list[float]]:
    """One ball per cell of a grid over the target, mortar classes in turn; the cell
    spacing (three largest diameters) keeps them apart; positions jittered in the cell."""
    params = load_parameters(case)
    mix = mix_from_parameters(params)
    plan = shooting_plan(params)
    rng = np.random.default_rng(seed)
    spacing = 3 * max(mix.mortar.diameters + mix.aggregate.diameters)
    half = plan.target_half_width - spacing
    centres = np.arange(-half, half + 1e-12, spacing)
    balls = Balls.empty()
    classes = []
    k = 0
    for y in centres:
        for z in centres:
            d = mix.mortar.diameters[k % len(mix.mortar.diameters)]
            k += 1
            jitter = rng.uniform(-spacing / 4, spacing / 4, 2)
            cos_a = rng.uniform(math.cos(plan.spread), 1.0)
            sin_a = math.sqrt(1 - cos_a**2)
            psi = rng.uniform(0, 2 * math.pi)
            balls.kind.append("mortar")
            balls.diameter.append(d)
            balls.density.append(mix.mortar.density)
            balls.position.append((plan.distance - d / 2 - 1e-4, y + jitter[0], z + jitter[1]))
            balls.velocity.append(
                (speed * cos_a, speed * sin_a * math.cos(psi), speed * sin_a * math.sin(psi))
            )
            classes.append(d)
    return balls, classes


def captured(work: Path, first_tag: int, n: int) -> np.ndarray:
    """Whether each test ball holds an intact bond to a wall ball at the end."""
    final = read_dump(work / "final.dump")
    types = dict(zip(final["id"].astype(int), final["type"].astype(int), strict=True))
    contacts = read_dump(work / "contacts.dump")
    out = np.zeros(n, dtype=bool)
    if len(contacts):
        for a, b, state in zip(
            contacts["c_contacts[1]"].astype(int),
            contacts["c_contacts[2]"].astype(int),
            contacts["c_contacts[7]"],
            strict=True,
        ):
            if state != INTACT:
                continue
            for ball, other in ((a, b), (b, a)):
                if ball >= first_tag and types.get(other) == TARGET_TYPE:
                    out[ball - first_tag] = True
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("case", type=Path)
    parser.add_argument("--speed", type=float, help="impact speed [m/s]")
    parser.add_argument(
        "--strengths", type=float, nargs="+", default=[1e4, 2e4, 5e4, 1e5, 2e5, 5e5, 1e6]
    )
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args(argv)
    case = args.case.resolve()
    params = load_parameters(case)
    if args.speed is None:
        p_ref = params.scalar("shooting/velocityFit/referencePressure")
        v_ref = params.scalar("shooting/velocityFit/referenceVelocity")
        slope = params.scalar("shooting/velocityFit/slope")
        args.speed = 1.2 * (v_ref + slope * (0.45e6 - p_ref))
    dt = params.scalar("dem/timeStep")
    tables = contact_tables(params)
    first_tag = shooting_plan(params)  # for the target size
    n_target = len(read_dump_target(case))
    results = []
    for strength in args.strengths:
        fractions: dict[str, list[bool]] = {}
        for repeat in range(args.repeats):
            work = case / "DEM" / "capture" / f"S{strength:g}_{repeat}"
            work.mkdir(parents=True, exist_ok=True)
            tested = dataclasses.replace(tables, normal_strength=strength, shear_strength=strength)
            (work / "contactTables.lmp").write_text(tested.lammps())
            balls, classes = test_balls(case, args.speed, seed=1000 + repeat)
            first = n_target + 1
            (work / "balls.data").write_text(
                data_file(balls, first, first_tag.box, "capture test balls")
            )
            cmd = [
                "liggghts",
                "-in",
                str(INPUT),
                "-log",
                str(work / "log.liggghts"),
                "-screen",
                "none",
                "-var",
                "caseDir",
                str(case),
                "-var",
                "work",
                str(work),
                "-var",
                "nSteps",
                str(math.ceil(TEST_TIME / dt)),
            ]
            subprocess.run(cmd, check=True)
            for d, ok in zip(classes, captured(work, first, len(balls)), strict=True):
                fractions.setdefault(f"{d * 1e3:g} mm", []).append(bool(ok))
        row = {"strength": strength, "speed": args.speed}
        row.update({k: float(np.mean(v)) for k, v in fractions.items()})
        row["tested"] = {k: len(v) for k, v in fractions.items()}
        results.append(row)
        print(
            f"S = {strength:8.3g} Pa at {args.speed:.3g} m/s: "
            + ", ".join(f"{k} {float(np.mean(v)):.0%}" for k, v in fractions.items())
        )
    write_atomically(case / "DEM" / "capture" / "capture.json", json.dumps(results, indent=1))
    return 0


def read_dump_target(case: Path) -> list[str]:
    """The target wall's atom lines (for the tag of the first test ball)."""
    lines = (case / "DEM" / "shooting" / "target.data").read_text().splitlines()
    start = lines.index("Atoms") + 2
    end = lines.index("Velocities") - 1
    return [line for line in lines[start:end] if line.strip()]


if __name__ == "__main__":
    sys.exit(main())
