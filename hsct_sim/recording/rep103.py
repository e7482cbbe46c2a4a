"""Frame conventions between the report's aerospace frames and ROS REP-103/105 (no ROS import; arrays or scalars).

Aerospace frames (hsct_msgs, English units):
  NED  local North-East-Down axes;   FRD  body Forward-Right-Down axes.
ROS frames (standard messages, SI units):
  ``odom``       ENU (x east, y north, z up), origin at the initial latitude/longitude at sea level;
  ``base_link``  FLU (x forward, y left, z up) at the CG.
The NED and FRD views are published as their own TF frames (``odom_ned``, ``base_link_frd``);
nothing is converted without its frame saying so.

Position in ``odom`` uses a local tangent plane at the origin:
east = (lon - lon0) R cos(lat0), north = (lat - lat0) R, up = h (R: the model's Earth radius).
Quaternions are (x, y, z, w) as geometry_msgs has them.
"""
from __future__ import annotations

import numpy as np

from ..core.units import FT_M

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
    """Unit quaternion (x, y, z, w), w >= 0, of a rotation matrix (Shepperd's method)."""
    m = np.asarray(m, dtype=float)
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
    q = np.array([x, y, z, w])
    q /= np.linalg.norm(q)
    if q[3] < 0:
        q = -q
    return tuple(float(c) for c in q)


def matrix_from_quaternion(q) -> np.ndarray:
    x, y, z, w = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def _cos_sin(*angles) -> tuple:
    """(cosines, sines) of the angles: floats of floats (one NumPy call each, the same values as on arrays),
    arrays of arrays."""
    if np.ndim(angles[0]) == 0:
        a = np.array(angles, dtype=float)
        return np.cos(a).tolist(), np.sin(a).tolist()
    return [np.cos(a) for a in angles], [np.sin(a) for a in angles]


def _q_ned_from_frd_parts(phi, theta, psi) -> tuple:
    (cr, cp, cy), (sr, sp, sy) = _cos_sin(phi / 2, theta / 2, psi / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


def q_ned_from_frd(phi, theta, psi) -> np.ndarray:
    """Quaternions (n, 4) (x, y, z, w) of the FRD body frame in NED: Euler 3-2-1 (yaw psi, pitch theta, roll phi, rad)."""
    return np.stack(_q_ned_from_frd_parts(*(np.asarray(a, dtype=float) for a in (phi, theta, psi))), axis=-1)


_K = float(np.sqrt(0.5))


def q_enu_from_flu_parts(phi, theta, psi) -> tuple:
    """(x, y, z, w), w >= 0, of base_link (FLU) in odom (ENU), each a float of float angles or an array of arrays.

    The product Q_ENU_TO_NED q_ned_from_frd Q_FLU_TO_FRD written out: with q_ned_from_frd = (a, b, c, d),
    sqrt(1/2) (-(a + b), b - a, c - d, -(c + d)).
    """
    a, b, c, d = _q_ned_from_frd_parts(phi, theta, psi)
    q = (-_K * (a + b), _K * (b - a), _K * (c - d), -_K * (c + d))
    if np.ndim(q[3]) == 0:
        return tuple(-v for v in q) if q[3] < 0 else q
    negative = q[3] < 0
    return tuple(np.where(negative, -v, v) for v in q)


def q_enu_from_flu(phi, theta, psi) -> np.ndarray:
    """Quaternions (..., 4) (x, y, z, w), w >= 0, of base_link (FLU) in odom (ENU): :func:`r_enu_from_flu` as
    quaternions (:func:`q_enu_from_flu_parts` stacked)."""
    return np.stack(q_enu_from_flu_parts(*(np.asarray(v, dtype=float) for v in (phi, theta, psi))), axis=-1)


def odom_position_m(lat, lon, h_ft, lat0, lon0, radius_ft) -> tuple:
    """(east, north, up) in metres of the aircraft in ``odom`` (local tangent plane, see module docstring);
    floats of floats, arrays of arrays."""
    east = (lon - lon0) * radius_ft * np.cos(lat0)
    north = (lat - lat0) * radius_ft
    return east * FT_M, north * FT_M, h_ft * FT_M


def frd_to_flu(v) -> tuple:
    """A body-axis vector (its components first: (3,) or (3, n)) from FRD to FLU components (same vector, same units)."""
    return v[0], -v[1], -v[2]


def sensor_offset_flu_m(offset_frd_ft) -> tuple:
    """A sensor's position relative to the CG, from FRD ft to FLU m."""
    x, y, z = frd_to_flu(offset_frd_ft)
    return float(x * FT_M), float(y * FT_M), float(z * FT_M)


def specific_force_flu_mps2(nx_g, ny_g, nz_up_g, g_fps2, bias_removed: bool) -> tuple:
    """Accelerometer load factors (report convention: x fwd, y right, z UP, g) as specific force in FLU m/s^2.

    The report's sensor outputs have the 1 g bias removed from n_z (eq. 6.2); an IMU measures the full
    specific force, so the bias is restored for those.  1 g is the local gravity the report divides by.
    """
    g_mps2 = g_fps2 * FT_M
    nz_full = nz_up_g + (1.0 if bias_removed else 0.0)
    return nx_g * g_mps2, -ny_g * g_mps2, nz_full * g_mps2
