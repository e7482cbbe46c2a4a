"""rclpy QoS profiles of the topic contract (:data:`hsct_sim.recording.topics.QOS`), and the rosbag2 form of
the profiles a topic's publishers actually offer (what the recorder writes in the bag's metadata)."""
from __future__ import annotations

from rclpy.qos import DurabilityPolicy, HistoryPolicy, LivelinessPolicy, QoSProfile, ReliabilityPolicy

from ..recording import topics as T

_HISTORY = {"keep_last": HistoryPolicy.KEEP_LAST, "keep_all": HistoryPolicy.KEEP_ALL}
_RELIABILITY = {"reliable": ReliabilityPolicy.RELIABLE, "best_effort": ReliabilityPolicy.BEST_EFFORT}
_DURABILITY = {"volatile": DurabilityPolicy.VOLATILE, "transient_local": DurabilityPolicy.TRANSIENT_LOCAL}


def profile(kind: str) -> QoSProfile:
    """The rclpy profile of a kind of the contract ("stream", "command", "latched")."""
    q = T.QOS[kind]
    return QoSProfile(history=_HISTORY[q["history"]], depth=q["depth"], reliability=_RELIABILITY[q["reliability"]],
                      durability=_DURABILITY[q["durability"]])


STREAM_QOS, COMMAND_QOS, LATCHED_QOS, EVENTS_QOS = (profile(k) for k in ("stream", "command", "latched", "events"))


def _duration(d) -> dict:
    ns = d.nanoseconds
    return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


def _name(policy) -> str:
    return policy.name.lower()


def ours(topic: str) -> bool:
    """A topic of the contract (the nodes publish it with a :data:`~hsct_sim.recording.topics.QOS` kind)."""
    return topic in T.TYPES or topic.startswith(T.IMU_PREFIX)


def rosbag2_profile(q: QoSProfile, topic: str = "") -> dict:
    """A publisher's offered QoS, as discovered, in rosbag2's metadata.yaml form (rmw's "infinite" durations
    as they come).  Discovery carries no history or depth (rosbag2 writes "unknown", 0): for a topic of the
    contract they are the contract's, which its publisher was created with."""
    liveliness = q.liveliness if q.liveliness != LivelinessPolicy.SYSTEM_DEFAULT else LivelinessPolicy.AUTOMATIC
    history, depth = _name(q.history), int(q.depth)
    if q.history == HistoryPolicy.UNKNOWN and ours(topic):
        contract = T.QOS[T.qos_kind(topic)]
        history, depth = contract["history"], contract["depth"]
    return {"history": history, "depth": depth, "reliability": _name(q.reliability),
            "durability": _name(q.durability), "deadline": _duration(q.deadline), "lifespan": _duration(q.lifespan),
            "liveliness": _name(liveliness), "liveliness_lease_duration": _duration(q.liveliness_lease_duration),
            "avoid_ros_namespace_conventions": bool(q.avoid_ros_namespace_conventions)}
