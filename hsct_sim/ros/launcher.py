"""Start, watch and cleanly stop the nodes of a scenario (``hsct-sim launch``); rclpy imported (for the nodes it
forks), never initialised.

The PyPI wheels of ROS 2 have no ``ros2 launch``; this is the small part of it the project needs.
A launch configuration is one standard ROS 2 parameter file with a section per node
(``/hsct/dynamics``, ``/hsct/controller``, ``/hsct/recorder``); each node to start (:func:`plan`) is forked from
this process once it imported the nodes' modules (:class:`ForkedNode`) and runs its module's ``main`` with
``--ros-args [--params-file FILE] [-p name:=value ...]``, the command line ``python -m hsct_sim.ros.<node>_node``
would be given (:meth:`Launch.arguments`; a plain scenario name has no file: its parameters are all ``-p``; nothing
is written to /tmp).
On a full ROS 2 installation ``ros2 launch hsct_sim hsct_sim.launch.py config:=FILE`` does the same.

* DDS stays on loopback (:mod:`hsct_sim.ros.environment`: the shipped Fast DDS profile) unless the caller
  chose a discovery range or a profile;
* the dynamics node alone (a plain scenario name, or ``skip`` the others) runs until Ctrl-C, SIGTERM or
  the time-out and writes nothing; an external controller then drives it;
* a plain scenario name whose scenario has a law of its own (a ``daveml_law:`` or ``controller:`` section:
  the NESC F-16 cases) starts the controller too, flying that law (its ``scenario`` parameter) in lockstep
  from the scenario's initial state for the scenario's duration, as ``hsct-sim run`` flies it;
* the run is complete when the controller exits 0 (it exits after ``exit_after_s``); the others
  are then stopped with SIGINT (each exits within 2 s; the recorder closes its bag), SIGTERM after
  a grace period, SIGKILL last;
* the recorder writes the results (:func:`hsct_sim.ros.run_results.write_results`: CSV, PNG, Rerun recording,
  summary) from its closed bag when the controller reports the run complete, before the controller exits (so
  ``ros2 launch`` gives the same results); where it did not (a time-out, Ctrl-C), they are written here from
  its bag once it stopped;
* a node that exits on its own with an error stops the launch (exit status 1) and is named.
"""
from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from importlib import import_module
from pathlib import Path

import yaml

from ..core.config_io import config_dir, parse_yaml
from ..core.errors import HsctSimError
from ..core.tables import DataFileError
from .environment import describe, ros_environment
from .shutdown import STOP_SIGNALS

READY_LINE = "recorder: ready"    # hsct_sim.ros.recorder_node.READY_LINE (not imported: it needs rclpy)
RESULTS_LINE = "recorder: results written"      # hsct_sim.ros.recorder_node.RESULTS_LINE
NODE_MODULES = {"dynamics": "hsct_sim.ros.dynamics_node", "recorder": "hsct_sim.ros.recorder_node",
                "controller": "hsct_sim.ros.controller_node"}
START_ORDER = ("dynamics", "recorder", "controller")
STOP_ORDER = ("controller", "recorder", "dynamics")
NAMESPACE = "/hsct"


class LaunchError(HsctSimError, RuntimeError):
    pass


def launch_configs() -> list:
    """Names of the launch configurations shipped in config/ros."""
    return sorted(p.stem for p in (config_dir() / "ros").glob("*.yaml"))


@dataclass
class LaunchConfig:
    """What ``hsct-sim launch NAME`` starts from: a parameter file (None for a plain scenario name) and the
    parameters of each node it has a section for."""
    path: Path | None
    sections: dict
    name: str = ""


