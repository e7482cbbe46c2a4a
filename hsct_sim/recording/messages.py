"""The messages of a run, built from a TimeHistory: what the dynamics node publishes, as columns.

Each topic is a :class:`TopicTable`: one message as a template (a dict with
the .msg field names; its strings and array lengths hold for every message)
plus ``columns`` of numbers by leaf path, one row per recorded step.  That is
what :meth:`hsct_sim.recording.cdr.Layout.fill` turns into CDR in one go, and
:meth:`TopicTable.message` turns back into the dict of any one row.
Field meanings and units are the hsct_msgs .msg files'.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np

from ..core import state as S
from ..core.frames import t_bv
from ..core.units import FT_M, IN_M, SLUG_KG
from . import rep103
from . import topics as T

NS_PER_S = 1_000_000_000


@dataclass
class TopicTable:
    topic: str
    msgtype: str
    template: dict
    columns: dict          # leaf path -> (n,) or (n, k) array
    stamps_ns: np.ndarray  # (n,) int64, log time of each message

    def __len__(self):
        return len(self.stamps_ns)

    def message(self, i: int) -> dict:
        """Row i as a nested dict (lists for arrays), e.g. for a live publisher or a test."""
        msg = copy.deepcopy(self.template)
        for path, values in self.columns.items():
            value = np.asarray(values)[i]
            value = value.tolist() if np.ndim(value) else value.item()
            _set(msg, path.split("."), value)
        return msg


def _set(msg, keys, value):
    for k in keys[:-1]:
        msg = msg[int(k)] if isinstance(msg, list) else msg.setdefault(k, {})
    last = keys[-1]
    if isinstance(msg, list):
        msg[int(last)] = value
    else:
        msg[last] = value


def stamps_ns(time_s) -> np.ndarray:
    return np.round(np.asarray(time_s, dtype=float) * NS_PER_S).astype(np.int64)


def _header(frame_id=T.BODY_FRAME):
    return {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": frame_id}


def _stamp_columns(ns):
    return {"header.stamp.sec": (ns // NS_PER_S).astype(np.int32), "header.stamp.nanosec": (ns % NS_PER_S).astype(np.uint32)}


# FlightState field <- TimeHistory signal (a rigid-body state or a model output): the one mapping, used by
# the node's messages (hsct_sim.ros.conversion), the library bag (below) and the reader (reader.py).
FLIGHT_STATE_SIGNALS = {
    "latitude_rad": "lat", "longitude_rad": "lon", "altitude_ft": "h",
    "v_north_fps": "v_north_fps", "v_east_fps": "v_east_fps", "v_down_fps": "v_down_fps",
    "v_east_earth_fps": "v_east_rel_fps", "h_dot_fps": "h_dot_fps",
    "u_fps": "u", "v_fps": "v", "w_fps": "w", "p_rps": "p", "q_rps": "q", "r_rps": "r",
    "phi_rad": "phi", "theta_rad": "theta", "psi_rad": "psi",
    "vt_fps": "vt_fps", "mach": "mach", "qbar_psf": "qbar_psf", "alpha_rad": "alpha_rad", "beta_rad": "beta_rad",
    "vt_dot_fps2": "vt_dot_fps2", "alpha_dot_rps": "alpha_dot_rps", "beta_dot_rps": "beta_dot_rps",
    "gamma_h_rad": "gamma_h_rad", "gamma_v_rad": "gamma_v_rad",
}
_RIGID_INDEX = {name: i for i, name in enumerate(S.RIGID_NAMES)}


def _columns(x, *index) -> list:
    """States ``index`` of ``x``: floats of one state (n_states,), (n,) columns of rows (n, n_states).  The
    mappings below take either, so the node's one message and the library's table are the same numbers."""
    if np.ndim(x) == 1:
        row = np.asarray(x, dtype=float).tolist()
        return [row[i] for i in index]
    x = np.asarray(x, dtype=float)
    return [x[:, i] for i in index]


_FLIGHT_STATE_FROM = [(f, _RIGID_INDEX.get(s), s) for f, s in FLIGHT_STATE_SIGNALS.items()]


def flight_state_fields(x, outputs) -> dict:
    """FlightState field -> value(s) of states ``x`` (..., n_states) and model ``outputs`` (same leading shape)."""
    if np.ndim(x) == 1:
        row = np.asarray(x, dtype=float).tolist()
        return {f: row[i] if i is not None else float(outputs[s]) for f, i, s in _FLIGHT_STATE_FROM}
    x = np.asarray(x, dtype=float)
    return {f: x[..., i] if i is not None else np.asarray(outputs[s], dtype=float) for f, i, s in _FLIGHT_STATE_FROM}


def _surface_field(input_name: str) -> str:
    return f"{input_name.lower()}_deg"


# ---- what the nodes and the batch recorder both publish (one definition, no ROS) ----------------------------
def engine_commands(model, u) -> np.ndarray:
    """Each engine's command (n, count): its first engine input (PLA1..n, a rocket's TAU), within the input limits."""
    eng = model.engines
    cmd = np.clip(np.asarray(u, dtype=float)[..., model.n_surfaces:], eng.input_min, eng.input_max)
    return cmd[..., :eng.count]


def engine_thrust_ranges(model, x, mach) -> tuple:
    """(thrust_max, thrust_min) (n, count), lbf, of states x (n, n_states) at Mach (n,): the engine set's own
    :meth:`thrust_range_lbf` (the HSCT's TLIMIT tables; a rocket's eq. [RK 4] at its command limits)."""
    x = np.atleast_2d(np.asarray(x, dtype=float))
    mach = np.asarray(mach, dtype=float).reshape(x.shape[0])
    return model.engines.thrust_range_lbf(x[:, S.N_RIGID:], x[:, S.H], mach, model.options.tlimit)


# ---- the standard messages (REP-103/105, SI): (n,) columns of rows of states, floats of one state ----------
def pose_enu(x, lat0: float, lon0: float, radius_ft: float) -> tuple:
    """((east, north, up) m of base_link in odom, quaternion (x, y, z, w)) of states x (n, n_states) or (n_states,)."""
    lat, lon, h, phi, theta, psi = _columns(x, S.LAT, S.LON, S.H, S.PHI, S.THETA, S.PSI)
    return (rep103.odom_position_m(lat, lon, h, lat0, lon0, radius_ft),
            rep103.q_enu_from_flu_parts(phi, theta, psi))


def odometry_fields(x, outputs, pose) -> dict:
    """nav_msgs/Odometry leaf path -> value(s): pose in odom; Earth-relative velocity (m/s) and inertial body
    rates (rad/s) in base_link (FLU) axes."""
    phi, theta, psi, p, q, r = _columns(x, S.PHI, S.THETA, S.PSI, S.P, S.Q, S.R)
    pos, quat = pose
    keys = ("v_north_fps", "v_east_rel_fps", "v_down_fps")
    if np.ndim(x) == 1:
        v_ned = np.array([float(outputs[k]) for k in keys])
    else:
        v_ned = np.stack([np.broadcast_to(np.asarray(outputs[k], dtype=float), (len(x),)) for k in keys], axis=-1)
    v_frd = np.matmul(t_bv(phi, theta, psi), v_ned[..., None])[..., 0].T
    lin = rep103.frd_to_flu(v_frd * FT_M)
    ang = rep103.frd_to_flu((p, q, r))
    out = {}
    for k, axis in enumerate("xyz"):
        out[f"pose.pose.position.{axis}"] = pos[k]
        out[f"twist.twist.linear.{axis}"] = lin[k]
        out[f"twist.twist.angular.{axis}"] = ang[k]
    for k, axis in enumerate("xyzw"):
        out[f"pose.pose.orientation.{axis}"] = quat[k]
    return out


def imu_fields(x, outputs, pose, sensor_names) -> list:
    """[(Imu topic, frame, {leaf path: value(s)})] at the CG (frame base_link) and at each accelerometer sensor:
    attitude in odom, body rates (FLU, rad/s), specific force (FLU, m/s^2, the 1 g bias restored: an IMU
    measures it)."""
    w = rep103.frd_to_flu(_columns(x, S.P, S.Q, S.R))
    _, quat = pose
    g = outputs["gravity_fps2"]
    specs = [("cg", T.BASE_LINK, "", False)]
    specs += [(n, T.imu_frame(n), f"_s{i + 1}", True) for i, n in enumerate(sensor_names)]
    out = []
    for name, frame, suffix, bias_removed in specs:
        a = rep103.specific_force_flu_mps2(*(outputs[f"n{ax}{suffix}_g"] for ax in "xyz"), g, bias_removed)
        cols = {}
        for k, axis in enumerate("xyz"):
            cols[f"angular_velocity.{axis}"] = w[k]
            cols[f"linear_acceleration.{axis}"] = a[k]
        for k, axis in enumerate("xyzw"):
            cols[f"orientation.{axis}"] = quat[k]
        out.append((T.imu_topic(name), frame, cols))
    return out


def static_transforms(sensor_names, sensor_offsets_ft) -> list:
    """[(parent, child, translation m, quaternion)]: odom -> odom_ned, base_link -> base_link_frd and
    base_link -> <sensor>_imu_link (at the sensor, parallel to base_link)."""
    items = [(T.ODOM, T.ODOM_NED, (0.0, 0.0, 0.0), rep103.Q_ENU_TO_NED),
             (T.BASE_LINK, T.BODY_FRAME, (0.0, 0.0, 0.0), rep103.Q_FLU_TO_FRD)]
    items += [(T.BASE_LINK, T.imu_frame(n), rep103.sensor_offset_flu_m(off), (0.0, 0.0, 0.0, 1.0))
              for n, off in zip(sensor_names, sensor_offsets_ft)]
    return items


def mass_fields(outputs) -> dict:
    """geometry_msgs/Inertia fields (SI) of the mass properties in ``outputs`` (model outputs, arrays or floats).

    m (kg); com: the CG in the station-datum frame (:data:`topics.STATION_FRAME`, FLU, m); the inertia tensor
    about the CG in FLU axes (kg m^2; FRD -> FLU leaves ixx, iyy, izz and the tensor's xz element, which is the
    report's Ixz, eq. 2.10).  They change as propellant burns.
    """
    inertia = SLUG_KG * FT_M ** 2
    o = {k: outputs[k] for k in _MASS_OUTPUTS}
    zero = np.zeros_like(o["mass_slug"]) if np.ndim(o["mass_slug"]) else 0.0
    return {"inertia.m": o["mass_slug"] * SLUG_KG, "inertia.com.x": -o["xcg_bs_in"] * IN_M,
            "inertia.com.y": -o["ycg_bl_in"] * IN_M, "inertia.com.z": o["zcg_wl_in"] * IN_M,
            "inertia.ixx": o["ixx_slugft2"] * inertia, "inertia.iyy": o["iyy_slugft2"] * inertia,
            "inertia.izz": o["izz_slugft2"] * inertia, "inertia.ixz": o["ixz_slugft2"] * inertia,
            "inertia.ixy": zero, "inertia.iyz": zero}


_MASS_OUTPUTS = ("mass_slug", "xcg_bs_in", "ycg_bl_in", "zcg_wl_in", "ixx_slugft2", "iyy_slugft2", "izz_slugft2",
                 "ixz_slugft2")


def mass_from_fields(m, com, ixx, iyy, izz, ixz) -> dict:
    """The time-history names (core units) of geometry_msgs/Inertia values: the inverse of :func:`mass_fields`."""
    inertia = SLUG_KG * FT_M ** 2
    return {"mass_slug": np.asarray(m) / SLUG_KG, "xcg_bs_in": -np.asarray(com[0]) / IN_M,
            "ycg_bl_in": -np.asarray(com[1]) / IN_M, "zcg_wl_in": np.asarray(com[2]) / IN_M,
            "ixx_slugft2": np.asarray(ixx) / inertia, "iyy_slugft2": np.asarray(iyy) / inertia,
            "izz_slugft2": np.asarray(izz) / inertia, "ixz_slugft2": np.asarray(ixz) / inertia}


def named_commands(input_names) -> bool:
    """Whether a vehicle is commanded with NamedInputs: its inputs are not exactly the SurfaceCommand and
    ThrottleCommand fields (the Reference H's 18 surfaces, gear and PLA1..4 are; a rocket's fins and TAU are
    not, nor would a two-engine vehicle's PLA1, PLA2 be: the node rejects a command naming unknown inputs)."""
    fields = {f for f in _fields_of(T.TYPES[T.SURFACE_COMMAND]) | _fields_of(T.TYPES[T.THROTTLE_COMMAND])
              if f.endswith("_deg")}
    return {_surface_field(n) for n in input_names} != fields


def time_history_tables(th, scenario, aircraft: int = 0, clock: bool = False, commands: bool = False) -> list:
    """The topics of a batch run, each with the dynamics node's name and type, in the order it first publishes them.

    Always: vehicle info and the static transforms, flight state,
    accelerometers, engines, the applied inputs (every command the model
    integrated, in each input's unit), mass properties, the IMUs (CG and each
    sensor), odometry and /tf.  ``commands`` adds the SurfaceCommand /
    ThrottleCommand a controller would have sent (the same numbers again;
    NamedInputs on controls/named for a vehicle whose inputs are not those
    messages' fields), ``clock`` a /clock topic (a replay makes its own).
    """
    model = scenario.model
    ns = stamps_ns(th.time_s)
    n = len(ns)
    dt_s = float(th.meta.get("dt_s", scenario.dt_s))
    steps = np.round(np.asarray(th.time_s) / dt_s).astype(np.uint64)
    stamp = _stamp_columns(ns)
    x = th.states[:, aircraft, :]
    outs = {k: v[:, aircraft] for k, v in th.outputs.items()}
    sensors = list(scenario.sensor_names)
    tables = []

    info = {
        "header": _header(""), "scenario": scenario.name, "vehicle": scenario.vehicle.name,
        "description": scenario.description, "integrator": str(th.meta.get("method", scenario.method)),
        "dt_s": dt_s, "state_names": list(model.state_names), "state_units": list(model.state_units),
        "input_names": list(model.input_names), "input_min_deg": [float(a) for a in model.input_min],
        "input_max_deg": [float(a) for a in model.input_max], "sensor_names": sensors,
        "sensor_bs_in": [float(s[0]) for s in model.sensors_bs_bl_wl_in],
        "sensor_bl_in": [float(s[1]) for s in model.sensors_bs_bl_wl_in],
        "sensor_wl_in": [float(s[2]) for s in model.sensors_bs_bl_wl_in],
        # The mass at the run's first step (constant for the HSCT; the mass topic has it at every step).
        "weight_lbf": float(outs["weight_lbf"][0]) if "weight_lbf" in outs else float(model.mass.weight_lbf),
        "xcg_pmac": float(outs["xcg_pmac"][0]) if "xcg_pmac" in outs else float(model.mass.xcg_pmac),
        "earth_rotation": bool(model.earth.rotating), "turbulence": bool(scenario.dryden),
        "turbulence_seed": int(scenario.turbulence_seed), "lockstep": False,
    }
    tables.append(TopicTable(T.VEHICLE_INFO, T.TYPES[T.VEHICLE_INFO], info, {}, ns[:1]))
    static = {"transforms": [{"header": _header(parent), "child_frame_id": child,
                              "transform": {"translation": dict(zip("xyz", map(float, pos))),
                                            "rotation": dict(zip("xyzw", map(float, q)))}}
                             for parent, child, pos, q in static_transforms(sensors, model.sensor_offsets_ft)]}
    tables.append(TopicTable(T.TF_STATIC, T.TYPES[T.TF_STATIC], static, {}, ns[:1]))

    if clock:
        tables.append(TopicTable(T.CLOCK, T.TYPES[T.CLOCK], {"clock": {"sec": 0, "nanosec": 0}},
                                 {"clock.sec": stamp["header.stamp.sec"],
                                  "clock.nanosec": stamp["header.stamp.nanosec"]}, ns))

    fs = {"header": _header(), "state_vector": [0.0] * model.n_states, "last_rejection": "",
          "surfaces_age_s": -1.0, "throttle_age_s": -1.0, "real_time_factor": 0.0, "real_time_factor_target": 0.0}
    cols = dict(stamp)
    cols["sim_time_s"] = np.asarray(th.time_s, dtype=float)
    cols["step"] = steps
    cols.update(flight_state_fields(x, outs))
    cols["state_vector"] = x
    # Gusts are not kept in a TimeHistory; with turbulence off they are zero, which the template says.
    tables.append(TopicTable(T.FLIGHT_STATE, T.TYPES[T.FLIGHT_STATE], fs, cols, ns))

    cg = [np.broadcast_to(np.asarray(outs[k], dtype=float), (n,)) for k in ("xcg_bs_in", "ycg_bl_in", "zcg_wl_in")]
    acc = {"header": _header(),
           "cg": {"name": "cg", "bs_in": float(cg[0][0]), "bl_in": float(cg[1][0]), "wl_in": float(cg[2][0]),
                  "gravity_bias_removed": False},
           "sensors": [{"name": name, "bs_in": float(loc[0]), "bl_in": float(loc[1]), "wl_in": float(loc[2]),
                        "gravity_bias_removed": True}
                       for name, loc in zip(sensors, model.sensors_bs_bl_wl_in)]}
    cols = dict(stamp)
    cols["cg.bs_in"], cols["cg.bl_in"], cols["cg.wl_in"] = cg
    for axis in "xyz":
        cols[f"cg.n{axis}_g"] = outs[f"n{axis}_g"]
        for k in range(len(acc["sensors"])):
            cols[f"sensors.{k}.n{axis}_g"] = outs[f"n{axis}_s{k + 1}_g"]
    tables.append(TopicTable(T.ACCELEROMETERS, T.TYPES[T.ACCELEROMETERS], acc, cols, ns))

    engines = model.engines
    if engines is not None and engines.count:
        tmax, tmin = engine_thrust_ranges(model, x, outs["mach"])
        command = engine_commands(model, th.inputs[:, aircraft, :])
        names = list(getattr(engines, "names", None) or [f"engine{k + 1}" for k in range(engines.count)])
        eng = {"header": _header(), "engines": [{"name": str(nm)} for nm in names]}
        cols = dict(stamp)
        for k in range(engines.count):
            cols[f"engines.{k}.pla_command_deg"] = command[:, k]
            cols[f"engines.{k}.pla_filtered_deg"] = outs[f"pla{k + 1}_filtered_deg"]
            cols[f"engines.{k}.net_thrust_lbf"] = outs[f"thrust{k + 1}_lbf"]
            cols[f"engines.{k}.thrust_max_lbf"] = tmax[:, k]
            cols[f"engines.{k}.thrust_min_lbf"] = tmin[:, k]
        tables.append(TopicTable(T.ENGINES, T.TYPES[T.ENGINES], eng, cols, ns))

    applied = {"header": _header(""), "names": list(model.input_names), "values_deg": [0.0] * model.n_inputs}
    tables.append(TopicTable(T.CONTROLS_APPLIED, T.TYPES[T.CONTROLS_APPLIED], applied,
                             dict(stamp, values_deg=th.inputs[:, aircraft, :]), ns))

    tables.append(TopicTable(T.MASS, T.TYPES[T.MASS], {"header": _header(T.STATION_FRAME)},
                             dict(stamp, **{k: np.broadcast_to(v, (n,)) for k, v in mass_fields(outs).items()}),
                             ns))

    # The odom origin is the run's first latitude and longitude, as the node sets it at its reset.
    pose = pose_enu(x, float(x[0, S.LAT]), float(x[0, S.LON]), float(model.earth.radius_ft)) if n else None
    if n:
        for topic, frame, cols in imu_fields(x, outs, pose, sensors):
            tables.append(TopicTable(topic, T.IMU_TYPE, {"header": _header(frame)}, dict(stamp, **_full(cols, n)),
                                     ns))
        tables.append(TopicTable(T.ODOMETRY, T.TYPES[T.ODOMETRY], {"header": _header(T.ODOM), "child_frame_id": T.BASE_LINK},
                                 dict(stamp, **odometry_fields(x, outs, pose)), ns))
        pos, q = pose
        tf = {"transforms": [{"header": _header(T.ODOM), "child_frame_id": T.BASE_LINK}]}
        cols = {f"transforms.0.{k}": v for k, v in stamp.items()}
        cols.update({f"transforms.0.transform.translation.{a}": pos[k] for k, a in enumerate("xyz")})
        cols.update({f"transforms.0.transform.rotation.{a}": q[k] for k, a in enumerate("xyzw")})
        tables.append(TopicTable(T.TF, T.TYPES[T.TF], tf, cols, ns))

    if commands:
        tables += _command_tables(th, model, stamp, ns, aircraft)
    return tables


def _full(columns: dict, n: int) -> dict:
    """Each column as n float values (a constant output is one number)."""
    return {k: np.broadcast_to(np.asarray(v, dtype=float), (n,)) for k, v in columns.items()}


def _command_tables(th, model, stamp, ns, aircraft):
    if named_commands(model.input_names):
        named = {"header": _header(""), "names": list(model.input_names), "values_deg": [0.0] * model.n_inputs}
        return [TopicTable(T.NAMED_COMMAND, T.TYPES[T.NAMED_COMMAND], named,
                           dict(stamp, values_deg=th.commanded_inputs[:, aircraft, :]), ns)]
    tables = []
    surf_fields = _fields_of(T.TYPES[T.SURFACE_COMMAND])
    cols = dict(stamp)
    for i, name in enumerate(model.input_names):
        if _surface_field(name) in surf_fields:
            cols[_surface_field(name)] = th.commanded_inputs[:, aircraft, i]
    tables.append(TopicTable(T.SURFACE_COMMAND, T.TYPES[T.SURFACE_COMMAND], {"header": _header("")}, cols, ns))

    thr_fields = _fields_of(T.TYPES[T.THROTTLE_COMMAND])
    cols = dict(stamp)
    for i, name in enumerate(model.input_names):
        if _surface_field(name) in thr_fields:
            cols[_surface_field(name)] = th.commanded_inputs[:, aircraft, i]
    if len(cols) > 2:
        tables.append(TopicTable(T.THROTTLE_COMMAND, T.TYPES[T.THROTTLE_COMMAND], {"header": _header("")}, cols, ns))
    return tables


def _fields_of(msgtype: str) -> set:
    from .cdr import parse_schema
    from .msgdefs import schema_text, split_type
    pkg, typ = split_type(msgtype)
    return {f.name for f in parse_schema(msgtype, schema_text(msgtype))[f"{pkg}/{typ}"]}
