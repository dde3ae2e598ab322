"""Two settings, each run with several insertion seeds: is the change beyond the scatter?

One run of a setting is one sample of a fluctuating scene: two quick-mesh runs that
differ only in ``particles/insertionSeed`` differ by up to 18 % in a near-wall collision
rate. A change of setting is read against that scatter with replicates: n_A runs of
setting A and n_B of setting B, each with its own seed. For every headline metric
(`studies.headline`), with x_A,i and x_B,j the runs' values:

- mean_A, sd_A (sample standard deviation, n - 1), and the same for B;
- change = (mean_B - mean_A) / |mean_A|, relative to setting A;
- se = sqrt(sd_A^2 / n_A + sd_B^2 / n_B) / |mean_A|, the standard error of that change
  (Welch), and z = change / se;
- ``beyondScatter``: |z| > 2 (about 95 % two-sided for normal scatter; with 3 runs a side
  the t distribution's 95 % point is ~2.8 to 4.3 by the degrees of freedom, so |z| between
  2 and 4 is suggestive, not proof; the table gives z for the reader to judge).

``python -m studies replicates --group NAME RUN... --group NAME RUN... [--json OUT]``
reads each RUN's ``report/metrics.json`` (the same analysis window for all: the reports'
``--window``) and prints the table; ``--json`` writes it.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from casesetup.atomic import write_atomic

from studies.headline import headline_values, metric_catalogue, read_report, size_classes

Z_BEYOND = 2.0


@dataclass(frozen=True)
class ReplicateComparison:
    """One metric of two replicate groups (the module docstring defines each field)."""

    metric: str
    label: str
    unit: str
    values_a: list[float]
    values_b: list[float]
    mean_a: float
    sd_a: float
    mean_b: float
    sd_b: float
    change: float | None
    se: float | None
    z: float | None
    beyond_scatter: bool


def compare_groups(
    values_a: list[float], values_b: list[float]
) -> tuple[float, float, float, float, float | None, float | None, float | None]:
    """mean_A, sd_A, mean_B, sd_B, change, se and z of two samples (module docstring)."""
    a, b = np.asarray(values_a, dtype=float), np.asarray(values_b, dtype=float)
    if a.size < 2 or b.size < 2:
        raise ValueError(f"replicates need 2 or more runs a group, have {a.size} and {b.size}")
    mean_a, mean_b = float(a.mean()), float(b.mean())
    sd_a, sd_b = float(a.std(ddof=1)), float(b.std(ddof=1))
    if mean_a == 0:
        return mean_a, sd_a, mean_b, sd_b, None, None, None
    change = (mean_b - mean_a) / abs(mean_a)
    se = math.sqrt(sd_a**2 / a.size + sd_b**2 / b.size) / abs(mean_a)
    z = change / se if se > 0 else None
    return mean_a, sd_a, mean_b, sd_b, change, se, z


def _group_values(runs: list[Path]) -> tuple[list[dict[str, float | None]], list[float]]:
    values, diameters = [], []
    for run in runs:
        report = read_report(run)
        if report is None:
            raise FileNotFoundError(f"{run}: no report/metrics.json (run the report first)")
        metrics, report_dir = report
        values.append(headline_values(metrics, report_dir))
        diameters = diameters or size_classes(metrics)
    return values, diameters


def compare_replicates(runs_a: list[Path], runs_b: list[Path]) -> list[ReplicateComparison]:
    """Every headline metric that all runs of both groups have, in table order."""
    values_a, diameters = _group_values(runs_a)
    values_b, _ = _group_values(runs_b)
    out = []
    for metric in metric_catalogue(diameters):
        a = [v.get(metric.key) for v in values_a]
        b = [v.get(metric.key) for v in values_b]
        if any(x is None for x in a + b):
            continue
        mean_a, sd_a, mean_b, sd_b, change, se, z = compare_groups(a, b)
        out.append(
            ReplicateComparison(
                metric.key,
                metric.label,
                metric.unit,
                a,
                b,
                mean_a,
                sd_a,
                mean_b,
                sd_b,
                change,
                se,
                z,
                z is not None and abs(z) > Z_BEYOND,
            )
        )
    return out


def table(rows: list[ReplicateComparison], name_a: str, name_b: str) -> str:
    """The comparison as a Markdown table."""

    def pct(value: float | None, sign: str = "+") -> str:
        return "" if value is None else f"{100 * value:{sign}.1f} %"

    lines = [
        f"| metric | {name_a}: mean (sd) | {name_b}: mean (sd) | change | se | z |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        z = "" if r.z is None else f"{r.z:+.2f}" + (" **" if r.beyond_scatter else "")
        lines.append(
            f"| {r.label} [{r.unit}] | {r.mean_a:.4g} ({r.sd_a:.2g}) | {r.mean_b:.4g} "
            f"({r.sd_b:.2g}) | {pct(r.change)} | {pct(r.se, '')} | {z} |"
        )
    return "\n".join(lines)


def write_json(
    path: Path,
    rows: list[ReplicateComparison],
    groups: dict[str, list[Path]],
) -> None:
    """The comparison and its runs, written atomically."""
    data = {
        "format": "shotcrete-replicates",
        "version": 1,
        "groups": {name: [str(p) for p in runs] for name, runs in groups.items()},
        "zBeyondScatter": Z_BEYOND,
        "metrics": [asdict(r) for r in rows],
    }
    write_atomic(path, json.dumps(data, indent=2) + "\n")
