"""Benchmark: DEM throughput with the project's contact models, one and two ranks.

A bed of 5000 aggregate spheres (SPEC section 3 sizes and mass fractions, dt 1e-5 s) is
poured into a steel tray and settled, then timed over a few short runs
(liggghts_inputs/verification/in.benchmarkBed). Contact models compared:

- hertzMindlin: stock `hertz / history / epsd2`, no events (the plain Hertz-Mindlin run);
- hertzMindlinEvents: the same with `surface events` and fix collision/events;
- bondModelUnbonded: `history/bonded / bond / epsd2 / events` with the bonding region
  away from the bed (the cost of the model where nothing bonds: the contact distance
  grows by the contact-sphere gap plus the elongation at break);
- bondModelBonded: the same with every contact of the bed bonded (the deposit);
- historyBonded: the project's tangential model alone, `hertz / history/bonded / epsd2`,
  no cohesion, no events (what the paste model's tangential part costs);
- pasteOff / pasteOn: `history/bonded / paste / epsd2`, no events, with the paste region
  away from the bed (what the model costs where no paste acts, e.g. the jet) and over it
  (every contact and film of the bed under paste: the deposit);
- pasteEventsOff / pasteEventsOn: the same with `surface events` (the shotcrete scene's
  contact law), to compare with hertzMindlinEvents;
- the paste configurations reach pairs up to h_f + pasteMaxSpeed dt / 2 with the bed's own
  speed bound (6 m/s); pasteOnSceneReach / pasteEventsOnSceneReach: "on" with the reach the
  shotcrete scene needs at its step (see SCENE_REACH_SPEED).

Throughput is particle-steps per second of each timed run, best of the repeats (and of
the rounds: with --rounds 2 every configuration runs twice, the second round in reverse
order, so that a load that changes during the run does not favour the first ones), in two
clocks: wall-clock from LIGGGHTS's own "Loop time", and CPU time (the busiest rank's
user + system time over the run, sampled from /proc when LIGGGHTS logs the run's end).
On a shared machine the CPU-time figure is what an idle machine would give for one rank;
at two ranks it includes the time a rank spins in MPI waiting for the other, so it is a
lower bound there. The load average is written too.

Usage: python scripts/benchmark_dem.py [--out docs/benchmarks/dem_throughput.json]
       [--particles 5000] [--settle-steps 30000] [--timed-steps 1000] [--repeats 3]
       [--rounds 1] [--np 1 2] [--configs hertzMindlin pasteOff pasteOn ...]
Run it through `source scripts/env.sh` (the project's LIGGGHTS on the PATH).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

from test_liggghts_drop import write_tray  # noqa: E402

from postprocessing.atomic import write_atomically  # noqa: E402

INPUT = ROOT / "liggghts_inputs" / "verification" / "in.benchmarkBed"
STOCK = "model hertz tangential history rolling_friction epsd2"
EVENTS = STOCK + " surface events"
BONDED = "model hertz tangential history/bonded cohesion bond rolling_friction epsd2 surface events"
HISTORY_BONDED = "model hertz tangential history/bonded rolling_friction epsd2"
PASTE = "model hertz tangential history/bonded cohesion paste rolling_friction epsd2"
PASTE_EVENTS = PASTE + " surface events"
# The paste reaches pairs and walls up to h_f + pasteMaxSpeed dt / 2 (its film charges a
# step's whole path). The bed's own bound: poured at 0.5 m/s from at most 0.29 m,
# 0.5 + sqrt(2 g 0.29) = 2.9 m/s, twice that between two particles: 6 m/s, reach
# 0.25 + 0.03 mm. The shotcrete scene's, at its step 3.125e-6 s: twice the time-step
# guard's impact-speed bound of 53 m/s (the guard's particle-particle speed) over half a
# step is 0.166 mm, which the bed's step 1e-5 s gives at 33 m/s ("SceneReach").
BED_SPEED = "pasteMaxSpeed 6"
SCENE_REACH_SPEED = "pasteMaxSpeed 33"
CONFIGS = {  # name: (pair model, wall model, events fix, bonded (paste) timed run[, settings])
    "hertzMindlin": (STOCK, STOCK, 0, 0),
    "hertzMindlinEvents": (EVENTS, EVENTS, 1, 0),
    "historyBonded": (HISTORY_BONDED, HISTORY_BONDED, 0, 0),
    "bondModelUnbonded": (BONDED, EVENTS, 1, 0),
    "bondModelBonded": (BONDED, EVENTS, 1, 1),
    "pasteOff": (PASTE, PASTE, 0, 0, BED_SPEED),
    "pasteOn": (PASTE, PASTE, 0, 1, BED_SPEED),
    "pasteEventsOff": (PASTE_EVENTS, PASTE_EVENTS, 1, 0, BED_SPEED),
    "pasteEventsOn": (PASTE_EVENTS, PASTE_EVENTS, 1, 1, BED_SPEED),
    "pasteOnSceneReach": (PASTE, PASTE, 0, 1, SCENE_REACH_SPEED),
    "pasteEventsOnSceneReach": (PASTE_EVENTS, PASTE_EVENTS, 1, 1, SCENE_REACH_SPEED),
}
LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
TICK = os.sysconf("SC_CLK_TCK")


def liggghts_cpu_seconds(root_pid: int) -> dict[int, float]:
    """User + system CPU seconds of every `liggghts` process under root_pid (the process
    itself, or the ranks mpirun started), by process id."""
    children, stats = {}, {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            text = Path(f"/proc/{entry}/stat").read_text()
        except OSError:
            continue
        name = text[text.index("(") + 1 : text.rindex(")")]
        fields = text[text.rindex(")") + 2 :].split()
        children.setdefault(int(fields[1]), []).append(int(entry))
        stats[int(entry)] = (name, (int(fields[11]) + int(fields[12])) / TICK)
    seconds, todo = {}, [root_pid]
    while todo:
        pid = todo.pop()
        if stats.get(pid, ("", 0))[0] == "liggghts":
            seconds[pid] = stats[pid][1]
        todo += children.get(pid, [])
    return seconds


def run_sampled(cmd: list[str], cwd: Path, runs: int) -> tuple[int, list[dict[int, float]]]:
    """Run LIGGGHTS; when the input marks the end of run k (file run<k>.done, k = 0 for
    the settling), sample its ranks' CPU times: samples[k] is taken at the end of run k."""
    samples: list[dict[int, float]] = []
    with open(cwd / "screen.txt", "w") as screen:
        proc = subprocess.Popen(cmd, cwd=cwd, stdout=screen, stderr=subprocess.STDOUT)
        while proc.poll() is None and len(samples) < runs:
            if (cwd / f"run{len(samples)}.done").exists():
                samples.append(liggghts_cpu_seconds(proc.pid))
            else:
                time.sleep(0.02)
        proc.wait()
    return proc.returncode, samples


