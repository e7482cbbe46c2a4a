"""Workflows behind the commands: run and report a scenario, record a scenario, reproduce a logged run,
the operating point of a case or scenario."""
from __future__ import annotations

import contextlib
import errno
import fcntl
import hashlib
import json
import os
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from ..analysis.run_difference import difference, largest
from ..control.interface import LawError
from ..recording import record_time_history
from ..recording.reader import read_log, time_histories
from ..recording.rerun_export import log_to_rrd
from ..recording.run_config import EVENTS_KEY, METADATA_NAME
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
                   progress=None, record_every: int = 1, controller=None, params=None) -> RunReport:
    """Simulate with each integrator in ``methods`` (default: the scenario's own); return the summary.

    Every run is also logged: an MCAP bag per integrator (what the nodes would have published,
    with the configuration and data files to reproduce it, and the run's report of clamped inputs and
    table excursions as metadata ``run_report``), its Rerun recording (.rrd) and that report as
    ``<scenario>_<method>_report.json``; ``rerun`` = "spawn" or a viewer URL also sends the first run to a
    live viewer.  A run that fails or is interrupted (Ctrl-C) keeps what it computed up to then: it is
    written like a whole run, and the report says where and why it stopped.  ``progress`` (optional): a
    callable method -> the ``progress`` callback of :func:`hsct_sim.sim.simulation.simulate`;
    ``record_every``: keep every n-th step only (a long run's memory); ``controller``: (law
    "package.module:Factory", its parameters) flown instead of the scenario's own; ``params``: parameters given
    over those of the scenario's own law (its ``controller:`` section).
    """
    scenario = load_scenario(scenario_name)
    if controller is not None:
        scenario.law, scenario.pitch_program = controller, None
    elif params:
        if scenario.law is None:        # were dropped without a word: the scenario's own flight flown as it was
            raise ValueError(f"--param {sorted(params)}: scenario {scenario_name!r} names no law (controller: "
                             "section) for them; name one with --controller MODULE:FACTORY")
        scenario.law = (scenario.law[0], {**scenario.law[1], **params})
    law = scenario.controller()                  # a law that cannot be made is an error before any run
    methods = methods or (scenario.method,)
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise ValueError(f"--out {out}: is a file, not a folder; give a folder (it is created if missing)")
    out.mkdir(parents=True, exist_ok=True)
    with output_lock(out):
        return _run_and_write(scenario, law, methods, out, rerun, progress, record_every)


@contextlib.contextmanager
def output_lock(out: Path):
    """Hold ``out`` for this process: a second run writing the same names into it at once is refused (before,
    both exited 0 listing the same files, every one of them the second run's)."""
    lock = open(out / ".hsct-sim.lock", "a+")  # noqa: SIM115 (held until the run ends, then closed)
    try:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            lock.seek(0)
            raise ValueError(f"--out {out}: another hsct-sim run is writing there ({lock.read().strip() or 'a process'}"
                             "); wait for it to finish or give another --out") from None
        lock.seek(0)
        lock.truncate()
        lock.write(f"pid {os.getpid()}")
        lock.flush()
        yield
    finally:
        lock.close()


class Outputs:
    """Each output written under a temporary name and renamed when complete, so a full disk, ``ulimit -f`` or an
    interruption never leaves a file cut mid-line under its real name; what failed is kept, not raised."""

    def __init__(self):
        self.written, self.failed = [], []

    def write(self, path: Path, writer, suffix: str | None = None) -> bool:
        """``writer(temporary path)``; then the rename. False (and the reason in ``failed``) if it failed.

        A target that is no regular file or folder (``/dev/stdout``, a pipe) is never renamed over: the finished
        temporary is copied into it, so a write error (``/dev/full``) is still seen.
        """
        special = path.exists() and not (path.is_file() or path.is_dir())
        # The temporary has the real name, in a folder of its own beside it: a bag folder names its .mcap after
        # itself (was ".partial-<pid>.<name>_0.mcap" in the finished bag, a hidden file its metadata listed).
        folder = Path(tempfile.mkdtemp(prefix=".hsct-sim-")) if special else path.parent / f".partial-{os.getpid()}"
        suffix = path.suffix if suffix is None else suffix      # what a writer may take the format from
        tmp = folder / f"{path.stem}{suffix}"
        try:
            folder.mkdir(exist_ok=True)
            writer(tmp)
            if special:
                with open(path, "wb") as target:
                    target.write(tmp.read_bytes())
            else:
                if tmp.is_dir() and path.is_dir() and not path.is_symlink():
                    shutil.rmtree(path)             # a bag folder of an earlier run of the same name
                os.replace(tmp, path)
            shutil.rmtree(folder, ignore_errors=True)
        except (OSError, ValueError) as exc:
            reason = f"{exc.strerror}" if isinstance(exc, OSError) and exc.strerror else str(exc)
            if isinstance(exc, OSError) and exc.errno == errno.EFBIG:
                reason = "file too large (beyond the file-size limit, ulimit -f)"
            self.failed.append(f"{path}: {reason}")
            shutil.rmtree(folder, ignore_errors=True)
            return False
        self.written.append(path)
        return True


