"""Particle metrics from the snapshots: speeds by size class, steady jet, spread, deflection.

Coordinates follow SPEC section 1: the nozzle axis is the x axis, the exit plane x = 0,
the sprayed wall the plane x = L_w, gravity along -y. The jet's own metrics (diffusion
angles, speed profile, centroid, steady jet) look at a *population* of particles: the
particles on their first flight (`FirstFlight`, from the DEM's exact arrival events), or,
for a run without an event stream, the free jet moving towards the wall (`FreeJet`),
which cannot tell a rebounding particle turned back by the air from the jet.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from casesetup.scene import Scene
from numpy.typing import NDArray

from postprocessing.events import EventStream
from postprocessing.sizes import classify, in_group
from postprocessing.snapshots import ParticleSnapshot

# Share of velocity directions inside the diffusion cone (SPEC section 6).
DIRECTION_FRACTION = 0.95

# Event kinds that end a particle's first flight, in order of preference
# (docs/formats.md): 7 = first contact with the sprayed wall or a deposited particle;
# 6 = first contact with the sprayed wall (streams without kind 7).
ARRIVAL_KINDS = ("arrived", "firstSprayedWallContact")


class JetPopulation(Protocol):
    """Which particles of a snapshot are the jet (`FirstFlight` or `FreeJet`)."""

    scene: Scene
    near_wall_distance: float

    @property
    def end(self) -> float: ...

    @property
    def name(self) -> str: ...

    def mask(self, snapshot: ParticleSnapshot) -> NDArray[np.bool_]: ...

    def incoming(self, snapshot: ParticleSnapshot) -> NDArray[np.bool_]: ...


@dataclass(frozen=True)
class _BeforeTheWall:
    """A population that ends where the near-wall zone begins (`FreeJet`, `FirstFlight`).

    Attributes
    ----------
    scene : casesetup.scene.Scene
        The sprayed wall x = L_w and the near-wall rule.
    near_wall_distance : float
        d_w [m].
    """

    scene: Scene
    near_wall_distance: float

    @property
    def end(self) -> float:
        """x where the population's zone ends, L_w - d_w [m] (`Scene.near_wall_start`)."""
        return self.scene.near_wall_start(self.near_wall_distance)

    def between_exit_and_zone(self, snapshot: ParticleSnapshot) -> NDArray[np.bool_]:
        """Particles with 0 < x < L_w - d_w."""
        x = snapshot.position[:, 0]
        return (x > self.scene.exit_x) & (x < self.end)


@dataclass(frozen=True)
class FreeJet(_BeforeTheWall):
    """The free jet: particles with 0 < x < L_w - d_w moving towards the wall (v_x > 0).

    ``d_w`` is the near-wall distance (0.1 m by default, the zone of seed 001 Figs. 11
    and 14). Particles inside the nozzle (x <= 0), in the near-wall zone, and particles
    flying back from the wall (v_x <= 0) are not part of it. A rebounding particle that
    the air has turned back towards the wall (v_x > 0 again) *is* part of it: this is the
    population of runs without an event stream only; `FirstFlight` is the jet. The
    attributes are those of the base: ``scene`` and ``near_wall_distance`` (d_w [m]).
    """

    @property
    def name(self) -> str:
        """The population's name in ``metrics.json``."""
        return "freeJet"

    def mask(self, snapshot: ParticleSnapshot) -> NDArray[np.bool_]:
        """Which particles of ``snapshot`` are in the free jet."""
        return self.between_exit_and_zone(snapshot) & (snapshot.velocity[:, 0] > 0.0)

    def incoming(self, snapshot: ParticleSnapshot) -> NDArray[np.bool_]:
        """Particles anywhere (nozzle included) moving towards the wall, v_x > 0."""
        return snapshot.velocity[:, 0] > 0.0


