"""The report's air section on a known velocity field, through real OpenFOAM output.

Plug flow in a straight box duct (blockMesh + simpleFoam, slip side walls), whose U is
then replaced by the linear field U_x = U0 (1 + a x). On the axis the report's centreline
must be that field: VTK's cell-to-point values at interior vertices of a uniform grid are
the averages of the cells around them, exact for a linear field, and linear interpolation
between vertices is exact too, so the only error is the 10-digit ASCII field (tolerance
1e-6 relative).
"""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest
from conftest import run
from foamlib import FoamFieldFile
from support import HALF, SLOPE, U0, box_duct, html_references, linear_flow_duct, run_cli


def test_known_velocity_field_gives_known_centreline(tmp_path) -> None:
    case = linear_flow_duct(tmp_path / "box", run)

    proc = run_cli("report", str(case))
    assert proc.returncode == 0, proc.stderr
    report = case / "report"
    metrics = json.loads((report / "metrics.json").read_text())
    assert "air" in metrics["sections"]
    with (report / "air_centreline.csv").open() as handle:
        rows = [{k: float(v) for k, v in r.items() if v} for r in csv.DictReader(handle)]
    x = np.array([r["x_m"] for r in rows])
    speed = np.array([r["speed_m_s"] for r in rows])
    # Leave out the last cell at each end: there VTK's point values take the patch values.
    inner = (x > -0.37 + 0.02) & (x < 1.2 - 0.02)
    np.testing.assert_allclose(speed[inner], U0 * (1 + SLOPE * x[inner]), rtol=1e-6)
    air = metrics["air"]
    assert air["exit_centre_velocity"] == pytest.approx(U0 * (1 - SLOPE * 1e-4), rel=1e-6)
    # Largest cell speed: in the last cell, centre half a cell (1.57 m / 79) before 1.2 m.
    u_max = U0 * (1 + SLOPE * (1.2 - 1.57 / 79 / 2))
    assert air["max_velocity"] == pytest.approx(u_max, rel=1e-6)
    assert air["max_mach"] == pytest.approx(u_max / 343, rel=1e-6)
    refs = html_references(report / "index.html")
    assert "air_centreline.png" in refs and "air_speed_z0.png" in refs
    assert all((report / r).is_file() for r in refs)


# Void fraction falling linearly across the duct (y from -HALF to HALF), 1 -> ALPHA_LOW.
ALPHA_LOW = 0.5
ALPHA_ATMOSPHERE = 0.6  # a patch whose fraction is written as a value of its own


def test_air_mass_flow_on_a_known_void_fraction(tmp_path) -> None:
    """The report's air mass flow is the integral of rho alpha_f phi over each patch.

    Plug flow U0 through the duct (phi_f = U0 |S_f| at the inlet faces); a two-way
    coupled run's void fraction alpha(y) = 1 - (1 - ALPHA_LOW)(y + h)/(2h) in the cells,
    zeroGradient at the inlet (the faces take their cells' values, as cfdDemFoam writes
    it) and a fixed ALPHA_ATMOSPHERE on the outlet. Closed form, inlet: rho U0 (2h)^2
    times the mean of alpha across the duct, (1 + ALPHA_LOW) / 2, exact for the cell
    values too (the midpoint rule integrates a linear profile exactly on the uniform
    4 x 4 inlet faces); outlet: rho U0 (2h)^2 ALPHA_ATMOSPHERE. Tolerance 1e-9: the
    10-digit ASCII fields.
    """
    case = box_duct(tmp_path / "box")
    run(["blockMesh"], case)
    run(["simpleFoam"], case)
    run(["postProcess", "-func", "writeCellCentres", "-latestTime"], case)
    latest = case / "3"
    y = np.asarray(FoamFieldFile(latest / "C").internal_field)[:, 1]
    alpha = 1 - (1 - ALPHA_LOW) * (y + HALF) / (2 * HALF)
    (latest / "voidFraction").write_text(
        "FoamFile { version 2.0; format ascii; class volScalarField; object voidFraction; }\n"
        "dimensions [0 0 0 0 0 0 0];\n"
        f"internalField nonuniform List<scalar> {len(alpha)} ("
        + " ".join(f"{a:.12g}" for a in alpha)
        + ");\nboundaryField { inlet { type zeroGradient; } sides { type zeroGradient; }\n"
        f"  atmosphere {{ type fixedValue; value uniform {ALPHA_ATMOSPHERE}; }} }}\n"
    )

    proc = run_cli("report", str(case))
    assert proc.returncode == 0, proc.stderr
    air = json.loads((case / "report" / "metrics.json").read_text())["air"]
    rho = 1.225
    area = (2 * HALF) ** 2
    assert air["fluid_fraction"] == "voidFraction"
    assert air["inlet_mass_flow"] == pytest.approx(rho * U0 * area * (1 + ALPHA_LOW) / 2, rel=1e-9)
    flows = {f["patch"]: f for f in air["patch_flows"]}
    assert flows["atmosphere"]["outflow"] == pytest.approx(
        rho * U0 * area * ALPHA_ATMOSPHERE, rel=1e-9
    )
    assert flows["atmosphere"]["inflow"] == 0
    # No fluid-volume monitor in this run: no storage term, in - out over in.
    assert air["air_storage_rate"] is None
    mean_inlet = (1 + ALPHA_LOW) / 2
    assert air["mass_imbalance"] == pytest.approx(1 - ALPHA_ATMOSPHERE / mean_inlet, rel=1e-9)


def test_mesh_without_an_inlet_skips_the_air_section(tmp_path) -> None:
    """A run whose mesh has no `inlet` patch (not a nozzle scene) gets no air section, with
    the reason, instead of a failed report."""
    case = box_duct(tmp_path / "box")
    for name in ("system/blockMeshDict", "0/U", "0/p"):
        path = case / name
        path.write_text(path.read_text().replace("inlet {", "entry {"))
    run(["blockMesh"], case)
    run(["simpleFoam"], case)
    proc = run_cli("report", str(case))
    assert proc.returncode == 0, proc.stderr
    metrics = json.loads((case / "report" / "metrics.json").read_text())
    assert "air" not in metrics["sections"]
    assert "no inlet patch" in metrics["skipped"]["air"]
