"""The stiff and extreme suite (SPEC section 7): each case runs stably or is refused.

Cases, each a clone of the coupled case with a few parameters changed:

- ``stiffContacts``: ``particles/shearModulus`` and ``steel/shearModulus`` x 100
  (contacts 100x stiffer) at the case's DEM step;
- ``stiffContactsGuardStep``: the same at the time-step guard's proposed step for those
  materials (``cfdDem/deltaT``, ``maxDeltaT`` kept whole multiples of it);
- ``smallParticles``: ``particles/diameters``, ``particles/contactRadiusOffset`` and the
  paste film (``paste/roughness``, ``paste/filmRange``) / 10 (relaxation time ~100x
  shorter), ``particles/massRate`` / 1000 (the same number of particles per second) and
  ``particles/maxInletSolidFraction`` / 1000 (the same insertion speed: it is the mass
  rate over the inlet's solid fraction), at the case's DEM step;
- ``smallParticlesGuardStep``: the same at the guard's proposed step;
- ``denseInlet``: ``particles/massRate`` x 3 (the insertion raises its speed to keep the
  solid fraction at ``particles/maxInletSolidFraction``);
- ``inletVelocity2x``, ``inletVelocity3x``: ``air/inletVelocity`` x 2 and x 3 (exit
  Mach 0.76 and 1.14, refused above ``air/maxExitMach``);
- ``longRun``: ``run/endTime`` = 1 s.

Before any compute each case goes through the checks `PRE_RUN_CHECKS`
(``python -m casesetup <check> CASE``: ``check --run coupled``, every parameter the run
uses, the same the Allrun runs first, then ``dem-variables``); a check that exits
non-zero refuses the case, and its ``error:`` line (parameter, value and limit) is the
case's message. ``--check "VERB ARGS" ...`` replaces the list (e.g. the single checks
``check-timestep``, ``check-coupling``). A case that passes is run (its Allrun) and
judged (`judge`):

- it ended cleanly (Allrun status 0: no NaN stop, no Courant stop);
- no NaN or Inf in any particle snapshot (the reader refuses them) or coupling log line;
- bounded kinetic energy: no particle ever faster than `SPEED_BOUND_FACTOR` times the
  air's nozzle exit speed (``air/inletVelocity`` times the area ratio): the air is the
  only thing that accelerates the aggregate, so faster particles mean an unstable step;
- mass balance closed: |inserted - in domain - left| <= 1e-9 kg + 1e-9 inserted at
  every line of ``DEM/post/massBalance.dat``.

Outcomes: ``refused`` (by a check, before compute), ``stable``, ``unstable`` (ran, but
failed a criterion; the reasons are listed) and ``failed`` (a step of the run failed).
SPEC section 7 asks that every case is ``refused`` or ``stable``.
"""

from __future__ import annotations

import copy
import csv
import io
import json
import shlex
import subprocess
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
from casesetup import CaseParameters, load_parameters
from casesetup.timestep_guard import timestep_limits

from studies.backends import Backend
from studies.ladder import dem_step_parameters, end_time_parameters
from studies.plan import Level, Study, plan_study
from studies.runner import run_environment, run_level

# The checks before compute, in order: python -m casesetup <check> CASE_DIR, with {np}
# replaced by the run's ranks; the one check of every parameter a coupled run uses (the
# same the Allrun's runCheck runs), then the DEM variables (the insertion plan).
PRE_RUN_CHECKS = ("check --run coupled --np {np}", "dem-variables")

CASE_NAMES = (
    "stiffContacts",
    "stiffContactsGuardStep",
    "smallParticles",
    "smallParticlesGuardStep",
    "denseInlet",
    "inletVelocity2x",
    "inletVelocity3x",
    "longRun",
)
LONG_RUN_END = 1.0  # [s]
SPEED_BOUND_FACTOR = 1.5
MASS_TOLERANCE_ABS = 1e-9  # [kg], the print precision of the balance file
MASS_TOLERANCE_REL = 1e-9
SUITE_FILE = "suite.json"
TABLE_JSON = "stiff.json"
TABLE_CSV = "stiff.csv"