@dataclass(frozen=True)
class FirstFlight(_BeforeTheWall):
    """Particles on their first flight: not yet arrived at the wall or the deposit.

    Particle i (LIGGGHTS tag) arrives at t_a(i), the time of its first event of the
    first kind the stream declares of: ``arrived`` (kind 7: first contact with the
    sprayed wall or with a deposited particle) and ``firstSprayedWallContact`` (kind 6,
    for streams without kind 7). The DEM records these at the exact step, not from
    snapshots. At snapshot time t, particle i is

    - *incoming* when it has not arrived by t: no arrival event, or t_a(i) > t (it may
      be in the nozzle or anywhere before the wall, whatever its direction);
    - *on its first flight in the jet* (`mask`) when it is incoming and
      0 < x < L_w - d_w: between the nozzle exit and the near-wall zone of depth d_w
      (0.1 m by default), where the wall's stagnation flow turns particles sideways
      before they touch it.

    A rebounding particle, even one the air has turned back towards the wall, has
    arrived and is never part of the first flight (SPEC section 6). A first-flight
    particle knocked backwards (v_x <= 0) by a collision is still part of it.

    Attributes
    ----------
    scene, near_wall_distance
        As for `FreeJet`.
    arrival_ids : ndarray
        Tags of the particles that arrived, sorted.
    arrival_times : ndarray
        Their arrival times t_a [s], in the same order.
    source : str
        The event kind used (``arrived`` or ``firstSprayedWallContact``).
    """

    arrival_ids: NDArray[np.int64]
    arrival_times: NDArray[np.float64]
    source: str

    @property
    def name(self) -> str:
        """The population's name in ``metrics.json``."""
        return "firstFlight"

    def arrived(self, snapshot: ParticleSnapshot) -> NDArray[np.bool_]:
        """Which particles of ``snapshot`` have arrived by its time (t_a <= t)."""
        ids = snapshot.ids.astype(np.int64)
        if self.arrival_ids.size == 0 or ids.size == 0:
            return np.zeros(ids.size, dtype=bool)
        pos = np.clip(np.searchsorted(self.arrival_ids, ids), 0, self.arrival_ids.size - 1)
        known = self.arrival_ids[pos] == ids
        return known & (self.arrival_times[pos] <= snapshot.time)

    def incoming(self, snapshot: ParticleSnapshot) -> NDArray[np.bool_]:
        """Particles that have not arrived by the snapshot's time (anywhere)."""
        return ~self.arrived(snapshot)

    def mask(self, snapshot: ParticleSnapshot) -> NDArray[np.bool_]:
        """Particles on their first flight between the exit and the near-wall zone."""
        return self.incoming(snapshot) & self.between_exit_and_zone(snapshot)


def first_flight(
    events: EventStream, scene: Scene, near_wall_distance: float
) -> FirstFlight | None:
    """The `FirstFlight` of a run from its event stream; None if no arrival kind is declared.

    Parameters
    ----------
    events : EventStream
    scene : casesetup.scene.Scene
        The sprayed wall x = L_w.
    near_wall_distance : float
        d_w [m].

    Returns
    -------
    FirstFlight or None
    """
    kind = next((k for k in ARRIVAL_KINDS if events.declares(k)), None)
    if kind is None:
        return None
    records = events.of_kind(kind)
    ids = records["idI"].astype(np.int64)
    times = records["time"].astype(np.float64)
    order = np.lexsort((times, ids))  # by id, then time: the first of each id is its arrival
    ids, times = ids[order], times[order]
    first = np.ones(ids.size, dtype=bool)
    first[1:] = ids[1:] != ids[:-1]
    return FirstFlight(
        scene=scene,
        near_wall_distance=near_wall_distance,
        arrival_ids=ids[first],
        arrival_times=times[first],
        source=kind,
    )


@dataclass(frozen=True)
class SpeedHistory:
    """Mean and peak speed of each size class at each snapshot time.

    Arrays are (n_classes, n_times); NaN where a class has no particle.
    """

    times: NDArray[np.float64]
    mean: NDArray[np.float64]
    peak: NDArray[np.float64]
    count: NDArray[np.int64]


def speed_history(snapshots: Sequence[ParticleSnapshot], classes: Sequence[float]) -> SpeedHistory:
    """Mean and peak particle speed per size class versus time.

    For size class k and snapshot time t: mean_k(t) = (1/N_k) sum |v_i| and
    peak_k(t) = max |v_i| over the N_k particles of class k in the domain at t, wherever
    they are (nozzle, free jet, at the wall or rebounding), as in seed 001 Fig. 9.

    Parameters
    ----------
    snapshots : sequence of ParticleSnapshot
    classes : sequence of float
        Class diameters [m].

    Returns
    -------
    SpeedHistory
    """
    shape = (len(classes), len(snapshots))
    mean = np.full(shape, np.nan)
    peak = np.full(shape, np.nan)
    count = np.zeros(shape, dtype=np.int64)
    for j, snap in enumerate(snapshots):
        cls = classify(snap.diameter, classes)
        speed = snap.speed
        for k in range(len(classes)):
            sel = speed[cls == k]
            count[k, j] = sel.size
            if sel.size:
                mean[k, j] = sel.mean()
                peak[k, j] = sel.max()
    times = np.array([s.time for s in snapshots], dtype=np.float64)
    return SpeedHistory(times=times, mean=mean, peak=peak, count=count)