def resolve(name_or_path: str) -> LaunchConfig:
    """A launch configuration: a path, a name in config/ros, or a plain scenario name (the dynamics node alone,
    its scenario given on its command line: nothing is written to disk)."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml") and p.exists():
        return LaunchConfig(p, node_sections(p), p.stem)
    candidate = config_dir() / "ros" / f"{name_or_path}.yaml"
    if candidate.exists():
        return LaunchConfig(candidate, node_sections(candidate), name_or_path)
    scenario = config_dir() / "scenarios" / f"{name_or_path}.yaml"
    if scenario.exists():
        return LaunchConfig(None, scenario_sections(scenario), name_or_path)
    raise LaunchError(f"no launch configuration {name_or_path!r}: not a file, not in {config_dir() / 'ros'} "
                      f"({', '.join(launch_configs())}), not a scenario in {config_dir() / 'scenarios'}")


def scenario_sections(path: Path) -> dict:
    """The node sections of a plain scenario name: the dynamics node on the scenario; with the scenario's own
    law, the controller flying it in lockstep (reset to the initial state) until the scenario's duration."""
    name = path.stem
    try:
        data = parse_yaml(path.read_text(encoding="utf-8"), str(path)) or {}
    except (OSError, UnicodeDecodeError, DataFileError) as exc:
        raise LaunchError(f"{path}: not a readable scenario: {exc}") from None
    if not isinstance(data, dict) or (data.get("daveml_law") is None and data.get("controller") is None):
        return {"dynamics": {"scenario": name}}
    duration = (data.get("integration") or {}).get("duration_s")
    if isinstance(duration, bool) or not isinstance(duration, (int, float)) or not duration > 0:
        raise LaunchError(f"{path}: field 'integration.duration_s' must be a positive number for its law to be "
                          f"flown through the nodes, got {duration!r}")
    return {"dynamics": {"scenario": name, "lockstep": True, "stop_at_s": float(duration)},
            "controller": {"scenario": name, "trim.option": "none", "use_sim_time": True,
                           "exit_after_s": float(duration)}}


def node_sections(path) -> dict:
    """{node: parameters} of a ROS 2 parameter file (or of a :class:`LaunchConfig`), for the nodes this launcher knows."""
    if isinstance(path, LaunchConfig):
        return path.sections
    path = Path(path)
    try:
        data = parse_yaml(path.read_text(encoding="utf-8"), str(path)) or {}
    except (OSError, UnicodeDecodeError, DataFileError) as exc:
        raise LaunchError(f"{path}: not a readable ROS 2 parameter file: {exc}") from None
    if not isinstance(data, dict):
        raise LaunchError(f"{path}: not a ROS 2 parameter file (top level must map node names)")
    out = {}
    for key, section in data.items():
        name = str(key).strip("/").split("/")[-1]
        if name not in NODE_MODULES:
            raise LaunchError(f"{path}: unknown node section {key!r}; nodes are {', '.join(NODE_MODULES)}")
        if not isinstance(section, dict) or "ros__parameters" not in section:
            raise LaunchError(f"{path}: section {key!r} needs ros__parameters")
        out[name] = section["ros__parameters"] or {}
    if "dynamics" not in out:
        raise LaunchError(f"{path}: no /hsct/dynamics section")
    return out


@dataclass
class Options:
    """The launcher's flags (``hsct-sim launch --help``); each one is honoured in every form of the command
    (a configuration name, a parameter file, a scenario name) or refused by :func:`plan` with the reason."""
    record: bool = False
    out: str | None = None
    foxglove_port: int | None = None
    foxglove_host: str = "127.0.0.1"
    dynamics_only: bool = False
    no_controller: bool = False
    no_recorder: bool = False
    lockstep: bool | None = None
    real_time_factor: float | None = None


