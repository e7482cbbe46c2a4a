"""Flight conditions of a trim problem: from trim variables to the model's state and inputs.

A condition is a set of named scalars (batched as arrays): air-relative speed
and angles or body velocities, attitude, position, Euler-angle rates and the
gearing's trim parameters.  :func:`build` turns a batch of conditions into
state and input arrays for :meth:`hsct_sim.vehicle.model.AircraftModel.evaluate`.

* Velocity: ``vt_fps, alpha_rad, beta_rad`` give the velocity relative to the
  air mass at the CG (eqs. [RH 2.17-2.18] inverted); the co-rotating atmosphere
  of eq. [RH 3.1] is added to get the inertial state.  The report's own trim
  (eq. 9.3) varies the inertial body velocities ``u_fps, w_fps`` directly;
  ``velocity_mode = "body"`` does that.
* Rates: the Euler-angle rates ``phi_dot_rps, theta_dot_rps, psi_dot_rps``
  (a turn is a constant psi_dot, a pull-up a theta_dot) give the body rates
  relative to the local frame by inverting eq. [RH 2.34]; the Earth and transport
  rates of eq. [RH 2.35] are added back.  ``rates_mode = "body"`` sets the
  inertial body rates ``p_rps, q_rps, r_rps`` as the report's trim does.
* Load-factor turns and pull-ups (TP-2835, "Analysis point definition"): when
  ``turn_load_g`` is set, psi_dot = +-g tan(phi_L)/V with cos(phi_L) =
  cos(gamma)/n; when ``pullup_load_g`` is set, theta_dot = g (n - cos gamma)/V.
  gamma is the flight-path angle of the condition itself (flat-Earth
  kinematics, eq. [RH 2.38] with no wind), so a turn whose gamma is being
  solved for keeps its load factor.
* Engines sit in equilibrium at the geared PLA (the report's trim has no engine
  dynamics, section 9.2).
"""
from __future__ import annotations

import numpy as np

from ..core import state as S
from ..core.frames import t_bv
from ..core.rigid_body import ned_velocity, position_rates, rates_relative_to_local

CONDITION_KEYS = ("vt_fps", "alpha_rad", "beta_rad", "u_fps", "v_fps", "w_fps", "p_rps", "q_rps", "r_rps",
                  "phi_rad", "theta_rad", "psi_rad", "h_ft", "lat_rad", "lon_rad",
                  "phi_dot_rps", "theta_dot_rps", "psi_dot_rps", "turn_load_g", "turn_sign", "pullup_load_g")


def kinematic_gamma(alpha, beta, phi, theta):
    """Flight-path angle of the air-relative velocity from attitude and aero angles (rad), no wind."""
    return np.arcsin(np.clip(np.cos(alpha) * np.cos(beta) * np.sin(theta)
                             - (np.sin(beta) * np.sin(phi) + np.sin(alpha) * np.cos(beta) * np.cos(phi))
                             * np.cos(theta), -1.0, 1.0))


def airmass_body_fps(model, h_ft, lat_rad, tbv):
    """Velocity of the co-rotating atmosphere in body axes (eq. [RH 3.1] without wind or gusts)."""
    omega = model.earth.omega_effective_rps
    if not omega:
        return np.zeros(np.shape(h_ft) + (3,))
    east = omega * model.earth.axis_distance_ft(h_ft, lat_rad)
    return tbv[..., :, 1] * east[..., None]          # [T_BV] (0, east, 0): the air moves east


def _col(cond, key, n):
    return np.broadcast_to(np.asarray(cond.get(key, 0.0), dtype=float), (n,))


