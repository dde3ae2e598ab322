"""The air alone in the full scene: cases/nozzleAir at its quick level, on the real tools.

python -m mesh, simpleFoam / pimpleFoam (serial and mpirun -np 2) and the air metrics,
through the case's own Allrun. What is checked, and why the limits:

- Mass: incompressible continuity makes the inflow (inlet + entrained air) equal the
  outflow at every converged iteration and every time step, up to the pressure
  solver's tolerance (1e-8 absolute, relTol 0.05 of a residual that ends near 1e-5
  of the initial one): 0.5 % is the issue's bound and leaves two orders of margin.
- Order of the velocities: continuity through the area ratio (D1/D3)^2 = 1.73 makes
  the mean exit velocity 1.73 x 75 m/s; the inlet is slower than the exit.
- Near-wall velocity: a free round jet decays as U_c / U_0 = B D / (x - x_0), with B
  ~ 5.8 (Hussein, Capp & George 1994), i.e. 0.2 U_0 at the 29 D where the axis enters
  the 0.1 m zone; the wall then stagnates it. 0.3 U_0 bounds it with margin for the
  quick level's faster numerical decay going either way, and rules out a jet that
  reaches the wall undecayed.
- Convergence: the steady run ends on its residual controls or at cfd/steady/iterations;
  the velocity at the three probes changes by less than 1 % of the exit velocity over
  the last 100 iterations.
- np 2 against serial: the same SIMPLE iterations from the same start, decomposed
  into two x-slabs; GAMG's agglomeration and the processor-boundary order of the
  sums differ, so the fields agree to the iteration-level wobble of a steady solution
  whose residuals have stalled near 1e-3 (the probes move by ~0.3 % at the exit and
  1-2 % near the wall). Measured: 0.07 % of the exit velocity on the centreline, 0.02 %
  in the entrained flow (docs/air_verification.md). Bounds: 1 % of the exit velocity
  on the centreline, 1 % in each integral mass flow.
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import CASES, copy_case, run
from foamlib import FoamFile

from postprocessing.air import air_metrics, probe_history


def _set(case, entries: dict[str, object]) -> None:
    with FoamFile(case / "caseParameters") as params:
        for key, value in entries.items():
            section, *path = key.split("/")
            node = params[section]
            for part in path[:-1]:
                node = node[part]
            node[path[-1]] = value


@pytest.fixture(scope="module")
def serial_case(tmp_path_factory):
    case = copy_case(CASES / "nozzleAir", tmp_path_factory.mktemp("serial"))
    run(["./Allrun"], case, timeout=3600)
    return case


@pytest.fixture(scope="module")
def parallel_case(tmp_path_factory):
    case = copy_case(CASES / "nozzleAir", tmp_path_factory.mktemp("np2"))
    run(["./Allrun", "-parallel"], case, timeout=3600)  # np 2 on 2 loaded cores: slow
    return case


def test_quick_full_scene_steady(serial_case) -> None:
    metrics = air_metrics(serial_case)
    for name in ("exit_centre_velocity", "inlet_mean_velocity", "near_wall_axis_velocity"):
        assert np.isfinite(getattr(metrics, name)), name
    assert metrics.inlet_mean_velocity < metrics.exit_centre_velocity
    assert metrics.near_wall_axis_velocity < 0.3 * metrics.exit_centre_velocity
    assert abs(metrics.mass_imbalance) < 0.005
    assert 0 < metrics.max_mach < 1
    # The metrics were written atomically by the Allrun step.
    out = serial_case / "postProcessing/air" / metrics.time
    assert {p.name for p in out.iterdir()} == {
        "airMetrics.json",
        "centreline.csv",
        "exitProfile.csv",
    }

    times, _, velocity = probe_history(serial_case)
    last = times >= times[-1] - 100
    change = np.abs(velocity[last][:, :, 0] - velocity[-1, :, 0]).max()
    assert change < 0.01 * metrics.exit_centre_velocity


def test_parallel_matches_serial(serial_case, parallel_case) -> None:
    serial = air_metrics(serial_case)
    parallel = air_metrics(parallel_case)
    u_ref = serial.exit_centre_velocity
    difference = np.nanmax(
        np.abs(np.subtract(serial.centreline["speed"], parallel.centreline["speed"]))
    )
    assert difference < 0.01 * u_ref
    for name in ("inlet_mass_flow", "entrained_mass_flow", "outflow_mass_flow"):
        assert getattr(parallel, name) == pytest.approx(getattr(serial, name), rel=0.01), name
    assert abs(parallel.mass_imbalance) < 0.005


def test_transient_quick(case_copy) -> None:
    case = case_copy("nozzleAir")
    # 4 ms of pimpleFoam from still air (~110 steps at Courant 1): the jet front leaves
    # the exit and crosses ~0.3 m; continuity must hold at every step regardless.
    end = 0.004
    _set(
        case,
        {"cfd/mode": "transient", "cfd/transient/endTime": end, "cfd/transient/writeInterval": end},
    )
    run(["./Allrun"], case, timeout=3600)
    assert "\nEnd\n" in (case / "log.pimpleFoam").read_text()
    metrics = air_metrics(case)
    assert float(metrics.time) == pytest.approx(end)
    assert metrics.inlet_mean_velocity < metrics.exit_centre_velocity
    assert abs(metrics.mass_imbalance) < 0.005


def test_bad_parameter_refused_before_meshing(case_copy) -> None:
    case = case_copy("nozzleAir")
    _set(case, {"air/inletTurbulenceIntensity": 4.2})  # a percentage where a fraction belongs
    with pytest.raises(AssertionError) as failure:
        run(["./Allrun"], case, timeout=3600)
    assert "air/inletTurbulenceIntensity = 4.2 must be <= 0.5" in str(failure.value)
    assert not (case / "constant/polyMesh").exists()
    assert not (case / "log.mesh").exists()
