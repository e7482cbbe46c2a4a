"""Arrays <-> messages for the dynamics node (message classes only; no node, no rclpy graph).

The numbers of every message come from :mod:`hsct_sim.recording.messages`, which builds the library
bag's messages too (one mapping of each); this module puts them into rclpy message objects.
Frame names (see :mod:`hsct_sim.recording.rep103` and hsct_msgs_py/README.md):
``odom`` (ENU), ``odom_ned`` (NED), ``base_link`` (FLU at the CG), ``base_link_frd`` (FRD at the CG),
``<sensor>_imu_link`` (FLU at an accelerometer sensor, parallel to base_link).
"""
from __future__ import annotations

import array

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import InertiaStamped, TransformStamped
from hsct_msgs.msg import (
    AccelerometerReading,
    Accelerometers,
    Engine,
    EngineState,
    FlightState,
    NamedInputs,
    SurfaceCommand,
    ThrottleCommand,
    VehicleInfo,
)
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu
from tf2_msgs.msg import TFMessage

from ..core import state as S
from ..recording import cdr
from ..recording import messages as M
from ..recording import topics as T
from ..recording.msgdefs import schema_text
from ..recording.topics import BASE_LINK, ODOM

BASE_LINK_FRD = T.BODY_FRAME


def stamp(t_s: float) -> Time:
    """builtin_interfaces/Time of a simulation time (s, >= 0), to the nanosecond."""
    ns = int(round(float(t_s) * 1e9))
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def stamped(msg, t_s, frame: str = ""):
    """``msg`` with its header's stamp at sim time t_s and its frame (the message, for chaining)."""
    msg.header.stamp = stamp(t_s)
    msg.header.frame_id = frame
    return msg


def time_of(t: Time) -> float:
    return t.sec + t.nanosec * 1e-9


def doubles(values) -> array.array:
    return array.array("d", np.asarray(values, dtype=float).reshape(-1).tolist())


# SurfaceCommand / ThrottleCommand fields <-> model input names.
def surface_fields():
    return [f for f in SurfaceCommand.get_fields_and_field_types() if f.endswith("_deg")]


SURFACE_FIELDS = surface_fields()
SURFACE_INPUTS = [f[:-4].upper() for f in SURFACE_FIELDS]
THROTTLE_FIELDS = [f for f in ThrottleCommand.get_fields_and_field_types() if f.endswith("_deg")]
THROTTLE_INPUTS = [f[:-4].upper() for f in THROTTLE_FIELDS]


def _command(cls, fields, inputs, t_s, u_by_name: dict):
    msg = stamped(cls(), t_s)
    for f, n in zip(fields, inputs):
        setattr(msg, f, float(u_by_name.get(n, 0.0)))
    return msg


def surface_command(t_s, u_by_name: dict) -> SurfaceCommand:
    return _command(SurfaceCommand, SURFACE_FIELDS, SURFACE_INPUTS, t_s, u_by_name)


def throttle_command(t_s, u_by_name: dict) -> ThrottleCommand:
    return _command(ThrottleCommand, THROTTLE_FIELDS, THROTTLE_INPUTS, t_s, u_by_name)


def named_inputs(t_s, names, values) -> NamedInputs:
    """A NamedInputs command (or report) of inputs by name, each in its unit (deg; % for a rocket's TAU)."""
    msg = stamped(NamedInputs(), t_s)
    msg.names = [str(n) for n in names]
    msg.values_deg = doubles(values)
    return msg


def command_values(msg) -> tuple[list, list]:
    """(input names, values) of a SurfaceCommand, ThrottleCommand or NamedInputs."""
    if isinstance(msg, SurfaceCommand):
        return SURFACE_INPUTS, [getattr(msg, f) for f in SURFACE_FIELDS]
    if isinstance(msg, ThrottleCommand):
        return THROTTLE_INPUTS, [getattr(msg, f) for f in THROTTLE_FIELDS]
    return list(msg.names), list(msg.values_deg)


