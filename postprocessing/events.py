"""The DEM's event stream ``DEM/post/events/events.<rank>.bin`` (docs/formats.md).

Each rank's file is one JSON header line, then packed little-endian records whose numpy
dtype the header gives (``record``: list of ``[name, dtype]``). Field names, dtypes and
kind numbers are taken from the header, never assumed; the kind table of docs/formats.md
is used only when a header carries no ``kinds``. A file still named ``.part`` (the run
has not ended cleanly) is read up to its last whole record and reported as incomplete.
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

# docs/formats.md, for headers without a "kinds" table.
DOCUMENTED_KINDS = {
    "particleParticle": 1,
    "particleNozzleWall": 2,
    "particleSprayedWall": 3,
    "bondFormed": 4,
    "bondBroken": 5,
    "firstSprayedWallContact": 6,
    "arrived": 7,
    "rebounded": 8,
    "leftDomain": 9,
    "reboundPlaneCrossing": 10,
    "coatOnlyParticleParticle": 11,
    "coatOnlyNozzleWall": 12,
    "coatOnlySprayedWall": 13,
}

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
    files : tuple of Path
        The files read, rank by rank.
    incomplete : tuple of Path
        Those of them still named ``.part`` (run not ended cleanly), read up to their
        last whole record.
    """

    records: np.ndarray
    kinds: dict[str, int]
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


def find_event_files(events_dir: Path) -> list[Path]:
    """One event file per rank of ``events_dir`` (``events.<rank>.bin``, else ``.bin.part``)."""
    if not events_dir.is_dir():
        return []
    by_rank: dict[int, Path] = {}
    for path in sorted(events_dir.iterdir()):
        match = EVENT_FILE_PATTERN.match(path.name)
        # A complete file wins over a left-over .part of the same rank.
        if match and (int(match.group(1)) not in by_rank or not match.group(2)):
            by_rank[int(match.group(1))] = path
    return [by_rank[rank] for rank in sorted(by_rank)]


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
        version, lacks a field the post-processing needs, or a complete (not ``.part``)
        file ends in a partial record.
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


def read_events(paths: Sequence[Path], progress: bool = True) -> EventStream:
    """Read every rank's event file and merge them in time order.

    Parameters
    ----------
    paths : sequence of Path
        One file per rank (as found by `find_event_files`).
    progress : bool, default: True
        Show a progress bar when standard error is a terminal.

    Returns
    -------
    EventStream

    Raises
    ------
    MissingInputError
        A rank's file is missing (headers give ``nRanks``).
    CorruptInputError
        A file is malformed (see `read_event_file`) or the ranks' headers disagree on
        the record layout or the kind table.
    """
    from tqdm import tqdm

    headers: list[dict] = []
    parts: list[np.ndarray] = []
    for path in tqdm(paths, desc="event files", unit="file", disable=None if progress else True):
        header, records = read_event_file(path)
        if headers and header["record"] != headers[0]["record"]:
            raise CorruptInputError(path, f"record layout differs from {paths[0].name}")
        if headers and header.get("kinds") != headers[0].get("kinds"):
            raise CorruptInputError(path, f"kind table differs from {paths[0].name}")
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
    declared = headers[0].get("kinds")
    kinds = {str(n): int(k) for k, n in declared.items()} if declared else dict(DOCUMENTED_KINDS)
    records = np.concatenate(parts)
    records = records[np.argsort(records["time"], kind="stable")]
    return EventStream(
        records=records,
        kinds=kinds,
        files=tuple(paths),
        incomplete=tuple(p for p in paths if p.name.endswith(".part")),
    )
