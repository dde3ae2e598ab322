"""The coupled solver starts, reads its case and steps LIGGGHTS in-process.

Reference: free fall, x(t) = x0 + v0 t + g t^2 / 2. LIGGGHTS integrates with velocity
Verlet, which is exact for a constant force, so positions pulled from LIGGGHTS after
each coupling step must match the closed form to round-off: 5000 DEM steps, each
adding a few ulp of a 0.1 m coordinate (~1e-17 m), so 1e-12 m is round-off, while
a single missed or extra DEM step would be off by ~v dt = 1e-5 m.
"""

from __future__ import annotations

import numpy as np
import pytest
from casesetup import load_parameters
from conftest import run
from support import ROUND_OFF, free_fall, read_tracks


@pytest.mark.parametrize("parallel", [False, True], ids=["serial", "np2"])
def test_positions_match_free_fall(case_copy, parallel: bool) -> None:
    case = case_copy("freeFall")
    run(["./Allrun", "-parallel"] if parallel else ["./Allrun"], case)

    tracks = read_tracks(case)
    t, pid = tracks[:, 0], tracks[:, 1]
    params = load_parameters(case)
    n_steps = round(params.scalar("cfd/endTime") / params.scalar("cfd/deltaT"))
    assert len(tracks) == 2 * (n_steps + 1), "one row per particle and coupling step"
    assert t[-1] == pytest.approx(params.scalar("cfd/endTime"))

    x_exact, v_exact = free_fall(case, t, pid)
    assert np.abs(tracks[:, 2:5] - x_exact).max() < ROUND_OFF
    assert np.abs(tracks[:, 5:8] - v_exact).max() < ROUND_OFF / params.scalar("cfd/deltaT")

    log = (case / "log.cfdDemFoam").read_text()
    assert "DEM steps per CFD step" in log
    if parallel:
        # The particles sit in different x halves: LIGGGHTS really ran on two ranks.
        assert "Finalising parallel run" in log
        assert "2 by 1 by 1 MPI processor grid" in (case / "log.liggghts").read_text()


def test_refuses_cfd_step_not_multiple_of_dem_step(case_copy) -> None:
    case = case_copy("freeFall")
    params = (case / "caseParameters").read_text()
    (case / "caseParameters").write_text(params.replace("deltaT          1e-3;", "deltaT 1.5e-5;"))
    # refused by the Allrun's check (casesetup.check) before the solver starts
    with pytest.raises(AssertionError, match="must be a whole multiple of dem/timeStep"):
        run(["./Allrun"], case)
