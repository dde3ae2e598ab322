"""Command line: ``python -m runcontrol <command> CASE ...`` (used by scripts/RunFunctions).

Commands
--------
diff-params OLD NEW [SECTION ...]
    Print ``section/key: old -> new`` for each parameter that differs between two
    parameter files (only the given top-level sections, if any).
start CASE --step NAME --np N [--resume | --clear]
    Begin an attempt of a solver step: with --resume, from the newest complete
    checkpoint if there is one (removing what was written after it); with --clear (or
    no checkpoint), remove the outputs of an earlier attempt first. Appends the
    ledger's start line and prints ``resume T`` or ``fresh``.
end CASE --step NAME --exit-code RC --wall S
    End the attempt: the ledger's end line, DEM/post/particles.vtk.series; prints the
    status (completed; checkpointed: exit status 75; failed).
checkpoint CASE
    Print the time of the newest complete checkpoint (nothing if none).
series CASE
    Write DEM/post/particles.vtk.series.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from casesetup.errors import ParameterError

from runcontrol import checkpoints, ledger, series
from runcontrol.params import parameter_changes


def _start(case: Path, step: str, n_procs: int, resume: bool, clear: bool) -> str:
    found = checkpoints.latest(case) if resume else None
    if found is not None:
        removed = checkpoints.prepare_resume(case, found)
        ledger.start_attempt(case, step, n_procs, found.time, removed)
        return f"resume {found.name}"
    removed = checkpoints.clear_attempt(case) if (clear or resume) else []
    ledger.start_attempt(case, step, n_procs, None, removed)
    return "fresh"


def _end(case: Path, step: str, exit_code: int, wall: float) -> str:
    found = checkpoints.latest(case)
    reached = found.time if found else None
    status = ledger.end_attempt(case, step, exit_code, wall, reached)
    post = case / "DEM" / "post"
    if post.is_dir():
        series.write_series(post)
    return status


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m runcontrol")
    sub = parser.add_subparsers(dest="command", required=True)
    diff = sub.add_parser("diff-params", help="parameters that differ between two files")
    diff.add_argument("old", type=Path)
    diff.add_argument("new", type=Path)
    diff.add_argument("sections", nargs="*")
    start = sub.add_parser("start", help="begin an attempt of a solver step")
    start.add_argument("case", type=Path)
    start.add_argument("--step", required=True)
    start.add_argument("--np", type=int, default=1)
    mode = start.add_mutually_exclusive_group()
    mode.add_argument("--resume", action="store_true")
    mode.add_argument("--clear", action="store_true")
    end = sub.add_parser("end", help="end an attempt of a solver step")
    end.add_argument("case", type=Path)
    end.add_argument("--step", required=True)
    end.add_argument("--exit-code", type=int, required=True)
    end.add_argument("--wall", type=float, required=True)
    for name in ("checkpoint", "series"):
        sub.add_parser(name).add_argument("case", type=Path)
    args = parser.parse_args(argv)
    try:
        if args.command == "diff-params":
            for line in parameter_changes(args.old, args.new, args.sections or None):
                print(line)
        elif args.command == "start":
            print(_start(args.case, args.step, args.np, args.resume, args.clear))
        elif args.command == "end":
            print(_end(args.case, args.step, args.exit_code, args.wall))
        elif args.command == "checkpoint":
            found = checkpoints.latest(args.case)
            if found is not None:
                print(found.name)
        elif args.command == "series":
            out = series.write_series(args.case / "DEM" / "post")
            print(out if out else "no particle snapshots")
    except (ParameterError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
