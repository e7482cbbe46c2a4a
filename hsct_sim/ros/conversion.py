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
from ..recording import messages as M
from ..recording import topics as T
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


def _fill(msg, fields: dict, row=None) -> None:
    """Set each leaf path ('a.b.c') of an rclpy message to its value (element ``row`` of it if given), as a float."""
    parents = {"": msg}
    for path, value in fields.items():
        head, _, leaf = path.rpartition(".")
        obj = parents.get(head)
        if obj is None:
            obj = msg
            for p in head.split("."):
                obj = getattr(obj, p)
            parents[head] = obj
        setattr(obj, leaf, float(value if row is None else value[row]))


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


class MessageFactory:
    """Builds every message the dynamics node publishes from the engine's arrays."""

    def __init__(self, scenario, sensor_names=()):
        self.scenario = scenario
        self.model = scenario.model
        self.sensor_names = tuple(sensor_names)
        self.radius_ft = float(self.model.earth.radius_ft)
        self.lat0 = self.lon0 = 0.0
        n_eng = self.model.engines.count if self.model.engines else 0
        self.engine_names = tuple(self.model.engines.names) if n_eng else ()
        self.n_surfaces = self.model.n_surfaces

    def set_origin(self, x) -> None:
        """Origin of ``odom``: the latitude and longitude of this state, at sea level."""
        self.lat0, self.lon0 = float(x[S.LAT]), float(x[S.LON])

    # ---- hsct_msgs ----------------------------------------------------------------------------
    def flight_state(self, t, k, x, o, gust, status: dict) -> FlightState:
        m = stamped(FlightState(), t, BASE_LINK_FRD)
        m.sim_time_s = float(t)
        m.step = int(k)
        for field, value in M.flight_state_fields(x, o).items():
            setattr(m, field, float(value))
        m.state_vector = doubles(x)
        m.gust_u_fps, m.gust_v_fps, m.gust_w_fps = (float(g) for g in gust)
        for key, value in status.items():
            setattr(m, key, value)
        return m

    def accelerometers(self, t, o) -> Accelerometers:
        msg = stamped(Accelerometers(), t, BASE_LINK_FRD)
        # Where the CG is now (it moves as a rocket burns).
        msg.cg = AccelerometerReading(name="cg", bs_in=o["xcg_bs_in"], bl_in=o["ycg_bl_in"], wl_in=o["zcg_wl_in"],
                                      nx_g=o["nx_g"], ny_g=o["ny_g"], nz_g=o["nz_g"], gravity_bias_removed=False)
        sensors = []
        for i, name in enumerate(self.sensor_names):
            loc = self.model.sensors_bs_bl_wl_in[i]
            sensors.append(AccelerometerReading(
                name=name, bs_in=float(loc[0]), bl_in=float(loc[1]), wl_in=float(loc[2]),
                nx_g=o[f"nx_s{i + 1}_g"], ny_g=o[f"ny_s{i + 1}_g"], nz_g=o[f"nz_s{i + 1}_g"], gravity_bias_removed=True))
        msg.sensors = sensors
        return msg

    def engines(self, t, x, u, o) -> EngineState:
        msg = stamped(EngineState(), t, BASE_LINK_FRD)
        eng = self.model.engines
        if eng:
            tmax, tmin = M.engine_thrust_ranges(self.model, x[None, :], [o["mach"]])
            cmd = M.engine_commands(self.model, u)
            msg.engines = [Engine(name=str(n), pla_command_deg=float(cmd[i]), pla_filtered_deg=o[f"pla{i + 1}_filtered_deg"],
                                  net_thrust_lbf=o[f"thrust{i + 1}_lbf"], thrust_max_lbf=float(tmax[0, i]),
                                  thrust_min_lbf=float(tmin[0, i]))
                           for i, n in enumerate(self.engine_names)]
        return msg

    def mass(self, t, o) -> InertiaStamped:
        """Mass, CG and inertia now (geometry_msgs/InertiaStamped, SI; see recording.messages.mass_fields)."""
        msg = stamped(InertiaStamped(), t, T.STATION_FRAME)
        _fill(msg, M.mass_fields(o))
        return msg

    def applied(self, t, u) -> NamedInputs:
        return named_inputs(t, self.model.input_names, u)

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
        return M.pose_enu(np.asarray(x)[None, :], self.lat0, self.lon0, self.radius_ft)

    def odometry(self, t, x, o, pose=None) -> Odometry:
        msg = stamped(Odometry(), t, ODOM)
        msg.child_frame_id = BASE_LINK
        _fill(msg, M.odometry_fields(np.asarray(x)[None, :], o, pose or self._pose(x)), 0)
        return msg

    def imus(self, t, x, o, pose=None) -> list:
        """sensor_msgs/Imu at the CG (frame base_link) and at each sensor (frame <name>_imu_link)."""
        out = []
        for _, frame, cols in M.imu_fields(np.asarray(x)[None, :], o, pose or self._pose(x),
                                           self.sensor_names):
            m = stamped(Imu(), t, frame)
            _fill(m, cols, 0)
            out.append(m)
        return out

    def tf(self, t, x, pose=None) -> TFMessage:
        pos, q = pose or self._pose(x)
        ts = stamped(TransformStamped(), t, ODOM)
        ts.child_frame_id = BASE_LINK
        tr = ts.transform.translation
        tr.x, tr.y, tr.z = (float(c) for c in pos[0])
        r = ts.transform.rotation
        r.x, r.y, r.z, r.w = (float(c) for c in q[0])
        return TFMessage(transforms=[ts])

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

    @staticmethod
    def clock(t) -> Clock:
        return Clock(clock=stamp(t))


