"""`python -m studies replicates`: a change of setting read against the seed scatter.

Each run is a directory with a constructed ``report/metrics.json`` whose headline values
are chosen, so the expected statistics are known in closed form: group A's deposited
mass 1, 2, 3 kg (mean 2, sample sd 1), group B's 4, 5, 6 kg (mean 5, sd 1), so the change
is (5 - 2) / 2 = 1.5, its standard error sqrt(1/3 + 1/3) / 2 = 0.408 and z = 3.67, beyond
the scatter; the rebound ratio equal in both groups (0.2, 0.3, 0.4: change 0, z 0) is
not. The values are exact binary fractions of small integers: compared to round-off.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest


def _run(root: Path, name: str, deposit: float, rebound: float) -> Path:
    report = root / name / "report"
    report.mkdir(parents=True)
    metrics = {
        "sections": ["deposit", "rebound"],
        "deposit": {"window": {"depositedMass": deposit}},
        "rebound": {"window": {"ratio": rebound}},
    }
    (report / "metrics.json").write_text(json.dumps(metrics))
    return root / name


def _studies(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "studies", *args], capture_output=True, text=True, timeout=120
    )


def test_change_standard_error_and_z_of_two_groups(tmp_path: Path) -> None:
    a = [_run(tmp_path, f"a{i}", d, r) for i, (d, r) in enumerate([(1, 0.2), (2, 0.3), (3, 0.4)])]
    b = [_run(tmp_path, f"b{i}", d, r) for i, (d, r) in enumerate([(4, 0.3), (5, 0.2), (6, 0.4)])]
    out = tmp_path / "replicates.json"
    proc = _studies(
        "replicates", "--group", "A", *map(str, a), "--group", "B", *map(str, b), "--json", str(out)
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    rows = {m["metric"]: m for m in json.loads(out.read_text())["metrics"]}
    assert set(rows) == {"deposit.mass", "rebound.ratio"}  # only metrics every run has
    deposit = rows["deposit.mass"]
    assert (deposit["mean_a"], deposit["sd_a"], deposit["mean_b"]) == pytest.approx((2, 1, 5))
    assert deposit["change"] == pytest.approx(1.5, rel=1e-12)
    assert deposit["se"] == pytest.approx(math.sqrt(2 / 3) / 2, rel=1e-12)
    assert deposit["z"] == pytest.approx(1.5 / (math.sqrt(2 / 3) / 2), rel=1e-12)
    assert deposit["beyond_scatter"] is True
    rebound = rows["rebound.ratio"]
    assert rebound["change"] == pytest.approx(0, abs=1e-12)
    assert rebound["beyond_scatter"] is False
    assert "| deposited mass (window end) [kg] | 2 (1) | 5 (1) | +150.0 % |" in proc.stdout


def test_a_group_of_one_run_is_refused(tmp_path: Path) -> None:
    a = _run(tmp_path, "a", 1, 0.2)
    b = [_run(tmp_path, f"b{i}", d, 0.2) for i, d in enumerate([4, 5])]
    proc = _studies("replicates", "--group", "A", str(a), "--group", "B", *map(str, b))
    assert proc.returncode == 2
    assert "2 runs or more each" in proc.stderr
    same = _studies("replicates", "--group", "A", *map(str, b), "--group", "A", *map(str, b))
    assert same.returncode == 2
    assert "both --group are named 'A'" in same.stderr


def test_a_run_without_a_report_is_named(tmp_path: Path) -> None:
    a = [_run(tmp_path, f"a{i}", d, 0.2) for i, d in enumerate([1, 2])]
    missing = tmp_path / "never-reported"
    missing.mkdir()
    proc = _studies(
        "replicates", "--group", "A", *map(str, a), "--group", "B", str(missing), str(a[0])
    )
    assert proc.returncode == 1
    assert f"{missing}: no report/metrics.json" in proc.stderr
