"""What became of every particle shot: arrival, deposit, rebound (docs/seed000.md 5).

SPEC section 6's rebound, for a target made of particles, measured on the output steps
(the level's ``outputInterval``) of the arrival zone Z: the box x >= L - d_z over the
target square (L the target surface, d_z = ``report/arrivalZone``):

- **deposit** at a step: the concrete particles joined to a target-wall ball through a
  chain of intact contact bonds (:func:`deposit_ids`);
- **arrived**: the particle is in Z at an output step (first such step: its arrival);
- **rebounded**: it arrived, was never in the deposit, and at a later output step it is
  not in Z (it has left the zone, through any face, or the domain); counted once, at the
  first such step, whatever it does later;
- **fell**: it was in the deposit, and at a later output step it is not in Z (knocked
  off, or a falling block; :mod:`.deposit` finds the groups); one that comes back into
  the deposit counts as deposited at the end;
- **undecided** at a step: arrived, neither rebounded nor fallen, and not in the deposit
  (still moving in Z, or resting there unbonded).

Rebound ratio R(t) = rebounded mass / arrived mass up to t, total and per kind (mortar,
aggregate); at the end of the run, the rebound ratio, with its standard error
sqrt(sum m_i^2 R (1 - R)) / sum m_i (particles taken as independent trials: the
statistical part of the difference between two runs). The rebound ratio *by arrival time*
of a bin is the fraction of the mass arriving in it that had rebounded by the end (the
seed's "aggregate rebounds more at the start of shooting").
A particle that enters and leaves Z between two output steps is missed; at <= 2 ms and
<= 30 m/s it moves <= 60 mm per interval, less than the zone's depth, and it stops at
the wall before it can leave.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from postprocessing.shooting.outputs import AGGREGATE, MORTAR, Frame, ShootingOutputs

KIND_TYPES = {"mortar": MORTAR, "aggregate": AGGREGATE}
NEVER = -1


def clusters(bonds: NDArray[np.int64], n_ids: int) -> NDArray[np.int64]:
    """Component label of every id 0 .. n_ids - 1 of the graph of bonded pairs."""
    if len(bonds) == 0:
        return np.arange(n_ids)
    graph = coo_matrix((np.ones(len(bonds)), (bonds[:, 0], bonds[:, 1])), shape=(n_ids, n_ids))
    return connected_components(graph, directed=False)[1]


def deposit_ids(frame: Frame, target_balls: int) -> NDArray[np.int64]:
    """Concrete ids of the deposit: joined to a wall ball (id <= target_balls) through
    intact bonds."""
    if len(frame.bonds) == 0:
        return np.empty(0, dtype=np.int64)
    n = int(frame.bonds.max()) + 1
    label = clusters(frame.bonds, n)
    ids = np.unique(frame.bonds)
    wall_labels = np.unique(label[ids[ids <= target_balls]])
    on_wall = np.isin(label[ids], wall_labels)
    return ids[on_wall & (ids > target_balls)]


@dataclass(frozen=True)
class Outcome:
    """Per particle that arrived (arrays over ``ids``), output-step indices or NEVER.

    Attributes
    ----------
    times : ndarray
        Output times [s].
    ids, kind_type, mass : ndarray
    arrived, deposited, rebounded, fell : ndarray of int
        Step index of arrival, of first being in the deposit, of rebound, of falling.
    in_deposit_final : ndarray of bool
        In the deposit at the last output step.
    deposit_mass : ndarray
        Deposit mass at each output step [kg].
    """

    times: NDArray[np.float64]
    ids: NDArray[np.int64]
    kind_type: NDArray[np.int64]
    mass: NDArray[np.float64]
    arrived: NDArray[np.int64]
    deposited: NDArray[np.int64]
    rebounded: NDArray[np.int64]
    fell: NDArray[np.int64]
    in_deposit_final: NDArray[np.bool_]
    deposit_mass: NDArray[np.float64]

    def select(self, kind: str | None) -> NDArray[np.bool_]:
        if kind is None:
            return np.ones(len(self.ids), dtype=bool)
        return self.kind_type == KIND_TYPES[kind]

    def by_step(self, index: NDArray[np.int64], kind: str | None) -> NDArray[np.float64]:
        """Cumulative mass whose event ``index`` is at or before each output step."""
        sel = self.select(kind) & (index != NEVER)
        out = np.zeros(len(self.times))
        np.add.at(out, index[sel], self.mass[sel])
        return np.cumsum(out)

    def rebound_ratio(self, kind: str | None = None) -> NDArray[np.float64]:
        """R(t) at each output step (NaN before the first arrival)."""
        arrived = self.by_step(self.arrived, kind)
        rebounded = self.by_step(self.rebounded, kind)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(arrived > 0, rebounded / arrived, np.nan)

    def final(self, kind: str | None = None) -> dict[str, float]:
        """Masses at the end [kg] and the rebound ratio."""
        sel = self.select(kind)
        mass = self.mass[sel]
        is_rebound = self.rebounded[sel] != NEVER
        in_deposit = self.in_deposit_final[sel] & ~is_rebound
        is_fallen = (self.fell[sel] != NEVER) & ~in_deposit
        rebounded = mass[is_rebound].sum()
        arrived = mass.sum()
        ratio = rebounded / arrived if arrived > 0 else float("nan")
        return {
            "arrived": float(arrived),
            "rebounded": float(rebounded),
            "deposited": float(mass[in_deposit].sum()),
            "fell": float(mass[is_fallen].sum()),
            "undecided": float(mass[~(is_rebound | in_deposit | is_fallen)].sum()),
            "reboundRatio": float(ratio),
            "reboundRatioError": float(np.sqrt((mass**2).sum() * ratio * (1 - ratio)) / arrived)
            if arrived > 0
            else float("nan"),
        }

    def ratio_by_arrival(
        self, edges: NDArray[np.float64], kind: str | None = None
    ) -> NDArray[np.float64]:
        """Rebound ratio of the mass arriving in each time bin [edges) (NaN if none)."""
        sel = self.select(kind)
        t = self.times[self.arrived[sel]]
        bins = np.digitize(t, edges) - 1
        out = np.full(len(edges) - 1, np.nan)
        for b in range(len(edges) - 1):
            m = bins == b
            total = self.mass[sel][m].sum()
            if total > 0:
                out[b] = self.mass[sel][m][self.rebounded[sel][m] != NEVER].sum() / total
        return out


def particle_outcome(run: ShootingOutputs) -> Outcome:
    """Arrival, deposit, rebound and fall of every particle of ``run`` (module docstring)."""
    frames = run.frames
    n_frames = len(frames)
    first: dict[int, int] = {}
    info: dict[int, tuple[int, float]] = {}
    deposited: dict[int, int] = {}
    rebounded: dict[int, int] = {}
    fell: dict[int, int] = {}
    previous: set[int] = set()
    deposit_mass = np.zeros(n_frames)
    last_deposit: set[int] = set()
    for k, frame in enumerate(frames):
        concrete = frame.types <= AGGREGATE
        ids = frame.ids[concrete]
        for pid, t, m in zip(ids, frame.types[concrete], frame.mass[concrete], strict=True):
            first.setdefault(int(pid), k)
            info.setdefault(int(pid), (int(t), float(m)))
        present = set(map(int, ids))
        deposit = set(map(int, deposit_ids(frame, run.target_balls))) & present
        for pid in deposit:
            deposited.setdefault(pid, k)
        deposit_mass[k] = sum(info[p][1] for p in deposit)
        for pid in previous - present:
            if pid in rebounded or pid in fell:
                continue
            if pid in deposited:
                fell[pid] = k
            else:
                rebounded[pid] = k
        previous = present
        last_deposit = deposit
    ids = np.array(sorted(first), dtype=np.int64)

    def index(table: dict[int, int]) -> NDArray[np.int64]:
        return np.array([table.get(int(p), NEVER) for p in ids], dtype=np.int64)

    return Outcome(
        times=np.array([f.time for f in frames]),
        ids=ids,
        kind_type=np.array([info[int(p)][0] for p in ids], dtype=np.int64),
        mass=np.array([info[int(p)][1] for p in ids]),
        arrived=index(first),
        deposited=index(deposited),
        rebounded=index(rebounded),
        fell=index(fell),
        in_deposit_final=np.isin(ids, np.array(sorted(last_deposit), dtype=np.int64)),
        deposit_mass=deposit_mass,
    )