def _changed(params: CaseParameters, changes: dict[str, Any]) -> CaseParameters:
    """The parameters with ``changes`` applied (to compute derived values such as the guard's)."""
    entries = copy.deepcopy(dict(params.entries))
    for name, value in changes.items():
        *sections, key = name.split("/")
        node = entries
        for section in sections:
            node = node[section]
        node[key] = value
    return CaseParameters(entries=entries, source=params.source)


def _guard_step(
    params: CaseParameters, changes: dict[str, Any], shared: dict[str, Any]
) -> dict[str, Any]:
    changed = _changed(params, {**shared, **changes})
    step = timestep_limits(changed).proposed_step
    return {**changes, **dem_step_parameters(changed, step)}


def suite_levels(params: CaseParameters, end_time: float | None = None) -> list[Level]:
    """The suite's cases for a coupled case (the table of the module docstring)."""
    g_p = params.scalar("particles/shearModulus", gt=0)
    g_s = params.scalar("steel/shearModulus", gt=0)
    diameters = [float(d) for d in params.get("particles/diameters")]
    rate = params.scalar("particles/massRate", gt=0)
    offset = params.scalar("particles/contactRadiusOffset", ge=0)
    # The paste film is part of the coat: a geometrically similar particle scales it too.
    film = {
        key: float(f"{params.scalar(key, gt=0) / 10:.6g}")
        for key in ("paste/roughness", "paste/filmRange")
        if params.has(key)
    }
    u_in = params.scalar("air/inletVelocity", gt=0)
    stiff = {"particles/shearModulus": 100 * g_p, "steel/shearModulus": 100 * g_s}
    small = {
        "particles/diameters": [float(f"{d / 10:.6g}") for d in diameters],
        "particles/contactRadiusOffset": float(f"{offset / 10:.6g}"),
        "particles/massRate": rate / 1000,
        # the insertion speed is m / (rho A phi_max): phi_max / 1000 keeps it
        "particles/maxInletSolidFraction": params.scalar("particles/maxInletSolidFraction") / 1000,
        **film,
    }
    shared = {} if end_time is None else end_time_parameters(params, end_time)
    cases = {
        "stiffContacts": (stiff, "contacts 100x stiffer (G x 100), the case's DEM step"),
        "stiffContactsGuardStep": (
            _guard_step(params, stiff, shared),
            "contacts 100x stiffer at the guard's proposed step",
        ),
        "smallParticles": (small, "particles 10x smaller, the same number per second"),
        "smallParticlesGuardStep": (
            _guard_step(params, small, shared),
            "particles 10x smaller at the guard's proposed step",
        ),
        "denseInlet": ({"particles/massRate": 3 * rate}, "3x the mass rate"),
        "inletVelocity2x": ({"air/inletVelocity": 2 * u_in}, "inlet velocity x 2"),
        "inletVelocity3x": ({"air/inletVelocity": 3 * u_in}, "inlet velocity x 3"),
        "longRun": ({"run/endTime": LONG_RUN_END}, f"run to {LONG_RUN_END:g} s"),
    }
    levels = []
    for name in CASE_NAMES:
        changes, text = cases[name]
        parameters = {**shared, **changes} if name != "longRun" else changes
        levels.append(Level(name=name, axis="stiff", parameters=parameters, description=text))
    return levels


def plan_suite(
    case: str | Path,
    output: str | Path,
    backend: Backend,
    names: Sequence[str] | None = None,
    end_time: float | None = None,
    checks: Sequence[str] = PRE_RUN_CHECKS,
) -> Study:
    """Clone the case once per suite case (all of `CASE_NAMES`, or ``names``)."""
    params = load_parameters(case)
    shared = backend.level_parameters()
    levels = [
        Level(**{**vars(lv), "parameters": {**shared, **lv.parameters}})
        for lv in suite_levels(params, end_time)
        if names is None or lv.name in names
    ]
    return plan_study(
        "stiff",
        case,
        output,
        levels,
        {lv.name: backend.allrun_command() for lv in levels},
        options={"checks": list(checks), "backend": backend.name, "np": backend.np},
    )