def measure(work: Path, name: str, nprocs: int, args: argparse.Namespace) -> dict:
    """Run one configuration; return its settling and timed-run figures."""
    pair, wall, events, bonded, *settings = CONFIGS[name]
    # the models' settings follow the pair model, and the wall's own keywords in fix wall/gran
    pair = " ".join([pair, *settings])
    wall = " ".join([wall, "mesh n_meshes 1 meshes tray", *settings])
    run_dir = work / f"{name}_np{nprocs}_{len(list(work.glob(f'{name}_np{nprocs}_*')))}"
    run_dir.mkdir()
    tray = run_dir / "tray.stl"
    write_tray(tray, half=0.1, height=0.3)
    variables = {
        "trayFile": tray,
        "nParticles": args.particles,
        "procsX": nprocs,
        "settleSteps": args.settle_steps,
        "timedSteps": args.timed_steps,
        "repeats": args.repeats,
        "bondedRun": bonded,
        "pairModel": pair,
        "wallModel": wall,
        "eventsFix": events,
    }
    cmd = ["liggghts", "-in", str(INPUT), "-log", "log.liggghts"]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), *cmd]
    for key, value in variables.items():
        cmd += ["-var", key, str(value)]
    load_before = os.getloadavg()[0]
    returncode, samples = run_sampled(cmd, run_dir, args.repeats + 1)
    log = (run_dir / "log.liggghts").read_text(errors="replace")
    if returncode != 0:
        raise RuntimeError(f"{name} np {nprocs} failed:\n{log[-3000:]}")
    loops = [(float(t), int(p), int(s), int(a)) for t, p, s, a in LOOP.findall(log)]
    settle, timed = loops[0], loops[1:]
    rates = [atoms * steps / seconds for seconds, _, steps, atoms in timed]
    # CPU time of timed run k: between the samples at the ends of runs k-1 and k, busiest rank
    cpu_rates = []
    for k, (_, _, steps, atoms) in enumerate(timed, start=1):
        before, after = samples[k - 1], samples[k]
        busiest = max(after[pid] - before[pid] for pid in after if pid in before)
        cpu_rates.append(atoms * steps / busiest if busiest > 0 else float("nan"))
    neighbours = [int(n) for n in re.findall(r"Total # of neighbors = (\d+)", log)]
    return {
        "config": name,
        "np": nprocs,
        "particles": timed[-1][3],
        "timedSteps": args.timed_steps,
        "particleStepsPerSecond": max(rates),
        "particleStepsPerSecondAll": rates,
        "particleStepsPerCpuSecond": max(cpu_rates) if cpu_rates else float("nan"),
        "particleStepsPerCpuSecondAll": cpu_rates,
        "settleSeconds": settle[0],
        "neighbours": neighbours[-1],
        "loadAverageBefore": load_before,
        "loadAverageAfter": os.getloadavg()[0],
    }


