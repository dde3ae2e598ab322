"""Round free jet verification: centreline decay constant and spreading rate, fitted.

In the self-similar region of a round jet issuing into still air (Pope 2000, sec. 5.1),

    U_0 / U_c(x) = (x - x_0) / (B D)          centreline decay, constant B
    r_1/2(x)     = S (x - x_0')                spreading, rate S

with U_c(x) the axial velocity on the axis, r_1/2(x) the radius where the axial velocity
is U_c / 2, D the nozzle exit diameter (D3), U_0 the exit centre velocity and x_0, x_0'
virtual origins. :func:`jet_verification` fits both lines by least squares over the
stations of a fit window [x_a, x_b] (in exit diameters) of a finished run of
``cases/freeJet`` and compares them with measurements and with standard k-epsilon.

Command line::

    python -m postprocessing.jet_verification CASE [--time T] [--fit-start 30 --fit-end 60]
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from casesetup import ParameterError, load_parameters

from postprocessing.air.fields import FoamFields, open_fields
from postprocessing.air.metrics import EXIT_OFFSET
from postprocessing.air.output import csv_text
from postprocessing.air.scene import air_scene
from postprocessing.atomic import write_atomically
from postprocessing.errors import CorruptInputError, PostprocessingError, RunDirectoryError
from postprocessing.jsonvalues import json_safe

OUTPUT_DIR = "postProcessing/jetVerification"
FIT_WINDOW = (30.0, 60.0)  # [D] self-similar for mean velocity in experiments from ~30 D
STATION_SPACING = 1.0  # [D]
RADIAL_POINTS = 600
RADIAL_EXTENT = 0.3  # radial samples reach 0.3 x (about three half-widths)
PROFILE_ETA = np.linspace(0.0, 2.5, 26)  # r / r_1/2 of the tabulated similarity profiles


@dataclass(frozen=True)
class Reference:
    """A published value of the round-jet constants (None where the source gives none)."""

    source: str
    decay_constant: float | None
    spreading_rate: float | None
    note: str


# Measurements, as tabulated in Pope (2000), Turbulent Flows, Table 5.1.
EXPERIMENTS = (
    Reference(
        "Wygnanski & Fiedler (1969), J. Fluid Mech. 38:577",
        5.7,
        0.086,
        "hot wire, Re ~ 1e5",
    ),
    Reference(
        "Panchapakesan & Lumley (1993), J. Fluid Mech. 246:197",
        6.06,
        0.096,
        "flying hot wire, Re = 1.1e4",
    ),
    Reference(
        "Hussein, Capp & George (1994), J. Fluid Mech. 258:31 (LDA)",
        5.8,
        0.094,
        "laser Doppler, Re = 9.55e4",
    ),
    Reference(
        "Hussein, Capp & George (1994), J. Fluid Mech. 258:31 (hot wire)",
        5.9,
        0.102,
        "stationary hot wire, Re = 9.55e4",
    ),
)

# Standard k-epsilon (Launder & Spalding 1974 constants) predicts a round jet that spreads
# too fast, the "round-jet/plane-jet anomaly" (Pope 1978, AIAA J. 16:279; Launder, Morse,
# Rodi & Spalding 1972, NASA SP-311): S ~ 0.11-0.12 (Wilcox 2006, Turbulence Modeling for
# CFD, 3rd ed., sec. 4.5: 0.120 from the similarity solution). Momentum conservation
# ties B to S (B S ~ 0.55-0.59 for the measured and near-Gaussian profiles), so B ~ 4.9-5.4.
STANDARD_K_EPSILON = Reference(
    "standard k-epsilon: Pope (1978); Launder et al. (1972); Wilcox (2006) sec. 4.5",
    None,
    0.120,
    "round-jet anomaly: S ~ 0.11-0.12 against the measured 0.086-0.102",
)
K_EPSILON_SPREADING_BAND = (0.11, 0.12)


@dataclass(frozen=True)
class LineFit:
    """Least-squares line y = slope x + intercept over the fit window, and its residual."""

    slope: float
    intercept: float
    rms_residual: float

    @property
    def origin(self) -> float:
        """x where the line crosses zero (the virtual origin)."""
        return -self.intercept / self.slope


def fit_line(x: np.ndarray, y: np.ndarray) -> LineFit:
    """Fit ``y = a x + b`` by least squares; refuse fewer than three finite points."""
    good = np.isfinite(x) & np.isfinite(y)
    if good.sum() < 3:
        raise ValueError(f"{good.sum()} finite points: a line fit needs at least 3")
    a, b = np.polyfit(x[good], y[good], 1)
    rms = float(np.sqrt(np.mean((a * x[good] + b - y[good]) ** 2)))
    return LineFit(float(a), float(b), rms)


def half_radius(r: np.ndarray, u: np.ndarray, u_centre: float) -> float:
    """r_1/2: the smallest r where u falls to u_centre / 2, by linear interpolation.

    ``r`` increases from the axis; NaN samples (outside the mesh) end the search.
    Returns NaN if u never falls below half the centre value.
    """
    target = 0.5 * u_centre
    for i in range(1, len(r)):
        if not (np.isfinite(u[i]) and np.isfinite(u[i - 1])):
            return math.nan
        if u[i - 1] >= target > u[i]:
            return float(r[i - 1] + (u[i - 1] - target) * (r[i] - r[i - 1]) / (u[i - 1] - u[i]))
    return math.nan


@dataclass(frozen=True)
class JetVerification:
    """Self-similar constants of a round free jet fitted from one written time.

    - exit_velocity U_0: |U| at (-1e-4 m, 0, 0), just inside the exit plane [m/s];
      diameter D: the nozzle exit diameter D3 [m]; reynolds_number: U_0 D / nu.
    - stations: x every 1 D from 1 D to the end of the domain minus 10 D; at each, the
      centreline axial velocity U_c (on the axis) and r_1/2, the smallest radius where
      the axial velocity, sampled along the radial line of the mesh's symmetry plane
      (+y on a 3-D mesh, the wedge's mid-plane on a wedge), is U_c / 2.
    - decay_constant B and decay_origin x_0 / D: the least-squares line
      U_0 / U_c = (x - x_0) / (B D) over the stations in the fit window; decay_rms: its
      rms residual in U_0 / U_c.
    - spreading_rate S and spreading_origin x_0' / D: the least-squares line
      r_1/2 = S (x - x_0') over the same stations; spreading_rms: its rms residual / D.
    - local_decay_variation, local_spreading_variation: (max - min) / mean over the fit
      window of the local slopes d(U_0/U_c)/d(x/D) and d r_1/2 / dx (central
      differences between stations 2 D apart): 0 for an exactly self-similar jet.
    - profile_collapse: rms over the fit-window stations and r / r_1/2 in [0, 2.5] of
      the deviation of u / U_c from its station average (similarity of the profiles).
    - profiles: u / U_c against r / r_1/2 at the first, middle and last fit stations.
    """

    case: str
    time: str
    exit_velocity: float
    diameter: float
    reynolds_number: float
    fit_window: tuple[float, float]
    decay_constant: float
    decay_origin: float
    decay_rms: float
    spreading_rate: float
    spreading_origin: float
    spreading_rms: float
    local_decay_variation: float
    local_spreading_variation: float
    profile_collapse: float
    stations: dict[str, list[float]] = field(repr=False)
    profiles: dict[str, list[float]] = field(repr=False)

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dictionary, with the literature comparison."""
        data = json_safe(asdict(self))
        data["comparison"] = json_safe(compare_with_literature(self))
        return data


def compare_with_literature(result: JetVerification) -> dict[str, Any]:
    """Relative errors (ours / theirs - 1) against each measurement and standard k-epsilon."""
    rows = []
    for ref in (*EXPERIMENTS, STANDARD_K_EPSILON):
        rows.append(
            {
                "source": ref.source,
                "note": ref.note,
                "decayConstant": ref.decay_constant,
                "spreadingRate": ref.spreading_rate,
                "decayConstantError": (
                    result.decay_constant / ref.decay_constant - 1 if ref.decay_constant else None
                ),
                "spreadingRateError": (
                    result.spreading_rate / ref.spreading_rate - 1 if ref.spreading_rate else None
                ),
            }
        )
    b_exp = [r.decay_constant for r in EXPERIMENTS if r.decay_constant]
    s_exp = [r.spreading_rate for r in EXPERIMENTS if r.spreading_rate]
    return {
        "references": rows,
        "experimentalDecayConstantRange": [min(b_exp), max(b_exp)],
        "experimentalSpreadingRateRange": [min(s_exp), max(s_exp)],
        "kEpsilonSpreadingRateBand": list(K_EPSILON_SPREADING_BAND),
        "decayConstantErrorVsExperimentMean": result.decay_constant / float(np.mean(b_exp)) - 1,
        "spreadingRateErrorVsExperimentMean": result.spreading_rate / float(np.mean(s_exp)) - 1,
    }


def _radial_direction(fields: FoamFields) -> np.ndarray:
    """Unit vector in the y-z plane along which radial profiles are sampled."""
    if not fields.wedge:
        return np.array([0.0, 1.0, 0.0])
    pts = np.asarray(fields.mesh.points)
    angle = np.arctan2(pts[:, 2], pts[:, 1])
    mid = 0.5 * (angle.max() + angle.min())
    return np.array([0.0, math.cos(mid), math.sin(mid)])


def _local_variation(x: np.ndarray, y: np.ndarray, spacing: float) -> float:
    good = np.isfinite(y)
    x, y = x[good], y[good]
    if x.size < 3:
        return math.nan
    slopes = (y[2:] - y[:-2]) / (2 * spacing)
    return float((slopes.max() - slopes.min()) / abs(slopes.mean()))


def jet_verification(
    case_dir: str | Path,
    time: float | str | None = None,
    fit_window: tuple[float, float] = FIT_WINDOW,
) -> JetVerification:
    """Fit the decay constant and spreading rate of a finished free-jet run.

    Parameters
    ----------
    case_dir : str or Path
        A run of a ``scene/type freeJet`` case.
    time : float or str, optional
        A written time; default the latest after 0.
    fit_window : (float, float), default: (30, 60)
        [x_a, x_b] in exit diameters; must lie inside the stations (1 D to the domain
        end minus 10 D).

    Raises
    ------
    casesetup.ParameterError
        Not a free-jet case, or a parameter is missing, or the window does not fit.
    postprocessing.PostprocessingError
        No written solution, or the fields cannot be read.
    """
    case_dir = Path(case_dir).resolve()
    if not case_dir.is_dir():
        raise RunDirectoryError(case_dir, "not a directory")
    params = load_parameters(case_dir)
    scene = air_scene(params)
    if scene.scene != "freeJet":
        raise ParameterError(
            f"{params.source}: parameter scene/type = {scene.scene} must be freeJet "
            "for the free-jet verification"
        )
    nu = params.scalar("air/viscosity", gt=0) / scene.density
    d = scene.nozzle.outlet_diameter
    last = math.floor(scene.domain_end / d - 10)
    start, end = fit_window
    if not 1 <= start < end <= last or end - start < 4 * STATION_SPACING:
        raise ParameterError(
            f"{params.source}: fit window [{start:g}, {end:g}] D must lie in [1, {last}] D "
            f"(geometry/freeJetLength = {scene.domain_end:g} m minus 10 D) and span >= 4 D"
        )
    x_d = np.arange(1.0, last + 0.5, STATION_SPACING)
    with open_fields(case_dir, time) as fields:
        time_name = fields.time_name
        u0 = float(np.linalg.norm(fields.sample(np.array([[-EXIT_OFFSET, 0, 0]]), ("U",))["U"]))
        if not np.isfinite(u0):
            raise CorruptInputError(case_dir / time_name / "U", "exit centre outside the mesh")
        direction = _radial_direction(fields)
        axis = fields.sample(np.c_[x_d * d, np.zeros((x_d.size, 2))], ("U",))["U"][:, 0]
        radial: list[tuple[np.ndarray, np.ndarray]] = []
        for x in x_d * d:
            r = np.linspace(
                0.0, min(RADIAL_EXTENT * x + d, 0.95 * scene.lateral_extent), RADIAL_POINTS
            )
            pts = np.c_[np.full_like(r, x), r[:, None] * direction[None, 1:]]
            radial.append((r, fields.sample(pts, ("U",))["U"][:, 0]))
    r_half = np.array([half_radius(r, u, uc) for (r, u), uc in zip(radial, axis, strict=True)])

    window = (x_d >= start) & (x_d <= end)
    decay = fit_line(x_d[window], u0 / axis[window])
    spread = fit_line(x_d[window] * d, r_half[window])

    eta_profiles = []
    for (r, u), uc, rh in zip(
        [radial[i] for i in np.flatnonzero(window)], axis[window], r_half[window], strict=True
    ):
        good = np.isfinite(u)
        eta_profiles.append(np.interp(PROFILE_ETA, r[good] / rh, u[good] / uc))
    eta_profiles = np.array(eta_profiles)
    collapse = float(np.sqrt(np.mean((eta_profiles - eta_profiles.mean(axis=0)) ** 2)))
    picks = np.flatnonzero(window)[[0, window.sum() // 2, -1]]
    profiles: dict[str, list[float]] = {"eta": PROFILE_ETA.tolist()}
    for i in picks:
        j = int(i - np.flatnonzero(window)[0])
        profiles[f"x/D={x_d[i]:g}"] = eta_profiles[j].tolist()

    in_window = x_d[window]
    return JetVerification(
        case=str(case_dir),
        time=time_name,
        exit_velocity=u0,
        diameter=d,
        reynolds_number=u0 * d / nu,
        fit_window=(float(start), float(end)),
        decay_constant=1.0 / decay.slope,
        decay_origin=decay.origin,
        decay_rms=decay.rms_residual,
        spreading_rate=spread.slope,
        spreading_origin=spread.origin / d,
        spreading_rms=spread.rms_residual / d,
        local_decay_variation=_local_variation(in_window, (u0 / axis)[window], STATION_SPACING),
        local_spreading_variation=_local_variation(
            in_window * d, r_half[window], STATION_SPACING * d
        ),
        profile_collapse=collapse,
        stations={
            "x/D": x_d.tolist(),
            "Uc": axis.tolist(),
            "U0/Uc": (u0 / axis).tolist(),
            "rHalf/D": (r_half / d).tolist(),
        },
        profiles=profiles,
    )


def write_jet_verification(
    result: JetVerification, directory: str | Path | None = None
) -> list[Path]:
    """Write ``jetVerification.json``, ``stations.csv`` and ``profiles.csv`` (atomically).

    The default directory is ``CASE/postProcessing/jetVerification/<time>/``.
    """
    out = Path(directory) if directory else Path(result.case) / OUTPUT_DIR / result.time
    files = {
        out / "jetVerification.json": json.dumps(result.to_dict(), indent=2, allow_nan=False)
        + "\n",
        out / "stations.csv": csv_text(
            {
                "x/D": result.stations["x/D"],
                "Uc [m/s]": result.stations["Uc"],
                "U0/Uc": result.stations["U0/Uc"],
                "rHalf/D": result.stations["rHalf/D"],
            }
        ),
        out / "profiles.csv": csv_text(
            {f"u/Uc {k}" if k != "eta" else "r/rHalf": v for k, v in result.profiles.items()}
        ),
    }
    for path, text in files.items():
        write_atomically(path, text)
    return list(files)


def summary(result: JetVerification) -> str:
    """Fitted constants beside the literature, for a terminal or a log."""
    cmp = compare_with_literature(result)
    b_lo, b_hi = cmp["experimentalDecayConstantRange"]
    s_lo, s_hi = cmp["experimentalSpreadingRateRange"]
    b_err = cmp["decayConstantErrorVsExperimentMean"]
    s_err = cmp["spreadingRateErrorVsExperimentMean"]
    return "\n".join(
        [
            f"free-jet verification of {result.case} at time {result.time}",
            f"  U0 = {result.exit_velocity:.4g} m/s, D = {result.diameter:g} m, "
            f"Re = {result.reynolds_number:.3g}, fit window {result.fit_window[0]:g}-"
            f"{result.fit_window[1]:g} D",
            f"  decay constant B  = {result.decay_constant:.4g} (x0 = {result.decay_origin:.3g} D;"
            f" experiments {b_lo:g}-{b_hi:g})",
            f"  spreading rate S  = {result.spreading_rate:.4g} (x0' = "
            f"{result.spreading_origin:.3g} D; experiments {s_lo:g}-{s_hi:g}, standard "
            f"k-epsilon {K_EPSILON_SPREADING_BAND[0]:g}-{K_EPSILON_SPREADING_BAND[1]:g})",
            f"  error vs mean of experiments: B {100 * b_err:+.1f} %, S {100 * s_err:+.1f} %",
            f"  self-similarity: local slope variation B {result.local_decay_variation:.3f}, "
            f"S {result.local_spreading_variation:.3f}; profile collapse rms "
            f"{result.profile_collapse:.4f}",
        ]
    )


def main(argv: list[str] | None = None) -> int:
    """Command line; returns the exit status (1 with a one-line message on bad input)."""
    parser = argparse.ArgumentParser(
        prog="python -m postprocessing.jet_verification", description=__doc__
    )
    parser.add_argument("case", type=Path)
    parser.add_argument("--time", help="written time (default: the latest)")
    parser.add_argument("--fit-start", type=float, default=FIT_WINDOW[0], help="x_a [D]")
    parser.add_argument("--fit-end", type=float, default=FIT_WINDOW[1], help="x_b [D]")
    args = parser.parse_args(argv)
    try:
        result = jet_verification(args.case, args.time, (args.fit_start, args.fit_end))
        paths = write_jet_verification(result)
    except (ParameterError, PostprocessingError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    print(summary(result))
    print(f"  written: {', '.join(str(p) for p in paths)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