def run_checks(level_dir: Path, checks: Sequence[str], np: int = 1) -> tuple[str | None, str]:
    """Run the pre-run checks in order; the first that refuses, and its message."""
    for check in checks:
        verb, *options = shlex.split(check.format(np=np))
        proc = subprocess.run(
            [sys.executable, "-m", "casesetup", verb, str(level_dir), *options],
            capture_output=True,
            text=True,
            env=run_environment(),
        )
        if proc.returncode != 0:
            lines = (proc.stderr or proc.stdout).strip().splitlines()
            errors = [line for line in lines if line.startswith("error:")]
            return check.format(np=np), "\n".join(errors or lines[-5:])
    return None, ""


def _write(path: Path, data: dict[str, Any]) -> None:
    from postprocessing.atomic import write_atomically

    write_atomically(path, json.dumps(data, indent=2) + "\n")


def run_case(study: Study, name: str, rerun: bool = False, nice: int = 0) -> dict[str, Any]:
    """Check one case, run it if it passes, judge it; write ``levels/<name>/suite.json``."""
    level_dir = study.level_dir(name)
    path = level_dir / SUITE_FILE
    if path.is_file() and not rerun:
        return json.loads(path.read_text())
    level = study.level(name)
    data: dict[str, Any] = {
        "name": name,
        "description": level.description,
        "parameters": level.parameters,
        "checked": datetime.now(UTC).isoformat(timespec="seconds"),
    }
    check, message = run_checks(
        level_dir, study.options.get("checks", PRE_RUN_CHECKS), int(study.options.get("np", 1))
    )
    if check is not None:
        data.update(outcome="refused", check=check, message=message)
        _write(path, data)
        return data
    result = run_level(study.directory, name, rerun=rerun, nice=nice, report=False)
    data["run"] = result.data
    if result.status == "refused":
        data.update(outcome="refused", check=result.data.get("failedStep"))
        data["message"] = result.data.get("message", "")
    elif result.status != "finished":
        data.update(outcome="failed", message=result.data.get("message", ""))
    else:
        verdict = judge(level_dir)
        data.update(verdict)
        data["outcome"] = "stable" if not verdict["problems"] else "unstable"
    _write(path, data)
    return data


def judge(run_dir: Path) -> dict[str, Any]:
    """The stability criteria of a finished run (module docstring); ``problems`` lists failures."""
    from postprocessing.errors import PostprocessingError
    from postprocessing.snapshots import find_snapshots, read_snapshot

    params = load_parameters(run_dir)
    area_ratio = (
        params.scalar("geometry/mixingDiameter") / params.scalar("geometry/outletDiameter")
    ) ** 2
    bound = SPEED_BOUND_FACTOR * params.scalar("air/inletVelocity") * area_ratio
    problems: list[str] = []
    max_speed = 0.0
    max_specific_ke = 0.0
    paths, _ = find_snapshots(run_dir / "DEM" / "post")
    for snap_path in paths:
        try:
            snap = read_snapshot(snap_path)
        except PostprocessingError as exc:
            problems.append(str(exc))
            continue
        if snap.count:
            speed = snap.speed
            max_speed = max(max_speed, float(speed.max()))
            mass = snap.diameter**3
            max_specific_ke = max(
                max_specific_ke, float(0.5 * np.sum(mass * speed**2) / mass.sum())
            )
    if max_speed > bound:
        problems.append(
            f"a particle reached {max_speed:.4g} m/s, above {SPEED_BOUND_FACTOR:g} x the "
            f"nozzle exit air speed = {bound:.4g} m/s"
        )
    if not paths:
        problems.append(f"no particle snapshot in {run_dir / 'DEM' / 'post'}")
    coupling = run_dir / "postProcessing" / "cfdDemCoupling" / "0" / "coupling.dat"
    log = _table(coupling)
    if log is not None and not np.all(np.isfinite(log)):
        problems.append(f"{coupling}: NaN or Inf in the coupling log")
    balance_path = run_dir / "DEM" / "post" / "massBalance.dat"
    mass_error = None
    balance = _table(balance_path)
    if balance is not None and balance.shape[0] > 0:
        inserted, in_domain, left = balance[:, 1], balance[:, 2], balance[:, 3]
        error = np.abs(inserted - in_domain - left)
        mass_error = float(error.max())
        limit = MASS_TOLERANCE_ABS + MASS_TOLERANCE_REL * inserted
        if np.any(error > limit):
            problems.append(f"{balance_path}: mass balance open by up to {mass_error:.3g} kg")
    else:
        problems.append(f"no mass balance line in {balance_path}")
    return {
        "maxSpeed": max_speed,
        "speedBound": bound,
        "maxSpecificKineticEnergy": max_specific_ke,
        "massBalanceError": mass_error,
        "snapshots": len(paths),
        "problems": problems,
    }


