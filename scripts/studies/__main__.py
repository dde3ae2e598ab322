"""Command line of the studies (docs/studies.md).

Commands
--------
ladder CASE [-o STUDY_DIR] [--np N] [--mesh-levels L ...] [--levels NAME ...]
       [--levels-file FILE] [--reference NAME] [--reference-metrics METRICS_JSON]
       [--end-time T] [--window T0 T1] [--plan-only] [--rerun] [--nice N]
    Plan the fidelity ladder of a coupled case (one clone per level under
    STUDY_DIR/levels, default CASE/studies/ladder), run the levels one after the other
    on this machine, then write the fidelity table, JSON and Pareto plot.
    ``--plan-only`` stops after the plan (``jobs.txt`` for a job array).
run-level STUDY_DIR (NAME | --index I) [--rerun] [--nice N]
    Run one level (a job array's task: ``--index $SLURM_ARRAY_TASK_ID``).
collect STUDY_DIR [--window T0 T1]
    Write the fidelity table, JSON and plot from the levels that have ended.
replicates --group NAME RUN... --group NAME RUN... [--json OUT]
    Two settings, each run with several insertion seeds: every headline metric's change
    of the second group's mean against the first's, with its standard error and z
    (studies/replicates.py), as a Markdown table; ``--json`` writes it.
stiff CASE [-o STUDY_DIR] [--cases NAME ...] [--end-time T] [--np N]
      [--check "VERB [OPTIONS]" ...] [--plan-only] [--rerun] [--nice N]
    The stiff and extreme suite (SPEC section 7): each case is checked before compute
    (refused with the check's message) or run and judged stable or not; writes
    STUDY_DIR/stiff.json and stiff.csv (default CASE/studies/stiff).

Exit status: 0 done; 1 a study could not be planned or collected (the message says why);
2 bad command line.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from casesetup import ParameterError, load_parameters

from studies import replicates, stiff
from studies.backends import LocalBackend
from studies.fidelity import collect
from studies.ladder import MESH_LEVELS, ladder_levels
from studies.plan import Level, load_study, plan_study
from studies.runner import level_by_index, run_level


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m studies", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)

    def common(p: argparse.ArgumentParser) -> None:
        p.add_argument("case", type=Path)
        p.add_argument("-o", "--output", type=Path, help="study directory")
        p.add_argument("--np", type=int, default=1, help="MPI ranks per run (default 1)")
        p.add_argument("--end-time", type=float, help="run/endTime of every level [s]")
        p.add_argument("--plan-only", action="store_true", help="plan, write jobs.txt, stop")
        p.add_argument("--rerun", action="store_true", help="run again levels that ended")
        p.add_argument("--nice", type=int, default=10, help="niceness of the runs (default 10)")

    ladder = sub.add_parser("ladder", help="the fidelity ladder of a coupled case")
    common(ladder)
    ladder.add_argument("--mesh-levels", nargs="+", default=list(MESH_LEVELS), metavar="L")
    ladder.add_argument("--levels", nargs="+", metavar="NAME", help="run only these levels")
    ladder.add_argument("--levels-file", type=Path, help="levels as JSON (docs/studies.md)")
    ladder.add_argument("--reference", help="reference level (default: reference)")
    ladder.add_argument("--reference-metrics", type=Path, metavar="METRICS_JSON")
    ladder.add_argument("--window", type=float, nargs=2, metavar=("T0", "T1"))

    one = sub.add_parser("run-level", help="run one level of a study")
    one.add_argument("study", type=Path)
    one.add_argument("name", nargs="?")
    one.add_argument("--index", type=int, help="0-based line of jobs.txt")
    one.add_argument("--rerun", action="store_true")
    one.add_argument("--nice", type=int, default=0)

    col = sub.add_parser("collect", help="fidelity table, JSON and plot of a study")
    col.add_argument("study", type=Path)
    col.add_argument("--window", type=float, nargs=2, metavar=("T0", "T1"))

    rep = sub.add_parser("replicates", help="two settings, several seeds each: change vs scatter")
    rep.add_argument(
        "--group",
        nargs="+",
        action="append",
        required=True,
        metavar="NAME RUN",
        help="a group's name, then its runs (each with report/metrics.json); give two",
    )
    rep.add_argument("--json", type=Path, help="write the comparison as JSON here")

    suite = sub.add_parser("stiff", help="the stiff and extreme suite (SPEC section 7)")
    common(suite)
    suite.add_argument("--cases", nargs="+", metavar="NAME", choices=stiff.CASE_NAMES)
    suite.add_argument(
        "--check",
        nargs="+",
        metavar="CHECK",
        default=list(stiff.PRE_RUN_CHECKS),
        help="python -m casesetup checks run before compute, each 'VERB [OPTIONS]' "
        "({np}: the ranks; default: " + ", ".join(repr(c) for c in stiff.PRE_RUN_CHECKS) + ")",
    )
    return parser


def _levels_from_file(path: Path) -> tuple[list[Level], str | None, str | None]:
    data = json.loads(path.read_text())
    levels = [
        Level(
            name=e["name"],
            axis=e.get("axis", "custom"),
            parameters=e.get("parameters", {}),
            description=e.get("description", ""),
            mesh_factor=e.get("meshFactor"),
            prepare=e.get("prepare"),
        )
        for e in data["levels"]
    ]
    return levels, data.get("reference"), data.get("base")


def _ladder(args: argparse.Namespace) -> int:
    backend = LocalBackend(np=args.np, nice=args.nice, rerun=args.rerun)
    output = args.output or args.case / "studies" / "ladder"
    if args.levels_file is not None:
        levels, reference, base = _levels_from_file(args.levels_file)
        shared = dict(backend.level_parameters())
        if args.end_time is not None:
            shared["run/endTime"] = args.end_time
        levels = [Level(**{**vars(lv), "parameters": {**shared, **lv.parameters}}) for lv in levels]
    else:
        params = load_parameters(args.case)
        levels = ladder_levels(params, args.mesh_levels, args.end_time, backend.level_parameters())
        reference, base = "reference", "base"
    reference = args.reference or reference
    study = plan_study(
        "ladder",
        args.case,
        output,
        levels,
        {lv.name: backend.allrun_command() for lv in levels},
        reference=reference,
        base=base,
        window=args.window,
        reference_metrics=args.reference_metrics,
        options={"backend": backend.name, "np": args.np, "nice": args.nice},
    )
    print(f"study {study.directory}: {len(study.levels)} levels ({', '.join(study.names)})")
    if args.plan_only:
        print(f"planned only; jobs: {Path(study.directory) / 'jobs.txt'}")
        return 0
    names = args.levels or [lv.name for lv in study.levels if lv.unavailable is None]
    backend.run(study, names)
    if study.reference_metrics is None and (
        study.reference is None
        or not (study.level_dir(study.reference) / "report" / "metrics.json").is_file()
    ):
        print(f"not collected: the reference level {study.reference} has not been run")
        return 0
    print(collect(study.directory).summary())
    return 0


def _run_level(args: argparse.Namespace) -> int:
    study = load_study(args.study)
    if (args.name is None) == (args.index is None):
        print("error: give a level NAME or --index I", file=sys.stderr)
        return 2
    name = args.name if args.name is not None else level_by_index(study, args.index).name
    if study.kind == "stiff":
        result = stiff.run_case(study, name, rerun=args.rerun, nice=args.nice)
        print(f"case {name}: {result['outcome']}")
        return 0
    result = run_level(args.study, name, rerun=args.rerun, nice=args.nice)
    print(f"level {name}: {result.status}")
    return 0


def _replicates(args: argparse.Namespace) -> int:
    if len(args.group) != 2 or any(len(g) < 3 for g in args.group):
        print(
            "error: give two --group NAME RUN RUN [RUN ...] (2 runs or more each)", file=sys.stderr
        )
        return 2
    (name_a, *a), (name_b, *b) = args.group
    if name_a == name_b:
        print(f"error: both --group are named {name_a!r}; give each its own name", file=sys.stderr)
        return 2
    runs_a, runs_b = [Path(run) for run in a], [Path(run) for run in b]
    groups = {name_a: runs_a, name_b: runs_b}
    rows = replicates.compare_replicates(runs_a, runs_b)
    print(replicates.table(rows, name_a, name_b))
    if args.json is not None:
        replicates.write_json(args.json, rows, groups)
        print(f"written: {args.json}")
    return 0


def _stiff(args: argparse.Namespace) -> int:
    backend = LocalBackend(np=args.np, nice=args.nice, rerun=args.rerun)
    output = args.output or args.case / "studies" / "stiff"
    study = stiff.plan_suite(
        args.case, output, backend, args.cases, end_time=args.end_time, checks=args.check
    )
    print(f"suite {study.directory}: {', '.join(study.names)}")
    if args.plan_only:
        return 0
    for name in study.names:
        result = stiff.run_case(study, name, rerun=args.rerun, nice=args.nice)
        print(f"case {name}: {result['outcome']}" + stiff.outcome_detail(result), flush=True)
    print(stiff.write_table(study).summary())
    return 0


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit status."""
    args = _parser().parse_args(argv)
    try:
        if args.command == "ladder":
            return _ladder(args)
        if args.command == "run-level":
            return _run_level(args)
        if args.command == "collect":
            print(collect(args.study, args.window).summary())
            return 0
        if args.command == "replicates":
            return _replicates(args)
        return _stiff(args)
    except (ParameterError, ValueError, KeyError, IndexError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
