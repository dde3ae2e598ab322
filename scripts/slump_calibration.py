"""Slump calibration of the paste: the slump test over the paste's yield stress.

Seed 001 calibrated its bonds on the slump test (section 3.4: 121 mm slump, 267 mm
spread in the 300 mm cone); the project calibrates the paste the same way, and only
there (SPEC section 4; never on rebound). The parameter that sets a slump is the yield
stress of the paste bridge, ``paste/yieldStress`` (sigma_y): the final shape of a
yield-stress material in the cone depends on sigma_y / (rho g H) alone (Roussel &
Coussot 2005, J. Rheol. 49, 705; the plastic viscosity sets how fast it gets there, not
where it stops). This script runs ``cases/slumpTest`` (its ``./Allrun``, each run in its
own copy under ``--work``) for every value of ``--yield-stress`` (and of
``--viscosity``, to show that it does not matter) at one level and writes the curve:
slump and spread, absolute and relative to the cone, against sigma_y.

At rest: a slump is the shape the material stops in. A run counts as at rest when 95 %
of its final particles are slower than 0.01 m/s and none is faster than 0.1 m/s (the
latter as tests/test_slump.py). The 95 % bound is ten times the test's 1 mm/s, which is
for the cohesionless heap: a standing paste cone keeps vibrating in its adhesive
contacts at 95 % below 1.4-1.6 mm/s with a slump of 0.1-2 mm, while a cone that is
still collapsing moves at 95 % below 0.25-0.32 m/s (measured, quick level), so any bound
between the two sorts them alike. Near the yield threshold a cone creeps and then fails
late, so a run not at rest is run again with three times the flow time
(``slump/flowTime``), up to ``--max-flow-time``; a run still moving then is written to
the curve (open marker) but takes no part in the calibration.

Calibration rule (docs/dem_verification.md section 4): sigma_y is the value at which
the relative slump (slump / cone height) of the runs at rest equals the seed's
121/300 = 0.403, found by linear interpolation in log(sigma_y) between the two runs
that bracket it. At the quick level (cone 0.4 x, same particles) the same material
has 2.5 times the relative yield stress sigma_y / (rho g H), so the full-size value is
sigma_y(quick) x H_full / H_quick; the one full-size run is the check of that rule.

Usage (through ``source scripts/env.sh``; each run is one LIGGGHTS process, run them
nice'd in the background, one at a time on a shared machine):

    python scripts/slump_calibration.py --level quick \
        --yield-stress 100 300 350 375 400 450 500 650 1000 3000 \
        --work /tmp/slump --out docs/benchmarks/slump_calibration_quick.json
    python scripts/slump_calibration.py --level full --yield-stress 880 \
        --out docs/benchmarks/slump_full.json

Writes ``--out`` (JSON: every run's slumpResult.json plus sigma_y, mu_p, flow time,
time step, rest state, wall time and the calibration; the runs that were repeated for
not being at rest under ``stillMovingRunsRepeated``) and, beside it, a CSV table and a
PNG of the curve. Each finished run also leaves ``calibrationRun.json`` in its case copy;
``--reuse`` reads those instead of running again (to extend a sweep, or finish one that
was stopped).
"""

from __future__ import annotations

import argparse
import csv
import io
import itertools
import json
import math
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "scripts")]

from casesetup import load_parameters, set_parameters  # noqa: E402
from casesetup.atomic import atomic_path  # noqa: E402
from casesetup.slump import slump_scene  # noqa: E402

from postprocessing.atomic import write_atomically  # noqa: E402
from postprocessing.slump import RESULT_FILE, read_dump  # noqa: E402

CASE = ROOT / "cases" / "slumpTest"
SEED_SLUMP, SEED_SPREAD = 0.121, 0.267  # seed 001 section 3.4 [m]
SEED_CONE_HEIGHT, SEED_CONE_BOTTOM = 0.300, 0.200  # [m]
TARGET_RELATIVE_SLUMP = SEED_SLUMP / SEED_CONE_HEIGHT
# At rest (module docstring): 95 % below SLOW, none above FAST [m/s]; the fraction above
# SLOW is reported.
SLOW, FAST = 0.01, 0.1


def rest_state(case: Path) -> dict:
    """Whether the final particles of ``case`` are at rest, and the speeds that say so."""
    p = read_dump(case / "DEM" / "post" / "slumpFinal.dump")
    speed = np.sqrt(p["vx"] ** 2 + p["vy"] ** 2 + p["vz"] ** 2)
    speed95 = float(np.percentile(speed, 95))
    return {
        "speed95": speed95,
        "fractionMoving": float(np.mean(speed > SLOW)),
        "atRest": bool(speed95 < SLOW and speed.max() < FAST),
    }


