"""A fork server for node processes: imports the nodes once, then forks one process per request.

A node process started the usual way spends most of its start-up importing (numpy, numba, rclpy, the node's
modules: about 1.5 s of CPU of its 1.6-2 s, measured over the suite's 128 node processes, 200 CPU-s in all).
Forked from this server, which did those imports once, it starts in a fraction of that: the node tests
(:class:`NodeProcesses` in conftest.py) and the signal trials (test_ros_signals.py) start their nodes here.
What the imports do is tested where the process is the point: ``hsct-sim launch``, the executables as ``ros2
run`` and launch_ros start them (test_ros2_launch.py, test_colcon.py) and the signal trials' start-up modes.

Protocol, one JSON object a line in, one line out::

  in:  {"log": LOG, "node": NODE, "args": [ARG, ...], "env": {NAME: VALUE, ...}}     out: pid PID
       NODE: dynamics, controller, recorder; or client (keeps the trim service busy)
                                             out: exit PID STATUS MONOTONIC_TIME   (as each child ends)

A child is the node's own ``main`` from its first line on (rclpy.init, parameters, the node, its run and its stop)
with ``args`` after the program name, the environment ``env`` (its ROS_DOMAIN_ID among it) and its output to
``LOG``; it exits through the normal interpreter exit, where the abort of issue 14 happened.  The server itself
starts no thread and no rclpy.
"""
from __future__ import annotations

import faulthandler
import json
import os
import queue
import select
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path


class Zygote:
    """This file run as a server, in ``env``: :meth:`fork` starts a node in it, returning a :class:`Forked`."""

    def __init__(self, env: dict):
        self.proc = subprocess.Popen([sys.executable, str(Path(__file__))], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, text=True, env=env)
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

    def fork(self, log, node: str, args=(), env: dict | None = None) -> Forked:
        """Start ``node`` with ``args`` (its command line after the program name) in ``env`` (default: the
        server's), its output to ``log`` (there, empty, on return)."""
        Path(log).write_bytes(b"")
        with self.lock:
            self.proc.stdin.write(json.dumps({"log": str(log), "node": node, "args": [str(a) for a in args],
                                              "env": env}) + "\n")
            self.proc.stdin.flush()
            try:
                return Forked(self, self.pids.get(timeout=30), log)
            except queue.Empty:
                raise AssertionError(f"the node zygote forked no {node} within 30 s (server status "
                                     f"{self.proc.poll()})") from None

    def close(self):
        self.proc.stdin.close()
        self.proc.wait(30)


class Forked:
    """A zygote's child, used like a Popen: pid, send_signal, kill, poll, wait (status; TimeoutExpired), returncode."""

    def __init__(self, zygote, pid, log):
        self.z, self.pid, self.log_path = zygote, pid, str(log)

    @property
    def returncode(self):
        return self.poll()

    def send_signal(self, sig):
        if self.poll() is None:
            os.kill(self.pid, sig)

    def kill(self):
        self.send_signal(signal.SIGKILL)

    def poll(self):
        return self.z.exits.get(self.pid, (None,))[0]

    def wait(self, timeout=None):
        with self.z.changed:
            if not self.z.changed.wait_for(lambda: self.pid in self.z.exits, timeout):
                raise subprocess.TimeoutExpired(str(self.pid), timeout)
        return self.z.exits[self.pid][0]


def trim_client() -> int:
    import rclpy
    from hsct_msgs.srv import Trim
    rclpy.init()
    node = rclpy.create_node("trim_client", namespace="hsct")
    client = node.create_client(Trim, "trim")
    client.wait_for_service()
    try:
        while True:
            future = client.call_async(Trim.Request(option="straight_level", target_names=["mach", "h_ft"],
                                                    target_values=[0.9, 30000.0], max_iterations=200))
            rclpy.spin_until_future_complete(node, future)
            print("trim answered", flush=True)      # by the live node (a dead one's service may linger)
    except KeyboardInterrupt:
        return 0


def child(mains: dict, request: dict) -> int:
    if request["env"] is not None:
        os.environ.clear()
        os.environ.update(request["env"])
    fd = os.open(request["log"], os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    os.dup2(fd, 1)
    os.dup2(fd, 2)
    faulthandler.enable()           # a crash says where
    if request["node"] == "client":
        return trim_client()
    return mains[request["node"]]([f"{request['node']}_node", *request["args"]])


def serve() -> None:
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")      # no BLAS threads in a process that forks
    from hsct_sim.ros import controller_node, dynamics_node, recorder_node
    mains = {"dynamics": dynamics_node.main, "controller": controller_node.main, "recorder": recorder_node.main}
    out = sys.stdout
    live = set()
    buf = b""
    while True:
        while live:
            pid, status = os.waitpid(-1, os.WNOHANG)
            if pid == 0:
                break
            live.discard(pid)
            code = os.waitstatus_to_exitcode(status)
            out.write(f"exit {pid} {code} {time.monotonic():.6f}\n")
            out.flush()
        ready, _, _ = select.select([sys.stdin], [], [], 0.005)
        if not ready:
            continue
        chunk = os.read(sys.stdin.fileno(), 65536)
        if not chunk:
            return
        buf += chunk
        while b"\n" in buf:
            line, buf = buf.split(b"\n", 1)
            request = json.loads(line)
            pid = os.fork()
            if pid == 0:
                sys.exit(child(mains, request))     # the interpreter's normal exit
            live.add(pid)
            out.write(f"pid {pid}\n")
            out.flush()


if __name__ == "__main__":
    serve()
