"""Frame conventions between the report's aerospace frames and ROS REP-103/105 (no ROS import; arrays or scalars).

Aerospace frames (hsct_msgs, English units):
  NED  local North-East-Down axes;   FRD  body Forward-Right-Down axes.
ROS frames (standard messages, SI units; REP-105's chain earth -> map -> odom -> base_link):
  ``earth``      ECEF (x to latitude 0 longitude 0, z to the north pole), on the model's Earth (a sphere of
                 its radius, or the WGS-84 ellipsoid);
  ``map``        ENU local tangent plane: origin on the surface (h = 0) below the run's initial latitude and
                 longitude, axes east, north, up there; a true Cartesian frame, fixed to the Earth;
  ``odom``       the same as ``map`` (a simulation's pose does not drift), so map -> odom is the identity;
  ``base_link``  FLU (x forward, y left, z up) at the CG.
The NED and FRD views are published as their own TF frames (``odom_ned``, ``base_link_frd``);
nothing is converted without its frame saying so.

Position in ``odom``: the aircraft's ECEF position minus the origin's, in the origin's ENU axes (the
geodetic-to-ENU of pymap3d's ``geodetic2enu``, on the same Earth): the pose is consistent with the twist
(the body velocity, rotated to odom by the published attitude, integrates to the pose).  The attitude is
base_link's relative to the odom axes, so it includes the turn of the local vertical away from the origin.
Quaternions are (x, y, z, w) as geometry_msgs has them.
"""
from __future__ import annotations

import numpy as np
from numba.extending import register_jitable

from ..core.compiled import kernel
from ..core.units import FT_M
from ..vehicle.model_kernel import t_bv_into

# Constant rotations, each mapping vector components from the second frame to the first.
R_ENU_FROM_NED = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
R_FLU_FROM_FRD = np.diag([1.0, -1.0, -1.0])
R_FRD_FROM_FLU = R_FLU_FROM_FRD

#: Quaternion of the FRD body frame relative to the FLU body frame (180 deg about x), (x, y, z, w).
Q_FLU_TO_FRD = (1.0, 0.0, 0.0, 0.0)
#: Quaternion of the NED frame relative to the ENU frame, (x, y, z, w).
Q_ENU_TO_NED = (np.sqrt(0.5), np.sqrt(0.5), 0.0, 0.0)


