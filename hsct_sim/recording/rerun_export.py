"""A run in Rerun (rerun-sdk 0.41): the aircraft in 3D over its flight path, and time series, on sim time.

Scene: ``/world`` is a local North-East-Down frame at the first position
(x north, y east, z down, ft; flat-Earth approximation around the start,
adequate for the tens of miles a run covers); ``/world/aircraft`` moves and
rotates with the body (FRD axes, Euler 3-2-1 attitude), carrying a simple
mesh of the vehicle (the Reference H's arrow wing, or a finned rocket body for
a rocket, :func:`vehicle_mesh`); ``/world/flight_path`` is the CG track.
Time series (angles in degrees for reading, units in every name) go under
``/states``, ``/air_data``, ``/accelerometers``, ``/engines``, ``/mass`` (mass,
CG and inertias, which change as a rocket burns its propellant), ``/surfaces``
and ``/commands``; a blueprint lays them out.  The timeline is ``sim_time``.
"""
from __future__ import annotations

import numpy as np

from ..core.signals import OutputIndex
from .reader import header_ns, named_values
from .rep103 import q_ned_from_frd
from .run_config import METADATA_NAME

EARTH_RADIUS_FT = 20_925_646.3      # WGS-84 equatorial radius; only the local-frame picture depends on it
TIMELINE = "sim_time"


def arrow_wing_mesh():
    """(vertices ft FRD about the CG, triangles): a cranked-arrow wing, fuselage, fin -- about the HSCT's size."""
    v = np.array([
        # fuselage: a flat diamond-section body, nose at +150 ft, tail at -160 ft
        [150, 0, 0], [60, 6, 0], [-160, 5, 0], [60, -6, 0], [60, 0, -6], [60, 0, 6], [-160, 0, -4],
        # wing (cranked arrow): apex, crank and tip per side
        [40, 0, 0], [-40, 40, 1], [-95, 65, 1], [-120, 62, 1], [-120, 0, 0],
        [-40, -40, 1], [-95, -65, 1], [-120, -62, 1],
        # fin
        [-110, 0, -2], [-160, 0, -45], [-170, 0, -45], [-165, 0, -2],
    ], dtype=np.float32)
    tris = np.array([
        [0, 1, 4], [0, 4, 3], [0, 3, 5], [0, 5, 1], [1, 2, 4], [4, 2, 3], [3, 2, 5], [5, 2, 1], [4, 6, 2],
        [7, 8, 11], [8, 9, 11], [9, 10, 11], [7, 12, 11], [12, 13, 11], [13, 14, 11],
        [15, 16, 18], [16, 17, 18],
    ], dtype=np.uint32)
    return v, tris


def rocket_mesh(length_ft=9.84, diameter_ft=0.656, nose_ft=1.64, cg_from_nose_ft=5.25, fin_root_ft=1.3,
                fin_tip_ft=0.5, fin_span_ft=0.66, sides=12):
    """(vertices ft FRD about the CG, triangles): a cone-nosed cylinder with four tail fins in a cross
    (the pitch pair along y, the yaw pair along z); the defaults are about the project rocket's size."""
    r = diameter_ft / 2.0
    x_nose, x_shoulder, x_tail = cg_from_nose_ft, cg_from_nose_ft - nose_ft, cg_from_nose_ft - length_ft
    ang = np.linspace(0.0, 2 * np.pi, sides, endpoint=False)
    ring = np.column_stack([np.cos(ang) * r, np.sin(ang) * r])
    v = [[x_nose, 0.0, 0.0]]
    v += [[x_shoulder, y, z] for y, z in ring]                 # 1 .. sides
    v += [[x_tail, y, z] for y, z in ring]                     # sides+1 .. 2 sides
    v.append([x_tail, 0.0, 0.0])                               # base centre
    tris = []
    for i in range(sides):
        j = (i + 1) % sides
        tris.append([0, 1 + i, 1 + j])                                       # nose cone
        tris += [[1 + i, 1 + sides + i, 1 + j], [1 + j, 1 + sides + i, 1 + sides + j]]  # body
        tris.append([2 * sides + 1, 1 + sides + j, 1 + sides + i])          # base
    for dy, dz in ((1, 0), (0, 1), (-1, 0), (0, -1)):
        k = len(v)
        v += [[x_tail, dy * r, dz * r], [x_tail + fin_root_ft, dy * r, dz * r],
              [x_tail + fin_tip_ft, dy * (r + fin_span_ft), dz * (r + fin_span_ft)],
              [x_tail, dy * (r + fin_span_ft), dz * (r + fin_span_ft)]]
        tris += [[k, k + 1, k + 2], [k, k + 2, k + 3]]
    return np.array(v, dtype=np.float32), np.array(tris, dtype=np.uint32)