@dataclass(frozen=True)
class SpeedProfile:
    """Mean and peak speed of each size class in bins of x; arrays (n_classes, n_bins)."""

    edges: NDArray[np.float64]
    mean: NDArray[np.float64]
    peak: NDArray[np.float64]
    count: NDArray[np.int64]

    @property
    def centres(self) -> NDArray[np.float64]:
        """Bin centres [m]."""
        return 0.5 * (self.edges[1:] + self.edges[:-1])


def speed_profile(
    snapshots: Sequence[ParticleSnapshot],
    classes: Sequence[float],
    population: JetPopulation,
    bin_width: float,
) -> SpeedProfile:
    """Mean and peak particle speed per size class versus distance x along the jet.

    The incoming particles of ``population`` (`FirstFlight.incoming`: not yet arrived at
    the wall or the deposit, wherever they are; or, without events, `FreeJet.incoming`:
    v_x > 0) are pooled over ``snapshots`` and binned in x, in bins of width w from
    floor(x_min / w) w (inside the nozzle) to the wall x = L_w. In bin b,
    mean_k = (1/N_kb) sum |v_i| and peak_k = max |v_i| over the N_kb particles of class k
    (NaN where N_kb = 0): the incoming jet's profile (seed 001 Fig. 10). The largest bin
    mean of class k is the class's headline speed, the peak of the mean speed (the
    paper's "peak velocity"); the peak_k are extremes of single particles.

    Parameters
    ----------
    snapshots : sequence of ParticleSnapshot
        The snapshots pooled (the report uses those of its analysis window).
    classes : sequence of float
        Class diameters [m].
    population : FirstFlight or FreeJet
        Which particles count; its ``scene.wall_distance`` is L_w [m].
    bin_width : float
        w [m].

    Returns
    -------
    SpeedProfile
    """
    x, speed, cls = [], [], []
    for snap in snapshots:
        moving = population.incoming(snap)
        x.append(snap.position[moving, 0])
        speed.append(snap.speed[moving])
        cls.append(classify(snap.diameter[moving], classes))
    x_all = np.concatenate(x) if x else np.empty(0)
    speed_all = np.concatenate(speed) if speed else np.empty(0)
    cls_all = np.concatenate(cls) if cls else np.empty(0, dtype=np.int64)
    wall_distance = population.scene.wall_distance
    inside = x_all < wall_distance
    x_all, speed_all, cls_all = x_all[inside], speed_all[inside], cls_all[inside]
    start = np.floor(min(x_all.min(initial=0.0), 0.0) / bin_width) * bin_width
    n_bins = max(1, int(np.ceil((wall_distance - start) / bin_width - 1e-9)))
    edges = start + bin_width * np.arange(n_bins + 1)
    shape = (len(classes), n_bins)
    mean = np.full(shape, np.nan)
    peak = np.full(shape, np.nan)
    count = np.zeros(shape, dtype=np.int64)
    bins = np.clip(np.searchsorted(edges, x_all, side="right") - 1, 0, n_bins - 1)
    for k in range(len(classes)):
        for b in range(n_bins):
            sel = speed_all[(cls_all == k) & (bins == b)]
            count[k, b] = sel.size
            if sel.size:
                mean[k, b] = sel.mean()
                peak[k, b] = sel.max()
    return SpeedProfile(edges=edges, mean=mean, peak=peak, count=count)


@dataclass(frozen=True)
class SteadyJet:
    """When the jet became steady, and the signals it was judged on.

    Attributes
    ----------
    time : float or None
        t_s [s]; None when the run never became steady by the criterion.
    times, count, mean_speed : ndarray
        The snapshot times, the number of jet particles N(t) and their mean speed U(t)
        (NaN when N = 0).
    """

    time: float | None
    times: NDArray[np.float64]
    count: NDArray[np.int64]
    mean_speed: NDArray[np.float64]


# Criterion of `time_to_steady_jet`.
STEADY_BAND = 0.10
STEADY_TREND = 0.05
STEADY_MIN_SNAPSHOTS = 3