def run_one(
    work: Path,
    level: str,
    yield_stress: float,
    viscosity: float | None,
    flow_time: float | None,
    reuse: bool,
) -> dict:
    """One slump run; returns its slumpResult.json plus what was varied. With ``reuse``,
    a finished run of the same name in ``work`` is read instead of run again."""
    name = f"{level}_sigma{yield_stress:g}" + (f"_mu{viscosity:g}" if viscosity is not None else "")
    name += f"_flow{flow_time:g}" if flow_time is not None else ""
    case = work / name
    summary = case / "calibrationRun.json"
    if reuse and summary.is_file():
        result = json.loads(summary.read_text())
        result.update(rest_state(case), case=case.name)  # the criterion may be newer
        if "timeStep" not in result:  # a run of an earlier version of this script
            params = load_parameters(case)
            result["flowTime"] = params.scalar("slump/flowTime")
            result["timeStep"] = params.scalar("dem/timeStep")
        write_atomically(summary, json.dumps(result, indent=2) + "\n")
        return result
    if case.exists():
        shutil.rmtree(case)
    ignore = shutil.ignore_patterns("log.*", "post", "constant", RESULT_FILE)
    shutil.copytree(CASE, case, ignore=ignore)
    entries: dict[str, object] = {
        "slump/level": level,
        "slump/bonded": True,
        "contacts/cohesionModel": "paste",
        "paste/yieldStress": yield_stress,
    }
    if viscosity is not None:
        entries["paste/plasticViscosity"] = viscosity
    if flow_time is not None:
        entries["slump/flowTime"] = flow_time
    set_parameters(case, entries)
    params = load_parameters(case)
    start = time.monotonic()
    with open(case / "log.Allrun", "w") as log:
        proc = subprocess.run(["./Allrun"], cwd=case, stdout=log, stderr=subprocess.STDOUT)
    seconds = time.monotonic() - start
    if proc.returncode != 0:
        raise RuntimeError(f"{case}: Allrun failed (rc {proc.returncode}), see {case}/log.Allrun")
    result = json.loads((case / RESULT_FILE).read_text())
    result.update(
        yieldStress=yield_stress,
        plasticViscosity=params.scalar("paste/plasticViscosity"),
        flowTime=params.scalar("slump/flowTime"),
        timeStep=params.scalar("dem/timeStep"),
        coneScale=slump_scene(params).scale,
        **rest_state(case),
        wallSeconds=seconds,
        loadAverage=os.getloadavg()[0],
        case=case.name,
    )
    write_atomically(summary, json.dumps(result, indent=2) + "\n")
    return result


def calibrate(runs: list[dict], scale: float) -> dict | None:
    """sigma_y at the seed's relative slump, interpolated in log(sigma_y), and its
    full-size equivalent (the relative yield stress sigma_y / (rho g H) kept)."""
    points = sorted(
        (r["yieldStress"], r["relativeSlump"]) for r in runs if r["yieldStress"] > 0 and r["atRest"]
    )
    for (s0, r0), (s1, r1) in itertools.pairwise(points):
        if (r0 - TARGET_RELATIVE_SLUMP) * (r1 - TARGET_RELATIVE_SLUMP) <= 0 and r0 != r1:
            w = (TARGET_RELATIVE_SLUMP - r0) / (r1 - r0)
            sigma = math.exp(math.log(s0) + w * (math.log(s1) - math.log(s0)))
            return {
                "targetRelativeSlump": TARGET_RELATIVE_SLUMP,
                "yieldStress": sigma,
                "bracket": [s0, s1],
                "fullSizeYieldStress": sigma / scale,
            }
    return None