def vehicle_mesh(vehicle: str = ""):
    """(vertices, triangles, body-axis arrow length ft) for a vehicle by name: the shape its vehicle file's
    ``mesh`` names; the arrow wing when the vehicle is not installed here (a log from elsewhere)."""
    from ..vehicle.vehicle import load_vehicle
    try:
        mesh = load_vehicle(vehicle).mesh if vehicle else "arrow_wing"
    except (FileNotFoundError, ValueError):
        mesh = "arrow_wing"
    return (*rocket_mesh(), 4.0) if mesh == "rocket" else (*arrow_wing_mesh(), 60.0)


def local_ned_ft(lat_rad, lon_rad, h_ft):
    """Position relative to the first sample in a local NED frame, ft."""
    lat0, lon0, h0 = lat_rad[0], lon_rad[0], h_ft[0]
    r = EARTH_RADIUS_FT + h0
    return np.column_stack([(lat_rad - lat0) * r, (lon_rad - lon0) * r * np.cos(lat0), -(h_ft - h0)])


def _groups(h: dict, surfaces=None, sensors=()) -> dict:
    """{entity path: values} of every time series we show, from time-history names.

    ``sensors``: the accelerometer sensors' names (VehicleInfo's): each one's load factors show as
    ``/accelerometers/<name>/n?_g``, the name the scenario, the messages and TF use.
    ``surfaces``: the vehicle's surface inputs (shown under /surfaces); None: the names in upper case other
    than PLA* (the HSCT's convention).
    """
    deg = np.degrees
    series = {}

    def put(path, name, scale=1.0):
        if name in h and np.ndim(h[name]) == 1:
            series[path] = np.asarray(h[name], dtype=float) * scale

    for name in ("u", "v", "w"):
        put(f"/states/velocity/{name}_fps", name)
    for name in ("p", "q", "r"):
        put(f"/states/rates/{name}_dps", name, deg(1.0))
    for name in ("phi", "theta", "psi"):
        put(f"/states/attitude/{name}_deg", name, deg(1.0))
    put("/states/position/h_ft", "h")
    put("/states/position/lat_deg", "lat", deg(1.0))
    put("/states/position/lon_deg", "lon", deg(1.0))
    put("/air_data/speed/vt_fps", "vt_fps")
    put("/air_data/mach/mach", "mach")
    put("/air_data/qbar/qbar_psf", "qbar_psf")
    put("/air_data/angles/alpha_deg", "alpha_rad", deg(1.0))
    put("/air_data/angles/beta_deg", "beta_rad", deg(1.0))
    put("/air_data/flight_path/gamma_v_deg", "gamma_v_rad", deg(1.0))
    put("/air_data/flight_path/gamma_h_deg", "gamma_h_rad", deg(1.0))
    put("/mass/mass/mass_slug", "mass_slug")
    put("/mass/cg/xcg_bs_in", "xcg_bs_in")
    for name in ("ixx_slugft2", "iyy_slugft2", "izz_slugft2"):
        put(f"/mass/inertia/{name}", name)
    for name in surfaces or ():
        put(f"/surfaces/{name.lower()}_deg", name)
    index = OutputIndex.of_outputs(h, sensors)
    for k in range(1, index.n_engines + 1):
        put(f"/engines/thrust/{index.thrust(k)}", index.thrust(k))
    for key in sorted(h):
        sensor = index.sensor_of(key)
        if key in ("nx_g", "ny_g", "nz_g"):
            put(f"/accelerometers/cg/{key}", key)
        elif sensor is not None:
            put(f"/accelerometers/{sensor[0]}/n{sensor[1]}_g", key)
        elif key.startswith("pla") and key.endswith("_deg"):
            put(f"/engines/pla/{key}", key)
        elif surfaces is None and key.isupper() and not key.startswith("PLA"):
            put(f"/surfaces/{key.lower()}_deg", key)
        elif key.startswith("command."):
            put(f"/commands/{key.split('.', 1)[1]}", key)
    return series


