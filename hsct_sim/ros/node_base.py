"""The nodes' common base: the ``hsct`` namespace, parameters declared from a spec, the run and close of a node."""
from __future__ import annotations

import math
import os
import re
import time

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, ParameterType, SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.parameter import Parameter
from std_msgs.msg import String

#: Parameters every rclpy node declares itself; not ours to check.
ROS_OWN = frozenset({"use_sim_time", "start_type_description_service"})
_TYPES = {"bool": ParameterType.PARAMETER_BOOL, "integer": ParameterType.PARAMETER_INTEGER,
          "double": ParameterType.PARAMETER_DOUBLE, "string": ParameterType.PARAMETER_STRING,
          "double_array": ParameterType.PARAMETER_DOUBLE_ARRAY}


# Discovery on loopback showed a new process the graph's nodes in 0.3-1.6 s (2 loaded cores): the time, from
# the node's creation, it looks for another of its name before it opens anything (the dynamics node's own loading
# takes most of it).  HSCT_DUPLICATE_WAIT_S sets another (s).  A look can miss a node discovered later (a loaded
# machine; two nodes started at once): the watch (DUPLICATE_WATCH_S) goes on while the node runs, and of two
# nodes of one name the one started later yields whenever they meet.
DUPLICATE_WAIT_S = 2.0
DUPLICATE_WATCH_S = 1.0         # wall s between the running node's looks for an older node of its name
# A node's claim topic can follow the node itself in discovery by more than a short look (measured in the suite's
# parallel load: a recorder yielded to a younger one whose claim came over 0.5 s after it): another node of the
# name without a claim counts as older (a node that says nothing of its start) only after this long, wall s.
UNCLAIMED_GRACE_S = 3.0
CLAIM = "_instance_"            # hidden topic ~/_instance_<start ns>_<pid>: when this node of the name started
_CLAIM_RE = re.compile(CLAIM + r"(\d+)_(\d+)$")


def duplicate_wait_s() -> float:
    """The look's length, s: HSCT_DUPLICATE_WAIT_S where set, else DUPLICATE_WAIT_S; read as the node looks, not at
    import (the test suite forks nodes from a process that imported this module once, tests/ros/node_zygote.py)."""
    return float(os.environ.get("HSCT_DUPLICATE_WAIT_S") or DUPLICATE_WAIT_S)


def check_parameter(name: str, kind: str, value, low, high) -> None:
    """A given parameter value against its kind and range: a ValueError the node reports as a configuration error
    (rclpy's own read "expected '3' got '4'" or an InvalidParameterValueException traceback)."""
    shown = f"{name}:={value!r}"
    if kind == "any":
        return
    ok = {"bool": lambda v: isinstance(v, bool),
          "integer": lambda v: isinstance(v, int) and not isinstance(v, bool),
          "double": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
          "string": lambda v: isinstance(v, str),
          "double_array": lambda v: isinstance(v, (list, tuple)) and all(
              isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)}[kind]
    if not ok(value):
        raise ValueError(f"parameter {shown}: must be a {kind.replace('_', ' ')}, got a {type(value).__name__}")
    if low is not None and kind in ("double", "integer") and not (math.isfinite(value) and low <= value <= high):
        raise ValueError(f"parameter {shown}: outside its range {low:g} to {high:g}")


