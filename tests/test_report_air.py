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
import re
from pathlib import Path

import numpy as np
import pytest
from conftest import CASES, run
from foamlib import FoamFieldFile
from test_report_synthetic import html_references, run_cli

U0 = 10.0  # inlet velocity [m/s]
SLOPE = 0.5  # a [1/m]
HALF = 0.05  # duct half-width [m]

_HEADER = (
    "FoamFile {{ version 2.0; format ascii; class {cls}; object {name}; }}\n"
    '#include "$FOAM_CASE/caseParameters"\n'
)
_FILES = {
    "system/controlDict": (
        "dictionary",
        """
application simpleFoam; startFrom startTime; startTime 0; stopAt endTime;
endTime $/box/iterations; deltaT 1; writeControl timeStep; writeInterval $/box/iterations;
writeFormat ascii; writePrecision 10; runTimeModifiable false;
""",
    ),
    "system/fvSchemes": (
        "dictionary",
        """
ddtSchemes { default steadyState; } gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) bounded Gauss linearUpwind grad(U);
             div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""",
    ),
    "system/fvSolution": (
        "dictionary",
        """
solvers { p { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }
          U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-10; relTol 0; } }
SIMPLE { nNonOrthogonalCorrectors 0; consistent yes; }
relaxationFactors { equations { U 0.9; ".*" 0.9; } fields { p 1; } }
""",
    ),
    # blockMesh takes a top-level "geometry" for its own: the parameters go under "case".
    "system/blockMeshDict": (
        "dictionary",
        """
x0 #eval{ -($[/case/geometry/mixingLength] + $[/case/geometry/contractionLength]
            + $[/case/geometry/accelerationLength]) };
x1 $/case/geometry/wallDistance; h $/case/geometry/domainHalfWidth;
mh #eval{ -$[/case/geometry/domainHalfWidth] };
vertices ( ($x0 $mh $mh) ($x1 $mh $mh) ($x1 $h $mh) ($x0 $h $mh)
           ($x0 $mh $h) ($x1 $mh $h) ($x1 $h $h) ($x0 $h $h) );
blocks ( hex (0 1 2 3 4 5 6 7) ($/case/box/cellsX $/case/box/cellsYZ $/case/box/cellsYZ)
         simpleGrading (1 1 1) );
boundary ( inlet { type patch; faces ((0 4 7 3)); }
           atmosphere { type patch; faces ((1 2 6 5)); }
           sides { type patch; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); } );
""",
    ),
    "constant/transportProperties": (
        "dictionary",
        """
transportModel Newtonian; nu #eval{ $[/air/viscosity] / $[/air/density] };
""",
    ),
    "constant/turbulenceProperties": ("dictionary", "simulationType laminar;\n"),
    "0/U": (
        "volVectorField",
        """
dimensions [0 1 -1 0 0 0 0]; internalField uniform ($/air/inletVelocity 0 0);
boundaryField { inlet { type fixedValue; value uniform ($/air/inletVelocity 0 0); }
                atmosphere { type zeroGradient; } sides { type slip; } }
""",
    ),
    "0/p": (
        "volScalarField",
        """
dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;
boundaryField { inlet { type zeroGradient; } atmosphere { type fixedValue; value uniform 0; }
                sides { type zeroGradient; } }
""",
    ),
}


def box_duct(root: Path) -> Path:
    """A straight duct from the nozzle inlet plane to the wall plane, plug flow U0."""
    (root / "system").mkdir(parents=True)
    (root / "constant").mkdir()
    (root / "0").mkdir()
    params = (CASES / "shotcrete" / "caseParameters").read_text()
    params = re.sub(r"domainHalfWidth\s+[0-9.]+;", f"domainHalfWidth {HALF};", params)
    params = re.sub(r"inletVelocity\s+[0-9.]+;", f"inletVelocity {U0};", params)
    # 79 cells (0.0199 m) from x = -0.37 to 1.2; 4 across, so the axis is a vertex line.
    params += "\nbox { cellsX 79; cellsYZ 4; iterations 3; }\n"
    (root / "caseParameters").write_text(params)
    for name, (cls, body) in _FILES.items():
        header = _HEADER.format(cls=cls, name=Path(name).name)
        if name == "system/blockMeshDict":
            header = header.replace("#include", "case { #include").rstrip() + " }\n"
        (root / name).write_text(header + body)
    return root


def test_known_velocity_field_gives_known_centreline(tmp_path) -> None:
    case = box_duct(tmp_path / "box")
    run(["blockMesh"], case)
    run(["simpleFoam"], case)
    run(["postProcess", "-func", "writeCellCentres", "-latestTime"], case)
    latest = case / "3"
    centres = np.asarray(FoamFieldFile(latest / "C").internal_field)
    field = np.zeros_like(centres)
    field[:, 0] = U0 * (1 + SLOPE * centres[:, 0])
    FoamFieldFile(latest / "U").internal_field = field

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
