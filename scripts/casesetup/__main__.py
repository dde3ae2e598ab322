"""Command line: ``python -m casesetup <command> CASE_DIR``.

Commands
--------
check CASE_DIR --run KIND [--np N] [--section-hashes]
    Refuse bad input before any compute (:mod:`casesetup.check`): every parameter a run
    of KIND (coupled, smoke, demOnly, slump, air) will use, on N MPI ranks; writes
    nothing. Every Allrun runs it first. With --section-hashes, also one line
    ``section-hash NAME HASH`` per parameter section (what the Allrun's steps record).
dem-variables CASE_DIR
    Write ``CASE_DIR/DEM/caseParameters.lmp`` from ``CASE_DIR/caseParameters``, with the
    derived DEM quantities (:mod:`casesetup.dem_derived`); logs the insertion chosen.
check-timestep CASE_DIR [--time-step DT]
    Check ``dem/timeStep`` (or DT) against the time-step guard
    (:mod:`casesetup.timestep_guard`); print every limit, exit 3 if the step is unsafe.
check-coupling CASE_DIR
    Check the coupled solver's settings (``cfdDem`` section) against the DEM step, the
    mesh level and the Courant number (:mod:`casesetup.coupling_checks`).
slump-geometry CASE_DIR
    Write the slump test's cone and floor, ``constant/geometry/{cone,floor}.stl``.

The slump and spread of a finished slump run are measured by ``python -m
postprocessing.slump CASE_DIR`` (a measurement, so post-processing).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from casesetup import slump
from casesetup.check import RUN_KINDS, check_case, run_control_hash, section_hashes
from casesetup.coupling_checks import check_coupling
from casesetup.errors import ParameterError
from casesetup.insertion import insertion_plan
from casesetup.liggghts_variables import write_variables
from casesetup.parameters import load_parameters
from casesetup.timestep_guard import TimestepError, timestep_limits

EXIT_BAD_INPUT = 2
EXIT_UNSAFE_STEP = 3


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m casesetup")
    sub = parser.add_subparsers(dest="command", required=True)
    chk = sub.add_parser("check", help="refuse bad input before any compute")
    chk.add_argument("case", type=Path)
    chk.add_argument("--run", required=True, choices=RUN_KINDS, help="what the Allrun runs")
    chk.add_argument("--np", type=int, default=1, help="MPI ranks of the run")
    chk.add_argument("--section-hashes", action="store_true", help="print section hashes")
    dem = sub.add_parser("dem-variables", help="write DEM/caseParameters.lmp")
    dem.add_argument("case", type=Path)
    guard = sub.add_parser("check-timestep", help="check the DEM step against the guard")
    guard.add_argument("case", type=Path)
    guard.add_argument("--time-step", type=float, help="check this step instead of dem/timeStep")
    for name, text in (
        ("check-coupling", "check the cfdDem settings of a coupled case"),
        ("slump-geometry", "write the slump test's cone and floor STL"),
    ):
        sub.add_parser(name, help=text).add_argument("case", type=Path)
    args = parser.parse_args(argv)

    try:
        if args.command == "check":
            print(check_case(args.case, args.run, args.np).text())
            if args.section_hashes:
                params = load_parameters(args.case)
                for name, digest in section_hashes(params).items():
                    print(f"section-hash {name} {digest}")
                print(f"run-control-hash {run_control_hash(params)}")
            return 0
        params = load_parameters(args.case)
        if args.command == "dem-variables":
            out = args.case / "DEM" / "caseParameters.lmp"
            write_variables(params, out)
            if params.has("particles/massRate") and params.has("geometry"):
                print(insertion_plan(params).summary())
            print(f"wrote {out}")
        elif args.command == "check-timestep":
            check = timestep_limits(params, args.time_step)
            print(check.report())
            if not check.ok:
                raise TimestepError(f"{params.source}: {check.refusal()}")
        elif args.command == "check-coupling":
            print(check_coupling(params).report())
        elif args.command == "slump-geometry":
            for path in slump.write_geometry(params, args.case):
                print(f"wrote {path}")
    except TimestepError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_UNSAFE_STEP
    except (ParameterError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0


if __name__ == "__main__":
    sys.exit(main())