def plan(config: LaunchConfig, opts: Options) -> tuple:
    """(nodes to start in start order, {node: parameter overrides}) of a configuration and the flags.

    The recorder starts where the configuration has one (unless --no-recorder or --dynamics-only) and whenever
    --record, --out or --foxglove asks for it (it writes the bag and serves Foxglove); its scenario is the
    dynamics node's.  Contradictory flags are an error that says which.
    """
    wants_recorder = [f for f, on in (("--record", opts.record), ("--out", opts.out is not None),
                                      ("--foxglove", opts.foxglove_port is not None)) if on]
    if opts.no_recorder and wants_recorder:
        raise LaunchError(f"--no-recorder contradicts {', '.join(wants_recorder)} (the recorder writes the bag "
                          f"and serves Foxglove)")
    if opts.real_time_factor is not None and opts.real_time_factor < 0:
        raise LaunchError("--rtf must be positive (use --free-run for as fast as possible)")
    sections = config.sections
    nodes = {"dynamics"}
    if "controller" in sections and not (opts.no_controller or opts.dynamics_only):
        nodes.add("controller")
    if wants_recorder or ("recorder" in sections and not (opts.no_recorder or opts.dynamics_only)):
        nodes.add("recorder")
    overrides = {n: {} for n in NODE_MODULES}
    if opts.real_time_factor is not None:
        overrides["dynamics"]["real_time_factor"] = float(opts.real_time_factor)
    if opts.lockstep is not None:
        overrides["dynamics"]["lockstep"] = bool(opts.lockstep)
    if "recorder" in nodes:
        rec = overrides["recorder"]
        if "recorder" not in sections:      # a recorder the file does not configure: the dynamics node's scenario
            rec["scenario"] = str(sections["dynamics"].get("scenario", "yaw_doublet"))
            rec["out_dir"] = "results"
        if opts.out is not None:
            rec["out_dir"] = opts.out
        if opts.foxglove_port is not None:
            # The recorder subscribes to every topic already: it serves them (hsct_sim.recording.foxglove_live).
            rec.update(foxglove_port=int(opts.foxglove_port), foxglove_host=opts.foxglove_host)
    return [n for n in START_ORDER if n in nodes], {n: o for n, o in overrides.items() if o}


def _param_arg(name, value) -> str:
    return f"{name}:={yaml.safe_dump(value, default_flow_style=True).strip().removesuffix('...').strip()}"


@dataclass
class NodeProcess:
    name: str
    popen: subprocess.Popen | ForkedNode
    lines: list = field(default_factory=list)
    ready: threading.Event = field(default_factory=threading.Event)
    thread: threading.Thread | None = None


class ForkedNode:
    """A node process forked from the launcher once it has imported the nodes' modules, used like a Popen (pid,
    stdout, poll, wait, send_signal, returncode).  A node started as a new interpreter spends 1.5 s of CPU of its
    1.6-2 s start importing (measured); forked, the launcher's one import serves all of them.

    The child: its own session, the stop signals blocked until the node takes them over (as
    :func:`~hsct_sim.ros.shutdown.block_stop_signals` gives a new interpreter), its output to the pipe the launcher
    reads, the launch's environment, and ``gate`` (a pipe's read end, or None): the node's start waits for a byte
    there (the controller, until the recorder hears the dynamics node); a stop signal while it waits ends it, 0.
    """

    def __init__(self, main, argv: list, env: dict, gate: int | None = None, not_its=()):
        read_fd, write_fd = os.pipe()
        for stream in (sys.stdout, sys.stderr):
            stream.flush()                        # nothing of the launcher's buffers written again by the child
        self.pid = os.fork()
        if self.pid == 0:                         # the child: never returns
            status = 1
            try:
                for fd in (read_fd, *not_its):    # the launcher's ends of its pipes and the others' outputs
                    os.close(fd)
                status = _forked_child(main, argv, env, write_fd, gate)
            finally:
                os._exit(status)
        os.close(write_fd)
        self.stdout = os.fdopen(read_fd, "r", encoding="utf-8", errors="replace")
        self.returncode = None

    def poll(self):
        if self.returncode is None:
            pid, status = os.waitpid(self.pid, os.WNOHANG)
            if pid:
                self.returncode = os.waitstatus_to_exitcode(status)
        return self.returncode

    def wait(self, timeout=None):
        end = None if timeout is None else time.monotonic() + timeout
        while self.poll() is None:
            if end is not None and time.monotonic() > end:
                raise subprocess.TimeoutExpired(f"pid {self.pid}", timeout)
            time.sleep(0.01)
        return self.returncode

    def send_signal(self, sig):
        if self.poll() is None:
            os.kill(self.pid, sig)


def _forked_child(main, argv, env, out_fd, gate) -> int:
    """The forked node's life (see :class:`ForkedNode`): its status."""
    from . import shutdown
    os.setsid()
    os.dup2(out_fd, 1)
    os.dup2(out_fd, 2)
    os.close(out_fd)
    for stream in (sys.stdout, sys.stderr):
        stream.reconfigure(line_buffering=True)     # the launcher echoes each line as it comes
    os.environ.clear()
    os.environ.update(env)
    for s in STOP_SIGNALS:
        signal.signal(s, signal.SIG_DFL)            # the launcher's handlers are not the node's
    if gate is not None:
        import select
        while not select.select([gate], [], [], 0.05)[0]:
            if set(signal.sigpending()) & set(STOP_SIGNALS):
                return 0                            # stopped before it started: nothing was opened
        os.close(gate)
    shutdown.install()                              # takes the pending signals over, as a new interpreter's start does
    sys.argv = list(argv)
    return main(argv)


