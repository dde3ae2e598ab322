"""metrics.json and its schema (postprocessing/metrics.schema.json, postprocessing.schema).

The report validates its metrics before writing: a run whose rebound section reports a
ratio of 1.5 (rebounded mass is part of the arrived mass, so the ratio is in [0, 1])
must be refused with a message naming ``rebound.ratio``, and ``report/`` left as it was.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from support import synthetic_run

import postprocessing.report as report
from postprocessing.compare import comparison_row
from postprocessing.report import REPORT_DIR, ReportOptions, build_report
from postprocessing.schema import MetricsSchemaError, load_schema, metric_columns, validate

OPTIONS = ReportOptions(renders=False, progress=False)


def test_validator_catches_each_keyword() -> None:
    schema = {
        "type": "object",
        "required": ["a", "b"],
        "properties": {
            "a": {"type": ["number", "null"], "minimum": 0, "maximum": 1},
            "b": {"type": "array", "items": {"type": "integer", "exclusiveMinimum": 0}},
            "c": {"enum": ["x", "y"]},
            "d": {"const": "fmt"},
        },
    }
    assert validate({"a": None, "b": [1, 2], "c": "x", "d": "fmt"}, schema) == []
    problems = validate({"a": 1.5, "b": [1, 0, True], "c": "z", "d": "other"}, schema)
    assert problems == [
        "a = 1.5 must be <= 1",
        "b.1 = 0 must be > 0",
        "b.2 = True is not of type integer",
        "c = 'z' must be one of ['x', 'y']",
        "d = 'other' must be 'fmt'",
    ]
    assert validate({"a": -0.1}, schema) == ["b is missing", "a = -0.1 must be >= 0"]


def test_schema_names_the_comparison_columns() -> None:
    columns = metric_columns(load_schema())
    assert columns["reboundRatio"] == ("rebound", "ratio")
    assert columns["diffusionHalfAngleSmall"] == ("particles", "diffusion", "small", "halfAngle")


def test_report_refuses_a_broken_metric(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    run = synthetic_run(tmp_path / "run", end=0.1)
    build_report(run, OPTIONS)
    metrics = json.loads((run / REPORT_DIR / "metrics.json").read_text())
    assert validate(metrics, load_schema()) == [], "a real report passes its schema"
    assert comparison_row(metrics, [])["reboundRatio"] == metrics["rebound"]["ratio"]
    before = (run / REPORT_DIR / "metrics.json").read_bytes()

    def broken(build):
        def build_broken(data, out):
            section = build(data, out)
            section.metrics["ratio"] = 1.5  # deliberately impossible
            return section

        return build_broken

    sections = tuple((k, broken(b) if k == "rebound" else b) for k, b in report.SECTIONS)
    monkeypatch.setattr(report, "SECTIONS", sections)
    with pytest.raises(MetricsSchemaError, match=r"rebound\.ratio = 1\.5 must be <= 1"):
        build_report(run, OPTIONS)
    assert (run / REPORT_DIR / "metrics.json").read_bytes() == before, "old report kept"
    assert not list(run.glob(".report.tmp-*")), "no scratch left behind"
