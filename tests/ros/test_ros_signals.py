"""SIGINT and SIGTERM at random moments stop every node cleanly: exit 0 within 2 s, bags readable.

The reproduction of issue 14's measured failures (before: SIGINT aborted the dynamics node with
"terminate called without an active exception", exit 134, in about half the tries; SIGTERM in
lockstep hung in rcl_wait): each node, in each mode, is signalled at 20 random moments, SIGINT and
SIGTERM alternately, each trial in its own ROS domain (a small pool of ids no other test uses,
so trials can run side by side).  Nodes are started as ``hsct-sim launch`` starts them (stop
signals blocked until the node takes them over, :func:`hsct_sim.ros.shutdown.block_stop_signals`),
so "start-up" covers the process from its first instruction; in the other modes the node is forked
from node_zygote.py with its imports done (its main, run and exit unchanged), which makes 160 trials
take about a minute instead of six.
"""
from __future__ import annotations

import os
import queue
import random
import signal
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
import yaml
from ros_e2e_support import ROS_MISSING

from hsct_sim.ros.environment import ros_environment
from hsct_sim.ros.shutdown import block_stop_signals

if ROS_MISSING:
    pytest.skip(ROS_MISSING, allow_module_level=True)

pytestmark = pytest.mark.slow

TRIALS = int(os.environ.get("HSCT_SIGNAL_TRIALS", "20"))
EXIT_WITHIN_S = 2.0             # every node, every mode (the recorder only closes its bag: hsct-sim launch writes
                                # the results from it afterwards, hsct_sim.ros.run_results)
HUNG_AFTER_S = 10.0             # a node not gone by then is killed and reported as hung
DOMAINS = range(226, 233)        # above the fixtures' blocks (10 .. 225); Fast DDS allows up to 232
PARALLEL = 3
READY = {"dynamics": "initial condition", "recorder": "recorder: ready", "client": "trim answered"}
DYNAMICS = {"scenario": "yaw_doublet", "real_time_factor": 1.0}
MODES = {   # (node, its parameters, what runs beside it, what it must have reached before the signal)
    "dynamics start-up": ("dynamics", dict(DYNAMICS, initial_condition="trim", **{
        "trim.option": "straight_level", "trim.targets.mach": 0.9, "trim.targets.h_ft": 30000.0}), None, None),
    "dynamics free-running": ("dynamics", dict(DYNAMICS, real_time_factor=0.0), None, "dynamics"),
    "dynamics lockstep": ("dynamics", dict(DYNAMICS, lockstep=True, lockstep_timeout_s=0.2), None, "dynamics"),
    "dynamics paused": ("dynamics", dict(DYNAMICS, lockstep=True, start_paused=True), None, "dynamics"),
    "dynamics mid-trim": ("dynamics", dict(DYNAMICS, lockstep=True), "client", "client"),
    "controller start-up": ("controller", {"trim.option": "none", "service_timeout_s": 60.0}, None, None),
    "recorder start-up": ("recorder", {"scenario": "", "out_dir": "OUT"}, None, None),
    "recorder recording": ("recorder", {"scenario": "", "out_dir": "OUT"}, "dynamics", "recorder"),
}


class Zygote:
    """node_zygote.py: forks node processes that have their imports done (see there)."""

    def __init__(self):
        self.proc = subprocess.Popen([sys.executable, str(Path(__file__).with_name("node_zygote.py"))],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
                                     env=ros_environment())
        self.lock = threading.Lock()
        self.pids = queue.Queue()
        self.exits = {}
        self.changed = threading.Condition()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.proc.stdout:
            kind, *rest = line.split()
            if kind == "pid":
                self.pids.put(int(rest[0]))
            else:
                with self.changed:
                    self.exits[int(rest[0])] = (int(rest[1]), float(rest[2]))
                    self.changed.notify_all()

    def fork(self, domain, log: Path, node: str, params: Path | None) -> "Forked":
        with self.lock:
            self.proc.stdin.write(f"fork {domain} {log} {node} {params or '-'}\n")
            self.proc.stdin.flush()
            return Forked(self, self.pids.get(timeout=30))

    def close(self):
        self.proc.stdin.close()
        self.proc.wait(30)


class Forked:
    """A zygote's child, used like a Popen: send_signal, wait (status; TimeoutExpired), poll."""

    def __init__(self, zygote, pid):
        self.z, self.pid = zygote, pid

    def send_signal(self, sig):
        os.kill(self.pid, sig)

    def poll(self):
        return self.z.exits.get(self.pid, (None,))[0]

    def wait(self, timeout):
        with self.z.changed:
            if not self.z.changed.wait_for(lambda: self.pid in self.z.exits, timeout):
                raise subprocess.TimeoutExpired(str(self.pid), timeout)
        return self.z.exits[self.pid][0]

    def kill(self):
        if self.poll() is None:
            os.kill(self.pid, signal.SIGKILL)