class Launch:
    def __init__(self, config, nodes=None, overrides: dict | None = None, domain_id=None,
                 timeout_s: float = 0.0, echo=True):
        self.config = config if isinstance(config, LaunchConfig) else resolve(str(config))
        self.sections = self.config.sections
        self.overrides = overrides or {}
        self.nodes = list(nodes) if nodes is not None else [n for n in START_ORDER if n in self.sections]
        self.env = ros_environment(domain_id=domain_id)
        self.timeout_s = timeout_s
        self.echo = echo
        self.procs: dict[str, NodeProcess] = {}
        self._print_lock = threading.Lock()
        self.ready_timeout_s = 30.0

    def command(self, node: str) -> list:
        """The node's command line as ``python -m`` would run it (the forked node is given its :meth:`arguments`)."""
        return [sys.executable, "-m", NODE_MODULES[node], *self.arguments(node)]

    def arguments(self, node: str) -> list:
        """The node's arguments: its section of the file (if the file has one), then each parameter given
        otherwise (a scenario name's, the flags') as ``-p name:=value``."""
        cmd = ["--ros-args"]
        if self.config.path is not None and node in self.sections:
            cmd += ["--params-file", str(self.config.path)]
        given = dict(self.sections.get(node, {})) if self.config.path is None else {}
        given.update(self.overrides.get(node, {}))
        for name, value in given.items():
            cmd += ["-p", _param_arg(name, value)]
        return cmd

    def _pump(self, proc: NodeProcess):
        for raw in proc.popen.stdout:
            line = raw.rstrip("\n")
            proc.lines.append(line)
            if line.strip() == READY_LINE:
                proc.ready.set()
            if self.echo:
                with self._print_lock:
                    print(f"[{proc.name}] {line}", flush=True)

    def start(self):
        """Every node at once, forked after one import of their modules (:class:`ForkedNode`), all before any
        thread of the launcher's starts: forked beside running
        threads, a child could inherit a lock one of them held.  The controller starts commanding once the recorder
        hears the dynamics node (its gate opened at the recorder's ready line), or 0.3 s after the dynamics node
        without a recorder (its services created before clients look for them)."""
        mains = {n: import_module(NODE_MODULES[n]).main for n in self.nodes}
        gate = os.pipe() if "controller" in self.nodes else None
        for node in self.nodes:
            # Forked with SIGINT/SIGTERM blocked: one sent before the node took them over waits for it.  Here too,
            # until the child is in self.procs: an interrupt between fork and that would leave it an orphan.
            with _stop_signals_held():
                outputs = [p.popen.stdout.fileno() for p in self.procs.values()]
                gate_ends = [] if gate is None else [gate[1]] if node == "controller" else list(gate)
                blocked = signal.pthread_sigmask(signal.SIG_BLOCK, STOP_SIGNALS)
                try:
                    popen = ForkedNode(mains[node], [f"{node}_node", *self.arguments(node)], self.env,
                                       gate[0] if node == "controller" else None, outputs + gate_ends)
                finally:
                    signal.pthread_sigmask(signal.SIG_SETMASK, blocked)
                self.procs[node] = NodeProcess(node, popen)
        if gate is not None:
            os.close(gate[0])
        for proc in self.procs.values():
            proc.thread = threading.Thread(target=self._pump, args=(proc,), daemon=True)
            proc.thread.start()
        if gate is not None:
            recorder = self.procs.get("recorder")
            if recorder is None:
                time.sleep(0.3)
            elif not recorder.ready.wait(self.ready_timeout_s):
                self._say(f"recorder not ready after {self.ready_timeout_s:g} s; starting the controller anyway")
            os.write(gate[1], b"g")
            os.close(gate[1])

    def stop(self, grace_s: float = 15.0) -> None:
        """SIGINT each running node in stop order, then SIGTERM, then SIGKILL."""
        for node in STOP_ORDER:
            proc = self.procs.get(node)
            if proc is None or proc.popen.poll() is not None:
                continue
            for sig, wait in ((signal.SIGINT, grace_s), (signal.SIGTERM, 5.0), (signal.SIGKILL, 5.0)):
                try:
                    proc.popen.send_signal(sig)
                except ProcessLookupError:
                    break
                try:
                    proc.popen.wait(timeout=wait)
                    break
                except subprocess.TimeoutExpired:
                    self._say(f"{node} did not stop after {sig.name}")
        for proc in self.procs.values():
            if proc.thread is not None:
                proc.thread.join(timeout=2.0)
            if proc.popen.stdout is not None and not (proc.thread and proc.thread.is_alive()):
                proc.popen.stdout.close()        # the pump has read it to the end

    def _say(self, text, who="launch"):
        if self.echo:
            with self._print_lock:
                for line in text.splitlines():
                    print(f"[{who}] {line}", flush=True)

    def write_results(self, status: int) -> int:
        """With a recorder: its results from its closed bag (see the module docstring); the launch's status."""
        if "recorder" not in self.procs:
            return status
        if any(line.strip() == RESULTS_LINE for line in self.procs["recorder"].lines):
            return status               # the recorder wrote them when the controller said the run was complete
        from .run_results import write_results
        params = {**self.sections.get("recorder", {}), **self.overrides.get("recorder", {})}
        try:
            self._say(write_results(params), "results")
        except KeyboardInterrupt:
            self._say("interrupted: results not written")
            return 130
        except Exception as exc:  # the bag is there whatever went wrong here: say so, fail the launch
            self._say(f"results not written: {type(exc).__name__}: {exc}")
            return status or 1
        return status

    def run(self) -> int:
        """Start, watch until complete (controller done), failed, timed out or interrupted; stop; status."""
        domain = self.env.get("ROS_DOMAIN_ID", "0")
        self._say(f"{self.config.path or self.config.name}: starting {', '.join(self.nodes)} "
                  f"(ROS_DOMAIN_ID={domain}, {describe(self.env)})")
        t0 = time.monotonic()
        main = threading.current_thread() is threading.main_thread()
        previous = signal.signal(signal.SIGTERM, _raise_interrupt) if main else None   # SIGTERM stops the nodes too
        try:
            try:
                status = self._watch(t0)
            finally:
                with _stop_signals_held(raise_after=False):     # a second Ctrl-C must not leave a node running
                    self.stop()
            return self.write_results(status)
        finally:
            if main:
                signal.signal(signal.SIGTERM, previous)

    def _watch(self, t0) -> int:
        """Start the nodes and watch them until complete, failed, timed out or interrupted; the status."""
        status = 0
        try:
            self.start()
            while True:
                done = False
                for name, proc in self.procs.items():
                    rc = proc.popen.poll()
                    if rc is None:
                        continue
                    if name == "controller" and rc == 0:
                        self._say("controller finished: run complete")
                        done = True
                        break
                    self._say(f"{name} exited with status {rc}" + ("" if rc else " before the run was complete"))
                    status = 1
                    done = True
                    break
                if done:
                    break
                if self.timeout_s and time.monotonic() - t0 > self.timeout_s:
                    self._say(f"time-out after {self.timeout_s:g} s")
                    status = 0 if "controller" not in self.procs else 1
                    break
                time.sleep(0.1)
        except KeyboardInterrupt:
            self._say("interrupted: stopping")
            status = 130
        return status


def _raise_interrupt(signum, _frame):
    raise KeyboardInterrupt


@contextlib.contextmanager
def _stop_signals_held(raise_after: bool = True):
    """SIGINT/SIGTERM in the block are kept and raised (KeyboardInterrupt) as it ends (or dropped: a stop
    signal while the nodes are being stopped asks for what is happening already).

    Not a signal mask: Python runs handlers in the main thread whichever thread the kernel picked (the pumps').
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    arrived = []
    previous = {s: signal.signal(s, lambda signum, _frame: arrived.append(signum)) for s in STOP_SIGNALS}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
    if arrived and raise_after:
        raise KeyboardInterrupt(signal.Signals(arrived[0]).name)

