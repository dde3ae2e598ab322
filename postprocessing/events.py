"""The DEM's event stream ``DEM/post/events/events.<rank>.bin`` (docs/formats.md).

Each rank's file is one JSON header line, then packed little-endian records whose numpy
dtype the header gives (``record``: list of ``[name, dtype]``). Field names, dtypes, kind
numbers (``kinds``) and the rebound planes (``reboundPlanes``) are taken from the header,
never assumed: the DEM writes them there, from its own table, and this module keeps no
second copy. A file still named ``.part`` (the run
has not ended cleanly) is read up to its last whole record and reported as incomplete;
when a rank has both a ``.bin`` and a ``.bin.part``, the newer file (modification time)
is read: newest data wins, a stale complete file never hides a newer partial one.

Records are checked for plausibility before anything is computed from them, and a
garbage record is refused naming the file and the record's index: a kind the header
does not declare, a non-finite number in any field, a time outside the run (below 0 or
after its end time), a contact duration below 0 or longer than the run, a negative
particle id.
"""

from __future__ import annotations

import json
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from postprocessing.errors import CorruptInputError, MissingInputError

FORMAT_NAME = "shotcrete-events"
SUPPORTED_VERSIONS = (1,)

# Fields the post-processing uses; a header without them is refused.
REQUIRED_FIELDS = ("kind", "flags", "idI", "idJ", "time", "x", "y", "z", "vx", "vy", "vz",
                   "diameterI", "value1", "value2", "value3")  # fmt: skip

FLAG_OPEN_AT_END = 1  # flags bit 0: contact still open when the run ended

EVENT_FILE_PATTERN = re.compile(r"^events\.(\d+)\.bin(\.part)?$")


@dataclass(frozen=True)
class EventStream:
    """All events of a run, from every rank, sorted by time.

    Attributes
    ----------
    records : ndarray
        Structured array with the header's fields (``kind``, ``idI``, ``time``, ...).
    kinds : dict of str to int
        Kind name -> kind number, as declared by the header.
    rebound_planes : tuple of float
        Distances from the sprayed wall [m] of the planes at which the DEM records
        rebound crossings (kind ``reboundPlaneCrossing``), as declared by the header.
    files : tuple of Path
        The files read, rank by rank.
    incomplete : tuple of Path
        Those of them still named ``.part`` (run not ended cleanly), read up to their
        last whole record.
    """

    records: np.ndarray
    kinds: dict[str, int]
    rebound_planes: tuple[float, ...]
    files: tuple[Path, ...]
    incomplete: tuple[Path, ...]

    def declares(self, name: str) -> bool:
        """Whether the DEM that wrote the stream knows the event kind ``name``."""
        return name in self.kinds

    def of_kind(self, name: str) -> np.ndarray:
        """Records of kind ``name`` (empty if the stream does not declare it)."""
        if name not in self.kinds:
            return self.records[:0]
        return self.records[self.records["kind"] == self.kinds[name]]


# Records of these kinds are contacts; value3 is their duration [s].
CONTACT_KINDS = ("particleParticle", "particleNozzleWall", "particleSprayedWall")


def find_event_files(events_dir: Path) -> list[Path]:
    """One event file per rank of ``events_dir``: ``events.<rank>.bin`` or ``.bin.part``,
    the newer of the two when both exist."""
    if not events_dir.is_dir():
        return []
    by_rank: dict[int, Path] = {}
    for path in sorted(events_dir.iterdir()):
        match = EVENT_FILE_PATTERN.match(path.name)
        if not match:
            continue
        rank = int(match.group(1))
        if rank not in by_rank or path.stat().st_mtime_ns > by_rank[rank].stat().st_mtime_ns:
            by_rank[rank] = path
    return [by_rank[rank] for rank in sorted(by_rank)]


def check_plausible(
    path: Path, records: np.ndarray, kinds: dict[str, int], end_time: float | None
) -> None:
    """Refuse a garbage record of ``path`` (see the module docstring).

    Raises
    ------
    CorruptInputError
        Names the file, the record's index in it and what is wrong.
    """
    if not records.size:
        return

    def refuse(mask: np.ndarray, what: str) -> None:
        bad = np.flatnonzero(mask)
        if bad.size:
            i = int(bad[0])
            record = {name: records[name][i].item() for name in records.dtype.names}
            raise CorruptInputError(
                path, f"record {i} ({bad.size} such records): {what}; record {record}"
            )

    known = np.array(sorted(kinds.values()))
    refuse(~np.isin(records["kind"], known), f"kind not declared by the header {kinds}")
    for name in records.dtype.names:
        if records.dtype[name].kind == "f":
            refuse(~np.isfinite(records[name]), f"{name} is not a finite number")
    time = records["time"]
    refuse(time < 0, "time before the start of the run")
    if end_time is not None:
        slack = 1e-9 * max(1.0, end_time)
        refuse(time > end_time + slack, f"time after the end of the run ({end_time:g} s)")
    contact = np.isin(records["kind"], [kinds[k] for k in CONTACT_KINDS if k in kinds])
    duration = records["value3"]
    refuse(contact & (duration < 0), "negative contact duration")
    if end_time is not None:
        refuse(contact & (duration > end_time + 1e-9), "contact longer than the run")
    refuse(records["idI"] < 0, "negative particle id")


