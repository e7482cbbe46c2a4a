"""The recorder: records every topic in the graph to an MCAP bag (rosbag2 layout); a stop closes the bag.

It discovers the topics the nodes publish (``/tf``, ``/tf_static``, ``/clock``, odometry, IMUs, commands,
everything but ROS's own ``/rosout`` and ``/parameter_events``) and subscribes to each as it appears, with
the publishers' durability, taking the CDR bytes as they arrive: the bag is
``<out_dir>/<scenario>_ros_bag/`` (:class:`hsct_sim.recording.Recorder`; log time the receive time on the
system clock, as rosbag2 records; header stamps stay simulation time).  Each sample is recorded once: a
topic's messages with the same header stamp (a paused node repeating its state, the run before a reset)
keep only the last.  With ``foxglove_port`` > 0 it serves the same messages live over the Foxglove
WebSocket protocol (:class:`hsct_sim.recording.foxglove_live.LiveServer`, on ``foxglove_host``, 127.0.0.1 by
default).  On SIGINT or SIGTERM it takes in what is already on its way, closes the bag and exits 0
(within the 2 s every node has).  It writes nothing else: ``hsct-sim launch`` then writes the CSV, PNG,
Rerun recording and summary from the closed bag, in its own process
(:func:`hsct_sim.ros.run_results.write_results`, which does the same for a recorder started otherwise).

Parameters: ``out_dir`` (bag and results), ``scenario`` (names the bag and the results, gives the bag's
metadata, the summary and the comparison; "" to name them ``run``), ``compare_with_library`` (false), ``mcap``
(true: keep the bag; false: it is removed once the results are written), ``foxglove_port`` (0: off),
``foxglove_host`` (127.0.0.1).
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

from . import environment, shutdown

if __name__ == "__main__":
    shutdown.install()      # before the heavy imports: a stop signal during start-up is a stop too
environment.apply_defaults()

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy  # noqa: E402
from rclpy.serialization import deserialize_message  # noqa: E402

from . import run_results  # noqa: E402
from .config import ParameterSpec  # noqa: E402
from .dynamics_node import LATCHED_QOS  # noqa: E402
from .node_base import ConfiguredNode  # noqa: E402
from .replay_node import message_class  # noqa: E402

READY_LINE = "recorder: ready"
NOT_RECORDED = frozenset({"/rosout", "/parameter_events"})
DISCOVERY_PERIOD_S = 0.1
# The recorder takes each message in Python (a deserialization for its stamp, a bag write): on a loaded machine it
# falls behind a free-running lockstep node by more than the nodes' stream depth (100), and the oldest messages
# were overwritten in its reader's queue: measured, 708 to 801 of the check case's 801 steps recorded in 4 runs
# at a load of 5 on 2 cores.  Its own queue holds a whole check case per topic.
RECORD_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=5000, reliability=ReliabilityPolicy.RELIABLE)
DRAIN_S = 0.5           # wall s at most, after a stop signal, to take in messages already sent
PARAMETERS = run_results.PARAMETERS + (
    ParameterSpec("foxglove_port", "integer", 0, "serve every topic live over the Foxglove WebSocket protocol on "
                  "this port; 0: no server", 0, 65535),
    ParameterSpec("foxglove_host", "string", "127.0.0.1", "address the Foxglove server binds to"),
)


def _stamp_ns(msg):
    """The sample time of a message (its header stamp; a TFMessage's first transform's; a Clock's), or None."""
    header = getattr(msg, "header", None)
    if header is None and getattr(msg, "transforms", None):
        header = msg.transforms[0].header
    t = header.stamp if header is not None else getattr(msg, "clock", None)
    return None if t is None else t.sec * 1_000_000_000 + t.nanosec


class RecorderNode(ConfiguredNode):
    def __init__(self, **kwargs):
        super().__init__("recorder", **kwargs)
        unknown = sorted(set(self.params) - {p.name for p in PARAMETERS})
        if unknown:
            raise ValueError(f"unknown parameter {unknown[0]!r}; known: {', '.join(p.name for p in PARAMETERS)}")
        self.declare(PARAMETERS)
        p = self.params
        self.out_dir = Path(str(p.get("out_dir", "results")))
        self.scenario_name = str(p.get("scenario", ""))
        self.held = {}              # topic -> (sample ns, receive ns, msgtype, data): the last of its sample
        self.subscribed = {}
        self.bag = self._open_bag()
        self.live = None
        port = int(p.get("foxglove_port", 0))
        if port:
            from ..recording.foxglove_live import LiveServer
            self.live = LiveServer(port, str(p.get("foxglove_host", "127.0.0.1")))
            self.get_logger().info(f"Foxglove WebSocket server on ws://{self.live.host}:{self.live.port}")
            self.create_timer(1.0, self.live.repeat_latched)      # late clients get vehicle info and static TF
        self.ready = self._said_ready = False
        self._discover()
        self.create_timer(DISCOVERY_PERIOD_S, self._discover)
        self._exec = None

    def _open_bag(self):
        from ..recording import Recorder
        from ..recording.run_config import run_metadata, vehicle_files
        metadata, attachments = {"source": "hsct_sim recorder node"}, []
        if self.scenario_name:
            # With the scenario's configuration and data files the log reproduces the run by itself.
            from ..sim.scenario import load_scenario
            scenario = load_scenario(self.scenario_name)
            metadata = run_metadata(scenario, extra=metadata)
            attachments = [(name, data) for name, data, _ in vehicle_files(scenario.vehicle)]
        return Recorder(run_results.bag_dir(self.out_dir, self.scenario_name), metadata, attachments, latched_topics=(),
                        on_error=lambda m: self.get_logger().error(f"MCAP log: {m}; the simulation goes on"))

    def _discover(self):
        """Subscribe to every topic that has appeared, with its publishers' durability."""
        for topic, types in self.get_topic_names_and_types():
            if topic in self.subscribed or topic in NOT_RECORDED or not types:
                continue
            msgtype = types[0]
            try:
                cls = message_class(msgtype)
            except (ImportError, AttributeError, ValueError):
                self.get_logger().warning(f"not recording {topic}: no Python type {msgtype} here")
                self.subscribed[topic] = None
                continue
            latched = any(i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL
                          for i in self.get_publishers_info_by_topic(topic))
            if latched:
                self.bag.latched.add(topic)
            self.subscribed[topic] = self.create_subscription(
                cls, topic, self._on_message(topic, msgtype, cls), LATCHED_QOS if latched else RECORD_QOS, raw=True)

    def _on_message(self, topic, msgtype, cls):
        def cb(data):
            received = time.time_ns()
            msg = deserialize_message(data, cls)
            sample = _stamp_ns(msg)
            held = self.held.get(topic)
            if held is not None and (sample is None or held[0] != sample):
                self._record(topic, *held[1:])
            self.held[topic] = (sample, received, msgtype, bytes(data))
            if self.live is not None:
                self.live.publish(topic, msgtype, data, received, latched=topic in self.bag.latched)
            if msgtype == "hsct_msgs/msg/VehicleInfo":
                self._on_info(msg)
        return cb

    def _record(self, topic, received, msgtype, data):
        self.bag.write(topic, msgtype, data, received)

    def _on_info(self, msg):
        if not self.ready:
            self.ready = True
            # The launcher starts the controller once it reads this line, so nothing is missed.
            self.create_timer(0.3, self._say_ready_once)

    def _say_ready_once(self):
        if not self._said_ready and self.count_publishers(self.resolve_topic_name("state")) > 0:
            self._said_ready = True
            print(READY_LINE, flush=True)

    def run(self, signals) -> int:
        """Record until a stop signal (hsct_sim.ros.shutdown); :meth:`close` closes the bag."""
        from rclpy.executors import SingleThreadedExecutor
        signals.running()
        self._exec = SingleThreadedExecutor(context=self.context)
        self._exec.add_node(self)
        shutdown.spin_until_stopped(self._exec, signals.event)
        # Take in what is already on its way (the dynamics node may be a few steps ahead), then stop.
        end = time.monotonic() + DRAIN_S
        while time.monotonic() < end:
            t0 = time.monotonic()
            self._exec.spin_once(timeout_sec=0.05)
            if time.monotonic() - t0 >= 0.045:
                break           # nothing came for 50 ms
        return 0

    def close(self):
        """Record the last sample of each topic, close the bag (and the Foxglove server), destroy the node."""
        try:
            for topic, held in self.held.items():
                self._record(topic, *held[1:])
            self.held.clear()
            if self.live is not None:
                self.live.close()
            self.bag.close()
            print(f"recorder: bag {'closed' if self.bag.ok else 'NOT complete'}: {self.bag.bag_dir}", flush=True)
        finally:
            if self._exec is not None:
                self._exec.shutdown()
            self.destroy_node()


def main(argv=None) -> int:
    environment.restore_interrupt()
    return shutdown.run_node(RecorderNode, argv, "recorder node")


if __name__ == "__main__":
    sys.exit(main())
