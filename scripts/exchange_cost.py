"""Benchmark from finished runs: cost of each part of a coupling step against particle count.

Reads the per-step log of coupled runs (``postProcessing/cfdDemCoupling/<start>/coupling.dat``,
whose ``wall<Part>`` and ``cpu<Part>`` columns are the seconds of each step in each part,
scripts/profile_coupling.py) and splits the steps into bins of the number of particles
in the domain. Per bin and per run it gives the mean CPU time per coupling step of the
CFD (PIMPLE: UEqn + pEqn + turbulence + cfdOther), the DEM (LIGGGHTS), particle location
(cell search), the void fraction (deposit and clipping), the drag (interpolation,
evaluation, deposit), the smoothing solves and the communication between ranks; the
exchange is the sum of the last five. Runs at np 1 and np 2 of the same case compare the
ranks; the bins compare particle counts within one run. CPU times, because wall times on
a shared machine include waiting for a core (these machines are noisy: compare ratios,
not absolute times).

Usage: python scripts/exchange_cost.py RUN [RUN ...] [--bins 6] [--out FILE.json]
(through `source scripts/env.sh`)
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
from pathlib import Path

import numpy as np
from profile_coupling import GROUPS, read_coupling_log

from postprocessing.atomic import write_atomically

EXCHANGE = GROUPS["exchange"]
PARTS = ("CFD", "DEM", *EXCHANGE)


def step_costs(run: Path, edges: np.ndarray) -> list[dict]:
    """Mean CPU time per step of each part, per particle-count bin [s]."""
    log = read_coupling_log(run)

    def cpu(part: str) -> np.ndarray:
        return log["cpu" + part[0].upper() + part[1:]]

    per_step = {part: cpu(part) for part in ("DEM", *EXCHANGE)}
    per_step["CFD"] = sum(cpu(p) for p in GROUPS["CFD"])
    particles = log["nParticles"]
    rows = []
    for low, high in itertools.pairwise(edges):
        sel = (particles >= low) & (particles < high)
        if not sel.any():
            continue
        row = {"particlesFrom": int(low), "particlesTo": int(high), "steps": int(sel.sum())}
        row["meanParticles"] = float(particles[sel].mean())
        row.update({part: float(per_step[part][sel].mean()) for part in PARTS})
        row["exchange"] = sum(row[part] for part in EXCHANGE)
        rows.append(row)
    return rows


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--bins", type=int, default=6)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args(argv)

    top = max(read_coupling_log(run)["nParticles"].max() for run in args.runs)
    edges = np.linspace(0, top + 1, args.bins + 1).round()
    result = {"runs": {}}
    print("run | particles | steps | " + " | ".join(PARTS) + " | exchange [cpu ms/step]")
    for run in args.runs:
        ranks = max(1, len(list(run.glob("processor[0-9]*"))))  # a killed run has no summary
        rows = step_costs(run, edges)
        result["runs"][str(run)] = {"nRanks": ranks, "bins": rows}
        for r in rows:
            ms = [1e3 * r[p] for p in (*PARTS, "exchange")]
            print(
                f"{run.name} np{ranks} | {r['meanParticles']:.0f} | {r['steps']} | "
                + " | ".join(f"{v:.1f}" for v in ms)
            )
    if args.out:
        write_atomically(args.out, json.dumps(result, indent=2) + "\n")
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
