"""Error against run time: the table, JSON and Pareto plot of a study (``collect``).

For each level with a report, its headline metrics (`studies.headline`) and their error
against the reference: e_m = (f_m - f_m,ref) / s_m, with s_m the metric's scale (the
reference's exit centre velocity for air velocities, |f_m,ref| otherwise); the
reference is the study's reference level (the finest affordable two-way run) or a given
``metrics.json``. A level's *worst error* is max_m |e_m| over the metrics both have.
``changeVsBase`` is the same difference taken against the base level (what the level's
own change does, without the base's distance from the reference). Where three or more
levels of the mesh group (levels with a mesh factor) have ended, each metric is
extrapolated from the three finest (`studies.richardson`) and every mesh level's error
against the extrapolated value is given too.

All levels' reports use one analysis window: the study's ``--window``, else the window
the reference's report detected (its steady part); a level whose report used another
window gets its report rebuilt with this one.

Writes into the study directory: ``fidelity.json`` (format ``shotcrete-fidelity``),
``fidelity.csv`` (one row per level), ``fidelity_richardson.csv`` (one row per metric)
and ``fidelity_pareto.png``.
"""

from __future__ import annotations

import csv
import io
import json
import subprocess
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np

from postprocessing.jsonvalues import json_safe
from studies.headline import (
    SCALE_AIR_EXIT,
    Metric,
    headline_values,
    metric_catalogue,
    read_report,
    size_classes,
)
from studies.plan import Study, load_study
from studies.richardson import extrapolate
from studies.runner import read_level_result, report_command

FIDELITY_FORMAT = "shotcrete-fidelity"
FIDELITY_VERSION = 1
FIDELITY_JSON = "fidelity.json"
FIDELITY_CSV = "fidelity.csv"
RICHARDSON_CSV = "fidelity_richardson.csv"
PARETO_PNG = "fidelity_pareto.png"

# The tolerances a user picks a level for: the cheapest level within each.
TOLERANCES = (0.05, 0.10, 0.20)
# Errors below this are drawn at it on the log axis (the reference's own zeros).
PLOT_FLOOR = 1e-4


@dataclass(frozen=True)
class FidelityResult:
    """What `collect` wrote."""

    directory: Path
    levels: int
    finished: int
    reference: str
    recommendation: dict[str, str | None]

    def summary(self) -> str:
        """One line for the terminal."""
        picks = ", ".join(f"{k}: {v}" for k, v in self.recommendation.items())
        return (
            f"fidelity {self.directory / FIDELITY_JSON}: {self.finished} of {self.levels} "
            f"levels with metrics, reference {self.reference}; cheapest within {picks}"
        )


def relative_errors(
    values: dict[str, float | None],
    reference: dict[str, float | None],
    metrics: list[Metric],
) -> dict[str, float | None]:
    """e_m = (f_m - f_m,ref) / s_m for every metric; None where undefined.

    s_m is |f_m,ref| (scale ``self``) or the reference exit centre velocity (``airExit``);
    e_m is None when either value is missing or s_m is 0.
    """
    exit_scale = reference.get("air.exitCentreVelocity")
    errors: dict[str, float | None] = {}
    for metric in metrics:
        value, ref = values.get(metric.key), reference.get(metric.key)
        scale = exit_scale if metric.scale == SCALE_AIR_EXIT else ref
        if value is None or ref is None or scale is None or scale == 0:
            errors[metric.key] = None
        else:
            errors[metric.key] = (value - ref) / abs(scale)
    return errors


def worst(errors: dict[str, float | None]) -> tuple[float | None, str | None]:
    """max |e_m| over the defined errors, and which metric it is."""
    defined = {k: abs(v) for k, v in errors.items() if v is not None}
    if not defined:
        return None, None
    key = max(defined, key=defined.get)
    return defined[key], key


def _choose_window(study: Study, reference_metrics: dict[str, Any] | None) -> list[float] | None:
    if study.window is not None:
        return list(study.window)
    window = (reference_metrics or {}).get("window")
    if window is None:
        return None
    return [float(window["start"]), float(window["end"])]


def _same_window(metrics: dict[str, Any], window: list[float]) -> bool:
    have = metrics.get("window")
    if have is None:
        return False
    return bool(np.allclose([have["start"], have["end"]], window, rtol=1e-9, atol=1e-12))


def _rebuild_report(level_dir: Path, window: list[float]) -> str | None:
    proc = subprocess.run(report_command(level_dir, window), capture_output=True, text=True)
    return None if proc.returncode == 0 else proc.stderr.strip()