def build(model, cond: dict, n: int, params, gear_matrix, u_reference, velocity_mode="wind", rates_mode="euler"):
    """States (n, n_states) and inputs (n, n_inputs) for a batch of conditions.

    ``params`` (n, n_parameters) are the trim parameters in the order of the
    gearing matrix (n_inputs, n_parameters); ``u_reference`` the inputs at zero parameters.
    """
    c = {k: _col(cond, k, n) for k in CONDITION_KEYS}
    phi, theta, psi, h, lat = c["phi_rad"], c["theta_rad"], c["psi_rad"], c["h_ft"], c["lat_rad"]
    tbv = t_bv(phi, theta, psi)
    if velocity_mode == "body":
        vel = np.stack([c["u_fps"], c["v_fps"], c["w_fps"]], axis=-1)
        vt = np.linalg.norm(vel, axis=-1)
    else:
        vt, a, b = c["vt_fps"], c["alpha_rad"], c["beta_rad"]
        vel = np.stack([vt * np.cos(a) * np.cos(b), vt * np.sin(b), vt * np.sin(a) * np.cos(b)], axis=-1)
        vel = vel + airmass_body_fps(model, h, lat, tbv)
    x = np.zeros((n, model.n_states))
    x[:, S.VEL] = vel
    x[:, S.H], x[:, S.LAT], x[:, S.LON] = h, lat, c["lon_rad"]
    x[:, S.PHI], x[:, S.THETA], x[:, S.PSI] = phi, theta, psi
    if rates_mode == "body":
        x[:, S.RATES] = np.stack([c["p_rps"], c["q_rps"], c["r_rps"]], axis=-1)
    else:
        g = model.earth.gravity_fps2(h)
        phi_dot, theta_dot, psi_dot = c["phi_dot_rps"].copy(), c["theta_dot_rps"].copy(), c["psi_dot_rps"].copy()
        if "turn_load_g" in cond or "pullup_load_g" in cond:
            gamma = kinematic_gamma(c["alpha_rad"], c["beta_rad"], phi, theta)
            if "turn_load_g" in cond:
                cos_tilt = np.clip(np.cos(gamma) / np.maximum(c["turn_load_g"], 1e-9), -1.0, 1.0)
                psi_dot = c["turn_sign"] * g * np.tan(np.arccos(cos_tilt)) / np.maximum(vt, 1.0)
            if "pullup_load_g" in cond:
                theta_dot = g * (c["pullup_load_g"] - np.cos(gamma)) / np.maximum(vt, 1.0)
        sf, cf, st, ct = np.sin(phi), np.cos(phi), np.sin(theta), np.cos(theta)
        rel = np.stack([phi_dot - psi_dot * st,                                    # eq. [RH 2.34] inverted
                        theta_dot * cf + psi_dot * sf * ct,
                        -theta_dot * sf + psi_dot * cf * ct], axis=-1)
        lon_dot, lat_dot, _, _ = position_rates(model.earth, ned_velocity(tbv, vel), lat, h)
        # rates_relative_to_local is affine in the rates: at zero rates it is minus the frame's own rate.
        frame = -rates_relative_to_local(model.earth, tbv, np.zeros_like(vel), lat, lon_dot, lat_dot)
        x[:, S.RATES] = rel + frame
    u = np.asarray(u_reference, dtype=float)[None, :] + np.asarray(params, dtype=float) @ gear_matrix.T
    if model.engines:
        x[:, S.N_RIGID:] = model.engine_steady_states(u[:, model.n_surfaces:])
    return x, u


def condition_from_state(model, x) -> dict:
    """The condition (air-relative speed and angles, attitude, position) of one state vector."""
    x = np.asarray(x, dtype=float)
    tbv = t_bv(x[None, S.PHI], x[None, S.THETA], x[None, S.PSI])
    va = x[None, S.VEL] - airmass_body_fps(model, x[None, S.H], x[None, S.LAT], tbv)
    va = va[0]
    vt = float(np.linalg.norm(va))
    return {"vt_fps": vt, "alpha_rad": float(np.arctan2(va[2], va[0])),
            "beta_rad": float(np.arcsin(np.clip(va[1] / max(vt, 1e-9), -1, 1))),
            "u_fps": float(x[S.U]), "v_fps": float(x[S.V]), "w_fps": float(x[S.W]),
            "p_rps": float(x[S.P]), "q_rps": float(x[S.Q]), "r_rps": float(x[S.R]),
            "phi_rad": float(x[S.PHI]), "theta_rad": float(x[S.THETA]), "psi_rad": float(x[S.PSI]),
            "h_ft": float(x[S.H]), "lat_rad": float(x[S.LAT]), "lon_rad": float(x[S.LON])}
