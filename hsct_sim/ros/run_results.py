"""The results of a run on the ROS 2 nodes, from the recorder's closed bag alone; no rclpy import.

The recorder node writes these when the controller reports the run complete (a stop signal only closes its
bag, so it stops within the 2 s every node has, issue 14); otherwise ``hsct-sim launch`` writes them, in its
own process, into the recorder's ``out_dir``:
``<scenario>_ros.csv`` (the library's CSV layout), a PNG of the main responses, a Rerun recording
``<scenario>_ros.rrd`` and a summary (``hsct-sim run``'s), and with ``compare_with_library`` it runs
the library's own simulation and reports the largest difference of every state.  The bag is read
back with :func:`hsct_sim.recording.time_histories` (the one message-to-time-history converter); its
VehicleInfo names the states and inputs.  The recorder's own parameters say what to write.
"""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np

from ..analysis.run_difference import difference, largest
from ..recording.messages import FLIGHT_STATE_SIGNALS
from .config import ParameterSpec

#: The recorder's parameters that say where the bag is and what to write from it (hsct_sim.ros.recorder_node).
PARAMETERS = (
    ParameterSpec("out_dir", "string", "results", "folder of the bag and of the results written from it"),
    ParameterSpec("scenario", "string", "", "scenario of the run (names, bag metadata, summary, comparison); '': none"),
    ParameterSpec("compare_with_library", "bool", False, "the results written from the bag (hsct-sim launch) also "
                  "run the library's simulation and compare"),
    ParameterSpec("mcap", "bool", True, "keep the MCAP bag once the results are written from it"),
)

# FlightState fields the reader also returns under their message names (altitude_ft = h, ...): not CSV columns.
_FIELD_ALIASES = set(FLIGHT_STATE_SIGNALS) - set(FLIGHT_STATE_SIGNALS.values())
_NOT_OUTPUTS = _FIELD_ALIASES | {"time_s", "gust_u_fps", "gust_v_fps", "gust_w_fps", "real_time_factor"}


def stem(scenario: str) -> str:
    """What names the bag and every result file: the scenario's name, ``run`` without one."""
    return Path(scenario or "run").stem


def bag_dir(out_dir, scenario: str) -> Path:
    """The recorder's bag: ``<out_dir>/<stem>_ros_bag``."""
    return Path(out_dir) / f"{stem(scenario)}_ros_bag"


def time_history_of(h: dict, info):
    """The TimeHistory of a log's named arrays (:func:`hsct_sim.recording.time_histories`) and its VehicleInfo."""
    from ..sim.simulation import TimeHistory
    states, inputs = tuple(info.state_names), tuple(info.input_names)
    n = len(h["time_s"])
    x = np.column_stack([h[s] for s in states])[:, None, :]
    u = np.column_stack([h.get(i, np.full(n, np.nan)) for i in inputs])[:, None, :]
    skip = _NOT_OUTPUTS | set(states) | set(inputs)
    outputs = {k: np.asarray(v, dtype=float)[:, None] for k, v in h.items() if k not in skip}
    return TimeHistory(np.asarray(h["time_s"]), x, u, outputs, states, tuple(info.state_units), inputs,
                       {"source": "ros", "dt_s": info.dt_s})


def _recorded_run(bag: Path):
    """(the last run in the bag (after the last reset, paused repeats left out) as a TimeHistory, the log, its time
    histories), or None.

    A bag the recorder never closed (killed: no metadata.yaml, the MCAP cut) gives what it holds readable.
    """
    from ..recording import read_log, time_histories
    if not bag.is_dir() or not any(bag.glob("*.mcap")):
        return None
    try:
        log = read_log(bag)
    except (OSError, ValueError):
        return None
    infos = [m for topic in log.topics_of_type("/VehicleInfo")[:1] for _, m in log.decoded(topic)]
    if not infos:
        return None
    h = time_histories(log)
    if not len(h.get("time_s", ())):
        return None
    th = time_history_of(h, infos[-1])
    th.meta["scenario"] = str(infos[-1].scenario)       # what was flown (the summary's title)
    return th, log, h


