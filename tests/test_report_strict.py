"""The report says the truth about a run (postprocessing.runstatus, postprocessing.events).

- A never-run case and a killed run get an "INCOMPLETE" headline (summary line, HTML
  title, metrics.json ``status``); ``--strict`` makes the command exit with status 3,
  without it the report is written and the status is 0.
- A garbage event record (a time of 5e305 s in a 0.1 s run, an undeclared kind, a NaN
  force) is refused naming the file and the record; no report is written.
- Newest data wins: a stale complete event file does not hide a newer ``.part`` of the
  same rank, which is read as partial.
The killed run is the synthetic one of tests/test_report_synthetic.py with the ledger
line of an attempt that never ended; the real kill -9 of a coupled run is in
tests/test_restart.py.
"""

from __future__ import annotations

import json
import os
import time

import numpy as np
import pytest
from conftest import CASES, copy_case
from support import RECORD, run_cli, synthetic_run

from postprocessing.events import find_event_files, read_events
from postprocessing.runinfo import run_info
from postprocessing.runstatus import run_status

DTYPE = np.dtype([(str(n), str(c)) for n, c in RECORD])


def report(run, *extra):
    return run_cli("report", str(run), "--no-renders", *extra)


def test_never_run_case_is_incomplete(tmp_path) -> None:
    case = copy_case(CASES / "shotcrete", tmp_path)
    plain = report(case)
    assert plain.returncode == 0, plain.stderr
    assert "INCOMPLETE: never run" in plain.stdout
    metrics = json.loads((case / "report" / "metrics.json").read_text())
    assert metrics["status"]["complete"] is False
    assert "(INCOMPLETE RUN)" in (case / "report" / "index.html").read_text()
    strict = report(case, "--strict")
    assert strict.returncode == 3, strict.stdout + strict.stderr


def test_killed_run_is_incomplete(tmp_path) -> None:
    run = synthetic_run(tmp_path / "run", end=0.1)
    complete = run_status(run, run_info(run))
    assert complete.complete, complete.reasons
    # an attempt that started and never ended, as a kill -9 leaves it
    start = {"event": "start", "attempt": 1, "step": "cfdDemFoam", "started": "2026-01-01T00:00Z"}
    (run / "ledger.jsonl").write_text(json.dumps(start) + "\n")
    events = run / "DEM/post/events/events.0.bin"
    events.rename(events.with_name("events.0.bin.part"))
    proc = report(run, "--strict")
    assert proc.returncode == 3
    assert "INCOMPLETE: attempt 1 of cfdDemFoam" in proc.stdout
    assert "killed, or still running" in proc.stdout
    assert "events.0.bin.part still .part" in proc.stdout


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("time", 5e305, "time after the end of the run"),
        ("kind", 77, "kind not declared by the header"),
        ("value2", float("nan"), "value2 is not a finite number"),
        ("value3", -1.0, "negative contact duration"),
    ],
)
def test_garbage_event_record_is_refused(tmp_path, field, value, message) -> None:
    run = synthetic_run(tmp_path / "run", end=0.1)
    path = run / "DEM/post/events/events.1.bin"
    data = path.read_bytes()
    header_end = data.index(b"\n") + 1
    records = np.frombuffer(data[header_end:], dtype=DTYPE).copy()
    records[3][field] = value
    path.write_bytes(data[:header_end] + records.tobytes())
    proc = report(run)
    assert proc.returncode == 1
    assert f"error: {path}: record 3 (1 such records): {message}" in proc.stderr
    assert not (run / "report").exists()


def test_newer_part_file_wins_over_a_stale_complete_one(tmp_path) -> None:
    run = synthetic_run(tmp_path / "run", end=0.1)
    events = run / "DEM/post/events"
    stale = events / "events.0.bin"
    newer = events / "events.0.bin.part"
    data = stale.read_bytes()
    header_end = data.index(b"\n") + 1
    records = np.frombuffer(data[header_end:], dtype=DTYPE)
    newer.write_bytes(data[:header_end] + records[:2].tobytes())
    old = time.time() - 3600
    os.utime(stale, (old, old))
    found = find_event_files(events)
    assert found[0] == newer
    stream = read_events(found, progress=False)
    assert newer in stream.incomplete
    assert stream.records.size == 2 + len(
        np.frombuffer((events / "events.1.bin").read_bytes().split(b"\n", 1)[1], dtype=DTYPE)
    )