def time_to_steady_jet(
    snapshots: Sequence[ParticleSnapshot], population: JetPopulation
) -> SteadyJet:
    """Time from which the jet holds a steady number of particles at a steady speed.

    Two signals are taken at each snapshot time t: N(t), the number of particles of the
    jet population (`FirstFlight.mask`: on their first flight between the exit and the
    near-wall zone; without events `FreeJet.mask`), and U(t), their mean speed. The jet
    is steady from t_s, the earliest snapshot time such that, over the tail of snapshots
    with t >= t_s (at least 3 of them), for both signals f with tail mean f_m:

    - every value is within 10 % of f_m: max |f - f_m| <= 0.10 f_m, and
    - the least-squares trend over the tail changes f by at most 5 % of f_m:
      |slope| (t_end - t_s) <= 0.05 f_m.

    A jet still filling (N growing) or still accelerating fails the second test even
    when its last values are close. When no tail passes, t_s is None ("not steady").
    Snapshot spacing bounds the resolution of t_s.

    Parameters
    ----------
    snapshots : sequence of ParticleSnapshot
    population : FirstFlight or FreeJet

    Returns
    -------
    SteadyJet
    """
    times = np.array([s.time for s in snapshots], dtype=np.float64)
    count = np.zeros(len(snapshots), dtype=np.int64)
    mean_speed = np.full(len(snapshots), np.nan)
    for j, snap in enumerate(snapshots):
        mask = population.mask(snap)
        count[j] = int(mask.sum())
        if count[j]:
            mean_speed[j] = snap.speed[mask].mean()
    steady = None
    for start in range(len(snapshots) - STEADY_MIN_SNAPSHOTS + 1):
        tail = slice(start, None)
        if _steady(times[tail], count[tail].astype(np.float64)) and _steady(
            times[tail], mean_speed[tail]
        ):
            steady = float(times[start])
            break
    return SteadyJet(time=steady, times=times, count=count, mean_speed=mean_speed)


def _steady(t: NDArray[np.float64], f: NDArray[np.float64]) -> bool:
    if not np.all(np.isfinite(f)) or f.mean() <= 0.0:
        return False
    level = f.mean()
    if np.max(np.abs(f - level)) > STEADY_BAND * level:
        return False
    slope = np.polyfit(t - t[0], f, 1)[0]
    return abs(slope) * (t[-1] - t[0]) <= STEADY_TREND * level


@dataclass(frozen=True)
class DiffusionAngle:
    """The diffusion cone of one group of size classes, in 3-D and projected on XY.

    Attributes
    ----------
    half_angle, full_angle : float or None
        3-D: the 95 % half-angle and twice it [rad]; None without particles.
    half_angle_xy, full_angle_xy : float or None
        The same of the directions projected on the XY plane [rad].
    count : int
        Velocity directions the 3-D angle was taken from.
    count_xy : int
        Those with a projection on XY (v_x, v_y) != 0.
    backward : int
        Directions with v_x <= 0 (first-flight particles knocked back by collisions).
    angles, angles_xy : ndarray
        theta_i and psi_i [rad].
    population : str
        ``firstFlight`` or ``freeJet`` (`FirstFlight` or `FreeJet`).
    """

    half_angle: float | None
    full_angle: float | None
    half_angle_xy: float | None
    full_angle_xy: float | None
    count: int
    count_xy: int
    backward: int
    angles: NDArray[np.float64]
    angles_xy: NDArray[np.float64]
    population: str


def _cone_half_angle(theta: NDArray[np.float64]) -> float | None:
    if theta.size == 0:
        return None
    return float(np.quantile(theta, DIRECTION_FRACTION, method="inverted_cdf"))


def diffusion_angle(
    snapshots: Sequence[ParticleSnapshot],
    group: Sequence[float],
    population: JetPopulation,
) -> DiffusionAngle:
    """Half-angle of the cone about the jet axis holding 95 % of the velocity directions.

    The directions are those of the particles of the group's size classes (small: 4 and
    6 mm, large: 10 and 12 mm) on their first flight (`FirstFlight.mask`: between the
    exit and the near-wall zone, not yet arrived at the wall or the deposit; without an
    event stream `FreeJet.mask`, labelled so), pooled over ``snapshots`` (the report's
    analysis window). For particle i with velocity v:

    - 3-D: theta_i = arccos(v_x / |v|), the angle between v and the nozzle axis +x,
      in [0, pi];
    - XY projection (the paper's side views): psi_i = atan2(|v_y|, v_x), the angle
      between (v_x, v_y) and +x, in [0, pi]; a particle with v_x = v_y = 0 has no
      projected direction and is left out of it.

    The half-angle is the smallest angle a such that at least 95 % of the angles are
    <= a (the inverted-CDF 0.95 quantile); the full angle is 2 a. The axis is the fixed
    nozzle axis, so gravity's turning of the jet adds to the angle (about atan(g t / v):
    3 deg for 0.1 s of flight at 20 m/s), in the XY projection entirely. Seed 001 does
    not say whether its 12 and 7 deg are half or full angles, or 3-D or projected: all
    four are reported.

    Parameters
    ----------
    snapshots : sequence of ParticleSnapshot
    group : sequence of float
        Class diameters of the group [m].
    population : FirstFlight or FreeJet

    Returns
    -------
    DiffusionAngle
    """
    angles, angles_xy, backward = [], [], 0
    for snap in snapshots:
        sel = population.mask(snap) & in_group(snap.diameter, group)
        v = snap.velocity[sel].astype(np.float64)
        speed = np.linalg.norm(v, axis=1)
        moving = speed > 0.0
        angles.append(np.arccos(np.clip(v[moving, 0] / speed[moving], -1.0, 1.0)))
        planar = np.hypot(v[:, 0], v[:, 1]) > 0.0
        angles_xy.append(np.arctan2(np.abs(v[planar, 1]), v[planar, 0]))
        backward += int(np.count_nonzero(v[:, 0] <= 0.0))
    theta = np.concatenate(angles) if angles else np.empty(0)
    psi = np.concatenate(angles_xy) if angles_xy else np.empty(0)
    half, half_xy = _cone_half_angle(theta), _cone_half_angle(psi)
    return DiffusionAngle(
        half_angle=half,
        full_angle=None if half is None else 2.0 * half,
        half_angle_xy=half_xy,
        full_angle_xy=None if half_xy is None else 2.0 * half_xy,
        count=int(theta.size),
        count_xy=int(psi.size),
        backward=backward,
        angles=theta,
        angles_xy=psi,
        population=population.name,
    )


