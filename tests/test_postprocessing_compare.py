"""Comparison of several runs: a synthetic sweep of wall distance."""

from __future__ import annotations

import csv
import json

import pytest
from support import html_references, run_cli, synthetic_run

from postprocessing.report import build_report
from postprocessing.rundata import ReportOptions


def test_wall_distance_sweep_gives_one_row_per_run(tmp_path) -> None:
    runs = [synthetic_run(tmp_path / f"L{d}", wall_distance=d, end=0.12) for d in (1.0, 1.5)]
    build_report(runs[0], ReportOptions(renders=False, progress=False))  # the other is built
    out = tmp_path / "sweep"
    proc = run_cli("compare", *map(str, runs), "-o", str(out))
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.count("\n") == 1 and "2 runs, varying geometry/wallDistance" in proc.stdout
    data = json.loads((out / "comparison.json").read_text())
    assert data["varying"] == ["geometry/wallDistance"]
    rows = {r["run"]: r for r in data["runs"]}
    assert rows["L1.0"]["wallDistance"] == 1.0 and rows["L1.5"]["wallDistance"] == 1.5
    for row in rows.values():
        metrics = json.loads((tmp_path / row["run"] / "report" / "metrics.json").read_text())
        assert row["reboundRatio"] == pytest.approx(metrics["rebound"]["ratio"])
        assert row["peakMeanSpeedAlongX_4mm"] == pytest.approx(25.0, rel=0.01)
    with (out / "comparison.csv").open() as handle:
        table = list(csv.DictReader(handle))
    assert [r["run"] for r in table] == ["L1.0", "L1.5"]
    assert {"rebound_vs_distance.png", "speed_vs_size.png"} <= {p.name for p in out.iterdir()}
    refs = html_references(out / "index.html")
    assert refs and all((out / r).is_file() for r in refs)