def r_ned_from_frd(phi, theta, psi) -> np.ndarray:
    """Direction cosines mapping FRD body vectors to NED (the transpose of the report's T_BV, eq. 2.2)."""
    cf, sf = np.cos(phi), np.sin(phi)
    ct, st = np.cos(theta), np.sin(theta)
    cp, sp = np.cos(psi), np.sin(psi)
    return np.array([
        [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
        [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
        [-st, sf * ct, cf * ct],
    ])


def r_enu_from_flu(phi, theta, psi) -> np.ndarray:
    """Direction cosines mapping base_link (FLU) vectors to odom (ENU)."""
    return R_ENU_FROM_NED @ r_ned_from_frd(phi, theta, psi) @ R_FRD_FROM_FLU


def quaternion_from_matrix(m) -> tuple:
    """Unit quaternion (x, y, z, w), w >= 0, of a rotation matrix (:func:`quaternion_parts`)."""
    return tuple(float(c) for c in quaternion_parts(np.asarray(m, dtype=float)))


def matrix_from_quaternion(q) -> np.ndarray:
    x, y, z, w = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


@register_jitable
def _q_ned_from_frd_parts(phi, theta, psi) -> tuple:
    cr, cp, cy = np.cos(phi / 2), np.cos(theta / 2), np.cos(psi / 2)
    sr, sp, sy = np.sin(phi / 2), np.sin(theta / 2), np.sin(psi / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


def q_ned_from_frd(phi, theta, psi) -> np.ndarray:
    """Quaternions (n, 4) (x, y, z, w) of the FRD body frame in NED: Euler 3-2-1 (yaw psi, pitch theta, roll phi, rad)."""
    return np.stack(_q_ned_from_frd_parts(*(np.asarray(a, dtype=float) for a in (phi, theta, psi))), axis=-1)


_K = float(np.sqrt(0.5))


@register_jitable
def q_enu_from_flu_parts(phi, theta, psi) -> tuple:
    """(x, y, z, w), w >= 0, of base_link (FLU) in odom (ENU), each a float of float angles or an array of arrays
    (also in compiled code: :func:`stream_signals`).

    The product Q_ENU_TO_NED q_ned_from_frd Q_FLU_TO_FRD written out: with q_ned_from_frd = (a, b, c, d),
    sqrt(1/2) (-(a + b), b - a, c - d, -(c + d)).
    """
    a, b, c, d = _q_ned_from_frd_parts(phi, theta, psi)
    w = -_K * (c + d)
    sign = 1.0 - 2.0 * (w < 0)           # the same quaternion with w >= 0 (a product with +-1 is exact)
    return -_K * (a + b) * sign, _K * (b - a) * sign, _K * (c - d) * sign, w * sign


def q_enu_from_flu(phi, theta, psi) -> np.ndarray:
    """Quaternions (..., 4) (x, y, z, w), w >= 0, of base_link (FLU) in odom (ENU): :func:`r_enu_from_flu` as
    quaternions (:func:`q_enu_from_flu_parts` stacked)."""
    return np.stack(q_enu_from_flu_parts(*(np.asarray(v, dtype=float) for v in (phi, theta, psi))), axis=-1)


@register_jitable
def ecef_ft(lat, lon, h_ft, a_ft, e2) -> tuple:
    """Earth-centred Earth-fixed (x, y, z), ft, of geodetic latitude, longitude (rad) and height (ft) on the
    ellipsoid of semi-major axis ``a_ft`` and first eccentricity squared ``e2`` (0: the sphere of radius a)."""
    n = a_ft / np.sqrt(1.0 - e2 * np.sin(lat) ** 2)
    c = (n + h_ft) * np.cos(lat)
    return c * np.cos(lon), c * np.sin(lon), (n * (1.0 - e2) + h_ft) * np.sin(lat)


@register_jitable
def enu_axes_in_ecef(lat, lon) -> tuple:
    """The east, north and up unit vectors at geodetic (lat, lon) (rad), each (x, y, z) in ECEF."""
    sf, cf, sl, cl = np.sin(lat), np.cos(lat), np.sin(lon), np.cos(lon)
    return (-sl, cl, 0.0 * sl), (-sf * cl, -sf * sl, cf), (cf * cl, cf * sl, sf)


@register_jitable
def odom_position_m(lat, lon, h_ft, lat0, lon0, a_ft, e2) -> tuple:
    """(east, north, up) in metres of the aircraft in ``odom`` (ENU at (lat0, lon0, h = 0), see the module
    docstring); floats of floats, arrays of arrays."""
    x, y, z = ecef_ft(lat, lon, h_ft, a_ft, e2)
    x0, y0, z0 = ecef_ft(lat0, lon0, 0.0 * lat0, a_ft, e2)
    dx, dy, dz = x - x0, y - y0, z - z0
    e, n, u = enu_axes_in_ecef(lat0, lon0)
    return ((e[0] * dx + e[1] * dy + e[2] * dz) * FT_M, (n[0] * dx + n[1] * dy + n[2] * dz) * FT_M,
            (u[0] * dx + u[1] * dy + u[2] * dz) * FT_M)


@register_jitable
def r_odom_from_local_into(lat, lon, lat0, lon0, out) -> None:
    """Direction cosines (3, 3) mapping the local ENU axes at (lat, lon) to the odom axes (ENU at (lat0, lon0))."""
    local = enu_axes_in_ecef(lat, lon)
    origin = enu_axes_in_ecef(lat0, lon0)
    for i in range(3):
        for j in range(3):
            out[i, j] = origin[i][0] * local[j][0] + origin[i][1] * local[j][1] + origin[i][2] * local[j][2]


@register_jitable
def quaternion_parts(m) -> tuple:
    """(x, y, z, w), w >= 0, of a rotation matrix (Shepperd's method; also in compiled code)."""
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0.0:
        s = 2.0 * np.sqrt(tr + 1.0)
        w, x, y, z = 0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        w, x, y, z = (m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        w, x, y, z = (m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s
    else:
        s = 2.0 * np.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        w, x, y, z = (m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s
    norm = np.sqrt(x * x + y * y + z * z + w * w)
    sign = 1.0 if w >= 0.0 else -1.0
    return sign * x / norm, sign * y / norm, sign * z / norm, sign * w / norm


def earth_to_map(lat0, lon0, a_ft, e2) -> tuple:
    """(translation m, quaternion (x, y, z, w)) of ``map`` in ``earth``: the origin's ECEF position and ENU axes."""
    pos = tuple(float(c * FT_M) for c in ecef_ft(lat0, lon0, 0.0, a_ft, e2))
    m = np.array(enu_axes_in_ecef(lat0, lon0), dtype=float).T     # columns: east, north, up in ECEF
    return pos, tuple(float(c) for c in quaternion_parts(m))


@register_jitable
def frd_to_flu(v) -> tuple:
    """A body-axis vector (its components first: (3,) or (3, n)) from FRD to FLU components (same vector, same units)."""
    return v[0], -v[1], -v[2]


def sensor_offset_flu_m(offset_frd_ft) -> tuple:
    """A sensor's position relative to the CG, from FRD ft to FLU m."""
    x, y, z = frd_to_flu(offset_frd_ft)
    return float(x * FT_M), float(y * FT_M), float(z * FT_M)


@register_jitable
def specific_force_flu_mps2(nx_g, ny_g, nz_up_g, g_fps2, bias_removed: bool) -> tuple:
    """Accelerometer load factors (report convention: x fwd, y right, z UP, g) as specific force in FLU m/s^2.

    The report's sensor outputs have the 1 g bias removed from n_z (eq. 6.2); an IMU measures the full
    specific force, so the bias is restored for those.  1 g is the local gravity the report divides by.
    """
    g_mps2 = g_fps2 * FT_M
    nz_full = nz_up_g + (1.0 if bias_removed else 0.0)
    return nx_g * g_mps2, -ny_g * g_mps2, nz_full * g_mps2


#: The signals :func:`stream_signals` derives for each row, in order (per IMU and per engine after these).
POSE_SIGNALS = ("odom_east_m", "odom_north_m", "odom_up_m", "q_x", "q_y", "q_z", "q_w",
                "v_flu_x_mps", "v_flu_y_mps", "v_flu_z_mps")
# Where stream_signals finds its inputs in a row (the indices ``at`` holds, in this order) and its constants.
(AT_LAT, AT_LON, AT_H, AT_PHI, AT_THETA, AT_PSI, AT_V_NORTH, AT_V_EAST_REL, AT_V_DOWN, AT_GRAVITY, AT_IMUS) = range(11)
C_LAT0, C_LON0, C_RADIUS, C_E2, C_FLAT, C_IMUS = range(6)


@kernel("void(float64[:, :], int64[:], float64[:], int64, int64, int64)")
def stream_signals(rows, at, consts, n_imus, n_engines, first):
    """The ROS views of each row of signals, into the row from column ``first`` on (:data:`POSE_SIGNALS`, then
    each IMU's specific force, FLU m/s^2, then each engine's command): base_link's position in odom
    (:func:`odom_position_m`) and attitude relative to the odom axes, its Earth-relative velocity in FLU
    (T_BV of eq. [RH 2.2] applied to the NED velocity), the IMUs' specific force
    (:func:`specific_force_flu_mps2`), each engine's command (its input within its limits).

    ``at`` (int64): the columns of the inputs (``AT_*``; then nx, ny, nz of each IMU, then each engine input);
    ``consts``: the odom origin (lat0, lon0 rad), the Earth's semi-major axis (ft), first eccentricity squared,
    1 for a flat Earth (latitude and longitude are north and east over the radius: odom is those distances,
    its axes the local ones) (``C_*``), then each IMU's 1 if its n_z
    has the 1 g bias removed, then each engine input's (min, max).
    """
    tbv = np.empty((3, 3))
    rel = np.empty((3, 3))
    att = np.empty((3, 3))
    for i in range(rows.shape[0]):
        r = rows[i]
        lat, lon, h = r[at[AT_LAT]], r[at[AT_LON]], r[at[AT_H]]
        phi, theta, psi = r[at[AT_PHI]], r[at[AT_THETA]], r[at[AT_PSI]]
        lat0, lon0 = consts[C_LAT0], consts[C_LON0]
        t_bv_into(phi, theta, psi, tbv)
        if consts[C_FLAT] != 0.0:
            e, n, u = ((lon - lon0) * consts[C_RADIUS] * FT_M, (lat - lat0) * consts[C_RADIUS] * FT_M, h * FT_M)
            rel[:, :] = 0.0
            rel[0, 0] = rel[1, 1] = rel[2, 2] = 1.0
        else:
            e, n, u = odom_position_m(lat, lon, h, lat0, lon0, consts[C_RADIUS], consts[C_E2])
            r_odom_from_local_into(lat, lon, lat0, lon0, rel)
        # odom from FLU = (odom from local ENU) (ENU from NED) T_BV^T (FRD from FLU), written out: ENU from NED
        # swaps the first two rows and negates the third, FRD from FLU negates the last two columns.
        for a in range(3):
            for b in range(3):
                sb = 1.0 if b == 0 else -1.0
                att[a, b] = sb * (rel[a, 0] * tbv[b, 1] + rel[a, 1] * tbv[b, 0] - rel[a, 2] * tbv[b, 2])
        qx, qy, qz, qw = quaternion_parts(att)
        vn, ve, vd = r[at[AT_V_NORTH]], r[at[AT_V_EAST_REL]], r[at[AT_V_DOWN]]
        v_frd = np.empty(3)
        for k in range(3):
            v_frd[k] = (tbv[k, 0] * vn + tbv[k, 1] * ve + tbv[k, 2] * vd) * FT_M
        vx, vy, vz = frd_to_flu(v_frd)
        c = first
        for value in (e, n, u, qx, qy, qz, qw, vx, vy, vz):
            r[c] = value
            c += 1
        g = r[at[AT_GRAVITY]]
        for k in range(n_imus):
            j = AT_IMUS + 3 * k
            ax, ay, az = specific_force_flu_mps2(r[at[j]], r[at[j + 1]], r[at[j + 2]], g, consts[C_IMUS + k] != 0.0)
            r[c], r[c + 1], r[c + 2] = ax, ay, az
            c += 3
        for k in range(n_engines):
            lo, hi = consts[C_IMUS + n_imus + 2 * k], consts[C_IMUS + n_imus + 2 * k + 1]
            r[c] = min(max(r[at[AT_IMUS + 3 * n_imus + k]], lo), hi)
            c += 1