@dataclass(frozen=True)
class CentroidLine:
    """The jet's centroid line and its deflection at the wall.

    Attributes
    ----------
    edges : ndarray
        x bin edges [m].
    y, z : ndarray
        Mean y and z of the jet particles in each bin [m] (NaN where empty).
    count : ndarray
        Particles per bin.
    fit : ndarray or None
        Coefficients (c2, c1, c0) of y_c(x) = c2 x^2 + c1 x + c0.
    deflection : float or None
        -y_c(L_w) from the fit [m] (positive when the jet drops).
    """

    edges: NDArray[np.float64]
    y: NDArray[np.float64]
    z: NDArray[np.float64]
    count: NDArray[np.int64]
    fit: NDArray[np.float64] | None
    deflection: float | None

    @property
    def centres(self) -> NDArray[np.float64]:
        """Bin centres [m]."""
        return 0.5 * (self.edges[1:] + self.edges[:-1])


def jet_centroid(
    snapshots: Sequence[ParticleSnapshot], population: JetPopulation, bin_width: float
) -> CentroidLine:
    """Centroid line of the jet and its deflection in -y at the wall.

    Jet particles of all sizes (`FirstFlight.mask`, without events `FreeJet.mask`) are
    pooled over ``snapshots`` and binned in x (width w from x = 0 to L_w - d_w). The
    centroid of bin b is the mean (y, z) of its particles. A parabola
    y_c(x) = c2 x^2 + c1 x + c0 (the shape of a ballistic drop) is fitted to the bin
    centroids by least squares weighted by the particles per bin, and the deflection is
    -y_c(L_w): the drop of the jet's centre line, extrapolated over the last d_w to the
    wall, below the nozzle axis (y = 0). Needs 3 non-empty bins.

    Parameters
    ----------
    snapshots : sequence of ParticleSnapshot
    population : FirstFlight or FreeJet
    bin_width : float
        w [m].

    Returns
    -------
    CentroidLine
    """
    n_bins = max(1, int(np.ceil(population.end / bin_width - 1e-9)))
    edges = np.linspace(0.0, n_bins * bin_width, n_bins + 1)
    sums = np.zeros((3, n_bins))
    for snap in snapshots:
        sel = population.mask(snap)
        pos = snap.position[sel]
        b = np.clip(np.searchsorted(edges, pos[:, 0], side="right") - 1, 0, n_bins - 1)
        sums[0] += np.bincount(b, minlength=n_bins)
        sums[1] += np.bincount(b, weights=pos[:, 1], minlength=n_bins)
        sums[2] += np.bincount(b, weights=pos[:, 2], minlength=n_bins)
    count = sums[0].astype(np.int64)
    with np.errstate(invalid="ignore", divide="ignore"):
        y = np.where(count > 0, sums[1] / sums[0], np.nan)
        z = np.where(count > 0, sums[2] / sums[0], np.nan)
    centres = 0.5 * (edges[1:] + edges[:-1])
    filled = count > 0
    fit = None
    deflection = None
    if filled.sum() >= 3:
        fit = np.polyfit(centres[filled], y[filled], 2, w=np.sqrt(count[filled]))
        deflection = float(-np.polyval(fit, population.scene.wall_distance))
    return CentroidLine(edges=edges, y=y, z=z, count=count, fit=fit, deflection=deflection)
