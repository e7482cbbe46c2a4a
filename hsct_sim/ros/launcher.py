"""Start, watch and cleanly stop the nodes of a scenario (``hsct-sim launch``); no rclpy import.

The PyPI wheels of ROS 2 have no ``ros2 launch``; this is the small part of it the project needs.
A launch configuration is one standard ROS 2 parameter file with a section per node
(``/hsct/dynamics``, ``/hsct/controller``, ``/hsct/recorder``); each node present is started as
``python -m hsct_sim.ros.<node>_node --ros-args --params-file FILE [-p name:=value ...]``.
On a full ROS 2 installation ``ros2 launch hsct_sim hsct_sim.launch.py config:=FILE`` does the same.

* discovery stays on loopback: ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST unless the caller set it;
* the dynamics node alone (a plain scenario name, or ``skip`` the others) runs until Ctrl-C, SIGTERM or
  the time-out and writes nothing; an external controller then drives it;
* the run is complete when the controller exits 0 (it exits after ``exit_after_s``); the others
  are then stopped with SIGINT (each exits within 2 s; the recorder closes its bag), SIGTERM after
  a grace period, SIGKILL last;
* then, with a recorder, the results are written from its closed bag, in this process
  (:func:`hsct_sim.ros.run_results.write_results`: CSV, PNG, Rerun recording, summary), so that no
  node's stop waits for them;
* a node that exits on its own with an error stops the launch (exit status 1) and is named.
"""
from __future__ import annotations

import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from ..core.config_io import config_dir
from ..core.errors import HsctSimError
from .environment import ros_environment
from .shutdown import block_stop_signals

READY_LINE = "recorder: ready"    # hsct_sim.ros.recorder_node.READY_LINE (not imported: it needs rclpy)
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


def resolve(name_or_path: str, record: bool = False) -> Path:
    """A launch configuration: a path, a name in config/ros, or a plain scenario name.

    A plain scenario name gives the dynamics node alone, which writes nothing; ``record`` adds the
    recorder (its files in ``results`` unless the launch overrides ``out_dir``).
    """
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml") and p.exists():
        return p
    candidate = config_dir() / "ros" / f"{name_or_path}.yaml"
    if candidate.exists():
        return candidate
    if (config_dir() / "scenarios" / f"{name_or_path}.yaml").exists():
        # A scenario without a launch configuration: the dynamics node alone (an external controller's use).
        data = {f"{NAMESPACE}/dynamics": {"ros__parameters": {"scenario": name_or_path}}}
        if record:
            data[f"{NAMESPACE}/recorder"] = {"ros__parameters": {"scenario": name_or_path, "out_dir": "results"}}
        tmp = Path(tempfile.mkdtemp(prefix="hsct_launch_")) / f"{name_or_path}.yaml"
        tmp.write_text(yaml.safe_dump(data))
        return tmp
    raise LaunchError(f"no launch configuration {name_or_path!r}: not a file, not in {config_dir() / 'ros'} "
                      f"({', '.join(launch_configs())}), not a scenario in {config_dir() / 'scenarios'}")


def node_sections(path: Path) -> dict:
    """{node: parameters} of a ROS 2 parameter file, for the nodes this launcher knows."""
    data = yaml.safe_load(path.read_text()) or {}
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


def _param_arg(name, value) -> str:
    return f"{name}:={yaml.safe_dump(value, default_flow_style=True).strip().removesuffix('...').strip()}"


@dataclass
class NodeProcess:
    name: str
    popen: subprocess.Popen
    lines: list = field(default_factory=list)
    ready: threading.Event = field(default_factory=threading.Event)
    thread: threading.Thread | None = None


class Launch:
    def __init__(self, config: Path, overrides: dict | None = None, skip=(), domain_id=None,
                 timeout_s: float = 0.0, echo=True, python=sys.executable):
        self.config = Path(config)
        self.sections = node_sections(self.config)
        self.overrides = overrides or {}
        self.nodes = [n for n in START_ORDER if n in self.sections and n not in skip]
        self.env = ros_environment(domain_id=domain_id)
        self.timeout_s = timeout_s
        self.echo = echo
        self.python = python
        self.procs: dict[str, NodeProcess] = {}
        self._print_lock = threading.Lock()
        self.ready_timeout_s = 30.0

    def command(self, node: str) -> list:
        cmd = [self.python, "-m", NODE_MODULES[node], "--ros-args", "--params-file", str(self.config)]
        for name, value in self.overrides.get(node, {}).items():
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
        for node in self.nodes:
            # Started with SIGINT/SIGTERM blocked: one sent before the node took them over waits for it.
            popen = subprocess.Popen(self.command(node), env=self.env, stdout=subprocess.PIPE,
                                     stderr=subprocess.STDOUT, text=True, start_new_session=True,
                                     preexec_fn=block_stop_signals)
            proc = NodeProcess(node, popen)
            proc.thread = threading.Thread(target=self._pump, args=(proc,), daemon=True)
            proc.thread.start()
            self.procs[node] = proc
            if node == "dynamics":
                time.sleep(0.3)     # let it create its services before clients look for them
            if node == "recorder" and "controller" in self.nodes:
                # Start commanding only once the recorder hears the dynamics node.
                if not proc.ready.wait(self.ready_timeout_s):
                    self._say(f"recorder not ready after {self.ready_timeout_s:g} s; starting the controller anyway")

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
        self._say(f"{self.config}: starting {', '.join(self.nodes)} (ROS_DOMAIN_ID={self.env.get('ROS_DOMAIN_ID', '0')}, "
                  f"discovery {self.env['ROS_AUTOMATIC_DISCOVERY_RANGE']})")
        t0 = time.monotonic()
        main = threading.current_thread() is threading.main_thread()
        previous = signal.signal(signal.SIGTERM, _raise_interrupt) if main else None   # SIGTERM stops the nodes too
        try:
            try:
                status = self._watch(t0)
            finally:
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

