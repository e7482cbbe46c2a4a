"""The recorder: records every topic in the graph to an MCAP bag (rosbag2 layout); a stop closes the bag.

It discovers the topics the nodes publish (``/tf``, ``/tf_static``, ``/clock``, odometry, IMUs, commands,
everything but ROS's own ``/rosout`` and ``/parameter_events``) and subscribes to each as it appears, with
the publishers' durability, taking the CDR bytes as they arrive: the bag is
``<out_dir>/<scenario>_ros_bag/`` (:class:`hsct_sim.recording.Recorder`; log time the receive time on the
system clock, DDS's, as rosbag2 records; header stamps stay simulation time).  Each sample is recorded once: a
topic's messages with the same header stamp (a paused node repeating its state, the run before a reset)
keep only the last.  With ``foxglove_port`` > 0 it serves the same messages live over the Foxglove
WebSocket protocol (:class:`hsct_sim.recording.foxglove_live.LiveServer`, on ``foxglove_host``, 127.0.0.1 by
default).  On SIGINT or SIGTERM it takes in what DDS already holds for it (until nothing came for
:data:`DRAIN_QUIET_S`, or each topic has a sample published after the signal; :data:`DRAIN_S` at most), closes the
bag and exits 0 (within the 2 s every node has).
When the controller reports the run complete (``controller/finished``, with the stamp of the run's last step) it
takes in the rest (until every topic of the node publishing the state has that step, :data:`LAST_STEP_WAIT_S` at
most), closes the bag,
writes the CSV, PNG, Rerun recording and summary from it (:func:`hsct_sim.ros.run_results.write_results`) and
says so (``recorder/results``, :data:`RESULTS_LINE`): the controller exits only then, so any launcher (``ros2
launch``, ``hsct-sim launch``) ends with the results; without that report ``hsct-sim launch`` writes them.

It keeps up with a node free-running at 100x real time at 40 Hz (45,000 messages/s) where the CPU allows:
its loop takes the messages off a wait set over the recorded topics itself, a burst at a time (no executor
callback per message), reads each one's sample time straight from its CDR bytes (:func:`stamp_offset`) and
hands the burst to the bag in one call (bench/bench_recorder.py measures it).

Parameters: ``out_dir`` (bag and results), ``scenario`` (names the bag and the results, gives the bag's
metadata, the summary and the comparison; "" to name them ``run``), ``compare_with_library`` (false), ``mcap``
(true: keep the bag; false: it is removed once the results are written), ``foxglove_port`` (0: off),
``foxglove_host`` (127.0.0.1).
"""
from __future__ import annotations

import json
import struct
import sys
import time
from contextlib import ExitStack
from pathlib import Path

from . import environment, shutdown

shutdown.install_if_started(__name__)      # before the heavy imports: a stop signal during start-up is a stop too
environment.apply_defaults()

from rclpy.callback_groups import CallbackGroup  # noqa: E402
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy  # noqa: E402
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy  # noqa: E402
from rclpy.serialization import deserialize_message  # noqa: E402
from std_msgs.msg import String  # noqa: E402

from ..recording import topics as T  # noqa: E402
from ..recording.run_config import EVENTS_KEY  # noqa: E402
from . import run_results  # noqa: E402
from .config import ParameterSpec  # noqa: E402
from .node_base import ConfiguredNode, usage_if_asked  # noqa: E402
from .qos import LATCHED_QOS, rosbag2_profile  # noqa: E402
from .replay_node import message_class  # noqa: E402

