"""Benchmark: per-rank cost of each part of a coupling step against particles, cells and ranks.

Runs the periodic box of tests/cases/couplingMomentum (uniform cubic cells, particles of
1 mm filling the whole box, launched at 10 m/s through still air, WenYuA, diffusion
smoothing, rankBoxes routing, walk locate) for a few CFD steps at each particle count,
mesh and rank count given, and writes the mean CPU seconds per CFD step of rank 0 in each
part (coupling.dat's ``cpu<Part>`` columns, scripts/profile_coupling.py), skipping the
first steps (octree and solver set-up). The particles fill the box uniformly, so the
ranks carry equal shares (``simple`` decomposition along x). With serial runs on two
meshes and two particle counts or more it also fits the per-particle and per-cell
coefficients of the cost model of docs/coupling.md ("Scaling").

Usage: python scripts/exchange_scaling.py WORKDIR [--particles 1000 10000 50000]
       [--cells 10 20] [--ranks 1 2] [--steps 40] [--out FILE.json]
(through `source scripts/env.sh`; `--cells n` is n x n cells across and 4n along)
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
from casesetup import set_parameters
from profile_coupling import GROUPS, read_coupling_log

from postprocessing.atomic import write_atomically

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "tests" / "cases" / "couplingMomentum"
PARTS = ("UEqn", "pEqn", "cfdOther", "DEM", *GROUPS["exchange"])
SKIP = 5  # first steps: octree, tetrahedral decomposition, GAMG agglomeration
DELTA_T = 2.5e-4  # Courant number below 0.6 on the finer mesh at 10 m/s


def run_case(work: Path, particles: int, cells: int, ranks: int, steps: int) -> Path:
    """Run one box case; return its directory."""
    case = work / f"n{particles}_c{cells}_np{ranks}"
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(CASE, case)
    set_parameters(
        case,
        {
            "box/length": 0.4,
            "box/width": 0.1,
            "box/cellsAlong": 4 * cells,
            "box/cellsAcross": cells,
            "box/slabStart": 0,
            "box/slabEnd": 0.4,
            "dem/nParticles": particles,
            "dem/launchSpeed": 10,
            "cfdDem/deltaT": DELTA_T,
            "cfdDem/endTime": steps * DELTA_T,
            "cfdDem/writeInterval": steps * DELTA_T,
        },
    )
    cmd = ["./Allrun"] + (["-parallel"] if ranks > 1 else [])
    if ranks > 2:
        raise SystemExit("the case's decomposeParDict is for 2 ranks")
    subprocess.run(cmd, cwd=case, check=True, capture_output=True)
    return case


def step_costs(case: Path) -> dict[str, float]:
    """Mean CPU seconds per CFD step of rank 0 in each part, after the first steps."""
    log = read_coupling_log(case)
    costs = {p: float(log["cpu" + p[0].upper() + p[1:]][SKIP:].mean()) for p in PARTS}
    costs["iterP"] = float(log["iterP"][SKIP:].mean())
    costs["iterSmoothing"] = float(log["iterSmoothing"][SKIP:].mean())
    costs["nDemSteps"] = float(log["nDemSteps"][SKIP:].mean())
    return costs


def fit(rows: list[dict]) -> dict[str, float]:
    """Least-squares coefficients of the serial per-part costs (docs/coupling.md, Scaling).

    Per particle [s]: locate, voidFraction, drag, communication; per particle and DEM step:
    DEM; per cell: UEqn + pEqn + cfdOther (CFD), smoothing; each with a constant per step
    (``<part>PerStep``).
    """
    serial = [r for r in rows if r["ranks"] == 1]
    n = np.array([r["particles"] for r in serial], float)
    c = np.array([r["cells"] for r in serial], float)
    out = {}
    for name, x, parts in (
        ("locatePerParticle", n, ("locate",)),
        ("voidFractionPerParticle", n, ("voidFraction",)),
        ("dragPerParticle", n, ("drag",)),
        ("communicationPerParticle", n, ("communication",)),
        ("smoothingPerCell", c, ("smoothing",)),
        ("cfdPerCell", c, ("UEqn", "pEqn", "cfdOther")),
    ):
        y = np.array([sum(r[p] for p in parts) for r in serial])
        slope, const = np.polyfit(x, y, 1)
        out[name], out[name.split("Per")[0] + "PerStep"] = float(slope), float(const)
    dem_steps = np.array([r["nDemSteps"] for r in serial])
    y = np.array([r["DEM"] for r in serial]) / dem_steps
    slope, const = np.polyfit(n, y, 1)
    out["demPerParticleStep"], out["demConstantPerStep"] = float(slope), float(const)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("work", type=Path)
    parser.add_argument("--particles", type=int, nargs="+", default=[1000, 10000, 50000])
    parser.add_argument("--cells", type=int, nargs="+", default=[10, 20])
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--steps", type=int, default=40)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args(argv)

    args.work.mkdir(parents=True, exist_ok=True)
    rows = []
    print("particles | cells | ranks | " + " | ".join(PARTS) + " [cpu ms/step, rank 0]")
    for cells in args.cells:
        for particles in args.particles:
            for ranks in args.ranks:
                case = run_case(args.work, particles, cells, ranks, args.steps)
                row = {"particles": particles, "cells": 4 * cells**3, "ranks": ranks}
                row.update(step_costs(case))
                rows.append(row)
                print(
                    f"{particles} | {row['cells']} | {ranks} | "
                    + " | ".join(f"{1e3 * row[p]:.2f}" for p in PARTS)
                    + f" | iterP {row['iterP']:.0f} iterSmoothing {row['iterSmoothing']:.0f}",
                    flush=True,
                )
    result = {"case": str(CASE.relative_to(ROOT)), "steps": args.steps, "rows": rows}
    if 1 in args.ranks and len(args.particles) > 1 and len(args.cells) > 1:
        result["fit"] = fit(rows)
        print(json.dumps(result["fit"], indent=2))
    if args.out:
        write_atomically(args.out, json.dumps(result, indent=2) + "\n")
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