def plot(runs: list[dict], path: Path, level: str, calibration: dict | None) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    runs = sorted(runs, key=lambda r: r["yieldStress"])
    rest = [r for r in runs if r["atRest"]]
    moving = [r for r in runs if not r["atRest"]]
    fig, ax = plt.subplots(figsize=(6, 4))
    for key, marker, colour, label in (
        ("relativeSlump", "o", "C0", "slump / cone height"),
        ("relativeSpread", "s", "C1", "spread / cone base"),
    ):
        x = [max(r["yieldStress"], 1.0) for r in rest]
        ax.plot(x, [r[key] for r in rest], marker + "-", color=colour, label=label)
        if moving:
            x = [max(r["yieldStress"], 1.0) for r in moving]
            still = label.split()[0] + ", still moving"
            ax.plot(x, [r[key] for r in moving], marker, mfc="none", color=colour, label=still)
    ax.axhline(TARGET_RELATIVE_SLUMP, color="C0", ls=":", label="seed 001: 121/300")
    ax.axhline(SEED_SPREAD / SEED_CONE_BOTTOM, color="C1", ls=":", label="seed 001: 267/200")
    if calibration:
        sigma = calibration["yieldStress"]
        ax.axvline(sigma, color="0.5", ls="--", label=f"calibrated: {sigma:.0f} Pa")
    ax.set_xscale("log")
    ax.set_xlabel("paste yield stress sigma_y [Pa] (0 plotted at 1)")
    ax.set_ylabel("relative slump, spread [-]")
    ax.set_title(f"slump test, level {level}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", choices=("quick", "full"), default="quick")
    parser.add_argument("--yield-stress", type=float, nargs="+", required=True)
    parser.add_argument("--viscosity", type=float, nargs="*", default=[])
    parser.add_argument(
        "--flow-time", type=float, default=None, help="slump/flowTime [s] (full-cone time)"
    )
    parser.add_argument(
        "--max-flow-time",
        type=float,
        default=3.0,
        help="a run not at rest is rerun with 3 x its flow time up to this [s] (full-cone time)",
    )
    parser.add_argument("--work", type=Path, default=Path("slump_calibration"))
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument(
        "--reuse", action="store_true", help="read finished runs in --work instead of rerunning"
    )
    args = parser.parse_args()

    args.work.mkdir(parents=True, exist_ok=True)
    runs, superseded = [], []
    for viscosity in args.viscosity or [None]:
        for sigma in args.yield_stress:
            flow = args.flow_time
            result = run_one(args.work.resolve(), args.level, sigma, viscosity, flow, args.reuse)
            while not result["atRest"] and 3 * result["flowTime"] <= args.max_flow_time + 1e-9:
                print(
                    f"sigma_y {sigma:g} Pa: still moving after flowTime "
                    f"{result['flowTime']:g} s, again at 3 x",
                    flush=True,
                )
                flow = 3 * result["flowTime"]
                superseded.append(result)
                result = run_one(
                    args.work.resolve(), args.level, sigma, viscosity, flow, args.reuse
                )
            runs.append(result)
            print(
                f"sigma_y {sigma:g} Pa, mu_p {result['plasticViscosity']:g} Pa s: slump "
                f"{result['slump'] * 1e3:.1f} mm ({result['relativeSlump']:.3f}), spread "
                f"{result['spread'] * 1e3:.1f} mm ({result['relativeSpread']:.3f}), "
                f"flowTime {result['flowTime']:g} s, "
                f"{'at rest' if result['atRest'] else 'STILL MOVING'} (95 % below "
                f"{result['speed95']:.1e} m/s), "
                f"{result['wallSeconds']:.0f} s at load {result['loadAverage']:.1f}",
                flush=True,
            )
    scale = runs[0]["coneScale"]
    default_mu = [r for r in runs if r["plasticViscosity"] == runs[0]["plasticViscosity"]]
    report = {
        "study": "slump test over the paste yield stress (scripts/slump_calibration.py)",
        "level": args.level,
        "seed001": {"slump": SEED_SLUMP, "spread": SEED_SPREAD, "coneHeight": SEED_CONE_HEIGHT},
        "runs": runs,
        "stillMovingRunsRepeated": superseded,
        "calibration": calibrate(default_mu, scale),
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_atomically(args.out, json.dumps(report, indent=2) + "\n")
    table = args.out.with_suffix(".csv")
    columns = ["yieldStress", "plasticViscosity", "flowTime", "timeStep", "slump", "spread",
               "relativeSlump", "relativeSpread", "particles", "speed95", "fractionMoving",
               "atRest", "wallSeconds"]  # fmt: skip
    rows = io.StringIO()
    writer = csv.writer(rows, lineterminator="\n")
    writer.writerow(columns)
    for r in runs:
        writer.writerow([r[c] for c in columns])
    write_atomically(table, rows.getvalue())
    plot(runs, args.out.with_suffix(".png"), args.level, report["calibration"])
    print(f"calibration: {report['calibration']}")
    print(f"written {args.out}, {table}, {args.out.with_suffix('.png')}")


if __name__ == "__main__":
    main()
