"""Issue 27, ROS side: parameters out of range are the node's own configuration error (exit 2, one line), and a
second dynamics node of the same name refuses to start.

Before: ``real_time_factor:=1e9``, ``turbulence_seed:=-5``, the controller's ``exit_after_s:=-1.0`` and the
recorder's ``foxglove_port:=70000`` were rclpy InvalidParameterValueException tracebacks; a type error read
"expected '3' got '4'"; two dynamics nodes of one name ran side by side and a subscriber saw two aircraft
interleaved (altitude 20,000/58,000 ft, time going back 96 times in 6 s).
"""
from __future__ import annotations

import subprocess
import time

import pytest
from ros_e2e_support import ROS_MISSING

if ROS_MISSING:
    pytest.skip(ROS_MISSING, allow_module_level=True)

pytestmark = pytest.mark.slow

DYNAMICS = {"scenario": "yaw_doublet", "real_time_factor": 1.0}


@pytest.mark.parametrize("node, params, words", [
    ("dynamics", dict(DYNAMICS, real_time_factor=1e9), "parameter real_time_factor:=1000000000.0: outside its range"),
    ("dynamics", dict(DYNAMICS, turbulence_seed=-5), "parameter turbulence_seed:=-5: outside its range -1 to"),
    ("dynamics", dict(DYNAMICS, lockstep="yes"), "parameter lockstep must be bool, got 'yes'"),
    ("dynamics", dict(DYNAMICS, rate_hz="fast"), "parameter rate_hz"),
    ("controller", {"trim.option": "none", "exit_after_s": -1.0}, "parameter exit_after_s:=-1.0: outside its range"),
    ("recorder", {"scenario": "", "foxglove_port": 70000}, "parameter foxglove_port:=70000: outside its range"),
])
def test_parameter_out_of_range_is_a_configuration_error(nodes, node, params, words):
    proc = nodes.start(node, params)
    assert proc.wait(timeout=60) == 2, nodes.log(proc)
    log = nodes.log(proc)
    assert f"hsct_sim {node} node: configuration error: {words}" in log, log
    assert "Traceback" not in log


def test_second_dynamics_node_of_the_same_name_refuses(nodes, client):
    first = nodes.start("dynamics", DYNAMICS)
    client.wait_for(lambda: ("dynamics", "/hsct") in client.node.get_node_names_and_namespaces(), 60, "the first")
    # Discovery under the suite's parallel load can take longer than the default look (node_base.DUPLICATE_WAIT_S).
    nodes.env["HSCT_DUPLICATE_WAIT_S"] = "15"
    second = nodes.start("dynamics", DYNAMICS)
    assert second.wait(timeout=60) == 2, nodes.log(second)
    assert "another node named /hsct/dynamics is running on this ROS graph" in nodes.log(second)
    time.sleep(0.5)
    assert first.poll() is None, nodes.log(first)           # the one that was there keeps running
    with pytest.raises(subprocess.TimeoutExpired):
        first.wait(timeout=0.1)


ONE_NAME = {"dynamics": DYNAMICS, "controller": {"trim.option": "none", "service_timeout_s": 60.0},
            "recorder": {"scenario": ""}}


@pytest.mark.parametrize("node", list(ONE_NAME))
def test_two_nodes_of_one_name_started_at_once_one_yields(nodes, node):
    """Issue 27: the duplicate check was a 2 s look from each node's start, so two started within it could both
    miss the other (and the controller and recorder had none).  Now each sees the other's start on the graph
    and the later one refuses (exit 2, the message); the other runs on."""
    if node == "controller":            # a controller looks once the vehicle is there (before any command)
        nodes.start("dynamics", DYNAMICS)
    pair = [nodes.start(node, dict(ONE_NAME[node], **({"out_dir": str(nodes.tmp / f"out{i}")}
                                                      if node == "recorder" else {}))) for i in range(2)]
    end = time.monotonic() + 90
    while all(p.poll() is None for p in pair):
        assert time.monotonic() < end, [nodes.log(p)[-1500:] for p in pair]
        time.sleep(0.1)
    gone = next(p for p in pair if p.poll() is not None)
    stays = next(p for p in pair if p is not gone)
    assert gone.returncode == 2, nodes.log(gone)
    assert f"another node named /hsct/{node} is running on this ROS graph" in nodes.log(gone), nodes.log(gone)
    assert "Traceback" not in nodes.log(gone)
    time.sleep(3.0)                     # three of the watch's looks: the one that stays is not made to yield too
    assert stays.poll() is None, nodes.log(stays)