def _table(path: Path) -> np.ndarray | None:
    """A whitespace table with # comments; None when the file is missing or empty."""
    if not path.is_file():
        return None
    rows = [
        [float(v) for v in line.split()]
        for line in path.read_text().splitlines()
        if line.strip() and not line.lstrip().startswith("#")
    ]
    return np.array(rows, dtype=np.float64) if rows else None


def outcome_detail(result: dict[str, Any]) -> str:
    """A few words after the outcome on the terminal."""
    if result["outcome"] == "refused":
        return f" by {result.get('check')}: {result.get('message', '').splitlines()[0]}"
    if result["outcome"] == "stable":
        return f" (max speed {result['maxSpeed']:.3g} m/s)"
    return f" ({'; '.join(result.get('problems', [])) or result.get('message', '')})"


@dataclass(frozen=True)
class SuiteTable:
    """What `write_table` wrote."""

    directory: Path
    outcomes: dict[str, str]

    def summary(self) -> str:
        """One line for the terminal."""
        counts: dict[str, int] = {}
        for outcome in self.outcomes.values():
            counts[outcome] = counts.get(outcome, 0) + 1
        text = ", ".join(f"{n} {k}" for k, n in sorted(counts.items()))
        return f"suite {self.directory / TABLE_JSON}: {text}"


def write_table(study: Study) -> SuiteTable:
    """``stiff.json`` and ``stiff.csv``: one row per case (outcome, message, criteria)."""
    from postprocessing.atomic import write_atomically

    rows = []
    for name in study.names:
        path = study.level_dir(name) / SUITE_FILE
        data = json.loads(path.read_text()) if path.is_file() else {"outcome": "notRun"}
        run = data.get("run") or {}
        rows.append(
            {
                "case": name,
                "change": study.level(name).description,
                "outcome": data["outcome"],
                "check": data.get("check"),
                "message": data.get("message") or "; ".join(data.get("problems", [])),
                "maxSpeed": data.get("maxSpeed"),
                "speedBound": data.get("speedBound"),
                "massBalanceError": data.get("massBalanceError"),
                "wallTime": run.get("elapsed"),
            }
        )
    root = Path(study.directory)
    table = {"format": "shotcrete-stiff-suite", "version": 1, "case": study.case, "rows": rows}
    write_atomically(root / TABLE_JSON, json.dumps(table, indent=2) + "\n")
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=list(rows[0]) if rows else ["case"])
    writer.writeheader()
    writer.writerows(rows)
    write_atomically(root / TABLE_CSV, text.getvalue())
    return SuiteTable(root, {r["case"]: r["outcome"] for r in rows})
