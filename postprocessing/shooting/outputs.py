"""The outputs of one run of the shooting scene, read once (docs/seed000.md section 5).

A run directory holds ``caseParameters``, ``DEM/shooting/segments.json`` (what each
segment inserted, written before the run) and ``DEM/post/shooting/``: ``zone_<step>``
and ``contacts_<step>`` dumps every output interval, ``massBalance.dat``, ``segments.dat``
and ``final.dump`` (the last three only after a clean end).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
from casesetup import CaseParameters, load_parameters
from casesetup.shooting.mix import Mix, mix_from_parameters
from casesetup.shooting.plan import ShootingPlan, shooting_plan
from numpy.typing import NDArray

from postprocessing.errors import CorruptInputError, MissingInputError
from postprocessing.shooting.dumps import INTACT, Dump, find_dumps, read_dump

POST = Path("DEM") / "post" / "shooting"
MANIFEST = Path("DEM") / "shooting" / "segments.json"
MORTAR, AGGREGATE = 1, 2  # atom types


@dataclass(frozen=True)
class Frame:
    """The arrival zone at one output step.

    Attributes
    ----------
    time : float
    ids, types : ndarray of int
        The particles in the zone.
    mass, radius : ndarray
    position, velocity : ndarray, shape (n, 3)
    bonds : ndarray of int, shape (m, 2)
        Pairs of ids with an intact contact bond (any pair of the pair style, wall balls
        included, in or out of the zone).
    """

    time: float
    ids: NDArray[np.int64]
    types: NDArray[np.int64]
    mass: NDArray[np.float64]
    radius: NDArray[np.float64]
    position: NDArray[np.float64]
    velocity: NDArray[np.float64]
    bonds: NDArray[np.int64]


def frame_from_dumps(time: float, zone: Dump, contacts: Dump | None) -> Frame:
    """A :class:`Frame` from a zone dump and the contact dump of the same step."""
    if contacts is not None and len(contacts):
        state = contacts["c_contacts[7]"]
        pairs = np.stack([contacts["c_contacts[1]"], contacts["c_contacts[2]"]], axis=1)
        bonds = pairs[state == INTACT].astype(np.int64)
    else:
        bonds = np.empty((0, 2), dtype=np.int64)
    return Frame(
        time=time,
        ids=zone["id"].astype(np.int64),
        types=zone["type"].astype(np.int64),
        mass=zone["mass"],
        radius=zone["radius"],
        position=np.stack([zone["x"], zone["y"], zone["z"]], axis=1),
        velocity=np.stack([zone["vx"], zone["vy"], zone["vz"]], axis=1),
        bonds=bonds,
    )


class ShootingOutputs:
    """The outputs of one shooting run; frames are read when first used.

    Raises
    ------
    MissingInputError
        No ``segments.json`` or no zone dump.
    """

    def __init__(self, path: str | Path, params: CaseParameters | None = None) -> None:
        self.path = Path(path)
        self.params = params if params is not None else load_parameters(self.path)
        manifest = self.path / MANIFEST
        if not manifest.is_file():
            raise MissingInputError(manifest, "no segment manifest (casesetup.shooting prepare)")
        self.manifest = json.loads(manifest.read_text())
        self.zone_paths, bad_zone = find_dumps(self.path / POST, "zone")
        self.contact_paths, bad_contacts = find_dumps(self.path / POST, "contacts")
        self.incomplete = bad_zone + bad_contacts
        if not self.zone_paths:
            raise MissingInputError(self.path / POST, "no zone_<step>.dump file")
        self.finished = (self.path / POST / "final.dump").is_file()

    @cached_property
    def plan(self) -> ShootingPlan:
        return shooting_plan(self.params)

    @cached_property
    def mix(self) -> Mix:
        return mix_from_parameters(self.params)

    @property
    def target_balls(self) -> int:
        """Ids 1 .. target_balls are the target wall's balls."""
        return int(self.manifest["targetBalls"])

    @property
    def time_step(self) -> float:
        return self.params.scalar("dem/timeStep", gt=0)

    @property
    def last_step(self) -> int:
        """The run's last DEM step (segments, then the settling steps)."""
        plan = self.plan
        return plan.segments * plan.segment_steps + plan.settle_steps

    @cached_property
    def frames(self) -> list[Frame]:
        """Every output step that has both dumps, in step order.

        Raises
        ------
        CorruptInputError
            A dump is from a later step than this run has (left by another run).
        """
        contacts = {read_dump(p).step: p for p in self.contact_paths}
        frames = []
        for path in self.zone_paths:
            zone = read_dump(path)
            if zone.step > self.last_step:
                raise CorruptInputError(
                    path,
                    f"step {zone.step} is after this run's last step {self.last_step}: left "
                    "by another run (run the case's Allclean, then Allrun)",
                )
            contact_path = contacts.get(zone.step)
            if contact_path is None:
                continue
            frames.append(
                frame_from_dumps(zone.step * self.time_step, zone, read_dump(contact_path))
            )
        if not frames:
            raise CorruptInputError(self.path / POST, "no step with both zone and contact dumps")
        return frames

    def inserted_mass(self, time: float) -> dict[str, float]:
        """Mass inserted up to ``time`` by kind [kg] (from segments.json)."""
        out = {"mortar": 0.0, "aggregate": 0.0}
        for segment in self.manifest["segments"]:
            if segment["step"] * self.time_step <= time + 1e-12:
                for kind in out:
                    out[kind] += segment["mass"][kind]
        return out

    def mass_balance(self) -> NDArray[np.float64] | None:
        """Columns time, concrete mass in the domain, count (massBalance.dat), or None."""
        path = self.path / POST / "massBalance.dat"
        if not path.is_file():
            path = path.with_name("massBalance.dat.part")
        if not path.is_file():
            return None
        data = np.loadtxt(path, comments="#", ndmin=2)
        return data if data.size else None