def blueprint():
    import rerun.blueprint as rrb
    ts = rrb.TimeSeriesView
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.Spatial3DView(origin="/world", name="aircraft and flight path (local NED, ft)"),
                rrb.Tabs(ts(origin="/air_data/angles", name="alpha, beta [deg]"),
                         ts(origin="/air_data/speed", name="VT [ft/s]"), ts(origin="/air_data/mach", name="Mach"),
                         ts(origin="/air_data/qbar", name="qbar [psf]"),
                         ts(origin="/air_data/flight_path", name="flight path [deg]")),
                row_shares=[3, 2]),
            rrb.Vertical(
                rrb.Tabs(ts(origin="/states/attitude", name="attitude [deg]"),
                         ts(origin="/states/rates", name="rates [deg/s]"),
                         ts(origin="/states/velocity", name="body velocity [ft/s]"),
                         ts(origin="/states/position", name="position")),
                rrb.Tabs(ts(origin="/accelerometers", name="accelerometers [g]")),
                rrb.Tabs(ts(origin="/engines/thrust", name="thrust per engine [lbf]"),
                         ts(origin="/engines/pla", name="engine command (PLA deg, rocket TAU %)")),
                rrb.Tabs(ts(origin="/mass/mass", name="mass [slug]"), ts(origin="/mass/cg", name="CG [in, body station]"),
                         ts(origin="/mass/inertia", name="inertias [slug ft^2]")),
                rrb.Tabs(ts(origin="/surfaces", name="surface positions [deg]"),
                         ts(origin="/commands", name="commands [deg; TAU %]"))),
            column_shares=[3, 2]),
        collapse_panels=True)


def log_histories(rec, h: dict, vehicle: str = "", surfaces=None, sensors=()) -> dict:
    """Send one run's named arrays (``time_s`` plus time-history names) to a RecordingStream; returns the series sent.

    ``vehicle`` picks the 3D mesh (:func:`vehicle_mesh`), ``surfaces`` the inputs shown as surfaces (see _groups).
    """
    import rerun as rr
    t = np.asarray(h["time_s"], dtype=float)
    times = rr.TimeColumn(TIMELINE, duration=t)
    rec.log("/world", rr.ViewCoordinates.FRD, static=True)          # x north, y east, z down: NED as FRD axes
    if all(k in h for k in ("lat", "lon", "h", "phi", "theta", "psi")):
        pos = local_ned_ft(h["lat"], h["lon"], h["h"])
        quat = q_ned_from_frd(h["phi"], h["theta"], h["psi"])
        rec.send_columns("/world/aircraft", indexes=[times],
                         columns=rr.Transform3D.columns(translation=pos, quaternion=quat))
        verts, tris, axis_ft = vehicle_mesh(vehicle)
        rec.log("/world/aircraft/mesh", rr.Mesh3D(vertex_positions=verts, triangle_indices=tris,
                                                  albedo_factor=[200, 200, 215, 255]), static=True)
        rec.log("/world/aircraft/body_axes", rr.Arrows3D(vectors=np.eye(3) * axis_ft,
                                                         colors=[[255, 0, 0], [0, 255, 0], [0, 0, 255]]), static=True)
        rec.log("/world/flight_path", rr.LineStrips3D([pos], radii=1.5, colors=[[255, 170, 0]]), static=True)
    series = _groups(h, surfaces, sensors)
    for path, values in series.items():
        rec.send_columns(path, indexes=[times], columns=rr.Scalars.columns(scalars=values))
    return series


def vehicle_of(log) -> tuple:
    """(vehicle name, surface input names or None, sensor names) of a log, from its VehicleInfo and run metadata."""
    import json
    name, inputs, sensors = "", None, ()
    for topic in log.topics_of_type("/VehicleInfo")[:1]:
        rows = log.decoded(topic)
        if rows:
            name, inputs = str(rows[0][1].vehicle), list(rows[0][1].input_names)
            sensors = tuple(rows[0][1].sensor_names)
    meta = log.metadata.get(METADATA_NAME, {})
    name = name or meta.get("vehicle", "")
    if inputs is None:
        return name, None, sensors
    # Logs from before engines named their inputs are the HSCT's, whose engine inputs are PLA1..4.
    engine_inputs = set(json.loads(meta["engine_inputs"])) if meta.get("engine_inputs") else \
        {n for n in inputs if n.startswith("PLA")}
    return name, [n for n in inputs if n not in engine_inputs], sensors


def _command_unit_suffixes(log) -> dict:
    import json
    meta = log.metadata.get(METADATA_NAME, {})
    names, units = json.loads(meta.get("input_names", "[]")), json.loads(meta.get("input_units", "[]"))
    return {n: ("pct" if u == "%" else u) for n, u in zip(names, units)}