def merge_rounds(old: dict, new: dict) -> dict:
    """One configuration's figures over two rounds: best rates, all samples, load range."""
    merged = dict(new)
    for key in ("particleStepsPerSecond", "particleStepsPerCpuSecond"):
        merged[key + "All"] = old[key + "All"] + new[key + "All"]
        finite = [r for r in merged[key + "All"] if r == r]  # NaN: no CPU sample
        merged[key] = max(finite) if finite else float("nan")
    merged["loadAverageBefore"] = min(old["loadAverageBefore"], new["loadAverageBefore"])
    merged["loadAverageAfter"] = max(old["loadAverageAfter"], new["loadAverageAfter"])
    merged["rounds"] = old.get("rounds", 1) + 1
    return merged


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default_out = ROOT / "docs" / "benchmarks" / "dem_throughput.json"
    parser.add_argument("--out", type=Path, default=default_out)
    parser.add_argument("--particles", type=int, default=5000)
    parser.add_argument("--settle-steps", type=int, default=30000)
    parser.add_argument("--timed-steps", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--rounds", type=int, default=1, help="times every configuration runs")
    parser.add_argument("--np", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--configs", nargs="+", default=list(CONFIGS), choices=list(CONFIGS))
    args = parser.parse_args()

    best: dict[tuple[str, int], dict] = {}
    with tempfile.TemporaryDirectory(prefix="benchmark_dem_") as tmp:
        for k in range(args.rounds):
            for name in args.configs if k % 2 == 0 else reversed(args.configs):
                for nprocs in args.np:
                    result = measure(Path(tmp), name, nprocs, args)
                    print(
                        f"{name:20s} np {nprocs}: {result['particleStepsPerSecond'] / 1e6:6.2f} M "
                        f"particle-steps/s wall, {result['particleStepsPerCpuSecond'] / 1e6:6.2f} "
                        f"M per CPU second, {result['neighbours']} neighbours "
                        f"(load {result['loadAverageBefore']:.1f})",
                        flush=True,
                    )
                    if (name, nprocs) in best:
                        result = merge_rounds(best[name, nprocs], result)
                    best[name, nprocs] = result
    results = [best[name, nprocs] for name in args.configs for nprocs in args.np]
    for key in ("particleStepsPerSecond", "particleStepsPerCpuSecond"):
        base = {r["np"]: r[key] for r in results if r["config"] == "hertzMindlin"}
        events = {r["np"]: r[key] for r in results if r["config"] == "hertzMindlinEvents"}
        for r in results:
            if r["np"] in base:
                r[key + "RelativeToHertzMindlin"] = r[key] / base[r["np"]]
            if r["np"] in events and "Events" in r["config"]:
                r[key + "RelativeToHertzMindlinEvents"] = r[key] / events[r["np"]]
    header = (
        f"{'config':20s} {'np':>3s} {'M/s wall':>9s} {'M/s CPU':>8s} {'vs HM (wall, CPU)':>18s}"
        f" {'vs HM+events (CPU)':>19s}"
    )
    print("\n" + header)
    for r in results:
        wall = r.get("particleStepsPerSecondRelativeToHertzMindlin", float("nan"))
        cpu = r.get("particleStepsPerCpuSecondRelativeToHertzMindlin", float("nan"))
        cpu_events = r.get("particleStepsPerCpuSecondRelativeToHertzMindlinEvents", float("nan"))
        print(
            f"{r['config']:20s} {r['np']:3d} {r['particleStepsPerSecond'] / 1e6:9.2f} "
            f"{r['particleStepsPerCpuSecond'] / 1e6:8.2f} {wall:9.2f} {cpu:8.2f} {cpu_events:19.2f}"
        )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    report = {
        "benchmark": "DEM throughput, settled bed, dt 1e-5 s",
        "input": str(INPUT.relative_to(ROOT)),
        "host": platform.node(),
        "cpus": os.cpu_count(),
        "results": results,
    }
    write_atomically(args.out, json.dumps(report, indent=2) + "\n")
    print(f"written {args.out}")


if __name__ == "__main__":
    main()
