"""``DEM/post/particles.vtk.series``: the particle snapshots as one time series.

ParaView's file-series format (JSON): ``{"file-series-version": "1.0", "files":
[{"name": "particles_0000000000.vtk", "time": 0.0}, ...]}``, with each snapshot's
physical time, read from its ``TIME`` field data (the simulated time of the DEM step,
docs/formats.md). Opening the ``.series`` file in ParaView gives the time axis in
seconds, shared with the air's ``case.foam``.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from casesetup.atomic import write_atomic

SERIES_NAME = "particles.vtk.series"
SNAPSHOT = re.compile(r"^particles_(\d+)\.vtk$")
_TIME = re.compile(rb"\nTIME 1 1 double\n([^\n]+)\n")


def snapshot_time(path: Path) -> float | None:
    """The ``TIME`` field of a snapshot's header, or None if it has none."""
    with path.open("rb") as handle:
        head = handle.read(512)
    match = _TIME.search(head)
    return float(match.group(1)) if match else None


def write_series(post_dir: Path) -> Path | None:
    """Write ``post_dir/particles.vtk.series`` for its snapshots (atomically).

    Returns the file written, or None when there is no snapshot.
    """
    files = []
    for path in sorted(post_dir.glob("particles_*.vtk")):
        match = SNAPSHOT.match(path.name)
        time = snapshot_time(path) if match else None
        if time is not None:
            files.append({"name": path.name, "time": time, "step": int(match.group(1))})
    if not files:
        return None
    files.sort(key=lambda f: f["step"])
    for f in files:
        del f["step"]
    out = post_dir / SERIES_NAME
    write_atomic(out, json.dumps({"file-series-version": "1.0", "files": files}, indent=1) + "\n")
    return out