def _run_and_write(scenario, law, methods, out, rerun, progress, record_every) -> RunReport:
    runs, stopped, interrupted = {}, None, False
    for m in methods:
        try:
            runs[m] = run_scenario(scenario, m, progress(m) if progress else None, record_every, law)
        except (SimulationError, SimulationInterrupted, LawError) as exc:
            stopped, interrupted = f"{m}: {exc}", isinstance(exc, SimulationInterrupted)
            if len(exc.partial.time_s):
                runs[m] = exc.partial
            break
    files, notes = Outputs(), []

    def bag_writer(th, bag):
        def write(tmp):
            rec = record_time_history(th, scenario, tmp, extra_metadata={"run_report": run_report(th)}, commands=True,
                                      clock=True, on_error=lambda text: None)
            if not rec.ok:
                raise ValueError(rec.error.replace(str(tmp), str(bag)).replace(tmp.name, bag.name)
                                 .removesuffix("; simulation continues without logging"))
        return write

    for m, th in runs.items():
        files.write(out / f"{scenario.name}_{m}.csv", lambda tmp, th=th: th.to_csv(
            tmp, si=scenario.vehicle.display_units == "SI"))
        files.write(out / f"{scenario.name}_{m}_report.json",
                    lambda tmp, th=th: tmp.write_text(json.dumps(run_report(th), indent=1) + "\n"))
        bag = out / f"{scenario.name}_{m}_bag"
        if files.write(bag, bag_writer(th, bag)):
            files.write(out / f"{scenario.name}_{m}.rrd", lambda tmp, bag=bag: log_to_rrd(bag, tmp))
    if rerun and runs:
        log_to_rrd(out / f"{scenario.name}_{next(iter(runs))}_bag", spawn=rerun == "spawn",
                   connect=None if rerun == "spawn" else rerun)
    whole = {m: th for m, th in runs.items() if len(th.time_s) > 1}
    if whole:
        files.write(out / f"{scenario.name}.png",
                    lambda tmp: plot_responses(whole, tmp, scenario.description, **responses_for(scenario, whole)))
    elif runs:
        notes.append(f"no plot: the run has {max(len(th.time_s) for th in runs.values())} recorded sample(s)")
    text = summary(scenario, runs) if runs else f"{scenario.name}: nothing computed"
    text += "\n\nwrote:\n" + "\n".join(f"  {p}" for p in files.written)
    text += "".join(f"\nnot written: {n}" for n in files.failed)
    text += "".join(f"\nlog not written: {n}" for n in notes)
    if files.failed and stopped is None:
        stopped = f"{len(files.failed)} output(s) not written: " + "; ".join(files.failed)
    return RunReport(text, stopped, interrupted)


def run_report(th) -> dict:
    """A run's report of what it bent or could not do: clamped inputs, table excursions, warnings, stop."""
    keys = ("inputs_clamped", "table_excursions", "table_lookups_outside", "warnings", "stopped")
    return {k: th.meta.get(k) for k in keys}


def record_scenario(scenario, path, method: str | None = None, **options):
    """Simulate a scenario and record it; returns (TimeHistory, Recorder)."""
    th = run_scenario(scenario, method)
    return th, record_time_history(th, scenario, path, **options)


