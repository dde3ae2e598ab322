"""The report command on a synthetic run directory written in the real formats.

`synthetic_run` scripts a shotcrete jet kinematically (no solver): particles of the five
size classes leave the nozzle at class speeds inside a cone, drop under gravity, arrive
at the wall, 30 % of them (by count, in every class) fly back and the rest bond to the
wall. It writes the snapshots and the DEM's event stream that such a run would write, so
the report's numbers can be checked against the script; then the corrupt and missing
input cases of the report.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from conftest import CASES
from support import (
    CLASSES,
    SPEEDS,
    html_references,
    run_cli,
    synthetic_run,
    write_events,
    write_snapshot,
)

from postprocessing.report import build_report
from postprocessing.rundata import ReportOptions


def test_report_of_a_synthetic_coupled_run(tmp_path) -> None:
    run = synthetic_run(tmp_path / "run")
    proc = run_cli("report", str(run))
    assert proc.returncode == 0, proc.stderr
    summary = proc.stdout.strip().splitlines()
    assert len(summary) == 1 and summary[0].startswith(f"report {run / 'report' / 'index.html'}")
    assert "; skipped air: " in summary[0]

    report = run / "report"
    metrics = json.loads((report / "metrics.json").read_text())
    assert metrics["format"] == "shotcrete-report"
    assert metrics["sections"] == ["run", "particles", "collisions", "rebound", "deposit"]
    # no air, no study, not the seed-000 shooting scene
    assert list(metrics["skipped"]) == ["air", "momentum", "fidelity", "shooting"]
    assert metrics["caseParameters"]["geometry/wallDistance"] == 1.2
    assert metrics["run"]["inputs"]["snapshots"] == 15
    assert metrics["run"]["inputs"]["eventFiles"] == ["events.0.bin", "events.1.bin"]

    # Collisions: the scripted counts.
    col = metrics["collisions"]
    n_arrived = metrics["rebound"]["arrivedCount"]
    assert (
        col["counts"]["particleParticle"] == 25 and col["nearWallCounts"]["particleParticle"] == 5
    )
    assert col["counts"]["particleSprayedWall"] == n_arrived
    assert col["wallToParticleRatio"] == pytest.approx(n_arrived / 5)

    # Rebound: 30 % of each class flies back; by the end some of them have not yet left
    # the 0.1 m zone (kind 8 not written yet), so the ratio is at most 0.3.
    reb = metrics["rebound"]
    assert reb["source"] == "events"
    assert 0.2 < reb["ratio"] <= 0.3 + 1e-9
    assert [e["diameter"] for e in reb["byClass"]] == list(CLASSES)
    assert all(
        s["meanSpeed"] == pytest.approx(5.0, rel=1e-6) for s in reb["speedAtPlanes"] if s["count"]
    )

    # Particles: class speeds are the scripted ones (plus g t of drop: < 1 %), the jet's
    # cone is 4 deg wide around +x.
    part = metrics["particles"]
    for entry, speed in zip(part["byClass"], SPEEDS, strict=True):
        assert entry["peakMeanSpeedAlongX"] == pytest.approx(speed, rel=0.01)
    small = np.degrees(part["diffusion"]["small"]["halfAngle"])
    # 95 % of a uniform 4 deg cap: 3.9 deg; gravity turns velocities by up to 1.5 deg.
    assert 3.5 < small < 5.5
    assert part["jet"]["deflection"] > 0
    # Deposit: the bonded 70 % touch the wall, so each reaches d from it; a fifth of them
    # are 12 mm, so the 95 % quantile of the depths is 12 mm.
    dep = metrics["deposit"]
    assert dep["depositedCount"] > 0 and dep["thickness"] == pytest.approx(0.012, rel=1e-6)
    assert dep["mass"]["unaccounted"] is not None

    # The HTML references only files that exist, and every figure and table exists.
    refs = html_references(report / "index.html")
    assert refs and all((report / r).is_file() for r in refs)
    for section in metrics["sections"]:
        for name in metrics[section]["figures"] + metrics[section]["tables"]:
            assert (report / name).is_file(), name
    assert "particles_" in " ".join(refs)  # the pyvista renders
    assert not list(run.glob(".report.*"))  # no scratch left behind


def test_report_of_an_empty_directory_fails_naming_it(tmp_path) -> None:
    empty = tmp_path / "empty"
    empty.mkdir()
    proc = run_cli("report", str(empty))
    assert proc.returncode == 1
    assert (
        proc.stderr.strip() == f"error: {empty}: not a run directory: no caseParameters, "
        "no OpenFOAM time directory, no DEM/post output and no log.* file"
    )
    assert not (empty / "report").exists()
    missing = run_cli("report", str(tmp_path / "nowhere"))
    assert missing.returncode == 1 and "nowhere: no such directory" in missing.stderr


def _corrupt_truncated_snapshot(run: Path) -> Path:
    path = sorted((run / "DEM/post").glob("particles_*.vtk"))[2]
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    return path


def _corrupt_missing_rank(run: Path) -> Path:
    path = run / "DEM/post/events/events.1.bin"
    path.unlink()
    return path


def _corrupt_event_tail(run: Path) -> Path:
    path = run / "DEM/post/events/events.0.bin"
    with path.open("ab") as handle:
        handle.write(b"\x00" * 5)
    return path


@pytest.mark.parametrize(
    "corrupt", [_corrupt_truncated_snapshot, _corrupt_missing_rank, _corrupt_event_tail]
)
def test_corrupt_input_names_the_file_and_keeps_no_partial_report(tmp_path, corrupt) -> None:
    run = synthetic_run(tmp_path / "run", end=0.1)
    # A complete earlier report stays as it was; no new metrics.json appears.
    build_report(run, ReportOptions(renders=False, progress=False))
    before = (run / "report" / "metrics.json").read_bytes()
    bad = corrupt(run)
    proc = run_cli("report", str(run))
    assert proc.returncode == 1
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: {bad}:")
    assert (run / "report" / "metrics.json").read_bytes() == before
    assert not list(run.glob(".report.*"))


def test_run_without_event_files_skips_collisions_and_rebound(tmp_path) -> None:
    run = synthetic_run(tmp_path / "run", end=0.1)
    for path in (run / "DEM/post/events").iterdir():
        path.unlink()
    result = build_report(run, ReportOptions(renders=False, progress=False))
    expected = f"no event file {run / 'DEM/post/events/events.<rank>.bin'}"
    assert result.skipped["collisions"] == expected and result.skipped["rebound"] == expected
    metrics = json.loads((run / "report" / "metrics.json").read_text())
    assert metrics["skipped"]["rebound"] == expected
    assert "rebound" not in metrics and "particles" in metrics


def test_run_before_any_particle_arrives(tmp_path) -> None:
    # The first output steps of a run: empty snapshots, event files with a header only.
    run = tmp_path / "run"
    run.mkdir()
    (run / "caseParameters").write_text((CASES / "shotcrete" / "caseParameters").read_text())
    for step in (1, 2):
        write_snapshot(run / "DEM/post", step, 0.01 * step, np.zeros((0, 3)), np.zeros((0, 3)), [])
    write_events(run / "DEM/post/events", [], part=True)
    result = build_report(run, ReportOptions(renders=False, progress=False))
    metrics = json.loads((run / "report" / "metrics.json").read_text())
    assert result.sections == ["run", "particles", "collisions", "rebound", "deposit"]
    assert metrics["particles"]["timeToSteadyJet"] is None
    assert metrics["particles"]["diffusion"]["small"]["halfAngle"] is None
    assert metrics["collisions"]["wallToParticleRatio"] is None
    assert metrics["rebound"]["ratio"] is None and metrics["deposit"]["thickness"] == 0
    assert any("events.0.bin.part" in w for w in metrics["warnings"])
