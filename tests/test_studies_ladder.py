"""The study driver (`python -m studies ladder`) on a tiny real case, and its error maths.

- Two levels of tests/cases/ladderBox (real blockMesh, cfdDemFoam and LIGGGHTS runs, a
  few seconds each), DEM step 1e-5 s and 5e-6 s: spheres in ballistic flight under
  constant gravity, which velocity Verlet integrates exactly, so the two levels' flights
  agree to the float32 snapshot precision and the expected error of the base against
  the reference is 0 (tolerance 1e-6). The driver must run both through the local
  back-end, report them, and write the table, JSON and Pareto plot.
- Against a constructed reference (the reference's own metrics.json with the headline
  speeds x 1.25 and the small particles' 3-D half-angle x 0.8) the errors are known
  exactly: 1/1.25 - 1 = -0.2 and 1/0.8 - 1 = 0.25.
- Richardson extrapolation and the error scales on constructed values of known form.
"""

from __future__ import annotations

import csv
import json
import subprocess
import sys

import pytest
from casesetup import load_parameters
from conftest import CASES, TEST_CASES, copy_case
from studies.fidelity import _richardson, relative_errors, worst
from studies.headline import Metric, metric_catalogue
from studies.ladder import ladder_levels
from studies.richardson import extrapolate

from postprocessing.rundata import ReportOptions, RunData
from postprocessing.sections.fidelity_section import fidelity_section

LEVELS = {
    "levels": [
        {"name": "base", "axis": "base", "parameters": {}, "description": "DEM step 1e-5 s"},
        {
            "name": "demStep-half",
            "axis": "demStep",
            "parameters": {"dem/timeStep": 5e-6},
            "description": "DEM step 5e-6 s",
        },
    ],
    "reference": "demStep-half",
    "base": "base",
}
SPEEDS = ("particles.peakMeanSpeed.4mm", "particles.peakMeanSpeed.12mm")


def studies(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "studies", *args], capture_output=True, text=True, timeout=600
    )


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    root = tmp_path_factory.mktemp("ladder")
    case = copy_case(TEST_CASES / "ladderBox", root)
    levels = root / "levels.json"
    levels.write_text(json.dumps(LEVELS))
    out = root / "study"
    proc = studies("ladder", str(case), "--levels-file", str(levels), "-o", str(out), "--nice", "0")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return case, levels, out, proc.stdout


def _fidelity(out) -> dict:
    return json.loads((out / "fidelity.json").read_text())


def test_driver_runs_the_levels_and_writes_table_json_and_plot(study) -> None:
    _, _, out, stdout = study
    assert "level base: finished" in stdout and "level demStep-half: finished" in stdout
    plan = json.loads((out / "study.json").read_text())
    assert plan["format"] == "shotcrete-study" and plan["reference"] == "demStep-half"
    assert (out / "jobs.txt").read_text().splitlines() == [
        f"python -m studies run-level {out} base",
        f"python -m studies run-level {out} demStep-half",
    ]
    # each level is a clone with its parameter set, run for real
    clone = (out / "levels" / "demStep-half" / "caseParameters").read_text()
    assert "5e-06" in clone
    for name in ("base", "demStep-half"):
        level = json.loads((out / "levels" / name / "level.json").read_text())
        assert level["status"] == "finished" and level["elapsed"] > 0
        assert (out / "levels" / name / "report" / "metrics.json").is_file()
    assert (out / "fidelity_pareto.png").stat().st_size > 0

    data = _fidelity(out)
    assert data["format"] == "shotcrete-fidelity" and data["reference"] == "demStep-half"
    rows = {r["name"]: r for r in data["levels"]}
    assert rows["demStep-half"]["worstError"] == 0.0
    base = rows["base"]
    # the same ballistic flight at both DEM steps: expected error 0
    angles = ("particles.diffusion.small.halfAngle", "particles.diffusion.large.halfAngle")
    for key in (*SPEEDS, *angles):
        assert base["values"][key] is not None, key
        assert base["errors"][key] == pytest.approx(0.0, abs=1e-6), key
    assert base["errors"]["air.exitCentreVelocity"] is None  # no air section in this case
    assert base["wallTime"] > 0 and base["worstError"] < 1e-6
    with (out / "fidelity.csv").open() as handle:
        table = list(csv.DictReader(handle))
    assert [r["level"] for r in table] == ["base", "demStep-half"]
    assert float(table[0]["wallTime_s"]) == pytest.approx(base["wallTime"], rel=1e-5)
    assert data["recommendation"][0]["level"] in ("base", "demStep-half")

    # a job array's task: line I + 1 of jobs.txt; an ended level is not run again
    proc = studies("run-level", str(out), "--index", "1")
    assert proc.returncode == 0 and proc.stdout.strip() == "level demStep-half: finished"
    assert studies("run-level", str(out), "--index", "2").returncode == 1