def write_results(recorder_params: dict) -> str:
    """Write the run's CSV, Rerun recording, PNG and summary from the closed bag; returns what to print.

    ``recorder_params``: the recorder's parameters of the run (:data:`PARAMETERS`; the defaults for
    those not given); with ``mcap`` false the bag is removed once the results are written.
    """
    p = {spec.name: recorder_params.get(spec.name, spec.default) for spec in PARAMETERS}
    out_dir, scenario = Path(str(p["out_dir"])), str(p["scenario"] or "")
    compare, keep_bag = bool(p["compare_with_library"]), bool(p["mcap"])
    bag = bag_dir(out_dir, scenario)
    recorded = _recorded_run(bag)
    if recorded is None:
        return f"nothing recorded in {bag}"
    th, log, h = recorded
    name = stem(scenario)
    lines = [f"{len(th.time_s)} steps, t = {th.time_s[0]:g} .. {th.time_s[-1]:g} s"]
    if not (bag / "metadata.yaml").exists():
        lines.append(f"note: the recorder did not close {bag} (killed?): these results are what the cut bag holds, "
                     f"up to t = {th.time_s[-1]:g} s")
    written = [bag] if keep_bag else []
    written.append(_rerun_recording(log, h, out_dir / f"{name}_ros.rrd", lines))
    del log, h              # the messages: as many as the run's steps times its topics
    sc = None
    if scenario:
        from ..sim.scenario import load_scenario
        sc = load_scenario(scenario)
        if tuple(sc.model.input_names) == th.input_names:
            th.input_units = tuple(sc.model.input_units)       # the CSV header's units (TAU in %)
    if not keep_bag:
        shutil.rmtree(bag, ignore_errors=True)
    csv = out_dir / f"{name}_ros.csv"
    th.to_csv(csv, si=sc is not None and sc.vehicle.display_units == "SI")
    written.append(csv)
    runs = {"ros": th}
    if sc is not None and compare:
        from ..control.laws import example_law
        from ..sim.scenario import run_scenario
        # The law the launched controller flies (the scenario's maneuvers and program, or its controller:),
        # under the same sampling contract: the library's run equals the nodes' in states and outputs.
        lib = run_scenario(sc, controller=sc.controller() if sc.law else example_law(sc.law_setup(), sc.source))
        n = min(len(lib.time_s), len(th.time_s))
        if n and np.allclose(lib.time_s[:n], th.time_s[:n]):
            runs_named = ("nodes", "library")
            worst = largest(difference(th.states[:n, 0, i], lib.states[:n, 0, i], runs_named, name)
                            for i, name in enumerate(th.state_names))
            beta = difference(np.degrees(th["beta_rad"][:n, 0]), np.degrees(lib["beta_rad"][:n, 0]), runs_named)
            lines.append(f"compared with the library's own simulation over {n} steps: largest state difference "
                         + (f"{worst.largest:.3g} ({worst.signal})" if worst.first_missing is None else str(worst))
                         + (f"; beta {beta.largest:.3g} deg" if beta.first_missing is None else f"; beta {beta}"))
            runs["library"] = lib
        else:
            lines.append("library comparison skipped: the recorded times do not start where the scenario does")
    if sc is not None and all(k in th.outputs for k in ("beta_rad", "nz_g")):
        from ..report.plotting import plot_responses, responses_for
        from ..report.summary import summary
        lines.append(summary(sc, runs))
        png = out_dir / f"{name}_ros.png"
        plot_responses(runs, png, f"{sc.description} (ROS 2 nodes)", **responses_for(sc, runs))
        written.append(png)
    lines.append("wrote:\n" + "\n".join(f"  {p}" for p in written if p is not None))
    return "\n".join(lines)


def _rerun_recording(log, histories: dict, rrd: Path, lines):
    """The bag (read already, with its time histories) as a Rerun recording (3D aircraft, flight path, time series),
    or None with the reason."""
    try:
        from ..recording.rerun_export import log_to_rrd
        log_to_rrd(log, rrd, histories=histories)
        return rrd
    except Exception as exc:  # the viewer file is a convenience: never lose the run over it
        lines.append(f"Rerun recording not written: {exc}")
        return None
