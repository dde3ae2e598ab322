"""The coupled shotcrete scene (cases/shotcrete, quick level) through its Allrun.

A short run (endTime below), serial and at np 2, on the real OpenFOAM, LIGGGHTS and MPI:
the first packets of aggregate enter the nozzle and are accelerated by the air. Checks:

- the run ends cleanly and closes its outputs (no `.part` file left), the particle
  snapshots are readable by pyvista with the documented arrays, the event stream of every
  rank is complete, and holds every contact once (LIGGGHTS runs once per coupling step;
  the open contacts each run leaves as the file's tail are removed by the next one);
- momentum bookkeeping: at every coupling step the drag summed over the particles equals
  the volume integral of the air's drag source to round-off (relative 1e-12);
- mass bookkeeping of the DEM: inserted = in the domain + left, every output step
  (to 1e-9 kg, the print precision of the balance file);
- the particles in the air move faster than they were inserted (by 5 %) and slower than the air
  at the nozzle exit (drag from a 75 m/s inlet through a 1.73 area ratio);
- np 2 agrees with serial: the same mass inserted (insertion does not depend on the
  decomposition), and the drag on the particles within 10 % (a 5 ms run of a chaotic
  granular flow: contact order differs between decompositions);
- the post-processing report runs on the serial and the np 2 run and produces every section the run
  supports, and its HTML references only files that exist.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import pyvista as pv
from casesetup import load_parameters
from conftest import CASES, copy_case, run, set_parameters
from support import html_references, run_cli

from postprocessing.coupling_log import read_coupling_log
from postprocessing.events import read_event_file

END_TIME = 0.005  # [s]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = {}
    for mode in ("serial", "parallel"):
        case = copy_case(CASES / "shotcrete", tmp_path_factory.mktemp(mode))
        # the quick mesh: the coupling's bookkeeping does not depend on the jet's resolution
        set_parameters(
            case, {"mesh/level": "quick", "run/endTime": END_TIME, "run/writeInterval": 0.0025}
        )
        run(["./Allrun"] if mode == "serial" else ["./Allrun", "-parallel"], case, timeout=1800)
        out[mode] = case
    return out


def particle_drag(log: dict[str, np.ndarray]) -> np.ndarray:
    """|particle drag| of the last step [N]."""
    return np.linalg.norm([log[f"particleDrag{c}"][-1] for c in "XYZ"])


@pytest.mark.parametrize("mode", ["serial", "parallel"])
def test_run_ends_cleanly_with_complete_outputs(runs, mode: str) -> None:
    case = runs[mode]
    assert "End" in (case / "log.cfdDemFoam").read_text()
    assert not list(case.rglob("*.part")), "a clean end renames every partial output"
    summary = json.loads((case / "postProcessing" / "cfdDemCoupling" / "summary.json").read_text())
    assert summary["nRanks"] == (2 if mode == "parallel" else 1)
    events = sorted((case / "DEM" / "post" / "events").glob("events.*.bin"))
    assert len(events) == summary["nRanks"]
    contacts = 0
    for path in events:
        _, records = read_event_file(path)
        keys = records[records["kind"] <= 3][["kind", "idI", "idJ", "time"]]
        assert len(np.unique(keys)) == len(keys), f"{path}: repeated contacts"
        contacts += len(keys)
    assert contacts > 0, "the first packets touch the nozzle wall"

    snapshots = sorted((case / "DEM" / "post").glob("particles_*.vtk"))
    assert len(snapshots) >= 2
    last = pv.read(snapshots[-1])
    assert last.n_points > 0
    for name in ("id", "type", "diameter", "velocity", "angularVelocity", "nBonds"):
        assert name in last.point_data, name


@pytest.mark.parametrize("mode", ["serial", "parallel"])
def test_momentum_and_mass_bookkeeping(runs, mode: str) -> None:
    case = runs[mode]
    log = read_coupling_log(case)
    assert log["momentumError"].max() < 1e-12, "drag on particles = - integral of the air's source"
    n, outside = log["nParticles"][-1], log["nOutsideFluid"][-1]
    assert n > 0 and outside < n, "some particles are in the air"

    balance = np.loadtxt(case / "DEM" / "post" / "massBalance.dat", ndmin=2)
    inserted, in_domain, left = balance[:, 1], balance[:, 2], balance[:, 3]
    assert np.all(np.abs(inserted - in_domain - left) < 1e-9)
    assert inserted[-1] > 0


def test_particles_accelerated_by_the_air(runs) -> None:
    case = runs["serial"]
    params = load_parameters(case)
    exit_speed = (
        params.scalar("air/inletVelocity")
        * (params.scalar("geometry/mixingDiameter") / params.scalar("geometry/outletDiameter")) ** 2
    )
    inlet_x = -(
        params.scalar("geometry/mixingLength")
        + params.scalar("geometry/contractionLength")
        + params.scalar("geometry/accelerationLength")
    )
    last = pv.read(sorted((case / "DEM" / "post").glob("particles_*.vtk"))[-1])
    inside = last.points[:, 0] > inlet_x + 0.01
    assert inside.sum() >= 10
    vx = last.point_data["velocity"][inside, 0]
    v_in = float(
        next(
            line.split()[-1]
            for line in (case / "DEM" / "caseParameters.lmp").read_text().splitlines()
            if line.startswith("variable insertion_velocity ")
        )
    )
    # Without drag, gravity (-y) and wall contacts can only slow the aggregate along x;
    # in 5 ms at relaxation times of 0.05-0.3 s the gain is a few m/s (1.18 v_in here).
    assert vx.mean() > 1.05 * v_in, "the drag accelerates the aggregate"
    assert np.abs(last.point_data["velocity"]).max() < exit_speed
    assert math.isfinite(vx.max())


def test_parallel_agrees_with_serial(runs) -> None:
    a, b = read_coupling_log(runs["serial"]), read_coupling_log(runs["parallel"])
    inserted = a["insertedMass"][-1]
    assert inserted == pytest.approx(b["insertedMass"][-1], rel=1e-9), "inserted mass"
    assert particle_drag(b) == pytest.approx(particle_drag(a), rel=0.10)


@pytest.mark.parametrize("mode", ["serial", "parallel"])
def test_report_of_the_coupled_run(runs, mode: str) -> None:
    # the parallel run is read per processor (patches without faces on a rank included)
    case = runs[mode]
    proc = run_cli("report", str(case))
    assert proc.returncode == 0, proc.stderr
    report = case / "report"
    metrics = json.loads((report / "metrics.json").read_text())
    assert {"run", "air", "particles", "collisions"} <= set(metrics["sections"]), metrics["skipped"]
    assert metrics["run"]["solvers"]["LIGGGHTS"].startswith("LIGGGHTS-PUBLIC 3.8.0")
    refs = html_references(report / "index.html")
    assert refs and all((report / r).is_file() for r in refs)