def _stamp_leaves(t_s: float, prefix: str = "header.stamp") -> dict:
    """{prefix.sec, prefix.nanosec} of a simulation time (s, >= 0), to the nanosecond, as :func:`stamp`."""
    ns = int(round(float(t_s) * 1e9))
    sec, nanosec = _STAMP_KEYS.get(prefix) or _STAMP_KEYS.setdefault(prefix, (f"{prefix}.sec", f"{prefix}.nanosec"))
    return {sec: ns // 1_000_000_000, nanosec: ns % 1_000_000_000}


_STAMP_KEYS = {}


def _fill(msg, leaves: dict) -> None:
    """Set each leaf path ('a.b.c', 'sensors.0.nx_g') of an rclpy message to its value."""
    for path, value in leaves.items():
        obj = msg
        *head, leaf = path.split(".")
        for p in head:
            obj = obj[int(p)] if p.isdigit() else getattr(obj, p)
        setattr(obj, leaf, value)


def _type_name(cls) -> str:
    return f"{cls.__module__.split('.')[0]}/msg/{cls.__name__}"


class MessageFactory:
    """Builds every message the dynamics node publishes from the engine's arrays.

    Each message is a template (its strings and array lengths: frames, names) and the leaves of this step
    ({leaf path: number}, from :mod:`hsct_sim.recording.messages`).  With ``encoded=True`` a method returns
    the message's CDR bytes for ``Publisher.publish``: the template is serialized once per topic
    (:func:`hsct_sim.recording.cdr.layout`) and each step's numbers are written into it
    (:class:`~hsct_sim.recording.cdr.RowWriter`), the same bytes rclpy would make of the message object
    (tests/test_ros_layer_pure.py) at a fraction of the cost.  Otherwise it returns the rclpy message.
    """

    def __init__(self, scenario, sensor_names=()):
        self.scenario = scenario
        self.model = scenario.model
        self.sensor_names = tuple(sensor_names)
        self.radius_ft = float(self.model.earth.radius_ft)
        self.lat0 = self.lon0 = 0.0
        n_eng = self.model.engines.count if self.model.engines else 0
        self.engine_names = tuple(self.model.engines.names) if n_eng else ()
        self.n_surfaces = self.model.n_surfaces
        self.input_names = [str(n) for n in self.model.input_names]
        self._writers = {}
        self._commands_of = (None, [])
        self._engine_keys = [tuple(f"engines.{i}.{f}" for f in ("pla_command_deg", "pla_filtered_deg", "net_thrust_lbf",
                                                               "thrust_max_lbf", "thrust_min_lbf"))
                             + (f"pla{i + 1}_filtered_deg", f"thrust{i + 1}_lbf") for i in range(n_eng)]

    def set_origin(self, x) -> None:
        """Origin of ``odom``: the latitude and longitude of this state, at sea level."""
        self.lat0, self.lon0 = float(x[S.LAT]), float(x[S.LON])

    def _make(self, cls, setup, leaves: dict, encoded: bool, key=()):
        """The message ``cls`` with ``setup`` (its template) applied and ``leaves`` filled: an rclpy
        message, or its CDR bytes (``encoded``; one writer per type and template ``key``)."""
        if encoded:
            writer = self._writers.get((cls, key))
            if writer is not None:
                return writer.bytes(leaves)
        msg = cls()
        setup(msg)
        _fill(msg, leaves)
        if not encoded:
            return msg
        if len(self._writers) > 64:          # templates that change (status texts): keep the recent ones
            self._writers.clear()
        types = cdr.parse_schema(_type_name(cls), schema_text(_type_name(cls)))
        writer = self._writers[(cls, key)] = cdr.RowWriter(cdr.layout(types, _type_name(cls), msg), leaves)
        return writer.bytes(leaves)

    # ---- hsct_msgs ----------------------------------------------------------------------------
    _STATUS_TEXTS = ("last_rejection", "status_message")

    def flight_state(self, t, k, x, o, gust, status: dict, encoded: bool = False):
        leaves = _stamp_leaves(t)
        leaves["sim_time_s"] = float(t)
        leaves["step"] = int(k)
        leaves.update(M.flight_state_fields(x, o))
        leaves["state_vector"] = np.asarray(x, dtype=float).tolist()
        leaves["gust_u_fps"], leaves["gust_v_fps"], leaves["gust_w_fps"] = np.asarray(gust, dtype=float).tolist()
        texts = tuple(str(status.get(n, "")) for n in self._STATUS_TEXTS)
        leaves.update((n, v) for n, v in status.items() if n not in self._STATUS_TEXTS)

        def setup(m):
            m.header.frame_id = BASE_LINK_FRD
            m.last_rejection, m.status_message = texts
        return self._make(FlightState, setup, leaves, encoded, texts)

    def accelerometers(self, t, o, encoded: bool = False):
        leaves = _stamp_leaves(t)
        # Where the CG is now (it moves as a rocket burns).
        leaves["cg.bs_in"], leaves["cg.bl_in"], leaves["cg.wl_in"] = o["xcg_bs_in"], o["ycg_bl_in"], o["zcg_wl_in"]
        for axis in "xyz":
            leaves[f"cg.n{axis}_g"] = o[f"n{axis}_g"]
            for i in range(len(self.sensor_names)):
                leaves[f"sensors.{i}.n{axis}_g"] = o[f"n{axis}_s{i + 1}_g"]

        def setup(m):
            m.header.frame_id = BASE_LINK_FRD
            m.cg = AccelerometerReading(name="cg", gravity_bias_removed=False)
            locs = self.model.sensors_bs_bl_wl_in
            m.sensors = [AccelerometerReading(name=name, bs_in=float(locs[i][0]), bl_in=float(locs[i][1]),
                                              wl_in=float(locs[i][2]), gravity_bias_removed=True)
                         for i, name in enumerate(self.sensor_names)]
        return self._make(Accelerometers, setup, leaves, encoded)

    def engines(self, t, x, u, o, encoded: bool = False):
        leaves = _stamp_leaves(t)
        if self.engine_names:
            tmax, tmin = M.engine_thrust_ranges(self.model, x[None, :], [o["mach"]])
            tmax, tmin = tmax[0].tolist(), tmin[0].tolist()
            cmd = self._engine_commands(u)
            for i, (command, filtered, thrust, high, low, pla, net) in enumerate(self._engine_keys):
                leaves[command], leaves[filtered] = cmd[i], o[pla]
                leaves[thrust], leaves[high], leaves[low] = o[net], tmax[i], tmin[i]

        def setup(m):
            m.header.frame_id = BASE_LINK_FRD
            m.engines = [Engine(name=str(n)) for n in self.engine_names]
        return self._make(EngineState, setup, leaves, encoded)

    def _engine_commands(self, u) -> list:
        """M.engine_commands of the held inputs, worked out again only when they change (a command)."""
        key = np.asarray(u, dtype=float).tobytes()
        if key != self._commands_of[0]:
            self._commands_of = (key, M.engine_commands(self.model, u).tolist())
        return self._commands_of[1]

    def mass(self, t, o, encoded: bool = False):
        """Mass, CG and inertia now (geometry_msgs/InertiaStamped, SI; see recording.messages.mass_fields)."""
        leaves = _stamp_leaves(t)
        leaves.update(M.mass_fields(o))

        def setup(m):
            m.header.frame_id = T.STATION_FRAME
        return self._make(InertiaStamped, setup, leaves, encoded)

    def applied(self, t, u, encoded: bool = False):
        """The inputs integrated from t on (NamedInputs, each in its unit)."""
        leaves = _stamp_leaves(t)
        leaves["values_deg"] = np.asarray(u, dtype=float).tolist()

        def setup(m):
            m.names = self.input_names
        return self._make(NamedInputs, setup, leaves, encoded)

    def vehicle_info(self, t, lockstep: bool, o: dict | None = None) -> VehicleInfo:
        """The vehicle and run; weight and CG those of the outputs ``o`` of the current state if given
        (the mass at this reset: a rocket's falls as it burns), else the run's initial ones."""
        sc, mdl = self.scenario, self.model
        msg = stamped(VehicleInfo(), t)
        msg.scenario, msg.vehicle, msg.description = sc.name, sc.vehicle.name, sc.description
        msg.integrator, msg.dt_s = sc.method, float(sc.dt_s)
        msg.state_names, msg.state_units = list(mdl.state_names), list(mdl.state_units)
        msg.input_names = list(mdl.input_names)
        msg.input_min_deg, msg.input_max_deg = doubles(mdl.input_min), doubles(mdl.input_max)
        msg.sensor_names = list(self.sensor_names)
        locs = mdl.sensors_bs_bl_wl_in.reshape(-1, 3)
        msg.sensor_bs_in, msg.sensor_bl_in, msg.sensor_wl_in = doubles(locs[:, 0]), doubles(locs[:, 1]), doubles(locs[:, 2])
        o = o or {}
        msg.weight_lbf = float(o.get("weight_lbf", mdl.mass.weight_lbf))
        msg.xcg_pmac = float(o.get("xcg_pmac", mdl.mass.xcg_pmac))
        msg.earth_rotation = bool(mdl.earth.omega_effective_rps)
        msg.turbulence, msg.turbulence_seed = bool(sc.dryden), int(sc.turbulence_seed)
        msg.lockstep = bool(lockstep)
        return msg

    # ---- standard messages (REP-103/105, SI) --------------------------------------------------------
    def _pose(self, x):
        return M.pose_enu(x, self.lat0, self.lon0, self.radius_ft)

    def odometry(self, t, x, o, pose=None, encoded: bool = False):
        leaves = _stamp_leaves(t)
        leaves.update(M.odometry_fields(x, o, pose or self._pose(x)))

        def setup(m):
            m.header.frame_id, m.child_frame_id = ODOM, BASE_LINK
        return self._make(Odometry, setup, leaves, encoded)

    def imus(self, t, x, o, pose=None, encoded: bool = False) -> list:
        """sensor_msgs/Imu at the CG (frame base_link) and at each sensor (frame <name>_imu_link)."""
        stamp_leaves = _stamp_leaves(t)
        out = []
        for _, frame, cols in M.imu_fields(x, o, pose or self._pose(x), self.sensor_names):
            def setup(m, frame=frame):
                m.header.frame_id = frame
            out.append(self._make(Imu, setup, dict(stamp_leaves, **cols), encoded, frame))
        return out

    def tf(self, t, x, pose=None, encoded: bool = False):
        pos, q = pose or self._pose(x)
        leaves = _stamp_leaves(t, "transforms.0.header.stamp")
        for axis, v in zip("xyz", pos):
            leaves[f"transforms.0.transform.translation.{axis}"] = float(v)
        for axis, v in zip("xyzw", q):
            leaves[f"transforms.0.transform.rotation.{axis}"] = float(v)

        def setup(m):
            m.transforms = [TransformStamped(child_frame_id=BASE_LINK)]
            m.transforms[0].header.frame_id = ODOM
        return self._make(TFMessage, setup, leaves, encoded)

    def static_tf(self, t) -> TFMessage:
        """odom -> odom_ned, base_link -> base_link_frd, base_link -> <sensor>_imu_link."""
        out = []
        for parent, child, pos, q in M.static_transforms(self.sensor_names, self.model.sensor_offsets_ft):
            ts = stamped(TransformStamped(), t, parent)
            ts.child_frame_id = child
            ts.transform.translation.x, ts.transform.translation.y, ts.transform.translation.z = (float(c) for c in pos)
            ts.transform.rotation.x, ts.transform.rotation.y, ts.transform.rotation.z, ts.transform.rotation.w = \
                (float(c) for c in q)
            out.append(ts)
        return TFMessage(transforms=out)

    def clock(self, t, encoded: bool = False):
        return self._make(Clock, lambda m: None, _stamp_leaves(t, "clock"), encoded)


