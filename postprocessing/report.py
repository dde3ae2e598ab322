"""``RUN_DIR/report/``: metrics.json, CSV tables, index.html and PNG figures of one run.

The report is built in a scratch directory inside the run and renamed to ``report/``
only when complete, with ``metrics.json`` written last: a failed or killed report leaves
the previous report (or none), never a partial one under the final name.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
import time
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from runcontrol.ledger import revision

from postprocessing.atomic import write_atomically
from postprocessing.html import write_index
from postprocessing.jsonvalues import json_safe
from postprocessing.reference import PAPER
from postprocessing.rundata import ReportOptions, RunData
from postprocessing.runstatus import RunStatus, run_status
from postprocessing.schema import check_metrics
from postprocessing.sections import SECTIONS, Section, SkipSection, run_section

REPORT_FORMAT = "shotcrete-report"
REPORT_VERSION = 1
REPORT_DIR = "report"
# What metrics.json keeps of each ledger attempt (scripts/runcontrol/ledger.py).
ATTEMPT_KEYS = ("attempt", "step", "started", "resumedFrom", "status", "reached", "wallTime",
                "nProcs", "revision")  # fmt: skip


@dataclass(frozen=True)
class ReportResult:
    """What `build_report` wrote.

    Attributes
    ----------
    directory : Path
        ``RUN_DIR/report``.
    sections : list of str
        Sections produced (``run`` first).
    skipped : dict of str to str
        Section -> why it was skipped.
    warnings : list of str
        What the reader must know about the inputs (failed logs, incomplete files).
    status : RunStatus
        Whether the run is complete (the report's headline).
    figures : int
        PNG files written.
    seconds : float
        Wall time of the report.
    """

    directory: Path
    sections: list[str]
    skipped: dict[str, str]
    warnings: list[str]
    status: RunStatus
    figures: int
    seconds: float

    def summary(self) -> str:
        """One line for the terminal."""
        skipped = "; ".join(f"{k}: {v}" for k, v in self.skipped.items())
        return (
            f"report {self.directory / 'index.html'}: {', '.join(self.sections)}"
            f" ({self.figures} figures, {self.seconds:.1f} s)"
            + (
                f"; {len(self.warnings)} warnings: {'; '.join(self.warnings)}"
                if self.warnings
                else ""
            )
            + (f"; skipped {skipped}" if skipped else "")
            + ("" if self.status.complete else f"; {self.status.headline}")
        )


def build_report(run_dir: str | Path, options: ReportOptions | None = None) -> ReportResult:
    """Compute every metric the run's outputs support and write ``RUN_DIR/report/``.

    Parameters
    ----------
    run_dir : str or Path
        A case directory after (or during) a run.
    options : ReportOptions, optional

    Returns
    -------
    ReportResult

    Raises
    ------
    postprocessing.PostprocessingError
        The directory holds no run, an input file is missing or corrupt, the
        requested window does not fit the run, or a metric fails the schema
        (``postprocessing/metrics.schema.json``; `postprocessing.schema.MetricsSchemaError`);
        the message names it. Nothing under ``report/`` is changed then.
    """
    start = time.perf_counter()
    run = RunData(run_dir, options or ReportOptions())
    _ = run.window  # a --window the run cannot fill is refused before any output
    scratch = Path(tempfile.mkdtemp(prefix=".report.tmp-", dir=run.path))
    try:
        sections: list[Section] = []
        skipped: dict[str, str] = {}
        for key, build in SECTIONS:
            try:
                sections.append(build(run, scratch))
            except SkipSection as reason:
                skipped[key] = str(reason)
        sections.insert(0, run_section(run, scratch))
        status = run_status(run.path, run.info)
        warnings = _warnings(run, status)
        title = f"Shotcrete CFD-DEM report: {run.path.name}"
        if not status.complete:
            title += " (INCOMPLETE RUN)"
        write_index(scratch / "index.html", title, sections, skipped, warnings)
        metrics = json_safe(_metrics(run, sections, skipped, warnings, status))
        check_metrics(metrics, run.path / REPORT_DIR / "metrics.json")
        _write_json(scratch / "metrics.json", metrics)
        _publish(scratch, run.path / REPORT_DIR)
    except BaseException:
        shutil.rmtree(scratch, ignore_errors=True)
        raise
    figures = sum(len(s.figures) for s in sections)
    return ReportResult(
        directory=run.path / REPORT_DIR,
        sections=[s.key for s in sections],
        skipped=skipped,
        warnings=warnings,
        status=status,
        figures=figures,
        seconds=time.perf_counter() - start,
    )


def _warnings(run: RunData, status: RunStatus) -> list[str]:
    warnings = [status.headline] if not status.complete else []
    warnings += [f"{p}: still being written (.part), not read" for p in run.incomplete_snapshots]
    if run.events is not None:
        warnings += [
            f"{p}: run did not end cleanly (.part); read up to its last whole record"
            for p in run.events.incomplete
        ]
    warnings += [f"{log.path}: {log.status}" for log in run.info.logs if log.status != "finished"]
    if run.parameter_problem:
        warnings.append(run.parameter_problem)
    return warnings


def _provenance(status: RunStatus) -> dict[str, Any] | None:
    """What produced the run: revision, builds and parameter hash of its last attempt."""
    if not status.attempts:
        return None
    last = status.attempts[-1]
    return {key: last.get(key) for key in ("revision", "builds", "parameters")}


def _metrics(
    run: RunData,
    sections: list[Section],
    skipped: dict[str, str],
    warnings: list[str],
    status: RunStatus,
) -> dict[str, Any]:
    metrics: dict[str, Any] = {
        "format": REPORT_FORMAT,
        "version": REPORT_VERSION,
        "generated": datetime.now(UTC).isoformat(timespec="seconds"),
        "generator": {"revision": revision()},
        "status": {"complete": status.complete, "reasons": status.reasons},
        "provenance": _provenance(status),
        "attempts": [{key: a.get(key) for key in ATTEMPT_KEYS} for a in status.attempts],
        "caseParameters": dict(run.parameters.flat()) if run.parameters is not None else None,
        "sections": [s.key for s in sections],
        "skipped": skipped,
        "warnings": warnings,
        "options": vars(run.options),
        "window": run.window.to_dict(),
        "paper": {key: vars(ref) for key, ref in PAPER.items()},
    }
    for section in sections:
        metrics[section.key] = section.metrics
        metrics[section.key]["tables"] = section.tables
        metrics[section.key]["figures"] = [name for name, _ in section.figures]
    return metrics


def _write_json(path: Path, data: dict[str, Any]) -> None:
    write_atomically(path, json.dumps(json_safe(data), indent=2, allow_nan=False) + "\n")


def _publish(scratch: Path, final: Path) -> None:
    """Swap the finished scratch directory in as ``final`` (old report removed after)."""
    old = None
    if final.exists():
        old = final.with_name(f".report.old-{os.getpid()}")
        final.rename(old)
    scratch.rename(final)
    if old is not None:
        shutil.rmtree(old)
