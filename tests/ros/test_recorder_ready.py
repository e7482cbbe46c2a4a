"""The recorder says ready (and ``hsct-sim launch`` starts the controller) only once every stream of the simulation
has delivered a sample to it.

Measured in CI on 2baa468: config/ros/fcs_lockstep.yaml's bag held 72 of the run's 161 steps
(tests/ros/test_fcs_ros.py; not reproduced here, under CPU load or not, in 9 runs).  The likely cause: the
recorder said ready on the state topic's publisher being in the graph, and the DDS match at the publisher can come
later; a volatile stream's samples from before the match never reach it, and a lockstep run's 4 s take about a
second.  Here a publisher that is in the graph but has sent nothing stands for the match not yet made: the recorder
said ready 0.3 s after the vehicle info.
"""
from __future__ import annotations

import time

import pytest
from ros_e2e_support import ROS_MISSING

if ROS_MISSING:
    pytest.skip(ROS_MISSING, allow_module_level=True)

from hsct_msgs.msg import FlightState, VehicleInfo
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

pytestmark = pytest.mark.slow
LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
STREAM = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)


def _wait_for_line(nodes, proc, text, client, seconds):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if text in nodes.log(proc):
            return True
        assert proc.poll() is None, nodes.log(proc)[-2000:]
        client.spin(0.1)
    return False


def test_ready_only_once_each_stream_has_delivered_a_sample(nodes, client):
    node = client.node
    node.create_publisher(VehicleInfo, "vehicle_info", LATCHED).publish(VehicleInfo(vehicle="test"))
    state = node.create_publisher(FlightState, "state", STREAM)
    accelerometers = node.create_publisher(FlightState, "accelerometers_stand_in", STREAM)
    applied = node.create_publisher(FlightState, "controls/applied", STREAM)
    rec = nodes.start("recorder", {"out_dir": str(nodes.tmp / "out")})
    client.wait_for(lambda: state.get_subscription_count() == accelerometers.get_subscription_count() == 1, 90,
                    "the recorder's subscriptions")
    # It has the vehicle info and both streams are in the graph, matched; neither sent a sample: not ready (it was,
    # 0.3 s after the vehicle info).
    assert not _wait_for_line(nodes, rec, "recorder: ready", client, 2.0), nodes.log(rec)
    msg = FlightState()
    msg.header.stamp.nanosec = 25_000_000
    state.publish(msg)
    assert not _wait_for_line(nodes, rec, "recorder: ready", client, 1.5), nodes.log(rec)
    # The second stream's sample makes it ready; the inputs applied (published only once a lockstep step's
    # commands are in) are not waited for.
    accelerometers.publish(msg)
    assert _wait_for_line(nodes, rec, "recorder: ready", client, 10.0), nodes.log(rec)
    assert applied.get_subscription_count() == 1
