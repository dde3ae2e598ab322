"""Command line: ``python -m casesetup.shooting <command> CASE_DIR``.

Commands
--------
check CASE_DIR
    Print the shooting plan and the time-step check (:mod:`.contacts`); exit 3 if the
    step is unsafe.
prepare CASE_DIR
    ``check``, then write ``DEM/contactTables.lmp`` (the contact family's tables) and
    ``DEM/shooting/`` (target wall, segments, ``segments.json``; :mod:`.particles`).
slump-prepare CASE_DIR
    The slump test of the scene's concrete (:mod:`.slump`): check the step, then write
    the LIGGGHTS variables, contact tables, particle templates, cone and floor.
slump-scene CASE_DIR
    Print the scene case whose concrete the slump case tests (``concrete/scene``).

Slump and spread of the finished run: ``python -m postprocessing.slump CASE_DIR``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from casesetup.errors import ParameterError
from casesetup.liggghts_variables import write_atomic
from casesetup.parameters import CaseParameters, load_parameters
from casesetup.shooting.contacts import check_time_step, contact_tables
from casesetup.shooting.particles import write_particles
from casesetup.shooting.plan import shooting_plan
from casesetup.shooting.slump import prepare as prepare_slump
from casesetup.shooting.slump import scene_case

EXIT_BAD_INPUT = 2
EXIT_UNSAFE_STEP = 3


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m casesetup.shooting")
    sub = parser.add_subparsers(dest="command", required=True)
    for name, text in (
        ("check", "print the shooting plan and check the time step"),
        ("prepare", "check, then write the contact tables and the particle data files"),
        ("slump-prepare", "slump test of the scene's concrete: check, write the inputs"),
        ("slump-scene", "print the scene case whose concrete the slump case tests"),
    ):
        sub.add_parser(name, help=text).add_argument("case", type=Path)
    args = parser.parse_args(argv)
    try:
        params = load_parameters(args.case)
        if args.command.startswith("slump-"):
            return _slump(args.command, params, args.case)
        print(shooting_plan(params).summary())
        check = check_time_step(params)
        print(check.report())
        if not check.ok:
            print(f"error: {params.source}: {check.refusal()}", file=sys.stderr)
            return EXIT_UNSAFE_STEP
        if args.command == "prepare":
            tables = args.case / "DEM" / "contactTables.lmp"
            header = f"# Generated from {params.source.name} by casesetup.shooting; do not edit.\n"
            write_atomic(tables, header + contact_tables(params).lammps())
            manifest = write_particles(params, args.case)
            print(
                f"wrote {tables} and {args.case / 'DEM' / 'shooting'}: {manifest['targetBalls']} "
                f"target balls, {len(manifest['segments'])} segments, "
                f"{sum(s['particles'] for s in manifest['segments'])} particles"
            )
    except (ParameterError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0


def _slump(command: str, params: CaseParameters, case: Path) -> int:
    if command == "slump-scene":
        print(scene_case(params))
        return 0
    check, files = prepare_slump(params, case)
    print(check.report())
    if not check.ok:
        print(f"error: {params.source}: {check.refusal()}", file=sys.stderr)
        return EXIT_UNSAFE_STEP
    print("wrote " + ", ".join(str(f.relative_to(case)) for f in files))
    return 0


if __name__ == "__main__":
    sys.exit(main())