READY_LINE = "recorder: ready"
RESULTS_LINE = "recorder: results written"     # hsct_sim.ros.launcher.RESULTS_LINE: it then writes none itself
NOT_RECORDED = frozenset({"/rosout", "/parameter_events"})
DISCOVERY_PERIOD_S = 0.1
READY_WAIT_WARN_S = 10.0   # wall s: a recorder not ready by then names the streams it has heard nothing from
# A lagging recorder must not lose what its reader's queue overwrites: measured, 708 to 801 of the check case's 801
# steps recorded in 4 runs at a load of 5 on 2 cores with the nodes' stream depth (100).  Its own queue holds a whole
# check case per topic.
RECORD_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=5000, reliability=ReliabilityPolicy.RELIABLE)
WAIT_S = 0.01           # wall s: longest wait for messages before the timers and services get their turn
# Each wake costs about as much as taking 2 messages (the wait set over every topic): a recorder that keeps up would
# wake for every message, so after a wake that took few it lets them gather for a moment (the bag's log time is
# DDS's receive time, not the take's).
GATHER_BELOW = 64
GATHER_S = 0.002
DRAIN_S = 1.4           # wall s at most, after a stop signal, to take in what DDS holds (the bag's close follows)
DRAIN_QUIET_S = 0.25    # ... done once nothing came for this long (a reliable writer's repairs come in bursts)
# After the controller's report, wall s at most to wait for the last step of every topic the dynamics node streams:
# a quiet spell is no proof (a sample lost and repaired comes after the writer's next heartbeat, seconds later;
# CI recorded a run whose last steps' accelerometers never reached the bag).  A stopped node repeats its state
# every 0.5 s, so each of its topics reaches the last step.
LAST_STEP_WAIT_S = 10.0
PARAMETERS = run_results.PARAMETERS + (
    ParameterSpec("foxglove_port", "integer", 0, "serve every topic live over the Foxglove WebSocket protocol on "
                  "this port; 0: no server", 0, 65535),
    ParameterSpec("foxglove_host", "string", "127.0.0.1", "address the Foxglove server binds to"),
)
_NO_SAMPLE = -1


def stamp_offset(cls) -> int:
    """Where a message's sample time (builtin_interfaces/Time: int32 sec, uint32 nanosec) lies in its CDR bytes.

    4 (right after the encapsulation header) for a message whose first field is a std_msgs/Header (its stamp comes
    first) or a Time (rosgraph_msgs/Clock); 8 for one whose first field is a sequence of those (tf2_msgs/TFMessage:
    the first transform's, after the sequence's uint32 length); :data:`_NO_SAMPLE` for any other.
    """
    first = next(iter(cls.get_fields_and_field_types().values()), "")
    if first in ("std_msgs/Header", "builtin_interfaces/Time"):
        return 4
    if first.startswith("sequence<") and "," not in first:
        inner = first[len("sequence<"):-1]
        if "/" in inner and stamp_offset(message_class(inner.replace("/", "/msg/", 1))) == 4:
            return 8
    return _NO_SAMPLE


def sample_key(data: bytes, offset: int):
    """The 8 bytes of the sample time at ``offset`` (equal bytes, equal stamps), or None (no stamp, empty sequence)."""
    if offset == _NO_SAMPLE or len(data) < offset + 8 or (offset == 8 and data[4:8] == b"\0\0\0\0"):
        return None
    return data[offset:offset + 8]


def sample_ns(key, data: bytes):
    """The sample time (ns) of a :func:`sample_key` (None: none), in the byte order of the message's CDR header."""
    if key is None:
        return None
    sec, nanosec = struct.unpack("<iI" if data[1] & 1 else ">iI", key)
    return sec * 1_000_000_000 + nanosec