def read_event_file(path: Path) -> tuple[dict, np.ndarray]:
    """Read one rank's event file.

    Parameters
    ----------
    path : Path
        ``events.<rank>.bin`` or ``events.<rank>.bin.part``.

    Returns
    -------
    header : dict
        The parsed JSON header.
    records : ndarray
        The records, with the dtype built from ``header["record"]``.

    Raises
    ------
    CorruptInputError
        The header is not one JSON line of format ``shotcrete-events`` of a supported
        version, lacks the kind table, the rebound planes or a record field the
        post-processing needs, or a complete (not ``.part``) file ends in a partial record.
    """
    with path.open("rb") as handle:
        line = handle.readline()
        body = handle.read()
    if not line.endswith(b"\n"):
        raise CorruptInputError(path, "no complete header line (empty or truncated file)")
    try:
        header = json.loads(line)
        dtype = np.dtype([(str(name), str(code)) for name, code in header["record"]])
    except (ValueError, KeyError, TypeError) as exc:
        raise CorruptInputError(path, f"malformed header: {exc}") from exc
    if header.get("format") != FORMAT_NAME:
        raise CorruptInputError(path, f"format is {header.get('format')!r}, not {FORMAT_NAME!r}")
    if header.get("version") not in SUPPORTED_VERSIONS:
        raise CorruptInputError(
            path,
            f"format version {header.get('version')!r} is not one of {SUPPORTED_VERSIONS}",
        )
    missing = [f for f in REQUIRED_FIELDS if f not in dtype.names]
    if missing:
        raise CorruptInputError(path, f"header record lacks fields {', '.join(missing)}")
    for key in ("kinds", "reboundPlanes"):
        if key not in header:
            raise CorruptInputError(path, f"header has no {key!r} (docs/formats.md)")
    whole, rest = divmod(len(body), dtype.itemsize)
    if rest and not path.name.endswith(".part"):
        raise CorruptInputError(
            path,
            f"truncated: {rest} bytes after the last whole record ({dtype.itemsize} bytes each)",
        )
    records = np.frombuffer(body, dtype=dtype, count=whole)
    if not np.all(np.isfinite(records["time"])):
        raise CorruptInputError(path, "event times hold NaN or Inf")
    return header, records


def without_repeated_open_records(records: np.ndarray) -> np.ndarray:
    """The records with each contact once: its closed record, else its last open one.

    A contact is (kind, idI, idJ, onset time). Writers before 2026-12-18 left the tail of
    open contacts (flags bit 0) of every LIGGGHTS run in the file; a coupled run runs
    LIGGGHTS once per coupling step, so a resting contact appeared once per step (up to
    300 copies in 0.2 s of the quick scene) and inflated the counts. Of the copies of a
    contact the closed record, or else the open one with the longest duration (value3),
    is kept; records without the open flag are all kept.
    """
    is_open = (records["flags"] & 1) != 0
    if not is_open.any():
        return records
    order = np.lexsort(
        (
            -records["value3"],
            is_open,
            records["time"],
            records["idJ"],
            records["idI"],
            records["kind"],
        )
    )
    key = records[["kind", "idI", "idJ", "time"]][order]
    first = np.ones(len(order), dtype=bool)
    first[1:] = key[1:] != key[:-1]
    keep = ~is_open[order] | first
    return records[np.sort(order[keep])]


def read_events(
    paths: Sequence[Path], progress: bool = True, end_time: float | None = None
) -> EventStream:
    """Read every rank's event file, check its records and merge them in time order.

    Parameters
    ----------
    paths : sequence of Path
        One file per rank (as found by `find_event_files`).
    progress : bool, default: True
        Show a progress bar when standard error is a terminal.
    end_time : float, optional
        The run's end time [s]: no record may be later (`check_plausible`).

    Returns
    -------
    EventStream

    Raises
    ------
    MissingInputError
        A rank's file is missing (headers give ``nRanks``).
    CorruptInputError
        A file is malformed (see `read_event_file`), holds an implausible record
        (`check_plausible`), or the ranks' headers disagree on the record layout,
        the kind table or the rebound planes.
    """
    from tqdm import tqdm

    headers: list[dict] = []
    parts: list[np.ndarray] = []
    for path in tqdm(paths, desc="event files", unit="file", disable=None if progress else True):
        header, records = read_event_file(path)
        if headers and header["record"] != headers[0]["record"]:
            raise CorruptInputError(path, f"record layout differs from {paths[0].name}")
        for key, what in (("kinds", "kind table"), ("reboundPlanes", "rebound planes")):
            if headers and header[key] != headers[0][key]:
                raise CorruptInputError(path, f"{what} differs from {paths[0].name}")
        headers.append(header)
        parts.append(records)
    first = paths[0]
    n_ranks = headers[0].get("nRanks", len(paths))
    ranks = {int(EVENT_FILE_PATTERN.match(p.name).group(1)) for p in paths}
    for rank in range(n_ranks):
        if rank not in ranks:
            raise MissingInputError(
                first.parent / f"events.{rank}.bin",
                f"missing: the run wrote {n_ranks} ranks' event files ({first.name} says so)",
            )
    kinds = {str(n): int(k) for k, n in headers[0]["kinds"].items()}
    for path, records in zip(paths, parts, strict=True):
        check_plausible(path, records, kinds, end_time)
    records = without_repeated_open_records(np.concatenate(parts))
    records = records[np.argsort(records["time"], kind="stable")]
    return EventStream(
        records=records,
        kinds=kinds,
        rebound_planes=tuple(float(d) for d in headers[0]["reboundPlanes"]),
        files=tuple(paths),
        incomplete=tuple(p for p in paths if p.name.endswith(".part")),
    )