def collect(study_dir: str | Path, window: list[float] | None = None) -> FidelityResult:
    """Write the study's fidelity table, JSON and Pareto plot from its levels' reports.

    Parameters
    ----------
    study_dir : str or Path
    window : (float, float), optional
        Overrides the study's window for every level's report.

    Raises
    ------
    ValueError
        The reference has no report (run it first) or the study names none.
    """
    study = load_study(study_dir)
    if window is not None:
        study.window = [float(t) for t in window]
    root = Path(study.directory)
    ref_metrics, ref_report = _reference(study)
    chosen = _choose_window(study, ref_metrics)

    rows: list[dict[str, Any]] = []
    for level in study.levels:
        level_dir = study.level_dir(level.name)
        result = read_level_result(level_dir) or {"status": "notRun"}
        row: dict[str, Any] = {
            "name": level.name,
            "axis": level.axis,
            "description": level.description,
            "parameters": level.parameters,
            "meshFactor": level.mesh_factor,
            "status": result.get("status"),
            "message": result.get("message") or level.unavailable,
            "wallTime": result.get("elapsed"),
            "loadBefore": result.get("loadBefore"),
            "loadAfter": result.get("loadAfter"),
            "values": None,
        }
        report = read_report(level_dir) if result.get("status") == "finished" else None
        if report is not None and chosen is not None and not _same_window(report[0], chosen):
            problem = _rebuild_report(level_dir, chosen)
            if problem is not None:
                row.update(status="reportFailed", message=problem)
                report = None
            else:
                report = read_report(level_dir)
        if report is not None:
            metrics, report_dir = report
            row["values"] = headline_values(metrics, report_dir)
            row["solverWallTime"] = (metrics.get("run") or {}).get("wallTime")
            row["nProcs"] = (metrics.get("run") or {}).get("nProcs")
            row["window"] = metrics.get("window")
        rows.append(row)

    if study.reference_metrics is None:
        # the reference level's report may have been rebuilt with the common window
        ref_row = next(r for r in rows if r["name"] == study.reference)
        if ref_row["values"] is None:
            raise ValueError(f"the reference level {study.reference} has no report")
        reference = ref_row["values"]
    else:
        reference = headline_values(ref_metrics, ref_report)
    catalogue = metric_catalogue(size_classes(ref_metrics))
    base_values = next(
        (r["values"] for r in rows if r["name"] == study.base and r["values"] is not None), None
    )
    for row in rows:
        if row["values"] is None:
            continue
        row["errors"] = relative_errors(row["values"], reference, catalogue)
        row["worstError"], row["worstMetric"] = worst(row["errors"])
        if base_values is not None:
            row["changeVsBase"] = relative_errors(row["values"], base_values, catalogue)

    richardson = _richardson(rows, catalogue, reference)
    recommendation = _recommend(rows, study.reference)
    data = {
        "format": FIDELITY_FORMAT,
        "version": FIDELITY_VERSION,
        "generated": datetime.now(UTC).isoformat(timespec="seconds"),
        "study": str(root),
        "case": study.case,
        "reference": study.reference_metrics or study.reference,
        "base": study.base,
        "window": chosen,
        "metrics": [asdict(m) for m in catalogue],
        "referenceValues": reference,
        "levels": rows,
        "richardson": richardson,
        "recommendation": recommendation,
        "files": {"table": FIDELITY_CSV, "richardson": RICHARDSON_CSV, "plot": PARETO_PNG},
        "definition": (__doc__ or "").split("Writes into the study directory")[0].strip(),
    }
    _write(root, data, catalogue)
    return FidelityResult(
        directory=root,
        levels=len(rows),
        finished=sum(r["values"] is not None for r in rows),
        reference=str(data["reference"]),
        recommendation={f"{r['tolerance']:g}": r["level"] for r in recommendation},
    )


def _reference(study: Study) -> tuple[dict[str, Any], Path]:
    if study.reference_metrics is not None:
        path = Path(study.reference_metrics)
        return json.loads(path.read_text()), path.parent
    if study.reference is None:
        raise ValueError(f"{study.directory}: the study names no reference level")
    report = read_report(study.level_dir(study.reference))
    if report is None:
        raise ValueError(
            f"{study.level_dir(study.reference)}: the reference level has no report "
            "(run it first: python -m studies run-level)"
        )
    return report


def _richardson(
    rows: list[dict[str, Any]], catalogue: list[Metric], reference: dict[str, float | None]
) -> dict[str, Any] | None:
    group = [r for r in rows if r["meshFactor"] is not None and r["values"] is not None]
    by_h: dict[float, dict[str, Any]] = {}
    for row in sorted(group, key=lambda r: r["meshFactor"]):
        by_h.setdefault(float(row["meshFactor"]), row)
    if len(by_h) < 3:
        return None
    finest = sorted(by_h)[:3]
    levels = [by_h[h] for h in finest]
    exit_scale = reference.get("air.exitCentreVelocity")
    out: dict[str, Any] = {"levels": [r["name"] for r in levels], "h": finest, "metrics": {}}
    for metric in catalogue:
        values = [r["values"].get(metric.key) for r in levels]
        ext = extrapolate(finest, values)
        errors = {}
        scale = exit_scale if metric.scale == SCALE_AIR_EXIT else ext.extrapolated
        for r, v in zip(levels, values, strict=True):
            ok = ext.extrapolated is not None and v is not None and scale not in (None, 0)
            errors[r["name"]] = (v - ext.extrapolated) / abs(scale) if ok else None
        out["metrics"][metric.key] = {**asdict(ext), "values": values, "errors": errors}
    return out