class _TakenByTheRecorder(CallbackGroup):
    """The recording subscriptions: the recorder's loop takes their messages itself, in bulk; the executor (timers,
    parameter services) never waits on them."""

    def can_execute(self, entity) -> bool:
        return False

    def beginning_execution(self, entity) -> bool:
        return False

    def ending_execution(self, entity) -> None:
        pass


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
        self.held = {}              # topic -> (sample key, receive ns, msgtype, data): the last of its sample
        self.events = []            # JSON texts of the run's resets and applied trims (sim/events), in order
        self.finish_requested = self.finished = False      # the controller said the run is complete / results out
        self.last_stamp_ns = None       # the run's last step (the controller's report), ns of simulation time
        self.pub_results = self.create_publisher(String, T.RESULTS_WRITTEN, LATCHED_QOS)
        self.subscribed = {}
        self.streams = {}           # subscription's handle -> (subscription, topic, msgtype, stamp offset): the loop's
        self._group = _TakenByTheRecorder()
        self.refuse_duplicate()          # before opening its bag: two recorders of one name would write one run twice
        self.bag = self._open_bag()
        self.live = None
        port = int(p.get("foxglove_port", 0))
        if port:
            from ..recording.foxglove_live import LiveServer
            self.live = LiveServer(port, str(p.get("foxglove_host", "127.0.0.1")))
            self.get_logger().info(f"Foxglove WebSocket server on ws://{self.live.host}:{self.live.port}")
            self.create_timer(1.0, self.live.repeat_latched)      # late clients get vehicle info and static TF
        self.ready = self._said_ready = self._ready_wait_warned = False
        self._drain_from_ns = None      # while draining (:meth:`_drain`): from when, system clock ns
        self._published_after = {}      # ... and whether each topic taken has delivered a sample published since
        self._ready_wait_start = 0.0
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
            if topic in self.subscribed or topic in NOT_RECORDED or not types or "/_" in topic:
                continue        # a hidden topic (a name part starting "_"), as rosbag2 records by default
            msgtype = types[0]
            try:
                cls = message_class(msgtype)
            except (ImportError, AttributeError, ValueError):
                self.get_logger().warning(f"not recording {topic}: no Python type {msgtype} here")
                self.subscribed[topic] = None
                continue
            publishers = self.get_publishers_info_by_topic(topic)
            latched = any(i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in publishers)
            if latched:
                self.bag.latched.add(topic)
            if publishers:      # what rosbag2 records: each publisher's offered QoS, as it offers it
                self.bag.offered[topic] = [rosbag2_profile(i.qos_profile, topic) for i in publishers]
            qos = RECORD_QOS
            if latched:     # as deep as its deepest publisher keeps (the run's events: every one of them)
                qos = QoSProfile(depth=max([LATCHED_QOS.depth] + [p["depth"] for p in self.bag.offered[topic]]),
                                 history=LATCHED_QOS.history, reliability=LATCHED_QOS.reliability,
                                 durability=LATCHED_QOS.durability)
            sub = self.subscribed[topic] = self.create_subscription(
                cls, topic, _taken_by_the_loop, qos, raw=True, callback_group=self._group)
            self.streams[sub.handle.pointer] = (sub, topic, msgtype, stamp_offset(cls))

    def take(self, timeout_s: float) -> int:
        """Wait up to ``timeout_s`` for messages on the recorded topics, take every one there is; how many."""
        streams = self.streams
        if not streams:
            time.sleep(timeout_s)
            return 0
        with ExitStack() as handles:
            subs = [sub.handle for sub, *_ in streams.values()]
            for handle in subs:
                handles.enter_context(handle)       # not destroyed while the wait set holds it
            handles.enter_context(self.context.handle)
            ws = _rclpy.WaitSet(len(subs), 0, 0, 0, 0, 0, self.context.handle)
            for handle in subs:
                ws.add_subscription(handle)
            ws.wait(int(timeout_s * 1e9))
            taken = 0
            for pointer in ws.get_ready_entities("subscription"):
                taken += self._take_all(*streams[pointer])
        return taken

    def _take_all(self, sub, topic, msgtype, offset) -> int:
        """Take what one subscription holds; record each sample once (the last message of each stamp)."""
        take, cls = sub.handle.take_message, sub.msg_type
        held, live, out = self.held.get(topic), self.live, []
        n, after, drain_from = 0, False, self._drain_from_ns
        while (got := take(cls, True)) is not None:
            data, info = got
            if drain_from is not None:
                after = after or info["source_timestamp"] >= drain_from
            # DDS delivers a topic in order, but a sample it repaired (resent after a loss) carries its later
            # receive time: readers that go by log time would put it after its successors (seen: a check
            # case's state read back as two runs).  A topic's log times never go back.
            received = max(info["received_timestamp"] or time.time_ns(), held[1] if held is not None else 0)
            sample = sample_key(data, offset)
            if held is not None and sample is not None and held[0] == sample:
                received = held[1]      # a repeat (a paused node's): the sample keeps the time it first came

            if held is not None and (sample is None or held[0] != sample):
                out.append((topic, msgtype, held[3], held[1]))
            held = (sample, received, msgtype, data)
            if live is not None:
                live.publish(topic, msgtype, data, received, latched=topic in self.bag.latched)
            n += 1
        if n:
            self.held[topic] = held
            if drain_from is not None:
                self._published_after[topic] = self._published_after.get(topic, False) or after
            if out:
                self.bag.write_encoded(out)
            if msgtype == "hsct_msgs/msg/VehicleInfo":
                self._on_info()
            if topic == T.EVENTS:
                self._on_events(out + [(topic, msgtype, held[3], held[1])])
            if topic == T.RUN_FINISHED:
                self.finish_requested = True
                try:
                    report = json.loads(deserialize_message(held[3], String).data or "{}")
                except ValueError:
                    report = None
                self.last_stamp_ns = report.get("last_stamp_ns") if isinstance(report, dict) else None
        return n

    def _on_events(self, written):
        """Keep each reset and applied trim (sim/events) for the bag's metadata (custom_data, and an MCAP
        metadata record at close): a run whose trim came from the service is reproducible from its bag."""
        for *_, data, _received in written:
            text = deserialize_message(data, String).data
            if text not in self.events:
                self.events.append(text)
        self.bag.custom[EVENTS_KEY] = "[" + ", ".join(self.events) + "]"

    def _on_info(self):
        if not self.ready:
            self.ready = True
            # The launcher starts the controller once it reads this line, so nothing is missed.
            self._ready_wait_start = time.monotonic()
            self.create_timer(0.3, self._say_ready_once)

    def _say_ready_once(self):
        """Say ready once every topic the simulation streams has delivered a sample: a subscription the graph
        lists can still be unmatched at the publisher, and a stream's samples before the match are lost (a lockstep
        run's bag in CI held 72 of its 161 steps; it said ready on the state's publisher being in the graph)."""
        if self._said_ready:
            return
        missing = self._streams_not_heard()
        if not missing:
            self._said_ready = True
            print(READY_LINE, flush=True)
        elif time.monotonic() - self._ready_wait_start > READY_WAIT_WARN_S and not self._ready_wait_warned:
            self._ready_wait_warned = True
            self.get_logger().warning(f"not ready after {READY_WAIT_WARN_S:g} s: no sample yet of "
                                      f"{', '.join(missing)}")

    def _streams_not_heard(self) -> list:
        """The topics the node publishing the state streams that have delivered no sample here yet (the state's own
        name while no node publishes it); not the inputs applied, which a lockstep node waiting for its first
        commands does not publish (it repeats the others)."""
        state = self.resolve_topic_name("state")
        try:
            topics = {name for i in self.get_publishers_info_by_topic(state)
                      for name, _ in self.get_publisher_names_and_types_by_node(i.node_name, i.node_namespace)}
        except RuntimeError:     # rclpy's NodeNameNonExistentError: it left the graph between the two queries
            topics = set()
        if not topics:
            return [state]
        waiting = {t for t in topics if t not in self.subscribed and t not in NOT_RECORDED and "/_" not in t}
        waiting |= {topic for topic in self._streamed_by_the_simulation() if topic not in self.held}
        return sorted(waiting - {self.resolve_topic_name("controls/applied")})

    def run(self, signals) -> int:
        """Record until a stop signal (hsct_sim.ros.shutdown); :meth:`close` closes the bag."""
        from rclpy.executors import SingleThreadedExecutor
        signals.running()
        self._exec = SingleThreadedExecutor(context=self.context)
        self._exec.add_node(self)
        next_turn = 0.0
        while not signals.event.is_set():
            if self.finished:
                signals.event.wait(WAIT_S)
            elif self.take(WAIT_S) < GATHER_BELOW:
                time.sleep(GATHER_S)
            if self.finish_requested and not self.finished:
                self.finish()
            now = time.monotonic()
            if now >= next_turn:            # discovery, the ready line, Foxglove's latched repeat, parameters
                self._exec.spin_once(timeout_sec=0)
                next_turn = now + WAIT_S
        if not self.finished:
            self._drain()
        return 0

    def _drain(self):
        """Take in what DDS already holds (a recorder behind a free-running node may hold seconds of it): until every
        topic taken meanwhile has a sample published after this call (DDS delivers a reliable topic in order, so
        all it sent before is in), or nothing came for :data:`DRAIN_QUIET_S`; :data:`DRAIN_S` at most.  A node still
        publishing kept it the whole 1.4 s, and the recorder's stop then took 2.24 s of its 2 (a CI's signal trial)."""
        self._drain_from_ns, self._published_after = time.time_ns(), {}
        end = time.monotonic() + DRAIN_S
        try:
            while time.monotonic() < end and self.take(DRAIN_QUIET_S):
                if all(self._published_after.values()):
                    break
        finally:
            self._drain_from_ns = None

    def _streamed_by_the_simulation(self) -> list:
        """The recorded topics with a sample time that the node publishing the flight state publishes (not latched)."""
        def nodes(topic):
            return {(i.node_namespace, i.node_name) for i in self.get_publishers_info_by_topic(topic)}
        simulation = nodes(self.resolve_topic_name("state"))
        return [topic for _sub, topic, _type, offset in self.streams.values()
                if offset != _NO_SAMPLE and topic not in self.bag.latched and nodes(topic) & simulation]

    def _take_the_last_step(self):
        """Take messages until every topic the simulation streams has a sample at or after the controller's last step
        (:data:`LAST_STEP_WAIT_S` at most; those still short are named)."""
        if self.last_stamp_ns is None:
            return
        topics = self._streamed_by_the_simulation()

        def reached(topic):
            held = self.held.get(topic)
            ns = None if held is None else sample_ns(held[0], held[3])
            return ns is not None and ns >= self.last_stamp_ns

        def short():
            return [t for t in topics if not reached(t)]
        end = time.monotonic() + LAST_STEP_WAIT_S
        while (missing := short()) and time.monotonic() < end:
            self.take(WAIT_S)
        if missing:
            self.get_logger().warning(f"closing the bag without the run's last step (t = {self.last_stamp_ns / 1e9:g} "
                                      f"s) of {', '.join(missing)}: not received within {LAST_STEP_WAIT_S:g} s")

    def finish(self):
        """The controller reported the run complete: take in the rest, close the bag, write the results from it
        (:func:`hsct_sim.ros.run_results.write_results`, what ``hsct-sim launch`` wrote itself before) and say so
        (``recorder/results``, and a line); then record nothing more and wait for a stop."""
        self._drain()
        self._take_the_last_step()
        self._close_bag()
        self.finished = True
        try:
            text = run_results.write_results(self.params)
        except Exception as exc:  # the bag is there whatever went wrong: say so, still answer the controller
            text = f"results not written: {type(exc).__name__}: {exc}"
            self.get_logger().error(text)
        print(f"{RESULTS_LINE}\n{text}", flush=True)
        self.pub_results.publish(String(data=text))

    def _close_bag(self):
        self.bag.write_encoded([(topic, msgtype, data, received)
                                for topic, (_, received, msgtype, data) in self.held.items()])
        self.held.clear()
        if self.live is not None:
            self.live.close()
            self.live = None
        self.bag.close()
        print(f"recorder: bag {'closed' if self.bag.ok else 'NOT complete'}: {self.bag.bag_dir}", flush=True)

    def close(self):
        """Record the last sample of each topic, close the bag (and the Foxglove server), destroy the node."""
        try:
            if not self.finished:
                self._close_bag()
        finally:
            if self._exec is not None:
                self._exec.shutdown()
            self.destroy_node()


def _taken_by_the_loop(_data):
    raise AssertionError("the recorder's loop takes these messages itself")


USAGE = ("recorder_node",
             "The hsct_sim recorder node: records every topic to a rosbag2 MCAP bag; optionally serves "
             "Foxglove live.")


def main(argv=None) -> int:
    if usage_if_asked(argv, *USAGE, PARAMETERS, ()):
        return 0
    environment.restore_interrupt()
    return shutdown.run_node(RecorderNode, argv, "recorder node")


if __name__ == "__main__":
    sys.exit(main())
