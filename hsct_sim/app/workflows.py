"""Workflows behind the commands: run and report a scenario, record a scenario, reproduce a logged run,
the operating point of a case or scenario."""
from __future__ import annotations

import hashlib
import json
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from ..control.interface import LawError
from ..recording import record_time_history
from ..recording.reader import read_log
from ..recording.rerun_export import log_to_rrd
from ..recording.run_config import METADATA_NAME
from ..report.plotting import plot_responses, responses_for
from ..report.summary import summary
from ..sim.scenario import load_scenario, run_scenario
from ..sim.simulation import SimulationError, SimulationInterrupted


@dataclass
class RunReport:
    """What ``hsct-sim run`` prints, and why it stopped early (None: it ran to the end)."""

    text: str
    stopped: str | None = None
    interrupted: bool = False


def run_and_report(scenario_name: str, out_dir, methods=None, rerun: str | None = None,
                   progress=None, record_every: int = 1, controller=None) -> RunReport:
    """Simulate with each integrator in ``methods`` (default: the scenario's own); return the summary.

    Every run is also logged: an MCAP bag per integrator (what the nodes would have published,
    with the configuration and data files to reproduce it, and the run's report of clamped inputs and
    table excursions as metadata ``run_report``), its Rerun recording (.rrd) and that report as
    ``<scenario>_<method>_report.json``; ``rerun`` = "spawn" or a viewer URL also sends the first run to a
    live viewer.  A run that fails or is interrupted (Ctrl-C) keeps what it computed up to then: it is
    written like a whole run, and the report says where and why it stopped.  ``progress`` (optional): a
    callable method -> the ``progress`` callback of :func:`hsct_sim.sim.simulation.simulate`;
    ``record_every``: keep every n-th step only (a long run's memory); ``controller``: (law
    "package.module:Factory", its parameters) flown instead of the scenario's own.
    """
    scenario = load_scenario(scenario_name)
    if controller is not None:
        scenario.law, scenario.pitch_program = controller, None
    law = scenario.controller()                  # a law that cannot be made is an error before any run
    methods = methods or (scenario.method,)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    runs, stopped, interrupted = {}, None, False
    for m in methods:
        try:
            runs[m] = run_scenario(scenario, m, progress(m) if progress else None, record_every, law)
        except (SimulationError, SimulationInterrupted, LawError) as exc:
            stopped, interrupted = f"{m}: {exc}", isinstance(exc, SimulationInterrupted)
            if len(exc.partial.time_s):
                runs[m] = exc.partial
            break
    written, notes = [], []
    for m, th in runs.items():
        csv = out / f"{scenario.name}_{m}.csv"
        th.to_csv(csv, si=scenario.vehicle.display_units == "SI", sensor_names=scenario.sensor_names)
        report = out / f"{scenario.name}_{m}_report.json"
        report.write_text(json.dumps(run_report(th), indent=1) + "\n")
        written += [csv, report]
        bag = out / f"{scenario.name}_{m}_bag"
        rec = record_time_history(th, scenario, bag, extra_metadata={"run_report": run_report(th)}, commands=True,
                                  clock=True, on_error=notes.append)
        if rec.ok:
            rrd = out / f"{scenario.name}_{m}.rrd"
            log_to_rrd(bag, rrd)
            written += [bag, rrd]
    if rerun and runs:
        log_to_rrd(out / f"{scenario.name}_{next(iter(runs))}_bag", spawn=rerun == "spawn",
                   connect=None if rerun == "spawn" else rerun)
    whole = {m: th for m, th in runs.items() if len(th.time_s) > 1}
    if whole:
        png = out / f"{scenario.name}.png"
        plot_responses(whole, png, scenario.description, **responses_for(scenario, whole))
        written.append(png)
    text = summary(scenario, runs) if runs else f"{scenario.name}: nothing computed"
    text += "\n\nwrote:\n" + "\n".join(f"  {p}" for p in written)
    text += "".join(f"\nlog not written: {n}" for n in notes)
    return RunReport(text, stopped, interrupted)


