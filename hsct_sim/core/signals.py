"""The measured signals by name: what a control law reads (``y``), a ROS controller gets in its messages,
and a log records: the one mapping from the state and the model's outputs to those names (no ROS import).

* The FlightState fields (``hsct_msgs/FlightState``): ft, ft/s, rad, rad/s, Mach, psf, each named with its
  unit; body axes FRD, Euler angles of FRD from NED (:data:`FLIGHT_STATE_SIGNALS`).
* The accelerometers (``hsct_msgs/Accelerometers``, eq. 6.1-6.2), load factors in g, nx forward +, ny right +,
  nz UP +: ``nx_g``, ``ny_g``, ``nz_g`` at the CG (nz includes the 1 g, reads 1 in level flight) and
  ``n<axis>_<sensor>_g`` at each named sensor (``ny_pilot_g``; gravity bias removed, reads 0 in level flight).
"""
from __future__ import annotations

from . import state as S

# FlightState field <- signal (a rigid-body state, by its state name, or a model output): the one mapping, used
# by the node's messages (hsct_sim.ros.conversion), the library bag and reader (recording) and the laws' y.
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
RIGID_INDEX = {name: i for i, name in enumerate(S.RIGID_NAMES)}


def accelerometer_signals(sensor_names) -> dict:
    """{signal name: model output name} of the accelerometers: the CG's, then each sensor's by its name."""
    out = {f"n{a}_g": f"n{a}_g" for a in "xyz"}
    for k, name in enumerate(sensor_names):
        out.update({f"n{a}_{name}_g": f"n{a}_s{k + 1}_g" for a in "xyz"})
    return out


def measured_signals(sensor_names) -> dict:
    """{signal name: source}, every signal a law can read: a source is a rigid-body state index (int) or a
    model output name (str)."""
    src = {f: RIGID_INDEX.get(s, s) for f, s in FLIGHT_STATE_SIGNALS.items()}
    src.update(accelerometer_signals(sensor_names))
    return src
