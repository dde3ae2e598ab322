"""The air's window means (`postprocessing.air.history`) on written probe and line files.

The files are written in the formats of OpenFOAM v1912's ``probes`` and ``sets`` function
objects (as cases/common/air/system/functionObjects configures them) with values whose
window means are known in closed form:

- the exit-centre probe |U|(t) = a + b t on uneven steps: the trapezoidal time mean of a
  linear signal over [t_1, t_N] is exact, a + b (t_1 + t_N) / 2, and its time standard
  deviation is |b| (t_N - t_1) / sqrt(12) up to the quadrature's error (uneven steps of
  at most 2e-3 s over 0.08 s: below 1e-3 relative), so those are the tolerances;
- a restart from 0.15 s: its probe file supersedes what the first file recorded after
  0.15 s;
- axis lines |U|(x, t_k) = c_k (1 - x): the mean over the write times in the window is
  mean(c_k) (1 - x), the same arithmetic to round-off.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from postprocessing.air.history import air_window_means, centreline_mean, exit_probe_mean
from postprocessing.errors import MissingInputError

EXIT = (-1e-4, 0.0, 0.0)
A, B = 140.0, 50.0  # |U| = A + B t at the exit centre [m/s]


def _write_probes(
    path: Path, times: np.ndarray, speeds: np.ndarray, exit_probe: bool = True
) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    first = "(-0.0001 0 0)" if exit_probe else "(0.001 0 0)"
    lines = [f"# Probe 0 {first}", "# Probe 1 (0.5 0 0)", "#  Probe  0  1", "#   Time"]
    for t, u in zip(times, speeds, strict=True):
        lines.append(f"  {t:.17g}   ({u:.17g} 0 0)   (1.5 0 0)")
    path.write_text("\n".join(lines) + "\n")


def _write_line(case: Path, time: float, c: float) -> None:
    directory = case / "postProcessing/air_lines" / f"{time:g}"
    directory.mkdir(parents=True, exist_ok=True)
    x = np.linspace(-0.2, 1.0, 41)
    rows = ["x,U_0,U_1,U_2"] + [f"{xi:.17g},{c * (1 - xi):.17g},0,0" for xi in x]
    (directory / "centreline_U.csv").write_text("\n".join(rows) + "\n")


@pytest.fixture()
def run(tmp_path: Path) -> Path:
    rng = np.random.default_rng(7)
    steps = rng.uniform(5e-4, 2e-3, 400)
    times = np.cumsum(steps)
    times = times[times < 0.3]
    _write_probes(tmp_path / "postProcessing/air_probes/0/U", times, A + B * times)
    for k, t in enumerate(np.arange(0.05, 0.31, 0.05)):
        _write_line(tmp_path, round(t, 10), 100.0 + 10.0 * k)
    return tmp_path


def test_exit_probe_time_mean_of_a_linear_signal(run: Path) -> None:
    mean, std, low, high, n = exit_probe_mean(run, 0.12, 0.2, EXIT)
    times = np.loadtxt(
        [
            line.split()[0]
            for line in (run / "postProcessing/air_probes/0/U").read_text().splitlines()
            if not line.startswith("#")
        ]
    )
    inside = times[(times >= 0.12) & (times <= 0.2)]
    t1, tn = inside[0], inside[-1]
    assert n == inside.size
    assert mean == pytest.approx(A + B * (t1 + tn) / 2, rel=1e-12)
    assert std == pytest.approx(abs(B) * (tn - t1) / math.sqrt(12), rel=1e-3)
    assert (low, high) == pytest.approx((A + B * t1, A + B * tn), rel=1e-12)


def test_a_restart_supersedes_the_earlier_record_after_its_start(run: Path) -> None:
    # a restart from 0.15 s wrote 0.15-0.2 s again, at twice the speed: only those count
    path = run / "postProcessing/air_probes/0.15/U"
    times = np.linspace(0.15, 0.2, 26)
    _write_probes(path, times, 2 * (A + B * times))
    mean, _, _, high, _ = exit_probe_mean(run, 0.16, 0.2, EXIT)
    assert mean == pytest.approx(2 * (A + B * 0.18), rel=1e-12)
    assert high == pytest.approx(2 * (A + B * 0.2), rel=1e-12)


def test_centreline_mean_over_the_write_times_in_the_window(run: Path) -> None:
    times, line = centreline_mean(run, 0.1, 0.2)
    assert times == ["0.1", "0.15", "0.2"]  # c = 110, 120, 130
    x = np.asarray(line["x"])
    assert np.asarray(line["speed"]) == pytest.approx(120.0 * np.abs(1 - x), abs=1e-9)
    assert np.asarray(line["speedStd"]) == pytest.approx(
        np.std([110.0, 120.0, 130.0]) * np.abs(1 - x), abs=1e-9
    )
    means = air_window_means(run, 0.1, 0.2, EXIT)
    assert means.centreline_at(0.4) == pytest.approx(120.0 * 0.6, rel=1e-12)
    assert means.centreline_at(2.0) is None  # beyond the line


def test_no_probe_at_the_exit_centre_is_refused_by_name(tmp_path: Path) -> None:
    times = np.linspace(0.0, 0.1, 11)
    _write_probes(
        tmp_path / "postProcessing/air_probes/0/U", times, A + B * times, exit_probe=False
    )
    with pytest.raises(MissingInputError, match="no probe at the exit centre"):
        exit_probe_mean(tmp_path, 0.0, 0.1, EXIT)


def test_a_window_with_one_sample_gives_no_mean(run: Path) -> None:
    mean, std, _, _, n = exit_probe_mean(run, 0.1, 0.1, EXIT)
    assert mean is None and std is None and n <= 1
