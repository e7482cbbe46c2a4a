"""The recorder node's ingest (issue 11): the sample time read from the CDR bytes, and a stop that keeps the backlog.

Measured before: the recorder deserialized every message only to read its header stamp, and a recorder stopped
while DDS still held messages for it closed the bag without them (bench/bench_recorder.py, stopped at once after
1,000 steps/s: 51 % of the messages in the bag).
"""
import signal
import subprocess
import sys
import threading
import time
from collections import Counter
from pathlib import Path

import pytest
from ros_e2e_support import ROS_MISSING

if ROS_MISSING:
    pytest.skip(ROS_MISSING, allow_module_level=True)

from rclpy.serialization import deserialize_message, serialize_message
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage

from hsct_sim.recording import read_log
from hsct_sim.ros.environment import ros_environment
from hsct_sim.ros.recorder_node import sample_key, stamp_offset
from hsct_sim.ros.replay_node import message_class

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
import bench_recorder


def _stamp(msg):
    if hasattr(msg, "header"):
        return msg.header.stamp
    return msg.transforms[0].header.stamp if hasattr(msg, "transforms") else msg.clock


def test_sample_key_is_the_stamp_rclpy_reads():
    """Every topic the node publishes: equal keys exactly where rclpy's deserialized stamps are equal."""
    topics = bench_recorder.encoded_topics(81)
    assert len(topics) == 13      # vehicle info, static TF, /clock and the 10 stream topics
    for topic, msgtype, rows in topics:
        cls = message_class(msgtype)
        offset = stamp_offset(cls)
        keys, stamps = [], []
        for data in rows:
            t = _stamp(deserialize_message(data, cls))
            key = sample_key(data, offset)
            assert key is not None, topic
            assert int.from_bytes(key[:4], "little", signed=True) == t.sec, topic
            assert int.from_bytes(key[4:], "little") == t.nanosec, topic
            keys.append(key)
            stamps.append((t.sec, t.nanosec))
        assert len(set(keys)) == len(set(stamps)) == len(rows), topic


def test_no_sample_key_without_a_stamp():
    """A message with no stamp first, or a TFMessage with no transform: no sample, each message recorded."""
    assert sample_key(serialize_message(String(data="x" * 40)), stamp_offset(String)) is None
    assert sample_key(serialize_message(TFMessage()), stamp_offset(TFMessage)) is None


@pytest.mark.slow
def test_recorder_stopped_at_once_records_everything_sent(domain_id, tmp_path):
    """bench_recorder's run stopped at once: 2,000 steps of every topic published at 1,000 steps/s (11,000
    messages/s; the recorder before took 7,000), the recorder stopped the moment the last is sent: within the 2 s,
    the bag has every message, once.

    Not flat out: a publisher at 40,000 messages/s outruns DDS's own delivery on 2 cores, and what the transport
    dropped comes back only on the writer's next heartbeat, seconds later (measured: complete 3.5 s after the last
    message, not 1 s after), whatever the recorder does.
    """
    run = bench_recorder.one_run(bench_recorder.encoded_topics(2000), domain_id, tmp_path, 1000.0, settle_s=0.0)
    assert run["exit"] == 0, run["log_tail"]
    assert run["stop_s"] < 2.5
    assert run["missing_by_topic"] == {} and run["duplicates"] == 0
    assert run["recorded_fraction"] == 1.0


@pytest.mark.slow
def test_recorder_stopped_while_the_publisher_goes_on_stops_at_once_with_all_sent_before(domain_id, tmp_path):
    """Stopped while every topic is still published (a free-running node): the drain ends once each topic has a
    sample published after the signal (DDS delivers a reliable topic in order: everything sent before it is in).
    It ran its whole 1.4 s before, and a CI's signal trial of a recording recorder took 2.24 s of its 2."""
    topics = bench_recorder.encoded_topics(6000)
    params = tmp_path / "recorder.yaml"
    params.write_text(f"/hsct/recorder:\n  ros__parameters:\n    out_dir: {str(tmp_path / 'out')!r}\n    scenario: ''\n")
    rec = subprocess.Popen([sys.executable, "-m", "hsct_sim.ros.recorder_node", "--ros-args", "--params-file",
                            str(params)], env=ros_environment(domain_id=domain_id), stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
    pub = bench_recorder.Publisher(domain_id, topics)
    stop = threading.Event()
    try:
        pub.wait_matched()
        worker = threading.Thread(target=pub.publish, args=(500.0, stop))     # 5,000 messages/s
        worker.start()
        time.sleep(2.0)
        sent_before_signal = pub.steps_sent
        rec.send_signal(signal.SIGINT)
        t0 = time.perf_counter()
        log, _ = rec.communicate(timeout=30)
        stop_s = time.perf_counter() - t0
        stop.set()
        worker.join()
    finally:
        if rec.poll() is None:
            rec.kill()
            rec.communicate()
        pub.close()
    assert rec.returncode == 0, log[-2000:]
    got = Counter(m.topic for m in read_log(next((tmp_path / "out").glob("*_bag"))).messages)
    for name in (name for name, _, rows in topics if len(rows) > 1):
        assert got[name] >= sent_before_signal, (name, got[name], sent_before_signal)
    assert stop_s < 1.3, (stop_s, log[-1500:])          # the drain alone was 1.4 s
