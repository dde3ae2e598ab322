"""Rebound: arrived and rebounded mass, and the speed of rebounding particles.

SPEC section 6: a particle that has touched the sprayed wall or the deposit (it has
*arrived*) and then leaves the zone within the bonding zone of the wall, or leaves the
domain, unbonded, has *rebounded*. The DEM decides both and writes them as events
(kinds 7 ``arrived`` and 8 ``rebounded``, 10 ``reboundPlaneCrossing`` at the rebound
planes its header declares); this module reads them and decides nothing of its own.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from postprocessing.events import EventStream
from postprocessing.sizes import classify, particle_mass


@dataclass(frozen=True)
class Crossings:
    """Particles seen moving away from the wall at a distance from it.

    Attributes
    ----------
    distance : float
        Distance of the plane from the wall [m].
    ids, time, speed, diameter : ndarray
        One entry per particle: its first crossing.
    """

    distance: float
    ids: NDArray[np.int64]
    time: NDArray[np.float64]
    speed: NDArray[np.float64]
    diameter: NDArray[np.float64]


@dataclass(frozen=True)
class ArrivalsRebounds:
    """Who arrived and who rebounded, when, and how big they were; one entry per particle.

    Attributes
    ----------
    arrived_id, arrived_time, arrived_diameter : ndarray
    arrived_y : ndarray
        y of the first contact point [m] (where the jet hits).
    rebounded_id, rebounded_time, rebounded_diameter : ndarray
    crossings : tuple of Crossings
        Rebound speeds at the stream's rebound planes (`EventStream.rebound_planes`).
    """

    arrived_id: NDArray[np.int64]
    arrived_time: NDArray[np.float64]
    arrived_diameter: NDArray[np.float64]
    arrived_y: NDArray[np.float64]
    rebounded_id: NDArray[np.int64]
    rebounded_time: NDArray[np.float64]
    rebounded_diameter: NDArray[np.float64]
    crossings: tuple[Crossings, ...]


def _first_per_particle(records: np.ndarray) -> np.ndarray:
    # Records are time-sorted, so the first occurrence of an id is its earliest event.
    _, first = np.unique(records["idI"], return_index=True)
    return records[np.sort(first)]


def from_events(events: EventStream) -> ArrivalsRebounds:
    """Arrivals and rebounds as the DEM recorded them (kinds 7, 8 and 10).

    Each particle counts once: its first ``arrived`` and first ``rebounded`` event. The
    rebound speed at a plane d from the wall (d one of the stream's ``rebound_planes``)
    is |v| of the particle's first ``reboundPlaneCrossing`` event with ``value1`` = d
    (within 1 mm).
    """
    arrived = _first_per_particle(events.of_kind("arrived"))
    rebounded = _first_per_particle(events.of_kind("rebounded"))
    crossing_events = events.of_kind("reboundPlaneCrossing")
    crossings = []
    for d in events.rebound_planes:
        rec = _first_per_particle(crossing_events[np.abs(crossing_events["value1"] - d) < 1e-3])
        speed = np.sqrt(
            rec["vx"].astype(np.float64) ** 2
            + rec["vy"].astype(np.float64) ** 2
            + rec["vz"].astype(np.float64) ** 2
        )
        crossings.append(
            Crossings(
                distance=d,
                ids=rec["idI"].astype(np.int64),
                time=rec["time"].astype(np.float64),
                speed=speed,
                diameter=rec["diameterI"].astype(np.float64),
            )
        )
    return ArrivalsRebounds(
        arrived_id=arrived["idI"].astype(np.int64),
        arrived_time=arrived["time"].astype(np.float64),
        arrived_diameter=arrived["diameterI"].astype(np.float64),
        arrived_y=arrived["y"].astype(np.float64),
        rebounded_id=rebounded["idI"].astype(np.int64),
        rebounded_time=rebounded["time"].astype(np.float64),
        rebounded_diameter=rebounded["diameterI"].astype(np.float64),
        crossings=tuple(crossings),
    )


@dataclass(frozen=True)
class ReboundMetrics:
    """Rebound ratio by mass, total, by size class and over time.

    Attributes
    ----------
    arrived_mass, rebounded_mass : float
        [kg].
    ratio : float or None
        rebounded_mass / arrived_mass (None when nothing arrived).
    class_arrived_mass, class_rebounded_mass : ndarray
        Per size class [kg].
    class_ratio : list of float or None
    time_edges : ndarray
        [s].
    cumulative_ratio : ndarray
        R(t) at the right edge of each time bin (NaN before anything arrived).
    """

    arrived_mass: float
    rebounded_mass: float
    ratio: float | None
    class_arrived_mass: NDArray[np.float64]
    class_rebounded_mass: NDArray[np.float64]
    class_ratio: list[float | None]
    time_edges: NDArray[np.float64]
    cumulative_ratio: NDArray[np.float64]


def rebound_metrics(
    record: ArrivalsRebounds,
    classes: Sequence[float],
    density: float,
    time_edges: NDArray[np.float64],
) -> ReboundMetrics:
    """Rebound ratio R = rebounded mass / arrived mass, total, by size class and over time.

    Mass of a particle m = density * pi d^3 / 6 with its physical diameter. The total R
    sums over every particle that arrived during the run; R_k over those of size class k;
    R(t) = M_rebounded(<= t) / M_arrived(<= t), cumulative, at each time-bin edge.
    Particles that arrived shortly before the run ended have had little time to
    rebound, so R near the end of a short run is biased low.

    Parameters
    ----------
    record : ArrivalsRebounds
    classes : sequence of float
        Class diameters [m].
    density : float
        Particle density [kg/m3].
    time_edges : ndarray
        [s].

    Returns
    -------
    ReboundMetrics
    """
    m_arr = particle_mass(record.arrived_diameter, density)
    m_reb = particle_mass(record.rebounded_diameter, density)
    arrived_mass = float(m_arr.sum())
    rebounded_mass = float(m_reb.sum())
    cls_arr = classify(record.arrived_diameter, classes)
    cls_reb = classify(record.rebounded_diameter, classes)
    class_arr = np.array([m_arr[cls_arr == k].sum() for k in range(len(classes))])
    class_reb = np.array([m_reb[cls_reb == k].sum() for k in range(len(classes))])
    cum_arr = np.array([m_arr[record.arrived_time <= t].sum() for t in time_edges[1:]])
    cum_reb = np.array([m_reb[record.rebounded_time <= t].sum() for t in time_edges[1:]])
    with np.errstate(invalid="ignore", divide="ignore"):
        cumulative = np.where(cum_arr > 0, cum_reb / cum_arr, np.nan)
    return ReboundMetrics(
        arrived_mass=arrived_mass,
        rebounded_mass=rebounded_mass,
        ratio=rebounded_mass / arrived_mass if arrived_mass > 0 else None,
        class_arrived_mass=class_arr,
        class_rebounded_mass=class_reb,
        class_ratio=[
            float(r / a) if a > 0 else None for r, a in zip(class_reb, class_arr, strict=True)
        ],
        time_edges=time_edges,
        cumulative_ratio=cumulative,
    )


@dataclass(frozen=True)
class FirstImpacts:
    """Each particle's first contact with the sprayed wall, and whether it rebounded.

    Attributes
    ----------
    ids, time, diameter : ndarray
        One entry per particle that touched the sprayed wall.
    normal_speed : ndarray
        Normal approach speed at the onset of the contact [m/s] (``value1`` of its first
        kind 3 event: with the paste, after the film's approach, before the contact).
    rebounded : ndarray of bool
        The particle has a ``rebounded`` event (kind 8) after that impact.
    """

    ids: NDArray[np.int64]
    time: NDArray[np.float64]
    diameter: NDArray[np.float64]
    normal_speed: NDArray[np.float64]
    rebounded: NDArray[np.bool_]


def first_wall_impacts(events: EventStream) -> FirstImpacts:
    """First sprayed-wall impact of every particle (kind 3), marked rebounded or stuck.

    A particle's first impact is its earliest ``particleSprayedWall`` event; it counts as
    rebounded when the particle has a ``rebounded`` event (kind 8, SPEC section 6) later
    than that impact, otherwise as stuck (it may still be in the deposit, or have been
    knocked off after the run's end). A particle that stuck at its first impact and was
    knocked off later by another counts as rebounded.
    """
    first = _first_per_particle(events.of_kind("particleSprayedWall"))
    rebounds = _first_per_particle(events.of_kind("rebounded"))
    rebound_time = dict(zip(rebounds["idI"].tolist(), rebounds["time"].tolist(), strict=True))
    ids = first["idI"].astype(np.int64)
    time = first["time"].astype(np.float64)
    rebounded = np.array(
        [rebound_time.get(int(i), -np.inf) >= t for i, t in zip(ids, time, strict=True)],
        dtype=bool,
    )
    return FirstImpacts(
        ids=ids,
        time=time,
        diameter=first["diameterI"].astype(np.float64),
        normal_speed=first["value1"].astype(np.float64),
        rebounded=rebounded,
    )
