"""The dynamics node's messages (issue 11: published as CDR bytes written into a per-topic template).

They are what rclpy makes of the same message, and, for the same run, the library bag's rows byte for byte
(one mapping, recording/messages.py, for both).  No DDS: message types and serialization only.
"""
import dataclasses

import numpy as np
import pytest
from ros_e2e_support import ROS_MISSING

if ROS_MISSING:
    pytest.skip(ROS_MISSING, allow_module_level=True)

from rclpy.serialization import deserialize_message, serialize_message  # noqa: E402

from hsct_sim.recording import cdr  # noqa: E402
from hsct_sim.recording import topics as T  # noqa: E402
from hsct_sim.recording.messages import time_history_tables  # noqa: E402
from hsct_sim.recording.msgdefs import schema_text  # noqa: E402
from hsct_sim.ros import conversion as C  # noqa: E402
from hsct_sim.sim.scenario import load_scenario, run_scenario  # noqa: E402

# The library's FlightState has no live status: the node's fields at those values.
LIBRARY_STATUS = {"surfaces_age_s": -1.0, "throttle_age_s": -1.0}


def _node_messages(f, th, i, encoded):
    """{topic: message} the factory builds for row i of a TimeHistory (one aircraft)."""
    t, x, u = float(th.time_s[i]), th.states[i, 0], th.inputs[i, 0]
    o = {k: float(v[i, 0]) for k, v in th.outputs.items()}
    pose = f._pose(x)
    out = {T.CLOCK: f.clock(t, encoded=encoded),
           T.FLIGHT_STATE: f.flight_state(t, i, x, o, np.zeros(3), LIBRARY_STATUS, encoded=encoded),
           T.ACCELEROMETERS: f.accelerometers(t, o, encoded=encoded),
           T.ENGINES: f.engines(t, x, u, o, encoded=encoded),
           T.CONTROLS_APPLIED: f.applied(t, u, encoded=encoded),
           T.MASS: f.mass(t, o, encoded=encoded),
           T.ODOMETRY: f.odometry(t, x, o, pose, encoded=encoded),
           T.TF: f.tf(t, x, pose, encoded=encoded)}
    for name, msg in zip(("cg",) + tuple(f.sensor_names), f.imus(t, x, o, pose, encoded=encoded)):
        out[T.imu_topic(name)] = msg
    return out


@pytest.fixture(scope="module", params=["yaw_doublet", "rocket_boost"])
def run(request):
    sc = load_scenario(request.param)
    sc = dataclasses.replace(sc, duration_s=min(sc.duration_s, 3.0))
    th = run_scenario(sc)
    f = C.MessageFactory(sc, sc.sensor_names)
    f.set_origin(th.states[0, 0])
    return sc, th, f


def test_encoded_messages_are_what_rclpy_serializes(run):
    """Each encoded message decodes to the rclpy message built from the same numbers, and has its length."""
    _, th, f = run
    for i in (0, len(th.time_s) // 2, len(th.time_s) - 1):
        objects, encoded = _node_messages(f, th, i, False), _node_messages(f, th, i, True)
        for topic, msg in objects.items():
            assert isinstance(encoded[topic], bytes)
            assert len(encoded[topic]) == len(serialize_message(msg)), topic
            assert deserialize_message(encoded[topic], type(msg)) == msg, topic


def test_node_messages_are_the_library_bag_rows(run):
    """The node's message of a step is the library bag's message of that step, byte for byte (a rocket's
    falling mass and moving CG included)."""
    sc, th, f = run
    tables = {tb.topic: tb for tb in time_history_tables(th, sc, clock=True)}
    rows = (0, 1, len(th.time_s) // 2, len(th.time_s) - 1)
    compared = set()
    for topic, table in tables.items():
        if topic in (T.VEHICLE_INFO, T.TF_STATIC):
            continue
        types = cdr.parse_schema(table.msgtype, schema_text(table.msgtype))
        layout = cdr.layout(types, table.msgtype, table.message(0))
        library = layout.fill(table.columns, len(table))
        for i in rows:
            assert _node_messages(f, th, i, True)[topic] == library[i].tobytes(), (topic, i)
        compared.add(topic)
    assert compared == set(_node_messages(f, th, 0, True)), compared ^ set(_node_messages(f, th, 0, True))


def test_a_changed_status_text_changes_the_message():
    """FlightState's strings are part of its template: a new status text is in the next message."""
    sc = load_scenario("yaw_doublet")
    f = C.MessageFactory(sc, sc.sensor_names)
    f.set_origin(sc.x0)
    o = {k: float(v[0]) for k, v in sc.model.evaluate(sc.x0[None], sc.u0[None]).outputs.items()}
    for text in ("", "paused: a reason", "", "stopped at stop_at_s = 3 s"):
        raw = f.flight_state(1.0, 40, sc.x0, o, np.zeros(3), {"status_message": text, "paused": bool(text)},
                             encoded=True)
        msg = deserialize_message(raw, C.FlightState)
        assert msg.status_message == text and msg.paused == bool(text) and msg.step == 40
        assert np.array_equal(msg.state_vector, sc.x0)