def histories_for_view(log, histories: dict | None = None) -> dict:
    """Time histories of a log plus its recorded commands ('command.<field>'), for the viewer.

    Commands are the SurfaceCommand/ThrottleCommand fields (the HSCT's) or, for other vehicles, the
    NamedInputs on controls/named ('command.<input>_<unit>', e.g. command.fin1_deg, command.tau_pct).
    ``histories``: the log's time histories where the caller has them already (decoding a log's messages is most
    of its reading), else read here.
    """
    h = dict(log.time_histories() if histories is None else histories)
    if "time_s" not in h:
        return h
    stamps = np.round(np.asarray(h["time_s"]) * 1e9).astype(np.int64)

    def place(rows):
        return np.minimum(np.searchsorted(stamps, [header_ns(m) for _, m in rows]), len(stamps) - 1)
    for topic in log.topics_of_type("/SurfaceCommand")[:1] + log.topics_of_type("/ThrottleCommand")[:1]:
        rows = log.decoded(topic)
        if not rows:
            continue
        idx = place(rows)
        for fld in rows[0][1].__slots__:
            if fld.endswith("_deg"):
                col = np.full(len(stamps), np.nan)
                col[idx] = [getattr(m, fld) for _, m in rows]
                h[f"command.{fld}"] = col
    named = [t for t in log.topics_of_type("/NamedInputs") if t.endswith("controls/named")]
    suffix = _command_unit_suffixes(log)
    for topic in named[:1]:
        rows = log.decoded(topic)
        cols = {}
        for (_t, m), i in zip(rows, place(rows)):
            for name, value in zip(m.names, named_values(m)):
                cols.setdefault(name, np.full(len(stamps), np.nan))[i] = value
        for name, col in cols.items():
            h[f"command.{name.lower()}_{suffix.get(name, 'deg')}"] = col
    return h


def open_stream(rrd_path=None, spawn: bool = False, connect: str | None = None, app_id: str = "hsct_sim"):
    """A RecordingStream to a .rrd file, a spawned viewer or a running viewer at ``connect`` (gRPC URL)."""
    import rerun as rr
    rec = rr.RecordingStream(app_id)
    bp = blueprint()
    if rrd_path is not None:
        rec.save(str(rrd_path), default_blueprint=bp)
    elif spawn:
        rec.spawn(default_blueprint=bp)
    else:
        check_viewer(connect)
        rec.connect_grpc(connect, default_blueprint=bp)
    return rec


VIEWER_CONNECT_TIMEOUT_S = 3.0


def check_viewer(url: str | None) -> None:
    """Refuse a viewer URL nothing listens at: Rerun's own client waits for it without end and without a word."""
    import socket
    from urllib.parse import urlsplit
    url = url or "rerun+http://127.0.0.1:9876/proxy"
    try:
        parts = urlsplit(url)
        host, port = parts.hostname, parts.port or 9876
    except ValueError as exc:
        raise ValueError(f"viewer URL {url!r}: {exc}; give e.g. rerun+http://127.0.0.1:9876/proxy") from None
    if not host or not parts.scheme:
        raise ValueError(f"viewer URL {url!r}: give e.g. rerun+http://127.0.0.1:9876/proxy")
    try:
        with socket.create_connection((host, port), timeout=VIEWER_CONNECT_TIMEOUT_S):
            pass
    except OSError as exc:
        raise ValueError(f"no Rerun viewer at {url} ({exc.strerror or exc} after at most "
                         f"{VIEWER_CONNECT_TIMEOUT_S:g} s): start one (rerun) or write a .rrd instead") from None


def log_to_rrd(log_path, rrd_path=None, spawn: bool = False, connect: str | None = None, histories=None):
    """Convert a log (bag or .mcap, or a LogData read already, with its ``histories`` if the caller has them) to a
    .rrd (or show it live); returns (LogData, series sent)."""
    from .reader import LogData, read_log
    log = log_path if isinstance(log_path, LogData) else read_log(log_path)
    h = histories_for_view(log, histories)
    if "time_s" not in h:
        raise ValueError(f"{log_path}: no FlightState messages to show"
                         + (f" ({log.stopped_at})" if log.stopped_at else ""))
    rec = open_stream(rrd_path, spawn, connect)
    vehicle, surfaces, sensors = vehicle_of(log)
    series = log_histories(rec, h, vehicle, surfaces, sensors)
    rec.flush()
    rec.disconnect()
    return log, series