def reproduce(log, work_dir=None):
    """Re-run a logged run from its MCAP alone: returns (Scenario, TimeHistory, notes).

    The vehicle is rebuilt from the attached data files (checked against their
    recorded hashes), the scenario from the recorded YAML, and the run uses the
    recorded integrator, step and duration.  ``notes`` lists anything that
    differs from the recording's set-up (e.g. the installed data changed).

    A node's run that a service restarted (a Trim with ``apply``, a Reset: the
    ``/hsct/sim/events`` the bag holds) is re-flown as the node flew its last run
    (the one the log's time histories are): from the state and inputs the last
    event restarted it from, with the inputs the node recorded as applied
    (``controls/applied``) at each step, whoever commanded them.
    """
    data = read_log(log) if not hasattr(log, "metadata") else log
    # A cut or damaged log was "not a log hsct_sim wrote" or "refh/earth.yaml is not attached": say why it is missing
    cut = "" if data.complete else f" in the part read: the log is cut short or damaged ({data.stopped_at})"
    meta = data.metadata.get(METADATA_NAME)
    if not meta:
        raise ValueError(f"{data.path}: no {METADATA_NAME} metadata record" + (cut or "; not a log hsct_sim wrote"))
    notes = []
    work = Path(work_dir or tempfile.mkdtemp(prefix="hsct_reproduce_"))
    expected = json.loads(meta["vehicle_files"])
    for name, sha in expected.items():
        blob = data.attachments.get(name)
        if blob is None:
            raise ValueError(f"{data.path}: vehicle data file {name} is not attached{cut}")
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
    events = run_events(data)
    if events:
        return scenario, _refly_last_run(data, scenario, meta["integrator"], events[-1], notes), notes
    th = run_scenario(scenario, meta["integrator"])
    return scenario, th, notes


def _refly_last_run(data, scenario, method: str, event: dict, notes: list):
    """The node's last run again: from ``event``'s state and inputs, with the logged applied inputs of each step."""
    from ..core.turbulence import DrydenTurbulence
    from ..sim.simulation import simulate
    model = scenario.model
    for kind, names in (("state", model.state_names), ("input", model.input_names)):
        if event[f"{kind}_names"] != list(names):
            raise ValueError(f"{data.path}: the {event['service']} event's {kind} names "
                             f"{event[f'{kind}_names']} are not the rebuilt model's {list(names)}")
    logged = time_histories(data)
    if "time_s" not in logged:
        raise ValueError(f"{data.path}: no flight state of the run after its {event['service']} event")
    t0, dt = float(event["time_s"]), scenario.dt_s
    steps = np.rint((logged["time_s"] - t0) / dt).astype(int)
    missing = [n for n in model.input_names if n not in logged]
    if missing:
        notes.append(f"no applied inputs logged for {', '.join(missing)}: held at the {event['service']} event's")
    u = np.full((int(steps[-1]) + 1, model.n_inputs), np.nan)
    u[0] = event["inputs"]
    for i, name in enumerate(model.input_names):
        if name in logged:
            u[steps, i] = logged[name]
    # A step without a logged applied message (a decimated topic) holds the inputs of the step before.
    for k in range(1, len(u)):
        u[k] = np.where(np.isnan(u[k]), u[k - 1], u[k])
    turbulence = DrydenTurbulence(seed=scenario.turbulence_seed) if scenario.dryden else None   # reseeded by a reset
    th = simulate(model, np.asarray(event["state"], float), lambda t: u[min(int(round(t / dt)), len(u) - 1)],
                  steps[-1] * dt, dt, method, scenario.wind_ned_fps, turbulence, sensor_names=scenario.sensor_names)
    th.time_s = th.time_s + t0
    return th


def reproduce_text(log) -> str:
    """``hsct-sim run --from-log``: re-fly a logged run (:func:`reproduce`) and say how its states compare."""
    data = read_log(log)
    _, again, notes = reproduce(data)
    logged = time_histories(data)
    events = run_events(data)
    start = (f"from its last {events[-1]['service']} (epoch {events[-1]['epoch']}, t = {events[-1]['time_s']:g} s)"
             if events else "from its scenario's initial state")
    lines = [f"{data.path}: re-flown {start}, {len(again.time_s)} steps"]
    names = [n for n in again.state_names if n in logged]
    if len(logged.get("time_s", ())) != len(again.time_s) or not names:
        lines.append(f"the log has {len(logged.get('time_s', ()))} flight states of the run: not compared")
    else:
        diff = largest(difference(logged[n], again.states[:, 0, again.state_names.index(n)], ("log", "re-flown run"),
                                  n) for n in names)
        lines.append(f"largest state difference {diff} against the logged states ({len(names)} states)")
    return "\n".join(lines + [f"note: {n}" for n in notes])


def run_events(log) -> list:
    """The resets and applied trims of a node's run, in order (dicts: service, request, epoch, time_s, state,
    inputs): the log's ``/hsct/sim/events`` messages, else its events metadata record (a bag the recorder node
    closed)."""
    from ..recording import topics as T
    data = read_log(log) if not hasattr(log, "metadata") else log
    if T.EVENTS in data.topics:
        texts = list(dict.fromkeys(m.data for _, m in data.decoded(T.EVENTS)))
        return [json.loads(t) for t in texts]
    record = data.metadata.get(EVENTS_KEY, {}).get(EVENTS_KEY)
    return json.loads(record) if record else []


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