def test_a_node_that_missed_an_older_one_at_start_yields_when_it_sees_it(nodes, client):
    """The look at start-up can miss (discovery slower than HSCT_DUPLICATE_WAIT_S): the running node watches on
    and stops once it sees an older node of its name; the older one, seeing a younger, runs on.  The younger
    here is a node in this process that took no look at all, its watch called as its timer calls it."""
    from hsct_sim.ros import shutdown
    from hsct_sim.ros.node_base import ConfiguredNode
    first = nodes.start("recorder", {"scenario": "", "out_dir": str(nodes.tmp / "first")})
    client.wait_for(lambda: ("recorder", "/hsct") in client.node.get_node_names_and_namespaces(), 60, "the first")
    late = ConfiguredNode("recorder", context=client.context)
    try:
        end = time.monotonic() + 30
        while late.duplicate is None:
            # failed once in a fresh CI (modules not yet byte-compiled, the machine loaded): say what the older was doing
            assert time.monotonic() < end, (f"the watch never saw the older recorder (its exit status {first.poll()}; "
                                            f"nodes of the graph {late.get_node_names_and_namespaces()}):\n"
                                            + nodes.log(first)[-2000:])
            client.spin(0.2)
            late._watch_duplicates()
        assert shutdown.SIGNALS.event.is_set() and "started before this one" in late.duplicate, late.duplicate
        time.sleep(3.0)                 # the older one's watch sees the younger's claim, and stays
        assert first.poll() is None, nodes.log(first)
    finally:
        shutdown.SIGNALS.event.clear()
        late.destroy_node()


def test_a_node_of_the_name_whose_claim_comes_late_is_not_taken_for_an_older_one(client):
    """Failed in the suite's parallel load: a running recorder yielded (exit 2, "started before this one") to a younger
    one whose claim topic discovery showed over 0.5 s (the suite's HSCT_DUPLICATE_WAIT_S) after the node.  A node of
    the name without a claim is taken for an older one only after node_base.UNCLAIMED_GRACE_S."""
    from rclpy.node import Node

    from hsct_sim.ros.node_base import UNCLAIMED_GRACE_S, ConfiguredNode
    running = ConfiguredNode("recorder", context=client.context)
    late = Node("recorder", namespace="hsct", context=client.context)      # on the graph, its claim not yet
    try:
        assert running._older_of_my_name(0.5) == ""
        client.wait_for(lambda: running._unclaimed_since is not None or running._older_of_my_name(0.5) != "", 30,
                        "the second node of the name")
        time.sleep(1.0)                                                     # past the short look, inside the grace
        assert running._older_of_my_name(0.5) == ""
        time.sleep(UNCLAIMED_GRACE_S)
        assert "started before this one" in running._older_of_my_name(0.5)   # a node that never says its start
    finally:
        late.destroy_node()
        running.destroy_node()


def test_a_rate_the_machine_cannot_step_in_real_time_is_warned(nodes):
    """Issue 27: `rate_hz:=100000` ran at 0.043x real time with no log line."""
    proc = nodes.start("dynamics", dict(DYNAMICS, rate_hz=100000.0))
    end = time.monotonic() + 60
    while "behind real time" not in nodes.log(proc) and time.monotonic() < end and proc.poll() is None:
        time.sleep(0.2)
    log = nodes.log(proc)
    assert "behind real time:" in log and "of the 1x asked, at 100000 Hz" in log, log
