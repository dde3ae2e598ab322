"""Readers of the run-output formats (docs/formats.md), on files written here in them.

The writers (tests/support.py) are the test inputs of every post-processing test: particle
snapshots through VTK's own legacy writer, event streams as the JSON header line plus
packed records built from the header's dtype, exactly as the format document gives them.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from support import RECORD, write_events, write_snapshot

from postprocessing.errors import CorruptInputError, MissingInputError
from postprocessing.events import find_event_files, read_events
from postprocessing.snapshots import find_snapshots, read_snapshot

# --- snapshots ---------------------------------------------------------------------------


@pytest.mark.parametrize(("binary", "version"), [(True, 42), (False, 42), (True, 51), (False, 51)])
def test_snapshot_round_trip(tmp_path, binary, version) -> None:
    rng = np.random.default_rng(1)
    pos = rng.random((7, 3))
    vel = rng.random((7, 3)).astype(np.float32)
    d = np.array([0.004, 0.006, 0.008, 0.010, 0.012, 0.004, 0.006])
    path = write_snapshot(
        tmp_path,
        1500,
        0.015,
        pos,
        vel,
        d,
        ids=np.arange(10, 17),
        n_bonds=[0, 1, 2, 0, 0, 3, 0],
        binary=binary,
        version=version,
    )
    snap = read_snapshot(path)
    assert snap.time == 0.015 and snap.step == 1500
    # ASCII VTK prints float arrays with 6 significant digits.
    np.testing.assert_allclose(snap.position, pos, rtol=1e-5)
    np.testing.assert_allclose(snap.velocity, vel, rtol=1e-5)
    np.testing.assert_allclose(snap.diameter, d, rtol=1e-6)
    assert snap.ids.tolist() == list(range(10, 17))
    assert snap.n_bonds.tolist() == [0, 1, 2, 0, 0, 3, 0]


def test_snapshots_sorted_by_step_and_part_files_left_out(tmp_path) -> None:
    for step in (200, 1000, 30):
        write_snapshot(tmp_path, step, step * 1e-5, [[0, 0, 0]], [[1, 0, 0]], 0.004)
    (tmp_path / "particles_0000002000.vtk.part").write_text("being written")
    complete, incomplete = find_snapshots(tmp_path)
    assert [p.name for p in complete] == [f"particles_{s:010d}.vtk" for s in (30, 200, 1000)]
    assert [p.name for p in incomplete] == ["particles_0000002000.vtk.part"]


@pytest.mark.parametrize("binary", [True, False])
def test_truncated_snapshot_is_refused_naming_the_file(tmp_path, binary) -> None:
    rng = np.random.default_rng(2)
    path = write_snapshot(
        tmp_path, 100, 0.001, rng.random((50, 3)), rng.random((50, 3)), 0.006, binary=binary
    )
    data = path.read_bytes()
    # Every cut from the middle of the points to the last byte.
    header_end = data.index(b"POINTS")
    for cut in range(header_end + 20, len(data) - 1, max(1, (len(data) - header_end) // 40)):
        path.write_bytes(data[:cut])
        with pytest.raises(CorruptInputError, match=path.name):
            read_snapshot(path)


def test_empty_and_arrayless_snapshots_are_refused(tmp_path) -> None:
    empty = tmp_path / "particles_0000000001.vtk"
    empty.write_bytes(b"")
    with pytest.raises(CorruptInputError, match="empty file"):
        read_snapshot(empty)
    import pyvista as pv

    poly = pv.PolyData(np.zeros((2, 3)))
    poly.field_data["TIME"] = [0.0]
    poly.field_data["STEP"] = [0]
    bare = tmp_path / "particles_0000000002.vtk"
    poly.save(bare)
    with pytest.raises(CorruptInputError, match="'id' is missing"):
        read_snapshot(bare)


# --- events ------------------------------------------------------------------------------


def _header_without(key: str) -> bytes:
    header = {
        "format": "shotcrete-events",
        "version": 1,
        "rank": 0,
        "nRanks": 1,
        "record": RECORD,
        "kinds": {"1": "particleParticle"},
        "reboundPlanes": [0.1],
    }
    del header[key]
    return json.dumps(header).encode() + b"\n"


def test_event_stream_merges_ranks_in_time_order(tmp_path) -> None:
    write_events(
        tmp_path,
        [{"kind": 1, "idI": 1, "time": 0.3}, {"kind": 3, "idI": 2, "time": 0.1}],
        rank=0,
        n_ranks=2,
    )
    write_events(tmp_path, [{"kind": 2, "idI": 5, "time": 0.2}], rank=1, n_ranks=2)
    stream = read_events(find_event_files(tmp_path), progress=False)
    assert stream.records["time"].tolist() == [0.1, 0.2, 0.3]
    assert stream.records["kind"].tolist() == [3, 2, 1]
    assert stream.of_kind("particleNozzleWall")["idI"].tolist() == [5]
    assert stream.incomplete == ()


def test_kind_numbers_come_from_the_header(tmp_path) -> None:
    renumbered = {"particleParticle": 11, "particleSprayedWall": 12}
    write_events(tmp_path, [{"kind": 12, "time": 0.1}, {"kind": 11, "time": 0.2}], kinds=renumbered)
    stream = read_events(find_event_files(tmp_path), progress=False)
    assert stream.of_kind("particleSprayedWall").size == 1
    assert not stream.declares("arrived")
    assert stream.of_kind("arrived").size == 0


def test_part_file_is_read_to_its_last_whole_record(tmp_path) -> None:
    rows = [{"kind": 1, "time": 0.01 * i} for i in range(5)]
    write_events(tmp_path, rows, part=True, tail=b"\x01\x02\x03")
    stream = read_events(find_event_files(tmp_path), progress=False)
    assert stream.records.size == 5
    assert [p.name for p in stream.incomplete] == ["events.0.bin.part"]


def test_complete_file_with_a_partial_record_is_corrupt(tmp_path) -> None:
    path = write_events(tmp_path, [{"kind": 1, "time": 0.1}], tail=b"\x00" * 7)
    with pytest.raises(CorruptInputError, match=r"events\.0\.bin: truncated: 7 bytes"):
        read_events([path], progress=False)


def test_missing_rank_is_named(tmp_path) -> None:
    write_events(tmp_path, [], rank=0, n_ranks=3)
    write_events(tmp_path, [], rank=2, n_ranks=3)
    with pytest.raises(MissingInputError, match=r"events\.1\.bin: missing"):
        read_events(find_event_files(tmp_path), progress=False)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"", "no complete header line"),
        (b'{"format": "shotcrete-events", "version": 1', "no complete header line"),
        (b"not json\n", "malformed header"),
        (b'{"format": "other", "version": 1, "record": [["kind", "<u2"]]}\n', "format is 'other'"),
        (
            b'{"format": "shotcrete-events", "version": 9, "record": [["kind", "<u2"]]}\n',
            "version 9",
        ),
        (
            b'{"format": "shotcrete-events", "version": 1, "record": [["kind", "<u2"]]}\n',
            "lacks fields",
        ),
        # The kinds and the rebound planes are the DEM's, in its header; no reader default.
        (_header_without("kinds"), "header has no 'kinds'"),
        (_header_without("reboundPlanes"), "header has no 'reboundPlanes'"),
    ],
)
def test_bad_headers_are_refused_naming_the_file(tmp_path, content, message) -> None:
    path = tmp_path / "events.0.bin"
    path.write_bytes(content)
    with pytest.raises(CorruptInputError, match=message) as error:
        read_events([path], progress=False)
    assert str(path) in str(error.value)


@pytest.mark.parametrize("binary", [True, False])
def test_snapshot_without_particles_is_read(tmp_path, binary) -> None:
    # The first output steps of a run: VTK warns "No points read!" on POINTS 0.
    path = write_snapshot(tmp_path, 0, 0.0, np.zeros((0, 3)), np.zeros((0, 3)), [], binary=binary)
    snap = read_snapshot(path)
    assert snap.position.shape == (0, 3) and snap.step == 0
    # Cut before its POINTS line it is truncated, not empty.
    data = path.read_bytes()
    path.write_bytes(data[: data.index(b"POINTS")])
    with pytest.raises(CorruptInputError, match=path.name):
        read_snapshot(path)