def test_errors_against_a_constructed_reference(study, tmp_path) -> None:
    case, levels, out, _ = study
    metrics = json.loads((out / "levels" / "demStep-half" / "report" / "metrics.json").read_text())
    for entry in metrics["particles"]["byClass"]:
        if entry["peakMeanSpeedAlongX"] is not None:
            entry["peakMeanSpeedAlongX"] *= 1.25
    metrics["particles"]["diffusion"]["small"]["halfAngle"] *= 0.8
    ref = tmp_path / "ref" / "report" / "metrics.json"
    ref.parent.mkdir(parents=True)
    ref.write_text(json.dumps(metrics))
    # the levels have ended: the driver only collects again, against the new reference
    proc = studies(
        "ladder", str(case), "--levels-file", str(levels), "-o", str(out), "--nice", "0",
        "--reference-metrics", str(ref),
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert "finished" in proc.stdout
    data = _fidelity(out)
    assert data["reference"] == str(ref)
    for row in data["levels"]:
        tol = 1e-12 if row["name"] == "demStep-half" else 1e-6
        for key in SPEEDS:
            assert row["errors"][key] == pytest.approx(-0.2, abs=tol)
        assert row["errors"]["particles.diffusion.small.halfAngle"] == pytest.approx(0.25, abs=tol)
        assert row["worstMetric"] == "particles.diffusion.small.halfAngle"
    assert [r["level"] for r in data["recommendation"]] == [None, None, None]

    # the report of a run shows the study: Pareto plot, table and JSON beside it
    run = RunData(out / "levels" / "base", ReportOptions(fidelity=out / "fidelity.json"))
    section = fidelity_section(run, tmp_path)
    assert section.metrics["reference"] == str(ref)
    assert [lv["name"] for lv in section.metrics["levels"]] == ["base", "demStep-half"]
    for name in ("fidelity_pareto.png", "fidelity.json", "fidelity.csv"):
        assert (tmp_path / name).is_file(), name


def test_unknown_parameter_is_refused_before_anything_is_cloned(tmp_path) -> None:
    case = copy_case(TEST_CASES / "ladderBox", tmp_path)
    levels = tmp_path / "levels.json"
    bad = {"levels": [{"name": "x", "parameters": {"dem/timeStepp": 1e-6}}], "reference": "x"}
    levels.write_text(json.dumps(bad))
    proc = studies("ladder", str(case), "--levels-file", str(levels), "-o", str(tmp_path / "s"))
    assert proc.returncode == 1
    assert proc.stderr.strip() == (
        f"error: {case / 'caseParameters'}: parameter dem/timeStepp is missing; "
        "a study sets only parameters the case already has"
    )
    assert not (tmp_path / "s").exists()


def test_level_refused_by_its_allrun_check(tmp_path) -> None:
    # The Allrun's runCheck (casesetup check) refuses an exit Mach number of 1.14 before
    # any compute: the level is recorded as refused with the check's message.
    case = copy_case(CASES / "shotcrete", tmp_path)
    levels = tmp_path / "levels.json"
    fast = {"name": "fast", "parameters": {"air/inletVelocity": 225.0}}
    levels.write_text(json.dumps({"levels": [fast], "reference": "fast"}))
    out = tmp_path / "s"
    proc = studies("ladder", str(case), "--levels-file", str(levels), "-o", str(out), "--nice", "0")
    assert proc.returncode == 0, proc.stderr
    assert "not collected: the reference level fast has not been run" in proc.stdout
    level = json.loads((out / "levels" / "fast" / "level.json").read_text())
    assert level["status"] == "refused" and level["failedStep"] == "check"
    assert "exit Mach number of 1.14" in level["message"]
    assert not (out / "levels" / "fast" / "constant" / "polyMesh").exists()


def test_richardson_recovers_a_known_order_and_limit() -> None:
    # f(h) = f0 + C h^p exactly: the observed order is p and the extrapolation f0, for a
    # constant refinement ratio and for uneven ones (Celik et al. 2008 fixed point).
    for h in ((1.0, 2.0, 4.0), (1.0, 1.5, 3.0), (0.7, 1.0, 4.0)):
        for p in (0.8, 2.0):
            result = extrapolate(h, [3.0 + 0.4 * x**p for x in h])
            assert result.convergence == "monotone"
            assert result.order == pytest.approx(p, rel=1e-9)
            assert result.extrapolated == pytest.approx(3.0, rel=1e-12)
    assert extrapolate((1, 2, 4), [1.0, 2.0, 1.5]).convergence == "oscillatory"
    assert extrapolate((1, 2, 4), [1.0, 1.5, 1.7]).convergence == "diverging"
    assert extrapolate((1, 2, 4), [1.0, None, 1.7]).convergence == "insufficient"


def test_mesh_group_errors_against_the_extrapolated_value() -> None:
    # Three mesh levels (factors 4, 2, 1) with f = 10 + 2 h^2 for a speed: every level's
    # error against the extrapolated 10 is 2 h^2 / 10; the air velocity's is taken in
    # units of the reference's exit velocity (here 100 m/s).
    catalogue = metric_catalogue([0.004])
    rows = [
        {
            "name": f"mesh-{h:g}",
            "meshFactor": h,
            "values": {
                "particles.peakMeanSpeed.4mm": 10 + 2 * h**2,
                "air.centreline.0.4": 40 + 3 * h,
            },
        }
        for h in (4.0, 2.0, 1.0)
    ]
    out = _richardson(rows, catalogue, {"air.exitCentreVelocity": 100.0})
    speed = out["metrics"]["particles.peakMeanSpeed.4mm"]
    assert speed["order"] == pytest.approx(2.0) and speed["extrapolated"] == pytest.approx(10.0)
    assert speed["errors"]["mesh-4"] == pytest.approx(32 / 10)
    assert speed["errors"]["mesh-1"] == pytest.approx(2 / 10)
    air = out["metrics"]["air.centreline.0.4"]
    assert air["extrapolated"] == pytest.approx(40.0)
    assert air["errors"]["mesh-2"] == pytest.approx(6 / 100)

    metrics = [Metric("a", "a", "m/s", "air", "airExit"), Metric("b", "b", "1", "wall", "self")]
    errors = relative_errors(
        {"a": 55.0, "b": 0.3}, {"a": 50.0, "b": 0.4, "air.exitCentreVelocity": 125.0}, metrics
    )
    assert errors == {"a": pytest.approx(5 / 125), "b": pytest.approx(-0.25)}
    assert worst(errors) == (pytest.approx(0.25), "b")


def test_default_scene_ladder_has_three_mesh_levels() -> None:
    # cases/shotcrete's base is the coarse mesh: the default ladder adds quick below it
    # and medium above, three mesh factors for Richardson, and the reference on medium.
    params = load_parameters(CASES / "shotcrete")
    levels = {lv.name: lv for lv in ladder_levels(params)}
    factors = params.get("mesh/levelFactors")
    assert levels["mesh-quick"].parameters["mesh/level"] == "quick"
    assert levels["mesh-medium"].parameters["mesh/level"] == "medium"
    assert "mesh-coarse" not in levels  # the base's own mesh is the base
    mesh_factors = {levels[n].mesh_factor for n in ("base", "mesh-quick", "mesh-medium")}
    assert mesh_factors == {float(factors[m]) for m in ("quick", "coarse", "medium")}
    assert levels["reference"].parameters["mesh/level"] == "medium"
