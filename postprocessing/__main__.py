"""Command line: ``python -m postprocessing report RUN_DIR`` and ``compare RUN_DIR... -o DIR``.

Ends with a one-line summary; an unusable input prints one line naming the file and
exits with status 1.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from casesetup import ParameterError

from postprocessing.errors import PostprocessingError


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m postprocessing", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    report = commands.add_parser("report", help="write RUN_DIR/report/ for one run")
    report.add_argument("run_dir", type=Path)
    report.add_argument(
        "--times",
        type=float,
        nargs="+",
        metavar="T",
        help="times [s] of the particle renders (nearest snapshot)",
    )
    report.add_argument("--no-renders", action="store_true", help="skip the pyvista renders")
    report.add_argument(
        "--window",
        type=float,
        nargs=2,
        metavar=("T0", "T1"),
        help="analysis window [s] of the steady metrics (default: the steady jet detected)",
    )
    report.add_argument(
        "--fidelity",
        type=Path,
        metavar="FIDELITY_JSON",
        help="study result for the fidelity section (default: RUN_DIR/studies/*/fidelity.json)",
    )
    compare = commands.add_parser("compare", help="put several runs side by side")
    compare.add_argument("run_dirs", type=Path, nargs="+")
    compare.add_argument("-o", "--output", type=Path, required=True, help="output directory")
    compare.add_argument(
        "--rebuild",
        action="store_true",
        help="rebuild every run's report first (default: only missing ones)",
    )
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit status."""
    args = _parser().parse_args(argv)
    from postprocessing.rundata import ReportOptions

    try:
        if args.command == "report":
            from postprocessing.report import build_report

            options = ReportOptions(
                render_times=tuple(args.times) if args.times else None,
                renders=not args.no_renders,
                window=tuple(args.window) if args.window else None,
                fidelity=args.fidelity,
            )
            print(build_report(args.run_dir, options).summary())
        else:
            from postprocessing.compare import compare_runs

            print(compare_runs(args.run_dirs, args.output, rebuild=args.rebuild).summary())
    except (PostprocessingError, ParameterError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
