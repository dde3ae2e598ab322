"""Several runs side by side (e.g. a sweep of wall distance), from their metrics.json.

Writes ``comparison.csv`` and ``comparison.json`` (one row per run), the figures rebound
ratio vs wall distance and particle speed vs size, and an ``index.html``, all into the
output directory, which is swapped in complete like a run's report.
"""

from __future__ import annotations

import json
import shutil
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass
from html import escape
from pathlib import Path
from typing import Any

from postprocessing import figures
from postprocessing.errors import CorruptInputError
from postprocessing.report import REPORT_DIR, REPORT_FORMAT, build_report
from postprocessing.schema import metric_columns
from postprocessing.sections import write_csv

WALL_DISTANCE = "geometry/wallDistance"


@dataclass(frozen=True)
class ComparisonResult:
    """What `compare_runs` wrote: the directory, the runs and the figures."""

    directory: Path
    runs: list[str]
    varying: list[str]
    figures: list[str]
    seconds: float

    def summary(self) -> str:
        """One line for the terminal."""
        return (
            f"comparison {self.directory / 'index.html'}: {len(self.runs)} runs, "
            f"varying {', '.join(self.varying) or 'nothing'}; "
            f"figures {', '.join(self.figures) or 'none'}"
            f" ({self.seconds:.1f} s)"
        )


def load_metrics(run_dir: Path) -> dict[str, Any]:
    """Read a run's ``report/metrics.json``.

    Raises
    ------
    CorruptInputError
        The file is not JSON or not a report of this format.
    """
    path = run_dir / REPORT_DIR / "metrics.json"
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise CorruptInputError(path, f"cannot read the report's metrics: {exc}") from exc
    if data.get("format") != REPORT_FORMAT:
        raise CorruptInputError(path, f"not a {REPORT_FORMAT} file")
    return data


def _get(data: dict[str, Any], *keys: str | int) -> Any:
    for key in keys:
        try:
            data = data[key]
        except (KeyError, IndexError, TypeError):
            return None
    return data


def comparison_row(metrics: dict[str, Any], varying: Sequence[str]) -> dict[str, Any]:
    """The headline metrics of one run (keys of docs/report.md, section "Comparison"):
    the varying parameters, the wall distance, and each metric the schema gives an
    ``x-column`` (``postprocessing/metrics.schema.json``)."""
    params = metrics.get("caseParameters") or {}
    row: dict[str, Any] = {
        "run": _get(metrics, "run", "name"),
        "directory": _get(metrics, "run", "directory"),
    }
    row.update({name: params.get(name) for name in varying})
    row["wallDistance"] = params.get(WALL_DISTANCE)
    row.update({column: _get(metrics, *keys) for column, keys in metric_columns().items()})
    for entry in _get(metrics, "particles", "byClass") or []:
        row[f"peakMeanSpeedAlongX_{entry['diameter'] * 1e3:g}mm"] = entry["peakMeanSpeedAlongX"]
    for entry in _get(metrics, "rebound", "byClass") or []:
        row[f"reboundRatio_{entry['diameter'] * 1e3:g}mm"] = entry["ratio"]
    return row


