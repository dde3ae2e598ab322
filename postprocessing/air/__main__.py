"""Command line of the air metrics (:mod:`postprocessing.air`)::

python -m postprocessing.air check CASE     # refuse bad air/cfd parameters
python -m postprocessing.air metrics CASE [--time T]
python -m postprocessing.air supply CASE    # constant/airSupply: rho U_in A_inlet
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from casesetup import ParameterError

from postprocessing.air.flows import SUPPLY_FILE, write_air_supply
from postprocessing.air.metrics import NEAR_WALL_DISTANCE, air_metrics
from postprocessing.air.output import summary, write_air_metrics
from postprocessing.air.scene import check_parameters

if TYPE_CHECKING:
    pass


def main(argv: list[str] | None = None) -> int:
    """Command line; returns the exit status (1 with a one-line message on bad input)."""
    from postprocessing.errors import PostprocessingError

    parser = argparse.ArgumentParser(prog="python -m postprocessing.air", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    check = commands.add_parser("check", help="check the air and cfd parameters of a case")
    check.add_argument("case", type=Path)
    metrics = commands.add_parser("metrics", help="write postProcessing/air/<time>/")
    metrics.add_argument("case", type=Path)
    metrics.add_argument("--time", help="written time (default: the latest)")
    metrics.add_argument(
        "--near-wall-distance", type=float, default=NEAR_WALL_DISTANCE, help="d_w [m]"
    )
    supply = commands.add_parser("supply", help=f"write {SUPPLY_FILE}: rho U_in A_inlet")
    supply.add_argument("case", type=Path)
    args = parser.parse_args(argv)
    try:
        if args.command == "check":
            for warning in check_parameters(args.case):
                print(f"warning: {warning}")
            print(f"{args.case}: air and cfd parameters OK")
        elif args.command == "supply":
            flow = write_air_supply(args.case)
            print(f"{args.case / SUPPLY_FILE}: air_supplyMassFlowRate {flow:.10g} kg/s")
        else:
            result = air_metrics(args.case, args.time, args.near_wall_distance)
            paths = write_air_metrics(result)
            print(summary(result))
            print(f"  written: {', '.join(str(p) for p in paths)}")
    except (ParameterError, PostprocessingError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
