"""A coupled run that is stopped and killed ends as if it had run through.

The scene is cases/shotcrete made tiny (a 30 mm nozzle 35 mm long, the sprayed wall
40 mm from the exit, 3-7 mm aggregate at 2 kg/s, 20 m/s air; ~3300 cells): in 20 ms
the aggregate enters, collides in the nozzle, links by its paste (the bonding zone
covers the whole domain) and reaches the wall, so every kind of state a checkpoint must
carry is there: open contacts and their event state, paste links and coat contacts, the
insertion's state and random streams, the coupling data of fix cfd/inprocess, the
smoothing's initial guesses, the air with its old time levels and cached gradients,
the write times.

One uninterrupted run is the reference. A second run of the same case is

1. stopped by SIGTERM (to the Allrun's process group, as SLURM and Ctrl-C do) at
   t = 7 ms: it runs on to its next write time (10 ms, within run/checkpointStopGrace),
   writes its checkpoint and exits with status 75, so does the Allrun; the report on
   it says INCOMPLETE, and --strict exits with 3;
2. resumed by ./Allrun, then killed with SIGKILL (no checkpoint written) past the write
   time 15 ms; the report says INCOMPLETE (killed);
3. resumed by ./Allrun from the newest complete checkpoint (15 ms), to the end (20 ms).

Every write time is a checkpoint of the uninterrupted run too (it writes the same
LIGGGHTS restart file there, which moves particles between ranks and rebuilds the
neighbour lists), so the resumed run continues exactly: the same particles, inserted
mass, paste links (nBonds), events of every kind, write times, and air fields equal to
round-off (ROUND_OFF of the field's largest value; a granular jet amplifies any
difference, so a lost bit of state would show as an O(1) difference of the air at 20
ms). The ledger lists the three attempts; the mass balance has each output time once.

A stop between write times (stopGrace 0) is checked on cases/freeFall, whose two
falling spheres have a closed-form path (velocity Verlet is exact for a constant
force): the off-grid checkpoint resumes with the positions to round-off and the later
write times on the first run's grid. (In a granular flow such a checkpoint continues
equally well but not bit for bit: the neighbour lists are rebuilt there.)
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
from conftest import CASES, copy_case, set_parameters
from foamlib import FoamFieldFile
from support import ROOT, free_fall, run_cli

from postprocessing.events import find_event_files, read_events
from postprocessing.snapshots import find_snapshots, read_snapshots

TINY = {
    "geometry/mixingDiameter": 0.03,
    "geometry/mixingLength": 0.02,
    "geometry/contractionLength": 0.005,
    "geometry/outletDiameter": 0.026,
    "geometry/accelerationLength": 0.01,
    "geometry/wallThickness": 0.004,
    "geometry/domainBehindExit": 0.015,
    "geometry/domainHalfWidth": 0.05,
    "geometry/wallDistance": 0.04,
    "mesh/level": "quick",
    "mesh/jetCoreSlope": 0.1,
    "particles/diameters": [0.003, 0.004, 0.005, 0.006, 0.007],
    "particles/massRate": 2.0,
    "cfdDem/smoothingLength": 0.014,
    "air/inletVelocity": 20,
    "run/endTime": 0.02,
    "run/writeInterval": 0.005,
    "run/checkpointStopGrace": 3600,
}
END = "0.02"
STOP_AT = 0.007  # [s] SIGTERM between the write times 0.005 and 0.01
STOPS_AT = 0.01  # the next write time, where it stops
KILL_AFTER = "0.015"  # SIGKILL once this checkpoint is complete and the run is past it
ROUND_OFF = 1e-12


def tiny_case(parent: Path) -> Path:
    case = copy_case(CASES / "shotcrete", parent)
    set_parameters(case, TINY)
    return case


def allrun(case: Path, *command: str) -> subprocess.Popen:
    """``./Allrun`` (or ``command``) in its own process group, output to allrun.out."""
    env = {k: v for k, v in os.environ.items() if k != "NP"}
    return subprocess.Popen(
        list(command) or ["./Allrun"],
        cwd=case,
        stdout=(case / "allrun.out").open("a"),
        stderr=subprocess.STDOUT,
        start_new_session=True,
        env=env,
    )


def simulated_time(case: Path) -> float:
    log = case / "log.cfdDemFoam"
    if not log.is_file():
        return -1.0
    times = re.findall(r"^Time = (\S+)$", log.read_text(errors="replace"), re.M)
    return float(times[-1]) if times else -1.0


def complete_checkpoint(case: Path, name: str) -> bool:
    state = case / name / "uniform" / "couplingState"
    return state.is_file() and "complete" in state.read_text()


def interrupt(case: Path, sig: int, when, *command: str, group: bool = True) -> int:
    """Start the Allrun (or ``command``), send ``sig`` once ``when()`` to its process
    group (or to its first process only); return its status."""
    proc = allrun(case, *command)
    deadline = time.monotonic() + 1200
    while not when():
        assert proc.poll() is None, f"the run ended before the signal: {proc.returncode}"
        assert time.monotonic() < deadline, "the run did not get there"
        time.sleep(0.2)
    if group:
        os.killpg(proc.pid, sig)
    else:
        os.kill(proc.pid, sig)
    return proc.wait(timeout=600)


def ledger(case: Path) -> list[dict]:
    return [json.loads(line) for line in (case / "ledger.jsonl").read_text().splitlines()]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    reference = tiny_case(tmp_path_factory.mktemp("reference"))
    proc = allrun(reference)
    assert proc.wait(timeout=1800) == 0, (reference / "allrun.out").read_text()[-3000:]

    case = tiny_case(tmp_path_factory.mktemp("interrupted"))
    stopped = interrupt(case, signal.SIGTERM, lambda: simulated_time(case) >= STOP_AT)
    stop = {"status": stopped, "out": (case / "allrun.out").read_text()}
    stop["report"] = run_cli("report", str(case), "--no-renders", "--strict")

    killed = interrupt(
        case,
        signal.SIGKILL,
        lambda: complete_checkpoint(case, KILL_AFTER) and simulated_time(case) > 0.016,
    )
    kill = {"status": killed, "report": run_cli("report", str(case), "--no-renders", "--strict")}

    proc = allrun(case)
    assert proc.wait(timeout=1800) == 0, (case / "allrun.out").read_text()[-3000:]
    return {"reference": reference, "case": case, "stop": stop, "kill": kill}


def test_sigterm_stops_at_a_checkpoint(runs) -> None:
    stop, case = runs["stop"], runs["case"]
    assert stop["status"] == 75, stop["out"][-3000:]
    assert "stopped at the checkpoint" in stop["out"]
    attempts = [e for e in ledger(case) if e["event"] == "end"]
    assert attempts[0]["status"] == "checkpointed"
    assert attempts[0]["reached"] == pytest.approx(STOPS_AT), "at the next write time"
    assert stop["report"].returncode == 3
    assert "INCOMPLETE: attempt 1 of cfdDemFoam stopped at the checkpoint" in stop["report"].stdout


def test_killed_run_report_is_incomplete(runs) -> None:
    kill = runs["kill"]
    assert kill["status"] == -signal.SIGKILL
    assert kill["report"].returncode == 3
    assert "killed, or still running" in kill["report"].stdout


def test_ledger_documents_the_attempts(runs) -> None:
    events = ledger(runs["case"])
    starts = [e for e in events if e["event"] == "start"]
    ends = {e["attempt"]: e for e in events if e["event"] == "end"}
    assert [s["attempt"] for s in starts] == [1, 2, 3]
    assert starts[0]["resumedFrom"] is None
    assert starts[1]["resumedFrom"] == pytest.approx(STOPS_AT)
    assert starts[2]["resumedFrom"] == pytest.approx(float(KILL_AFTER))
    assert 2 not in ends, "attempt 2 was killed: no end line"
    assert ends[3]["status"] == "completed"
    assert all(s["revision"] and s["parameters"] for s in starts)


def counts(case: Path) -> dict:
    post = case / "DEM" / "post"
    balance = np.loadtxt(post / "massBalance.dat")
    final = read_snapshots(find_snapshots(post)[0][-1:], progress=False)[0]
    stream = read_events(find_event_files(post / "events"), progress=False)
    kinds = {name: int((stream.records["kind"] == k).sum()) for name, k in stream.kinds.items()}
    state = (case / END / "uniform" / "couplingState").read_text()
    return {
        "particles": int(re.search(r"nParticles\s+(\d+);", state).group(1)),
        "snapshotParticles": final.count,
        "insertedMass": balance[-1, 1],
        "bonds": int(final.n_bonds.sum()),
        "events": kinds,
        "balanceTimes": balance[:, 0].tolist(),
    }


def test_same_counts_as_the_uninterrupted_run(runs) -> None:
    ref, got = counts(runs["reference"]), counts(runs["case"])
    assert got["particles"] == ref["particles"] > 100
    assert got["snapshotParticles"] == ref["snapshotParticles"]
    assert got["insertedMass"] == ref["insertedMass"]
    assert got["bonds"] == ref["bonds"] > 0
    assert got["events"] == ref["events"]
    # every kind of contact state was open at the checkpoints: particle pairs, walls, coats
    for kind in ("particleParticle", "particleNozzleWall", "particleSprayedWall"):
        assert ref["events"][kind] > 0, kind
    assert ref["events"]["coatOnlyParticleParticle"] > 0
    assert got["balanceTimes"] == ref["balanceTimes"], "each output time once, in order"


def test_same_snapshots(runs) -> None:
    """Every snapshot holds the same particles in the same state. The paste links
    (nBonds) of the snapshots at the steps a run resumed from (10 and 15 ms) are counted
    again by the resumed attempt's set-up pass, which sees the full-step velocities
    where the running pass saw the half-step ones (the film's link test depends on the
    approach speed): there they may differ, the next snapshots agree again."""
    post = "DEM/post"
    ref = read_snapshots(find_snapshots(runs["reference"] / post)[0], progress=False)
    got = read_snapshots(find_snapshots(runs["case"] / post)[0], progress=False)
    assert [s.step for s in got] == [s.step for s in ref]
    resumed_at = {
        int(float(re.search(r"demStep\s+(\S+);", state.read_text()).group(1)))
        for name in (f"{STOPS_AT:g}", KILL_AFTER)
        for state in [runs["case"] / name / "uniform" / "couplingState"]
    }
    assert len(resumed_at) == 2
    for a, b in zip(ref, got, strict=True):
        ia, ib = np.argsort(a.ids), np.argsort(b.ids)
        assert np.array_equal(a.ids[ia], b.ids[ib]), a.step
        assert np.array_equal(a.position[ia], b.position[ib]), a.step
        assert np.array_equal(a.velocity[ia], b.velocity[ib]), a.step
        if a.step not in resumed_at and a.n_bonds is not None:
            assert np.array_equal(a.n_bonds[ia], b.n_bonds[ib]), a.step


def test_same_write_times_and_fields(runs) -> None:
    ref, case = runs["reference"], runs["case"]
    names = sorted(p.name for p in ref.iterdir() if re.fullmatch(r"[0-9.e-]+", p.name))
    for name in names:
        assert (case / name).is_dir(), f"write time {name} missing"
    # the newest checkpoint/kept (2) keep their DEM restart and smoothing state
    kept = [n for n in names if (ref / n / "uniform" / "smoothingState").is_file()]
    assert kept == ["0.015", "0.02"], kept
    for field in ("U", "p"):
        a = np.asarray(FoamFieldFile(ref / END / field).internal_field, dtype=float)
        b = np.asarray(FoamFieldFile(case / END / field).internal_field, dtype=float)
        scale = np.abs(a).max()
        assert np.abs(a - b).max() <= ROUND_OFF * scale, field


# The slow free fall: write times every WRITE s of simulated time, the signal once the
# run has passed 1.2 WRITE. The window of a stop "between the write times WRITE and
# 2 WRITE" is 0.8 WRITE of simulated time (3200 coupling steps): on an idle machine the
# 0.2 s polling and the signal's way to the solver took up to ~1000 steps.
WRITE = 4.0  # [s]


def slow_free_fall(parent: Path) -> Path:
    """cases/freeFall for 3 WRITE / 1 ms coupling steps, long enough to be stopped between
    two write times; a weak gravity (0.09 m of fall in all) and no initial velocity keep
    the spheres in the box."""
    case = copy_case(CASES / "freeFall", parent)
    still = [0.0, 0.0, 0.0]
    set_parameters(
        case,
        {
            "cfd/endTime": 3 * WRITE,
            "cfd/writeInterval": WRITE,
            "dem/gravity": 0.18 / (3 * WRITE) ** 2,
            "dem/particle1/velocity": still,
            "dem/particle2/velocity": still,
        },
    )
    return case


def assert_free_fall_resumed(case: Path, t_stop: float, times_in: Path | None = None) -> None:
    where = times_in or case
    times = sorted(float(p.name) for p in where.iterdir() if re.fullmatch(r"[0-9.e-]+", p.name))
    grid = [0.0, WRITE, 2 * WRITE, 3 * WRITE]
    assert times == sorted([*grid, t_stop]), "later writes on the first run's grid"
    files = sorted(
        (case / "postProcessing/particleTracks").glob("*/tracks.dat"),
        key=lambda p: float(p.parent.name),
    )
    tracks = np.vstack([np.loadtxt(p) for p in files])
    x_exact, _ = free_fall(case, tracks[:, 0], tracks[:, 1])
    # 12000 coupling steps of 100 DEM steps: round-off of ~1e-17 m per DEM step, 1.2e-11 m
    assert np.abs(tracks[:, 2:5] - x_exact).max() < 5e-11
    assert tracks[:, 0].max() == pytest.approx(3 * WRITE)


@pytest.mark.parametrize("ranks", ["1", "2"])
def test_stop_between_write_times_continues_the_free_fall(tmp_path, ranks) -> None:
    case = slow_free_fall(tmp_path)
    command = ("./Allrun", "-np", ranks)
    status = interrupt(case, signal.SIGTERM, lambda: simulated_time(case) >= 1.2 * WRITE, *command)
    assert status == 75, (case / "allrun.out").read_text()[-2000:]
    t_stop = next(e for e in ledger(case) if e["event"] == "end")["reached"]
    assert WRITE < t_stop < 2 * WRITE, "stopped at once, between two write times"
    proc = allrun(case, *command)
    assert proc.wait(timeout=600) == 0, (case / "allrun.out").read_text()[-2000:]
    # a parallel run's time directories are the decomposed ones
    assert_free_fall_resumed(case, t_stop, case / "processor0" if ranks == "2" else None)


def test_batch_job_stops_on_its_warning_and_resumes(tmp_path) -> None:
    """scripts/slurm/coupled.sbatch outside SLURM: SIGUSR1 to the batch shell (what
    `sbatch --signal=B:USR1@300` sends) reaches the solver, which stops at a checkpoint;
    the job ends with status 75 (a SLURM job would requeue itself); the same job again
    resumes and finishes."""
    case = slow_free_fall(tmp_path)
    job = ("bash", str(ROOT / "scripts" / "slurm" / "coupled.sbatch"), str(case))
    status = interrupt(
        case, signal.SIGUSR1, lambda: simulated_time(case) >= 1.2 * WRITE, *job, group=False
    )
    assert status == 75, (case / "allrun.out").read_text()[-2000:]
    t_stop = next(e for e in ledger(case) if e["event"] == "end")["reached"]
    proc = allrun(case, *job)
    assert proc.wait(timeout=600) == 0, (case / "allrun.out").read_text()[-2000:]
    assert_free_fall_resumed(case, t_stop)