def run_report(th) -> dict:
    """A run's report of what it bent or could not do: clamped inputs, table excursions, warnings, stop."""
    keys = ("inputs_clamped", "table_excursions", "table_lookups_clamped", "warnings", "stopped")
    return {k: th.meta.get(k) for k in keys}


def record_scenario(scenario, path, method: str | None = None, **options):
    """Simulate a scenario and record it; returns (TimeHistory, Recorder)."""
    th = run_scenario(scenario, method)
    return th, record_time_history(th, scenario, path, **options)


def reproduce(log, work_dir=None):
    """Re-run a logged batch run from its MCAP alone: returns (Scenario, TimeHistory, notes).

    The vehicle is rebuilt from the attached data files (checked against their
    recorded hashes), the scenario from the recorded YAML, and the run uses the
    recorded integrator, step and duration.  ``notes`` lists anything that
    differs from the recording's set-up (e.g. the installed data changed).
    """
    data = read_log(log) if not hasattr(log, "metadata") else log
    meta = data.metadata.get(METADATA_NAME)
    if not meta:
        raise ValueError(f"{data.path}: no {METADATA_NAME} metadata record; not a log hsct_sim wrote")
    notes = []
    work = Path(work_dir or tempfile.mkdtemp(prefix="hsct_reproduce_"))
    expected = json.loads(meta["vehicle_files"])
    for name, sha in expected.items():
        blob = data.attachments.get(name)
        if blob is None:
            raise ValueError(f"{data.path}: vehicle data file {name} is not attached")
        if hashlib.sha256(blob).hexdigest() != sha:
            raise ValueError(f"{data.path}: attached {name} does not match its recorded SHA-256")
        target = work / "config" / name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(blob)
    raw = json.loads(meta["scenario_yaml"])
    raw["vehicle"] = str(work / "config" / meta["vehicle_path"])
    scen_path = work / "config" / "scenarios" / "reproduced.yaml"
    scen_path.parent.mkdir(parents=True, exist_ok=True)
    scen_path.write_text(yaml.safe_dump(raw, sort_keys=False))
    scenario = load_scenario(scen_path)
    if scenario.vehicle.data_hash() != meta["vehicle_data_hash"]:
        notes.append("vehicle data hash of the rebuilt vehicle differs from the recorded one "
                     "(file paths enter the hash); the attached files matched their SHA-256")
    scenario.duration_s = float(meta["duration_s"])
    scenario.dt_s = float(meta["dt_s"])
    x0 = np.array(json.loads(meta["initial_state"]))
    if x0.shape == scenario.x0.shape and not np.array_equal(x0, scenario.x0):
        notes.append("initial state rebuilt from the scenario differs from the recorded one; using the recorded one")
        scenario.x0 = x0
    th = run_scenario(scenario, meta["integrator"])
    return scenario, th, notes


@dataclass
class OperatingPoint:
    """Where a linear model is taken: a trimmed case, or a scenario's initial state and controls."""

    model: object
    x: np.ndarray | None
    u: np.ndarray | None
    where: str
    converged: bool = True
    trim_summary: str = ""              # the trim's one-line summary (cases only)
    message: str = ""
    linmod: dict = field(default_factory=dict)   # the case's linear-model options


def operating_point(case: str | None = None, scenario: str | None = None) -> OperatingPoint:
    """Trim ``case`` (config/cases) or take ``scenario``'s initial point (the report's linear-model procedure)."""
    if case:
        from ..analysis.cases import load_case
        from ..analysis.trim import trim
        c = load_case(case)
        r = trim(c.model, c.request, c.x_guess, c.u_guess)
        return OperatingPoint(c.model, r.x, r.u, f"case {c.name}", bool(r.converged), r.summary().splitlines()[0],
                              str(r.message), dict(c.linmod))
    sc = load_scenario(scenario)
    return OperatingPoint(sc.model, sc.x0, sc.u0, f"scenario {sc.name}")
