"""Round free jet verification: cases/freeJet (axisymmetric wedge) on the real tools.

The nozzle of seed 001 blows into still air with no wall for 79 exit diameters;
simpleFoam with standard k-epsilon at the case's default level (medium), then the
self-similar fits of postprocessing.jet_verification over 30-60 D:

    U_0 / U_c = (x - x_0) / (B D),    r_1/2 = S (x - x_0').

Reference band (the model's, not the experiments'): standard k-epsilon over-predicts
the round-jet spreading rate, the round-jet/plane-jet anomaly (Pope 1978, AIAA J.
16:279; Launder, Morse, Rodi & Spalding 1972, NASA SP-311): S = 0.11-0.12 (Wilcox 2006,
Turbulence Modeling for CFD, sec. 4.5: 0.120 from the similarity solution), against
0.086-0.102 measured (Pope 2000, Table 5.1). Momentum conservation fixes B S (0.545 and
0.58 in the measurements of Hussein et al. 1994 and Panchapakesan & Lumley 1993; 0.56
here), so the model's B = 0.56 / S = 4.7-5.1, below the measured 5.7-6.06.

Tolerances, from the mesh study (docs/air_verification.md, quick/coarse/medium/fine):
the medium level's S is 7 % below the Richardson estimate of the grid-converged value
(0.119) and its B 7 % above (4.76). The accepted bands are the model's widened by that
discretisation error, S in [0.102, 0.126] and B in [4.4, 5.5]; their edges are kept
away from the experiments: S must exceed the largest measured value and B fall below
the smallest, i.e. the model shows the anomaly it is known for and was not tuned.
B S checks the jet's momentum flux (a property of the solution, not of the model) to
within 8 % of the measured 0.545-0.58, the spread of the fits' own virtual origins.
"""

from __future__ import annotations

import numpy as np
import pytest
from casesetup import load_parameters
from conftest import CASES, copy_case, run, set_parameters

from postprocessing.air import air_metrics
from postprocessing.jet_verification import EXPERIMENTS, jet_verification


@pytest.fixture(scope="module")
def free_jet(tmp_path_factory):
    case = copy_case(CASES / "freeJet", tmp_path_factory.mktemp("freeJet"))
    run(["./Allrun"], case, timeout=3600)  # ~400 s CPU; a loaded machine triples it
    return case


def test_free_jet_self_similar_constants(free_jet) -> None:
    result = jet_verification(free_jet)
    s_measured = [r.spreading_rate for r in EXPERIMENTS]
    b_measured = [r.decay_constant for r in EXPERIMENTS]

    assert 0.102 <= result.spreading_rate <= 0.126
    assert 4.4 <= result.decay_constant <= 5.5
    assert result.spreading_rate > max(s_measured)
    assert result.decay_constant < min(b_measured)
    assert 0.50 <= result.decay_constant * result.spreading_rate <= 0.63

    # Self-similar in the window: local slopes vary little, profiles collapse.
    assert result.local_spreading_variation < 0.05
    assert result.local_decay_variation < 0.05
    assert result.profile_collapse < 0.01

    out = free_jet / "postProcessing/jetVerification" / result.time
    assert (out / "jetVerification.json").is_file()
    assert (free_jet / "log.jetVerification").is_file()


# The full scene against the free jet (the check of the default mesh): the same
# nozzle, model and numerics, so from the exit to 0.8 m, where the sprayed wall at 1.2 m
# has not yet turned the jet (its stagnation region reaches ~1-2 half-widths, 0.1-0.25 m,
# in front of the wall), the full scene's centreline must follow the verified wedge's:
# within 10 % of the exit centre velocity (the bound) at the default level of
# the coupled scene, and a mesh as coarse as the former quick one must miss it.
CENTRELINE_END = 0.8  # [m]
CENTRELINE_BOUND = 0.10  # of U_exit


def centreline_difference(full_scene, free_jet) -> float:
    """max |U_full(x) - U_wedge(x)| over 0 <= x <= 0.8 m, over the wedge's U_exit."""
    full, wedge = air_metrics(full_scene), air_metrics(free_jet)
    x = np.linspace(0.0, CENTRELINE_END, 161)
    u_full = np.interp(x, full.centreline["x"], full.centreline["speed"])
    u_wedge = np.interp(x, wedge.centreline["x"], wedge.centreline["speed"])
    return float(np.abs(u_full - u_wedge).max() / wedge.exit_centre_velocity)


@pytest.fixture(scope="module")
def full_scene(tmp_path_factory):
    """cases/nozzleAir at each level of interest, steady, serial."""
    default = load_parameters(CASES / "shotcrete").word("mesh/level")
    runs = {}
    for level in sorted({default, "quick"}):
        case = copy_case(CASES / "nozzleAir", tmp_path_factory.mktemp(f"full-{level}"))
        set_parameters(case, {"mesh/level": level})
        run(["./Allrun"], case, timeout=3600)
        runs[level] = case
    return default, runs


def test_default_full_scene_follows_the_free_jet(free_jet, full_scene) -> None:
    default, runs = full_scene
    assert centreline_difference(runs[default], free_jet) <= CENTRELINE_BOUND


def test_quick_full_scene_misses_the_free_jet(free_jet, full_scene) -> None:
    """The quick level (16 cells around, ~3 across the half-velocity radius) ends the
    potential core early: the check above fails on it (measured 18 % of U_exit)."""
    _, runs = full_scene
    assert centreline_difference(runs["quick"], free_jet) > CENTRELINE_BOUND