def _recommend(rows: list[dict[str, Any]], reference: str | None) -> list[dict[str, Any]]:
    out = []
    for tol in TOLERANCES:
        within = [
            r
            for r in rows
            if r.get("worstError") is not None
            and r["worstError"] <= tol
            and r.get("wallTime") is not None
        ]
        pick = min(within, key=lambda r: r["wallTime"]) if within else None
        out.append(
            {
                "tolerance": tol,
                "level": None if pick is None else pick["name"],
                "wallTime": None if pick is None else pick["wallTime"],
                "isReference": pick is not None and pick["name"] == reference,
            }
        )
    return out


def _write(root: Path, data: dict[str, Any], catalogue: list[Metric]) -> None:
    from postprocessing.atomic import write_atomically

    keys = [m.key for m in catalogue]
    table = io.StringIO()
    writer = csv.writer(table)
    writer.writerow(
        ["level", "axis", "status", "wallTime_s", "nProcs", "worstError", "worstMetric"]
        + [f"error_{k}" for k in keys]
    )
    for row in data["levels"]:
        errors = row.get("errors") or {}
        writer.writerow(
            [
                row["name"],
                row["axis"],
                row["status"],
                _cell(row.get("wallTime")),
                _cell(row.get("nProcs")),
                _cell(row.get("worstError")),
                row.get("worstMetric") or "",
            ]
            + [_cell(errors.get(k)) for k in keys]
        )
    write_atomically(root / FIDELITY_CSV, table.getvalue())

    rich = io.StringIO()
    writer = csv.writer(rich)
    richardson = data["richardson"]
    names = richardson["levels"] if richardson else []
    writer.writerow(
        ["metric", "convergence", "order", "extrapolated", "gci"]
        + [f"value_{n}" for n in names]
        + [f"error_{n}" for n in names]
    )
    if richardson:
        for key in keys:
            entry = richardson["metrics"][key]
            writer.writerow(
                [key, entry["convergence"]]
                + [_cell(entry[k]) for k in ("order", "extrapolated", "gci")]
                + [_cell(v) for v in entry["values"]]
                + [_cell(entry["errors"][n]) for n in names]
            )
    write_atomically(root / RICHARDSON_CSV, rich.getvalue())
    pareto_plot(data, catalogue, root / PARETO_PNG)
    write_atomically(root / FIDELITY_JSON, json.dumps(json_safe(data), indent=2) + "\n")


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


def pareto_plot(data: dict[str, Any], catalogue: list[Metric], path: Path) -> None:
    """Worst error against wall time (Pareto front drawn), and every metric's error."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12.8, 4.8))
    rows = [r for r in data["levels"] if r.get("worstError") is not None and r.get("wallTime")]
    ax = axes[0]
    for r in rows:
        err = max(r["worstError"], PLOT_FLOOR)
        is_ref = r["name"] == data["reference"]
        ax.plot(r["wallTime"], err, "*" if is_ref else "o", color="C3" if is_ref else "C0")
        ax.annotate(r["name"], (r["wallTime"], err), fontsize=7, xytext=(3, 3),
                    textcoords="offset points")  # fmt: skip
    front = _pareto_front([(r["wallTime"], max(r["worstError"], PLOT_FLOOR)) for r in rows])
    if front:
        ax.step(*zip(*front, strict=True), where="post", color="grey", lw=1, label="Pareto front")
    for tol in TOLERANCES:
        ax.axhline(tol, color="grey", ls=":", lw=0.8)
    ax.set(
        xscale="log",
        yscale="log",
        xlabel="wall time [s]",
        ylabel="worst |error| over the headline metrics",
        # a --reference-metrics file is named by its file name: a full path overflows
        title=f"Error against run time (reference {Path(str(data['reference'])).name})",
    )
    if front:
        ax.legend(fontsize=8)
    ax = axes[1]
    groups = sorted({m.group for m in catalogue})
    for g, group in enumerate(groups):
        xs, ys = [], []
        for r in rows:
            for m in catalogue:
                e = (r.get("errors") or {}).get(m.key)
                if m.group == group and e is not None:
                    xs.append(r["wallTime"])
                    ys.append(max(abs(e), PLOT_FLOOR))
        ax.plot(xs, ys, "o", ms=3, alpha=0.7, color=f"C{g}", label=group)
    ax.set(
        xscale="log",
        yscale="log",
        xlabel="wall time [s]",
        ylabel="|error| of each metric",
        title="By metric group",
    )
    if rows:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _pareto_front(points: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Points not beaten by a cheaper one with a smaller error, by increasing time."""
    front, best = [], float("inf")
    for t, e in sorted(points):
        if e < best:
            front.append((t, e))
            best = e
    return front