def compare_runs(
    run_dirs: Sequence[str | Path], output: str | Path, rebuild: bool = False
) -> ComparisonResult:
    """Compare runs: one table row each, and the sweep figures.

    A run without ``report/metrics.json`` (or every run, with ``rebuild``) gets its
    report built first. Parameters that differ between the runs' caseParameters are
    listed as columns. Rebound ratio is plotted against ``geometry/wallDistance`` (with
    seed 000's values) when some run has one; the peak of the mean speed along x against
    particle size for every run that has particles.

    Parameters
    ----------
    run_dirs : sequence of str or Path
    output : str or Path
        Directory to write (replaced when complete).
    rebuild : bool, default: False

    Returns
    -------
    ComparisonResult

    Raises
    ------
    postprocessing.PostprocessingError
        A run cannot be reported, or a report's metrics cannot be read.
    """
    start = time.perf_counter()
    runs = [Path(r).resolve() for r in run_dirs]
    reports = []
    for run in runs:
        if rebuild or not (run / REPORT_DIR / "metrics.json").is_file():
            build_report(run)
        reports.append(load_metrics(run))
    all_params = [r.get("caseParameters") or {} for r in reports]
    names = sorted({k for p in all_params for k in p})
    varying = [n for n in names if len({json.dumps(p.get(n)) for p in all_params}) > 1]
    rows = [comparison_row(r, varying) for r in reports]
    columns = list(dict.fromkeys(k for row in rows for k in row))

    output = Path(output).resolve()
    output.parent.mkdir(parents=True, exist_ok=True)
    scratch = Path(tempfile.mkdtemp(prefix=f".{output.name}.tmp-", dir=output.parent))
    try:
        write_csv(
            scratch / "comparison.csv", columns, *[[row.get(c) for row in rows] for c in columns]
        )
        made = _figures(rows, reports, scratch)
        _write_index(scratch / "index.html", columns, rows, made)
        (scratch / "comparison.json").write_text(
            json.dumps(
                {"format": "shotcrete-comparison", "version": 1, "varying": varying, "runs": rows},
                indent=2,
            )
            + "\n"
        )
        if output.exists():
            shutil.rmtree(output)
        scratch.rename(output)
    except BaseException:
        shutil.rmtree(scratch, ignore_errors=True)
        raise
    return ComparisonResult(
        directory=output,
        runs=[str(r["run"]) for r in rows],
        varying=varying,
        figures=made,
        seconds=time.perf_counter() - start,
    )


def _figures(rows: list[dict[str, Any]], reports: list[dict[str, Any]], out: Path) -> list[str]:
    made = []
    with_ratio = [
        r for r in rows if r["reboundRatio"] is not None and r["wallDistance"] is not None
    ]
    if with_ratio:
        with_ratio.sort(key=lambda r: r["wallDistance"])
        figures.rebound_vs_distance(
            [r["wallDistance"] for r in with_ratio],
            [r["reboundRatio"] for r in with_ratio],
            out / "rebound_vs_distance.png",
        )
        made.append("rebound_vs_distance.png")
    with_speed = [
        (row, rep)
        for row, rep in zip(rows, reports, strict=True)
        if _get(rep, "particles", "byClass")
    ]
    if with_speed:
        classes = [e["diameter"] for e in with_speed[0][1]["particles"]["byClass"]]
        speeds = [[_class_value(rep, d) for d in classes] for _, rep in with_speed]
        figures.speed_vs_size(
            [str(row["run"]) for row, _ in with_speed], classes, speeds, out / "speed_vs_size.png"
        )
        made.append("speed_vs_size.png")
    return made


def _class_value(report: dict[str, Any], diameter: float) -> float | None:
    for entry in report["particles"]["byClass"]:
        if abs(entry["diameter"] - diameter) < 1e-9:
            return entry["peakMeanSpeedAlongX"]
    return None


def _write_index(
    path: Path, columns: list[str], rows: list[dict[str, Any]], made: list[str]
) -> None:
    def cell(value: Any) -> str:
        if isinstance(value, float):
            return f"{value:.4g}"
        return escape("n/a" if value is None else str(value))

    head = "".join(f"<th>{escape(c)}</th>" for c in columns)
    body = "".join(
        "<tr>" + "".join(f"<td>{cell(row.get(c))}</td>" for c in columns) + "</tr>" for row in rows
    )
    images = "".join(f'<p><img src="{escape(m)}" alt="{escape(m)}"></p>' for m in made)
    path.write_text(
        '<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>Run comparison</title>'
        "</head><body><h1>Run comparison</h1><p>SI units (angles in rad). "
        '<a href="comparison.csv">comparison.csv</a>, '
        '<a href="comparison.json">comparison.json</a>. '
        "Paper values in the figures are the papers' own results.</p>"
        f'<table border="1"><tr>{head}</tr>{body}</table>{images}</body></html>\n'
    )
