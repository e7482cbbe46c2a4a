"""End-to-end fixtures: real node processes, a client node in the test process, one ROS domain per test.

Everything here skips cleanly, naming what is missing, where rclpy or hsct_msgs is not importable
(set-up: tools/setup_env.sh VENV --ros).  DDS discovery is kept on loopback
(ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST) for the nodes and the client.
"""
from __future__ import annotations

import atexit
import itertools
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from ros_e2e_support import ROS_MISSING

from hsct_sim.ros.environment import ros_environment

# The bag and Foxglove checks shared with the library tests live in tests/.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import domains

if not ROS_MISSING:
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

# Domain ids: one per test, from this session's (or xdist worker's) block.
_DOMAINS = itertools.count(domains.block_start())
if not ROS_MISSING:
    LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    STREAM = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)


@pytest.fixture
def domain_id():
    return next(_DOMAINS)


_ZYGOTE = []        # this worker's node_zygote server, started at its first node


def zygote():
    """This session's (or xdist worker's) fork server of node processes (node_zygote.py), started once."""
    if not _ZYGOTE:
        from node_zygote import Zygote
        _ZYGOTE.append(Zygote(ros_environment()))
        atexit.register(_ZYGOTE[0].close)
    return _ZYGOTE[0]


class NodeProcesses:
    """The test's node processes, forked from the session's zygote (node_zygote.py: the nodes' imports done once),
    each in the test's ROS domain with its output to a log file."""

    def __init__(self, domain_id, tmp_path):
        self.domain_id = domain_id
        self.tmp = tmp_path
        self.env = ros_environment(domain_id=domain_id)
        self.procs = []

    def params_file(self, sections: dict) -> Path:
        import yaml
        path = self.tmp / f"params_{len(self.procs)}.yaml"
        path.write_text(yaml.safe_dump({f"/hsct/{n}": {"ros__parameters": p} for n, p in sections.items()}))
        return path

    def start(self, node: str, params: dict, launch_ros: bool = False):
        """Start a node process (a node_zygote.Forked, used like a Popen); ``launch_ros``: with exactly the
        arguments launch_ros gives a Node action."""
        path = self.params_file({node: params})
        log = self.tmp / f"{node}_{len(self.procs)}.log"
        ros_args = (["-r", "__ns:=/hsct", "-r", f"__node:={node}"] if launch_ros else []) + ["--params-file", str(path)]
        proc = zygote().fork(log, node, ["--ros-args", *ros_args], self.env)
        self.procs.append(proc)
        return proc

    def log(self, proc) -> str:
        return Path(proc.log_path).read_text()

    def stop_all(self):
        for proc in reversed(self.procs):
            if proc.poll() is None:
                proc.send_signal(signal.SIGINT)
        for proc in reversed(self.procs):
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()


@pytest.fixture
def nodes(domain_id, tmp_path):
    n = NodeProcesses(domain_id, tmp_path)
    yield n
    n.stop_all()


class Client:
    """A node in the test process with its own context on the test's domain."""

    def __init__(self, domain_id):
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id)
        self.node = rclpy.create_node("test_client", namespace="hsct", context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.records = {}

    def subscribe(self, msg_type, topic, qos=None, keep=None):
        qos = qos or STREAM
        store = self.records.setdefault(topic, [])

        def cb(msg):
            store.append(msg)
            if keep and len(store) > keep:
                del store[: len(store) - keep]
        self.node.create_subscription(msg_type, topic, cb, qos)
        return store

    def spin(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=min(0.05, max(0.0, end - time.monotonic())))

    def wait_for(self, predicate, timeout=20.0, what="condition"):
        end = time.monotonic() + timeout
        while not predicate():
            if time.monotonic() > end:
                raise AssertionError(f"timed out after {timeout} s waiting for {what}")
            self.executor.spin_once(timeout_sec=0.05)

    def call(self, srv_type, name, request, timeout=30.0):
        client = self.node.create_client(srv_type, name)
        assert client.wait_for_service(timeout_sec=timeout), f"service {name} not available"
        future = client.call_async(request)
        self.wait_for(future.done, timeout, f"answer from {name}")
        return future.result()

    def close(self):
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.shutdown(context=self.context)


@pytest.fixture
def client(domain_id):
    c = Client(domain_id)
    yield c
    c.close()