class ConfiguredNode(Node):
    """A node whose parameters are given by a launch file, a YAML file or ``-p``; ``self.params`` holds them.

    The subclass checks ``self.params`` against its configuration (an unknown or misspelt name is an
    error that names it, never a silent default), then :meth:`declare` declares every parameter it
    has, with type, range and description, for the standard parameter services.
    """

    def __init__(self, name: str, **kwargs):
        kwargs.setdefault("namespace", "hsct")
        super().__init__(name, **kwargs)
        self.params = {k: p.value for k, p in self._parameter_overrides.items() if k not in ROS_OWN}
        self._live = {}
        self._created = time.monotonic()
        # On the graph at once: another node of this name compares its start with this one's (the later yields).
        self._claim = (time.time_ns(), os.getpid())
        self.create_publisher(String, f"~/{CLAIM}{self._claim[0]}_{self._claim[1]}", 1)
        self._unclaimed_since = None
        self.duplicate = None       # why this node yielded to an older one of its name (run_node: exit status 2)

    def declare(self, specs, prefixed=(), on_change=None) -> None:
        """Declare ``specs`` (:class:`hsct_sim.ros.config.ParameterSpec`) and each given ``prefix<name>``.

        The declared value is the one given (checked already), else the spec's default.  ``on_change(name,
        value)`` applies a change of a ``live`` parameter; the others are read only.
        """
        declared = set()
        for p in specs:
            self._declare_one(p.name, p.kind, p.default, p.description, p.low, p.high, p.live)
            declared.add(p.name)
        for prefix, kind, text in prefixed:
            for name in self.params:
                if name.startswith(prefix) and name not in declared:
                    self._declare_one(name, kind, None, text, None, None, False)
        self._on_change = on_change
        if on_change is not None:
            self.add_on_set_parameters_callback(self._apply_live)

    def _declare_one(self, name, kind, default, text, low, high, live):
        value = self.params.get(name, default)
        if name in self.params:
            check_parameter(name, kind, value, low, high)
        d = ParameterDescriptor(name=name, description=text, read_only=not live)
        if kind == "any":
            d.dynamic_typing = True
        else:
            d.type = _TYPES[kind]
            if kind == "double":
                value = float(value)
            elif kind == "double_array":
                value = [float(v) for v in value]
        if low is not None and kind == "double":
            d.floating_point_range = [FloatingPointRange(from_value=float(low), to_value=float(high))]
        elif low is not None and kind == "integer":
            d.integer_range = [IntegerRange(from_value=int(low), to_value=int(high), step=1)]
        self.declare_parameter(name, value, d, ignore_override=True)
        if live:
            self._live[name] = kind

    def refuse_duplicate(self, wait_s: float | None = None) -> None:
        """Refuse to run beside another node of this name (its subscribers would get two aircraft interleaved)
        that started before this one; then watch on (:meth:`_watch_duplicates`) while the node runs.

        Looks until ``wait_s`` after the node was created, for discovery to show the graph.  Of two nodes started
        at once, each sees the other's start (``~/_instance_<ns>_<pid>``): the later one refuses, the earlier
        goes on.  ``wait_s``: None, :func:`duplicate_wait_s`.
        """
        wait_s = duplicate_wait_s() if wait_s is None else wait_s
        while True:
            why = self._older_of_my_name(wait_s)
            if why:
                raise ValueError(why)
            if time.monotonic() - self._created >= wait_s and self._unclaimed_since is None:
                break
            time.sleep(0.05)
        self.create_timer(DUPLICATE_WATCH_S, self._watch_duplicates, clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _older_of_my_name(self, wait_s: float) -> str:
        """Why this node must not run ("": it may): another node of its name started before it, or one that says
        nothing of its start (not an hsct_sim node, or an older one) has been on the graph for ``wait_s``, and at
        least UNCLAIMED_GRACE_S."""
        me = (self.get_name(), self.get_namespace())
        others = sum(1 for n in self.get_node_names_and_namespaces() if n == me) - 1
        if others <= 0:
            self._unclaimed_since = None
            return ""
        prefix = f"{self.get_fully_qualified_name().rstrip('/')}/{CLAIM}"
        claims = [tuple(int(g) for g in m.groups()) for topic, _ in self.get_topic_names_and_types()
                  if topic.startswith(prefix) and (m := _CLAIM_RE.search(topic))]
        claims = [c for c in claims if c != self._claim]
        now = time.monotonic()
        if len(claims) < others:        # discovery shows nodes before their topics: give a claim time to come
            self._unclaimed_since = self._unclaimed_since or now
        else:
            self._unclaimed_since = None
        unclaimed_s = now - self._unclaimed_since if self._unclaimed_since else 0.0
        if any(c < self._claim for c in claims) or unclaimed_s >= max(wait_s, UNCLAIMED_GRACE_S):
            return (f"another node named {me[1].rstrip('/')}/{me[0]} is running on this ROS graph "
                    f"(ROS_DOMAIN_ID={os.environ.get('ROS_DOMAIN_ID', '0')}), started before this one: stop it, or "
                    "give this one another name (-r __node:=NAME) or namespace (-r __ns:=/NS), or another domain")
        return ""

    def _watch_duplicates(self) -> None:
        """While running: an older node of this name found (discovered late) -- this one stops (exit status 2)."""
        if self.duplicate is None:
            why = self._older_of_my_name(duplicate_wait_s())
            if why:
                self.duplicate = why
                self.get_logger().error(f"{why}; this one stops")
                from .shutdown import SIGNALS
                SIGNALS.event.set()

    def _apply_live(self, parameters: list[Parameter]) -> SetParametersResult:
        # rclpy has checked type, range and read-only by now; NaN is outside every range.
        for p in parameters:
            if p.name in self._live and isinstance(p.value, float) and not math.isfinite(p.value):
                return SetParametersResult(successful=False, reason=f"{p.name} must be finite, got {p.value}")
        for p in parameters:
            if p.name in self._live:
                self._on_change(p.name, p.value)
        return SetParametersResult(successful=True)


def usage_if_asked(argv, executable: str, summary: str, specs, prefixed=()) -> bool:
    """Print the node's usage and parameters and return True if -h/--help is among its own arguments (those
    before ``--ros-args``): the node then starts nothing."""
    import sys

    from .config import parameter_table
    args = list(sys.argv if argv is None else argv)[1:]
    own = args[:args.index("--ros-args")] if "--ros-args" in args else args
    if not any(a in ("-h", "--help") for a in own):
        return False
    print(f"usage: {executable} [-h] [--ros-args [--params-file FILE] [-p NAME:=VALUE ...] [-r __ns:=/hsct] ...]\n\n"
          f"{summary}\n\nParameters (a ROS 2 parameter file's /hsct/<node> section, or -p):\n\n"
          f"{parameter_table(specs, prefixed)}")
    return True
