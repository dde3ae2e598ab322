"""The report's analysis window (``--window T0 T1``) on the scripted run of test_report_synthetic.

The scripted run (a kinematic jet, no solver) has particle-particle collisions at
t = 0.01 (j + 1) s for j = 0..24, the first 5 near the wall, so the counts in any window
are known; the window must reach the collision, rebound and deposit sections, and a
window the run cannot fill is refused before anything is written.
"""

from __future__ import annotations

import json

import pytest
from support import run_cli, synthetic_run

from postprocessing.errors import WindowError
from postprocessing.report import build_report
from postprocessing.rundata import ReportOptions, RunData

END = 0.2


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    return synthetic_run(tmp_path_factory.mktemp("window") / "run", end=END)


def _metrics(run_dir) -> dict:
    return json.loads((run_dir / "report" / "metrics.json").read_text())


def test_chosen_window_reaches_every_section(run) -> None:
    build_report(run, ReportOptions(renders=False, progress=False, window=(0.1, 0.2)))
    metrics = _metrics(run)
    expected = {"start": 0.1, "end": 0.2, "source": "option"}
    assert metrics["window"] == expected
    part = metrics["particles"]
    assert part["analysisWindow"]["source"] == "option"
    assert part["analysisWindow"]["snapshots"] == 6  # t = 0.10, 0.12, ..., 0.20
    assert part["population"] == {"name": "firstFlight", "arrivalEvents": "arrived"}

    col = metrics["collisions"]["window"]
    assert {k: col[k] for k in expected} == expected
    # onsets 0.10 ... 0.20 (j = 9..19): 11 particle-particle events, none near the wall
    assert col["counts"]["particleParticle"] == 11
    assert col["nearWallCounts"]["particleParticle"] == 0
    assert col["wallToParticleRatio"] is None
    assert col["nearWallRates"]["particleSprayedWall"] == pytest.approx(
        col["nearWallCounts"]["particleSprayedWall"] / 0.1
    )
    reb = metrics["rebound"]["window"]
    assert 0 < reb["arrivedMass"] <= metrics["rebound"]["arrivedMass"]
    assert reb["ratio"] == pytest.approx(reb["reboundedMass"] / reb["arrivedMass"])
    dep = metrics["deposit"]["window"]
    assert dep["depositedMass"] == pytest.approx(metrics["deposit"]["depositedMass"])
    assert dep["depositionRate"] > 0


def test_default_window_is_the_detected_steady_part(run) -> None:
    data = RunData(run, ReportOptions(progress=False))
    window, steady = data.window, data.steady_jet.time
    # the run's end: its last output, snapshots (0.2 s) or events (the scripted
    # collisions reach 0.25 s)
    assert data.end_time == pytest.approx(0.25)
    if steady is None:
        assert window.to_dict() == {"start": 0.0, "end": data.end_time, "source": "wholeRun"}
    else:
        assert window.to_dict() == {"start": steady, "end": data.end_time, "source": "steadyJet"}


@pytest.mark.parametrize(
    ("window", "message"),
    [
        ((0.1, 0.5), "--window end T1 = 0.5 s is after the run's last output at 0.25 s"),
        ((0.15, 0.1), "--window end T1 = 0.1 s must be > T0 = 0.15 s"),
        ((-0.1, 0.1), "--window start T0 = -0.1 s must be >= 0"),
    ],
)
def test_window_the_run_cannot_fill_is_refused_before_any_output(run, window, message) -> None:
    path = run / "report" / "metrics.json"
    before = path.read_bytes() if path.exists() else None
    with pytest.raises(WindowError, match="^" + str(run) + ": " + message.replace(".", r"\.")):
        build_report(run, ReportOptions(renders=False, progress=False, window=window))
    assert (path.read_bytes() if path.exists() else None) == before
    assert not list(run.glob(".report.*"))


def test_window_on_the_command_line(run) -> None:
    proc = run_cli("report", str(run), "--no-renders", "--window", "0.1", "0.5")
    assert proc.returncode == 1
    assert proc.stderr.strip() == (
        f"error: {run}: --window end T1 = 0.5 s is after the run's last output at 0.25 s"
    )
