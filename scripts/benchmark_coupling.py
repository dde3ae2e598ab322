"""Benchmark: cost of the CFD-DEM exchange against particle count and MPI ranks.

Runs the fixed-cloud test case (tests/cases/couplingVoidFraction) in frozen air for a
few coupling steps with clouds of increasing size, at np 1 and np 2, and reads the
solver's own timing split (postProcessing/cfdDemCoupling/summary.json, CPU seconds of the
master rank per part). The exchange is
point-to-point (each particle goes only to the ranks whose sub-mesh box holds it), so
its cost should grow linearly with the particle count and split across ranks.

Usage: python scripts/benchmark_coupling.py [--out docs/benchmarks/coupling_exchange.json]
Prints a table and writes the figures as JSON. Timings are wall-clock on this machine:
compare ratios within one run, not absolute numbers across machines.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests"), str(ROOT / "scripts")]

from conftest import copy_case, run, set_parameters  # noqa: E402
from profile_coupling import GROUPS  # noqa: E402

from postprocessing.atomic import write_atomically  # noqa: E402

CLOUDS = [  # (box side [m], cloud side [m], solid fraction of the cloud)
    (0.16, 0.08, 0.25),
    (0.32, 0.16, 0.25),
    (0.48, 0.24, 0.25),
]
STEPS = 20
EXCHANGE = GROUPS["exchange"]


def measure(work: Path, box: float, cloud: float, fraction: float, np_: int) -> dict:
    name = f"box{box}_np{np_}"
    case = copy_case(ROOT / "tests" / "cases" / "couplingVoidFraction", work, name)
    dt = 1e-3
    set_parameters(
        case,
        {
            "box/size": box,
            "box/cells": 32,
            "box/cloudSize": cloud,
            "box/cloudSolidFraction": fraction,
            "cfdDem/endTime": STEPS * dt,
            "cfdDem/writeInterval": 1.0,
        },
    )
    run(["./Allrun", "-parallel"] if np_ == 2 else ["./Allrun"], case, timeout=3600)
    summary = json.loads((case / "postProcessing" / "cfdDemCoupling" / "summary.json").read_text())
    cpu = summary["cpuTime"]  # master rank; wall times include waiting for a shared core
    steps = summary["nSteps"]
    row = {
        "np": np_,
        "nParticles": summary["nParticlesEnd"],
        "cells": 32**3,
        "steps": steps,
        "exchangePerStep": sum(cpu[p] for p in EXCHANGE) / steps,
        "demPerStep": cpu["DEM"] / steps,
        "loadAverage": summary["loadAverage"],
    }
    row.update({f"{p}PerStep": cpu[p] / steps for p in EXCHANGE})
    return row


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "docs/benchmarks/coupling_exchange.json")
    args = parser.parse_args()

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for box, cloud, fraction in CLOUDS:
            for np_ in (1, 2):
                rows.append(measure(Path(tmp), box, cloud, fraction, np_))
                r = rows[-1]
                print(
                    f"np {r['np']}  particles {r['nParticles']:6d}  exchange "
                    f"{1e3 * r['exchangePerStep']:8.2f} cpu ms/step ("
                    + ", ".join(f"{p} {1e3 * r[p + 'PerStep']:.2f}" for p in EXCHANGE)
                    + f")  per particle {1e6 * r['exchangePerStep'] / r['nParticles']:.2f} us",
                    flush=True,
                )
    result = {"machine": platform.node(), "processor": platform.processor(), "rows": rows}
    write_atomically(args.out, json.dumps(result, indent=2) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
