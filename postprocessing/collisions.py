"""Collision metrics from the DEM's contact events (kinds 1-3 and 11-13 of docs/formats.md).

A collision is one event: the onset of a new contact, recorded exactly by the DEM (not
sampled from dumps), with its contact point, normal impact speed, peak normal force and
duration. A coat-only encounter (kinds 11-13) is one in which the cohesion model acted
(a bond, or the paste within its film) while the bodies never touched: it exchanges
momentum without being a collision, and is counted apart.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from casesetup.scene import Scene
from numpy.typing import NDArray

from postprocessing.events import FLAG_OPEN_AT_END, EventStream

CONTACT_KINDS = ("particleParticle", "particleNozzleWall", "particleSprayedWall")
COAT_KINDS = ("coatOnlyParticleParticle", "coatOnlyNozzleWall", "coatOnlySprayedWall")

# Peak-force histogram: logarithmic bins, this many per decade.
FORCE_BINS_PER_DECADE = 5


@dataclass(frozen=True)
class ForceStatistics:
    """Distribution of the peak normal force of one kind of collision [N]."""

    count: int
    mean: float | None
    median: float | None
    p95: float | None
    max: float | None


@dataclass(frozen=True)
class CollisionMetrics:
    """Collision counts by kind, overall, near the wall and over time.

    Attributes
    ----------
    counts, near_wall_counts, open_at_end : dict of str to int
        Events of each kind over the whole run; those with the contact point within
        d_w of the sprayed wall (x >= L_w - d_w); contacts still open at the end.
    wall_to_particle_ratio : float or None
        near_wall_counts[particleSprayedWall] / near_wall_counts[particleParticle]
        (None when the denominator is 0).
    time_edges : ndarray
        Bins of onset time [s].
    per_bin, near_wall_per_bin : dict of str to ndarray
        Events of each kind per time bin, overall and near the wall.
    peak_force : dict of str to ForceStatistics
    force_edges : ndarray
        Logarithmic peak-force bins [N].
    force_histogram : dict of str to ndarray
        Events per force bin.
    coat_counts, coat_near_wall_counts : dict of str to int, or None
        Coat-only encounters of each kind (COAT_KINDS), whole run and with the point of
        onset (middle of the gap; on the wall for walls) within d_w of the wall; None when
        the stream does not declare these kinds (a DEM before they were recorded).
    """

    counts: dict[str, int]
    near_wall_counts: dict[str, int]
    open_at_end: dict[str, int]
    wall_to_particle_ratio: float | None
    time_edges: NDArray[np.float64]
    per_bin: dict[str, NDArray[np.int64]]
    near_wall_per_bin: dict[str, NDArray[np.int64]]
    peak_force: dict[str, ForceStatistics]
    force_edges: NDArray[np.float64]
    force_histogram: dict[str, NDArray[np.int64]]
    coat_counts: dict[str, int] | None = None
    coat_near_wall_counts: dict[str, int] | None = None


def collision_metrics(
    events: EventStream,
    scene: Scene,
    near_wall_distance: float,
    time_edges: NDArray[np.float64],
) -> CollisionMetrics:
    """Count collisions by kind, near the wall and over time; peak-force distributions.

    Kinds: particle-particle (1), particle-nozzle wall (2), particle-sprayed wall (3);
    apart, the coat-only encounters (11-13: the cohesion acted, the bodies did not touch).
    An event is near the wall when its contact point at onset has x >= L_w - d_w
    (d_w = 0.1 m by default: seed 001 Fig. 14). The wall-to-particle ratio is the number
    of particle-sprayed-wall events near the wall divided by the number of
    particle-particle events near the wall, over the whole run 0 <= t <= T (seed 001
    reports 19.51 over 0-0.9 s). Events are binned by onset time. The peak force of an
    event is the largest normal contact force over its contact (``value2``); for contacts
    still open at the run's end it is the peak so far.

    Parameters
    ----------
    events : EventStream
    scene : casesetup.scene.Scene
        The sprayed wall x = L_w and the near-wall rule (`Scene.near_wall`).
    near_wall_distance : float
        d_w [m].
    time_edges : ndarray
        Edges of the onset-time bins [s].

    Returns
    -------
    CollisionMetrics
    """
    counts, near, open_end, per_bin, near_bin, forces = {}, {}, {}, {}, {}, {}
    peaks = {}
    for kind in CONTACT_KINDS:
        rec = events.of_kind(kind)
        close = scene.near_wall(rec["x"], near_wall_distance)
        counts[kind] = int(rec.size)
        near[kind] = int(close.sum())
        open_end[kind] = int(np.count_nonzero(rec["flags"] & FLAG_OPEN_AT_END))
        per_bin[kind] = np.histogram(rec["time"], bins=time_edges)[0]
        near_bin[kind] = np.histogram(rec["time"][close], bins=time_edges)[0]
        peaks[kind] = np.asarray(rec["value2"], dtype=np.float64)
        forces[kind] = _statistics(peaks[kind])
    denominator = near["particleParticle"]
    ratio = near["particleSprayedWall"] / denominator if denominator else None
    force_edges = _force_edges(np.concatenate(list(peaks.values())))
    histogram = {kind: np.histogram(f, bins=force_edges)[0] for kind, f in peaks.items()}
    coat, coat_near = None, None
    if all(events.declares(kind) for kind in COAT_KINDS):
        coat, coat_near = {}, {}
        for kind in COAT_KINDS:
            rec = events.of_kind(kind)
            coat[kind] = int(rec.size)
            coat_near[kind] = int(np.count_nonzero(scene.near_wall(rec["x"], near_wall_distance)))
    return CollisionMetrics(
        counts=counts,
        near_wall_counts=near,
        open_at_end=open_end,
        wall_to_particle_ratio=ratio,
        time_edges=time_edges,
        per_bin=per_bin,
        near_wall_per_bin=near_bin,
        peak_force=forces,
        force_edges=force_edges,
        force_histogram=histogram,
        coat_counts=coat,
        coat_near_wall_counts=coat_near,
    )


def _statistics(force: NDArray[np.float64]) -> ForceStatistics:
    if force.size == 0:
        return ForceStatistics(count=0, mean=None, median=None, p95=None, max=None)
    return ForceStatistics(
        count=int(force.size),
        mean=float(force.mean()),
        median=float(np.median(force)),
        p95=float(np.quantile(force, 0.95)),
        max=float(force.max()),
    )


def _force_edges(force: NDArray[np.float64]) -> NDArray[np.float64]:
    positive = force[force > 0]
    if positive.size == 0:
        return np.array([0.0, 1.0])
    low = int(np.floor(np.log10(positive.min())))
    high = int(np.ceil(np.log10(positive.max())))
    high = max(high, low + 1)
    n = round((high - low) * FORCE_BINS_PER_DECADE)
    return np.logspace(low, high, n + 1)