def _params(node, params, tmp, tag) -> Path:
    path = tmp / f"{tag}_{node}.yaml"
    path.write_text(yaml.safe_dump({f"/hsct/{node}": {"ros__parameters": params}}))
    return path


def _exec(node: str, params: dict, tmp: Path, domain: int, tag: str):
    """The node as hsct-sim launch starts it: a new interpreter, stop signals blocked until it takes them."""
    log = tmp / f"{tag}_{node}.log"
    cmd = [sys.executable, "-m", f"hsct_sim.ros.{node}_node", "--ros-args", "--params-file",
           str(_params(node, params, tmp, tag))]
    return subprocess.Popen(cmd, env=ros_environment(domain_id=domain), stdout=log.open("w"),
                            stderr=subprocess.STDOUT, text=True, preexec_fn=block_stop_signals), log


def _wait_line(log: Path, text: str, timeout: float = 60.0):
    end = time.monotonic() + timeout
    while not (log.exists() and text in log.read_text()):
        assert time.monotonic() < end, f"no {text!r} in {log.name} after {timeout} s:\n{log.read_text()[-2000:]}"
        time.sleep(0.02)


def _stop(proc):
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(5)


def _trial(mode: str, i: int, tmp: Path, domains: queue.Queue, rng: random.Random, zygote: Zygote):
    node, params, beside, ready = MODES[mode]
    sig = (signal.SIGINT, signal.SIGTERM)[i % 2]
    tag = f"{mode.replace(' ', '_')}_{i}"
    out = tmp / tag
    params = {k: (str(out) if v == "OUT" else v) for k, v in params.items()}
    domain = domains.get()
    others, proc = [], None
    try:
        if beside == "dynamics":
            others.append(zygote.fork(domain, tmp / f"{tag}_dynamics.log", "dynamics",
                                      _params("dynamics", dict(DYNAMICS, real_time_factor=4.0), tmp, tag + "_beside")))
        if ready is None:       # anywhere in the start-up: from the first instruction to about when it is up
            proc, log = _exec(node, params, tmp, domain, tag)
            time.sleep(rng.uniform(0.0, 1.5))
        else:
            log = tmp / f"{tag}_{node}.log"
            proc = zygote.fork(domain, log, node, _params(node, params, tmp, tag))
            if beside == "client":
                others.append(zygote.fork(domain, tmp / f"{tag}_client.log", "client", None))
            _wait_line(log if ready == node else tmp / f"{tag}_{ready}.log", READY[ready])
            time.sleep(rng.uniform(0.0, 0.3))
        t0 = time.monotonic()
        proc.send_signal(sig)
        try:
            rc = proc.wait(HUNG_AFTER_S)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(5)
            rc = "hung"
        took = time.monotonic() - t0
        bag_ok = True
        for bag in (out.glob("*_bag") if out.exists() else ()):
            from hsct_sim.recording import read_log
            try:
                read_log(bag)
            except Exception as exc:  # the finding is the message
                bag_ok = f"{type(exc).__name__}: {exc}"
        return mode, sig.name, rc, took, bag_ok, log
    finally:
        for p in others + ([proc] if proc is not None else []):
            _stop(p)       # a node left running by a failed trial would run on after the test
        domains.put(domain)


def test_every_node_stops_cleanly_on_signals_at_random_moments(tmp_path):
    rng = random.Random(14)
    domains = queue.Queue()
    for d in DOMAINS:
        domains.put(d)
    wanted = os.environ.get("HSCT_SIGNAL_MODES", "")       # e.g. "controller start-up": the modes it names only
    modes = [m for m in MODES if wanted in m]
    jobs = [(mode, i, random.Random(rng.random())) for i in range(TRIALS) for mode in modes]
    t0 = time.monotonic()
    zygote = Zygote()
    try:
        with ThreadPoolExecutor(PARALLEL) as pool:
            results = list(pool.map(lambda job: _trial(*job[:2], tmp_path, domains, job[2], zygote), jobs))
    finally:
        zygote.close()
    bad = [(mode, sig, rc, round(took, 2), bag, log.read_text()[-1500:]) for mode, sig, rc, took, bag, log in results
           if rc != 0 or took > EXIT_WITHIN_S or bag is not True]
    print(f"{len(results)} trials in {time.monotonic() - t0:.1f} s; exit after the signal, s (median / slowest):")
    for mode in modes:
        took = sorted(r[3] for r in results if r[0] == mode)
        print(f"  {mode:24s} {took[len(took) // 2]:.2f} / {took[-1]:.2f}")
    assert not bad, (f"{len(bad)} of {len(results)} trials failed: " + "; ".join(str(b[:5]) for b in bad)
                     + "\n\n" + "\n\n".join(b[5] for b in bad[:3]))
