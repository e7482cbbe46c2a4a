"""The model evaluation of one aircraft, compiled: every equation of :mod:`hsct_sim.vehicle.model` in one kernel.

:func:`evaluate_aircraft` is the derivative function x_dot = f(x, u, wind, gust)
and every output, for one aircraft, from the model's data packed once by
:func:`pack_model` into ``fdata``/``idata`` (:mod:`hsct_sim.core.kernel_data`);
:func:`evaluate_batch` runs it over aircraft in parallel.  The physics (and why
each term is there) is described in :mod:`hsct_sim.vehicle.model`; the
components are the compiled kernels of the atmosphere, the Earth, the mass
model, the aerodynamic models and the engines.

The model's header in ``idata`` (``MH_*``) says where each component's data
are and which kind it is; the options (RIGID, TLIMIT, the translational form)
are fields of it too, so one compiled kernel serves every vehicle and flag.

A status per aircraft comes back: 0, or ``STATUS_ALTITUDE`` when the altitude
is outside the standard atmosphere's range (the caller raises, naming it).
"""
from __future__ import annotations

import numba
import numpy as np

from ..core import state as S
from ..core.atmosphere import H_MAX_FT, H_MIN_FT, atmosphere_point
from ..core.compiled import part, serial_and_parallel
from ..core.earth import j2_gravity_ned, radii_of_curvature
from ..core.kernel_data import KernelData
from ..core.rigid_body import accelerations_one
from .aero.forces import MIN_SPEED_FPS, aero_forces_one
from .aero.kernels import N_AERO_INPUTS, N_COEFFICIENTS, aero_coefficients
from .mass import MS_CG, MS_INERTIA, MS_MASS, MS_R_ARC, MS_SIZE, MS_WEIGHT, MS_XCG_PMAC, mass_at
from .propulsion.kernels import (
    ENGINES_NONE,
    ENGINES_REFH,
    ENGINES_ROCKET,
    ENGINES_THROTTLE,
    engines_evaluate,
    engines_thrust,
    refh_thrust_limits,
)

# Earth kinds and the Earth's floats (offset MH_EARTH in fdata).
EARTH_ROUND, EARTH_FLAT, EARTH_WGS84 = range(3)
(E_KIND, E_OMEGA, E_RADIUS, E_G0, E_GRAVITY_CONSTANT, E_ACCEL_SEA_LEVEL, E_A, E_E2, E_GM, E_J2,
 E_SIZE) = range(11)
# The model header in idata, from offset 0.
(MH_EARTH, MH_MASS, MH_AERO_KIND, MH_AERO, MH_ENGINE_KIND, MH_ENGINES, MH_N_SURFACES, MH_N_ENGINE_INPUTS,
 MH_N_ENGINE_STATES, MH_N_ENGINES, MH_PROPELLANT, MH_N_PROPELLANT, MH_GEOMETRY, MH_SENSORS, MH_N_SENSORS,
 MH_RIGID, MH_TLIMIT, MH_REPORT_FORM, MH_N_OUTPUTS, MH_DISPERSED, MH_ENGINE_LIMITS, MH_SIZE) = range(22)

# Per-aircraft variations of a batch (Monte Carlo runs), one row per aircraft: the mass properties
# (mass_at's MS_* order), multipliers of the six steady coefficients (CD CY CL Cl Cm Cn) and of the
# thrust.  MH_DISPERSED says which parts of the row are used (bits).
D_MASS, D_AERO, D_THRUST, D_SIZE = 0, MS_SIZE, MS_SIZE + 6, MS_SIZE + 7
DISPERSED_MASS, DISPERSED_AERO, DISPERSED_THRUST = 1, 2, 4

STATUS_OK, STATUS_ALTITUDE = 0, 1

#: The outputs every vehicle has, in the order of the kernel's output row; then, per vehicle, the ECEF
#: position (curved Earth), the aerodynamic and propulsive forces, per engine thrust and filtered PLA,
#: per sensor its load factors, and per engine its thrust range now, ``max_thrust<k>_lbf``/``min_thrust<k>_lbf``
#: (not ``thrust<k>_...``: code sums the ``thrust*_lbf`` outputs as the engines' thrust) (see :func:`output_names`).
BASE_OUTPUTS = (
    "mach", "qbar_psf", "vt_fps", "vt_arc_fps", "alpha_rad", "beta_rad", "alpha_arc_rad", "beta_arc_rad",
    "vt_dot_fps2", "alpha_dot_rps", "beta_dot_rps", "gamma_h_rad", "gamma_v_rad", "h_dot_fps",
    "v_north_fps", "v_east_fps", "v_down_fps", "v_east_rel_fps", "nx_g", "ny_g", "nz_g",
    "density_slugft3", "speed_of_sound_fps", "pressure_psf", "temperature_R", "gravity_fps2",
    "mass_slug", "weight_lbf", "xcg_pmac", "xcg_bs_in", "ixx_slugft2", "iyy_slugft2", "izz_slugft2", "ixz_slugft2",
    "ycg_bl_in", "zcg_wl_in", "CD", "CY", "CL", "Cl", "Cm", "Cn", "ecef_x_ft", "ecef_y_ft", "ecef_z_ft")
(O_MACH, O_QBAR, O_VT, O_VT_ARC, O_ALPHA, O_BETA, O_ALPHA_ARC, O_BETA_ARC, O_VT_DOT, O_ALPHA_DOT, O_BETA_DOT,
 O_GAMMA_H, O_GAMMA_V, O_H_DOT, O_VN, O_VE, O_VD, O_VEC, O_NX, O_NY, O_NZ, O_RHO, O_A, O_P, O_T, O_G, O_MASS,
 O_WEIGHT, O_XCG_PMAC, O_XCG_BS, O_IXX, O_IYY, O_IZZ, O_IXZ, O_YCG, O_ZCG, O_COEF, O_ECEF) = (
    tuple(range(36)) + (36, 42))
O_FORCES = len(BASE_OUTPUTS)          # fx_aero mx_aero fy_aero ... then the same for prop: 12
O_ENGINES = O_FORCES + 12             # thrust_k, pla_k_filtered per engine


def output_names(model) -> tuple:
    """The names of the kernel's output row for ``model`` (an AircraftModel), in order."""
    names = list(BASE_OUTPUTS)
    for source in ("aero", "prop"):
        for axis in "xyz":
            names += [f"f{axis}_{source}_lbf", f"m{axis}_{source}_ftlbf"]
    for k in range(model.engines.count if model.engines else 0):
        names += [f"thrust{k + 1}_lbf", f"pla{k + 1}_filtered_deg"]
    for k in range(len(model.sensors_bs_bl_wl_in)):
        names += [f"n{axis}_s{k + 1}_g" for axis in "xyz"]
    for k in range(model.engines.count if model.engines else 0):
        names += [f"max_thrust{k + 1}_lbf", f"min_thrust{k + 1}_lbf"]
    return tuple(names)


def pack_model(model) -> tuple:
    """``(KernelData, fdata, idata)`` of an AircraftModel: every component's data, the header at idata[0]."""
    from ..core.earth import WGS84_A_FT, WGS84_E2, WGS84_GM_FT3S2, WGS84_J2
    kd = KernelData()
    header = kd.ints([0] * MH_SIZE)
    earth = model.earth
    kind = {"round": EARTH_ROUND, "flat": EARTH_FLAT, "wgs84": EARTH_WGS84}[earth.kind]
    kd.set_int(header + MH_EARTH, kd.floats([kind, earth.omega_effective_rps, earth.radius_ft, earth.g0_fps2,
                                             earth.gravity == "constant", earth.accelerometer_g == "sea_level",
                                             WGS84_A_FT, WGS84_E2, WGS84_GM_FT3S2, WGS84_J2]))
    kd.set_int(header + MH_MASS, model.mass_model.pack(kd))
    kd.set_int(header + MH_AERO_KIND, model.vehicle.aero.kernel_kind)
    kd.set_int(header + MH_AERO, model.vehicle.aero.pack(kd))
    engines = model.engines
    kd.set_int(header + MH_ENGINE_KIND, engines.kernel_kind if engines else ENGINES_NONE)
    kd.set_int(header + MH_ENGINES, engines.pack(kd) if engines else 0)
    kd.set_int(header + MH_N_SURFACES, model.n_surfaces)
    kd.set_int(header + MH_N_ENGINE_INPUTS, model.n_inputs - model.n_surfaces)
    kd.set_int(header + MH_N_ENGINE_STATES, model.n_states - S.N_RIGID)
    kd.set_int(header + MH_N_ENGINES, engines.count if engines else 0)
    kd.set_int(header + MH_PROPELLANT, kd.ints(list(model._propellant) or [0]))
    kd.set_int(header + MH_N_PROPELLANT, len(model._propellant))
    g = model.geometry
    kd.set_int(header + MH_GEOMETRY, kd.floats([g.s_ft2, g.b_ft, g.cbar_ft]))
    kd.set_int(header + MH_SENSORS, kd.floats(model.sensors_bs_bl_wl_in.reshape(-1).tolist() or [0.0]))
    kd.set_int(header + MH_N_SENSORS, len(model.sensors_bs_bl_wl_in))
    opts = model.options
    kd.set_int(header + MH_RIGID, opts.rigid)
    kd.set_int(header + MH_TLIMIT, opts.tlimit)
    kd.set_int(header + MH_REPORT_FORM, opts.translational_form == "report")
    kd.set_int(header + MH_N_OUTPUTS, len(output_names(model)))
    # The engine inputs' limits, maximum then minimum (the thrust range outputs: the engines at them).
    kd.set_int(header + MH_ENGINE_LIMITS, kd.floats(list(model.input_max[model.n_surfaces:])
                                                    + list(model.input_min[model.n_surfaces:]) or [0.0]))
    return (kd,) + kd.finish()


@part("void(float64, float64, float64, float64[:, :])")
def t_bv_into(phi, theta, psi, m):
    """[T_BV], local NED to body, eq. [RH 2.2] (yaw psi, pitch theta, roll phi; rad), into ``m`` (3, 3)."""
    cf, sf = np.cos(phi), np.sin(phi)
    ct, st = np.cos(theta), np.sin(theta)
    cp, sp = np.cos(psi), np.sin(psi)
    m[0, 0], m[0, 1], m[0, 2] = ct * cp, ct * sp, -st
    m[1, 0], m[1, 1], m[1, 2] = sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct
    m[2, 0], m[2, 1], m[2, 2] = cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct


@part("float64(float64)", inline=True)
def _guarded_cos(angle):
    """cos(angle) kept at least 1e-10 in magnitude with its own sign, eqs. [RH 2.33], [RH 2.36]."""
    c = np.cos(angle)
    if abs(c) < 1e-10:
        return -1e-10 if c < 0 else 1e-10
    return c


@part("void(float64, float64, float64, float64, float64, float64, float64[:])", inline=True)
def _cross(a0, a1, a2, b0, b1, b2, out):
    out[0] = a1 * b2 - a2 * b1
    out[1] = a2 * b0 - a0 * b2
    out[2] = a0 * b1 - a1 * b0


@part("int64(float64[:], float64[:], float64[:], float64[:], float64[:], int64[:], float64[:], boolean, "
      "float64[:], float64[:], float64[:, :], int64[:], float64[:, :])")
def evaluate_aircraft(x, u, wind_ned, gust_body, fdata, idata, dispersion, want_outputs, xdot, out, m_total, counts,
                      seen):
    """x_dot (``xdot``), the outputs (``out``, :func:`output_names` order) and [M] of eq. [RH 2.29] of one aircraft.

    ``wind_ned`` steady wind (ft/s, local NED), ``gust_body`` turbulence (ft/s, body axes), ``dispersion``
    this aircraft's row of variations (``D_*``, used as ``MH_DISPERSED`` says).  Returns a status.
    """
    dispersed = idata[MH_DISPERSED]
    h, lat = x[S.H], x[S.LAT]
    if not (H_MIN_FT <= h <= H_MAX_FT):
        return STATUS_ALTITUDE
    ef = idata[MH_EARTH]
    earth_kind, omega, radius = int(fdata[ef + E_KIND]), fdata[ef + E_OMEGA], fdata[ef + E_RADIUS]
    curved = earth_kind != EARTH_FLAT
    a_wgs, e2_wgs = fdata[ef + E_A], fdata[ef + E_E2]
    n_surf, n_eng_in, n_eng_st = idata[MH_N_SURFACES], idata[MH_N_ENGINE_INPUTS], idata[MH_N_ENGINE_STATES]
    geo = idata[MH_GEOMETRY]
    s_ft2, b_ft, cbar_ft = fdata[geo], fdata[geo + 1], fdata[geo + 2]

    # Mass properties (chapter 5; the rocket's eq. [RK 10] through the propellant states).
    propellant = 0.0
    for i in range(idata[MH_N_PROPELLANT]):
        propellant += x[idata[idata[MH_PROPELLANT] + i]]
    ms = np.empty(MS_SIZE)
    mass_at(fdata, idata, idata[MH_MASS], propellant, ms)
    if dispersed & DISPERSED_MASS:
        for i in range(MS_SIZE):
            ms[i] = dispersion[D_MASS + i]
    mass = ms[MS_MASS]
    inertia = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            inertia[i, j] = ms[MS_INERTIA + 3 * i + j]
    rx, ry, rz = ms[MS_R_ARC], ms[MS_R_ARC + 1], ms[MS_R_ARC + 2]

    uu, vv, ww, p, q, r = x[S.U], x[S.V], x[S.W], x[S.P], x[S.Q], x[S.R]
    phi, theta, psi = x[S.PHI], x[S.THETA], x[S.PSI]
    tbv = np.empty((3, 3))
    t_bv_into(phi, theta, psi, tbv)
    atm = np.empty(7)
    atmosphere_point(h, atm)
    if earth_kind == EARTH_WGS84:
        m_r, n_r = radii_of_curvature(lat, a_wgs, e2_wgs)
    else:
        m_r, n_r = radius, radius

    # Air mass velocity [RH 3.1]: wind, the co-rotating atmosphere, turbulence (see model.py).
    am_n, am_e, am_d = wind_ned[0], wind_ned[1], wind_ned[2]
    if omega != 0.0:
        am_e += omega * ((n_r + h) * np.cos(lat))
    am_local = np.empty(3)
    for i in range(3):
        am_local[i] = tbv[i, 0] * am_n + tbv[i, 1] * am_e + tbv[i, 2] * am_d
    earth_body = np.zeros(3)                                                          # [RH 2.1]
    if omega != 0.0:
        l0, l2 = np.cos(lat) * omega, -np.sin(lat) * omega
        for i in range(3):
            earth_body[i] = tbv[i, 0] * l0 + tbv[i, 1] * 0.0 + tbv[i, 2] * l2
    pa, qa, ra = p - earth_body[0], q - earth_body[1], r - earth_body[2]

    # Air data at the CG and the ARC, eqs. [RH 3.1-3.7].
    va = np.empty(3)
    va[0], va[1], va[2] = uu - (am_local[0] + gust_body[0]), vv - (am_local[1] + gust_body[1]), \
        ww - (am_local[2] + gust_body[2])
    varc = np.empty(3)
    _cross(pa, qa, ra, rx, ry, rz, varc)
    for i in range(3):
        varc[i] = va[i] + varc[i]                                                     # [RH 3.2]
    vt_cg = np.sqrt(va[0] * va[0] + va[1] * va[1] + va[2] * va[2])
    vt_arc = np.sqrt(varc[0] * varc[0] + varc[1] * varc[1] + varc[2] * varc[2])        # [RH 3.5]
    alpha_arc = np.arctan2(varc[2], varc[0])                                          # [RH 3.3]
    beta_arc = np.arcsin(min(max(varc[1] / max(vt_arc, MIN_SPEED_FPS), -1.0), 1.0))   # [RH 3.4]
    alpha_cg = np.arctan2(va[2], va[0])
    beta_cg = np.arcsin(min(max(va[1] / max(vt_cg, MIN_SPEED_FPS), -1.0), 1.0))
    mach = vt_arc / atm[3]                                                            # [RH 3.6]
    qbar = 0.5 * atm[2] * vt_cg ** 2                                                  # [RH 3.7]

    # Kinematics [RH 2.30-2.35].
    vn = tbv[0, 0] * uu + tbv[1, 0] * vv + tbv[2, 0] * ww                             # [RH 2.30]
    ve = tbv[0, 1] * uu + tbv[1, 1] * vv + tbv[2, 1] * ww
    vd = tbv[0, 2] * uu + tbv[1, 2] * vv + tbv[2, 2] * ww
    if curved:
        vec = ve - omega * (n_r + h) * np.cos(lat)                                    # [RH 2.32]
        lon_dot, lat_dot = vec / ((n_r + h) * _guarded_cos(lat)), vn / (m_r + h)      # [RH 2.31-2.33]
    else:
        vec = ve
        lon_dot, lat_dot = ve / radius, vn / radius
    h_dot = -vd
    rel = np.empty(3)                                                                 # [RH 2.35]
    if curved:
        wt = omega + lon_dot
        l0, l1, l2 = wt * np.cos(lat), -lat_dot, -wt * np.sin(lat)
        for i in range(3):
            rel[i] = x[S.P + i] - (tbv[i, 0] * l0 + tbv[i, 1] * l1 + tbv[i, 2] * l2)
    else:
        rel[0], rel[1], rel[2] = p, q, r
    correction = np.empty(6)     # the air-relative acceleration's terms (model.py)
    _cross(rel[0], rel[1], rel[2], am_local[0], am_local[1], am_local[2], correction[:3])
    if omega != 0.0:
        east_dot = omega * (h_dot * np.cos(lat) - (m_r + h) * np.sin(lat) * lat_dot)
        for i in range(3):
            correction[i] = correction[i] - tbv[i, 1] * east_dot
    _cross(p, q, r, earth_body[0], earth_body[1], earth_body[2], correction[3:])

    # Propulsion (chapter 4) about the ARC, then at the CG like [RH 3.12].
    f_applied = np.zeros(6)
    f_prop = np.zeros(6)
    n_engines = idata[MH_N_ENGINES]
    thrust, plaf = np.zeros(max(n_engines, 1)), np.zeros(max(n_engines, 1))
    thrust_total = 0.0
    if idata[MH_ENGINE_KIND] != ENGINES_NONE:
        f_arc = np.empty(6)
        engines_evaluate(idata[MH_ENGINE_KIND], fdata, idata, idata[MH_ENGINES], x[S.N_RIGID:S.N_RIGID + n_eng_st],
                         u[n_surf:n_surf + n_eng_in], h, mach, idata[MH_TLIMIT] != 0, thrust[:n_engines], f_arc,
                         xdot[S.N_RIGID:S.N_RIGID + n_eng_st], plaf[:n_engines], counts, seen)
        if dispersed & DISPERSED_THRUST:      # the forces are linear in each engine's thrust
            for k in range(n_engines):
                thrust[k] *= dispersion[D_THRUST]
            for i in range(6):
                f_arc[i] *= dispersion[D_THRUST]
        m_r_f = np.empty(3)
        _cross(rx, ry, rz, f_arc[0], f_arc[1], f_arc[2], m_r_f)
        for i in range(3):
            f_prop[i] = f_arc[i]
            f_prop[3 + i] = f_arc[3 + i] + m_r_f[i]
        for k in range(n_engines):
            thrust_total += thrust[k]

    # Aerodynamics [RH 3.8-3.13] and the apparent mass [RH 3.31].
    ain = np.empty(N_AERO_INPUTS)
    ain[0], ain[1], ain[2], ain[3], ain[4], ain[5] = mach, alpha_arc, beta_arc, vt_arc, qbar, h
    ain[6], ain[7], ain[8], ain[9], ain[10] = pa, qa, ra, ms[MS_WEIGHT], thrust_total
    coef = np.empty(N_COEFFICIENTS)
    surfaces = np.zeros(max(n_surf, 1))
    for i in range(n_surf):
        surfaces[i] = u[i]
    aero_coefficients(idata[MH_AERO_KIND], fdata, idata, idata[MH_AERO], ain, surfaces, idata[MH_RIGID] != 0, coef,
                      counts, seen)
    if dispersed & DISPERSED_AERO:
        for i in range(6):
            coef[i] *= dispersion[D_AERO + i]
    f_aero = np.empty(6)
    m_apparent = np.empty((6, 6))
    r_arc = np.empty(3)
    r_arc[0], r_arc[1], r_arc[2] = rx, ry, rz
    aero_forces_one(coef, varc, vt_arc, alpha_arc, qbar, r_arc, s_ft2, b_ft, cbar_ft, f_aero, m_apparent)

    # Gravity [RH 2.5-2.6] (J2 on WGS-84), inertial forces [RH 2.26] and [RH 2.29].
    if earth_kind == EARTH_WGS84:
        g_n, g_d = j2_gravity_ned(lat, h, a_wgs, e2_wgs, fdata[ef + E_GM], fdata[ef + E_J2])
        g = np.hypot(g_n, g_d)
    else:
        g0 = fdata[ef + E_G0]
        g = g0 if fdata[ef + E_GRAVITY_CONSTANT] != 0.0 else g0 * (radius / (radius + h)) ** 2
        g_n, g_d = 0.0, g
    w_d = mass * g_d
    ct = np.cos(theta)
    grav = np.empty(3)
    grav[0], grav[1], grav[2] = -w_d * np.sin(theta), w_d * ct * np.sin(phi), w_d * ct * np.cos(phi)
    for i in range(3):
        f_applied[i] = f_prop[i] + f_aero[i] + (grav[i] + (mass * g_n) * tbv[i, 0])
        f_applied[3 + i] = f_prop[3 + i] + f_aero[3 + i]
    m_inertial = np.zeros((6, 6))                                                     # [RH 2.13]
    for i in range(3):
        m_inertial[i, i] = mass
        for j in range(3):
            m_inertial[3 + i, 3 + j] = inertia[i, j]
    report_earth = np.zeros(3)
    if idata[MH_REPORT_FORM] != 0 and omega != 0.0:
        for i in range(3):
            report_earth[i] = earth_body[i]
    vdot = np.empty(6)
    accelerations_one(x[S.U:S.W + 1], x[S.P:S.R + 1], mass, inertia, f_applied, m_inertial, m_apparent, correction,
                      report_earth, vdot, m_total)
    for i in range(6):
        xdot[i] = vdot[i]
    xdot[S.LON], xdot[S.LAT], xdot[S.H] = lon_dot, lat_dot, h_dot
    sf, cf = np.sin(phi), np.cos(phi)                                                 # [RH 2.34-2.36]
    ctg, st = _guarded_cos(theta), np.sin(theta)
    xdot[S.PHI] = rel[0] + (rel[1] * sf * st + rel[2] * cf * st) / ctg
    xdot[S.THETA] = rel[1] * cf - rel[2] * sf
    xdot[S.PSI] = (rel[1] * sf + rel[2] * cf) / ctg
    if not want_outputs:
        return STATUS_OK

    # Outputs.
    vt = max(vt_cg, MIN_SPEED_FPS)
    uw = max(np.hypot(va[0], va[2]), MIN_SPEED_FPS)
    vad0, vad1, vad2 = vdot[0] + correction[0], vdot[1] + correction[1], vdot[2] + correction[2]
    vt_dot = (va[0] * vad0 + va[1] * vad1 + va[2] * vad2) / vt
    out[O_MACH], out[O_QBAR], out[O_VT], out[O_VT_ARC] = mach, qbar, vt_cg, vt_arc
    out[O_ALPHA], out[O_BETA], out[O_ALPHA_ARC], out[O_BETA_ARC] = alpha_cg, beta_cg, alpha_arc, beta_arc
    out[O_VT_DOT] = vt_dot
    out[O_ALPHA_DOT] = (va[0] * vad2 - va[2] * vad0) / uw ** 2                        # [RH 2.19]
    out[O_BETA_DOT] = (vt * vad1 - va[1] * vt_dot) / (vt * uw)                        # [RH 2.21]
    out[O_GAMMA_H] = np.arctan2(vec, vn)                                              # [RH 2.37-2.38]
    out[O_GAMMA_V] = np.arctan2(-vd, np.hypot(vec, vn))
    out[O_H_DOT], out[O_VN], out[O_VE], out[O_VD], out[O_VEC] = h_dot, vn, ve, vd, vec
    g_ref = fdata[ef + E_G0] if fdata[ef + E_ACCEL_SEA_LEVEL] != 0.0 else g
    spec = np.empty(3)                                                                # [RH 6.1]
    _cross(p, q, r, uu, vv, ww, spec)
    for i in range(3):
        g_body = tbv[i, 0] * g_n + tbv[i, 1] * 0.0 + tbv[i, 2] * g_d
        spec[i] = vdot[i] + spec[i] - g_body
    n_cg = np.empty(3)
    n_cg[0], n_cg[1], n_cg[2] = spec[0] / g_ref, spec[1] / g_ref, -spec[2] / g_ref
    out[O_NX], out[O_NY], out[O_NZ] = n_cg[0], n_cg[1], n_cg[2]
    out[O_RHO], out[O_A], out[O_P], out[O_T], out[O_G] = atm[2], atm[3], atm[1], atm[0], g
    out[O_MASS], out[O_WEIGHT], out[O_XCG_PMAC], out[O_XCG_BS] = mass, ms[MS_WEIGHT], ms[MS_XCG_PMAC], ms[MS_CG]
    out[O_IXX], out[O_IYY], out[O_IZZ], out[O_IXZ] = inertia[0, 0], inertia[1, 1], inertia[2, 2], -inertia[0, 2]
    out[O_YCG], out[O_ZCG] = ms[MS_CG + 1], ms[MS_CG + 2]
    for i in range(6):
        out[O_COEF + i] = coef[i]
    if curved:
        e2 = e2_wgs if earth_kind == EARTH_WGS84 else 0.0
        c = (n_r + h) * np.cos(lat)
        out[O_ECEF], out[O_ECEF + 1] = c * np.cos(x[S.LON]), c * np.sin(x[S.LON])
        out[O_ECEF + 2] = (n_r * (1.0 - e2) + h) * np.sin(lat)
    else:
        out[O_ECEF] = out[O_ECEF + 1] = out[O_ECEF + 2] = np.nan
    for i in range(3):
        out[O_FORCES + 2 * i], out[O_FORCES + 2 * i + 1] = f_aero[i], f_aero[3 + i]
        out[O_FORCES + 6 + 2 * i], out[O_FORCES + 7 + 2 * i] = f_prop[i], f_prop[3 + i]
    for k in range(n_engines):
        out[O_ENGINES + 2 * k], out[O_ENGINES + 2 * k + 1] = thrust[k], plaf[k]
    # Sensors [RH 6.2-6.3]: offsets from the CG of this evaluation (it moves as a rocket burns).
    so = idata[MH_SENSORS]
    base = O_ENGINES + 2 * n_engines
    wd = vdot[3:]
    off, lever, tmp = np.empty(3), np.empty(3), np.empty(3)
    for k in range(idata[MH_N_SENSORS]):
        off[0] = -(fdata[so + 3 * k] - ms[MS_CG]) / 12.0
        off[1] = (fdata[so + 3 * k + 1] - ms[MS_CG + 1]) / 12.0
        off[2] = -(fdata[so + 3 * k + 2] - ms[MS_CG + 2]) / 12.0
        _cross(p, q, r, off[0], off[1], off[2], tmp)
        _cross(p, q, r, tmp[0], tmp[1], tmp[2], lever)
        _cross(wd[0], wd[1], wd[2], off[0], off[1], off[2], tmp)
        for i in range(3):
            lever[i] = tmp[i] + lever[i]
        out[base + 3 * k] = n_cg[0] + lever[0] / g_ref
        out[base + 3 * k + 1] = n_cg[1] + lever[1] / g_ref
        out[base + 3 * k + 2] = n_cg[2] - lever[2] / g_ref - 1.0
    if n_engines:
        _thrust_range(x[S.N_RIGID:S.N_RIGID + n_eng_st], h, mach, fdata, idata, out[base + 3 * idata[MH_N_SENSORS]:],
                      np.zeros_like(counts), np.zeros_like(seen))
    return STATUS_OK


@part("void(float64[:], float64, float64, float64[:], int64[:], float64[:], int64[:], float64[:, :])")
def _thrust_range(states, h, mach, fdata, idata, out, kd_counts, kd_seen):
    """Each engine's (thrust_max, thrust_min) (lbf) into ``out`` (2 per engine): what it would settle at with
    its inputs at their maximum / minimum, the propellant on board kept (the engine sets' ``thrust_range_lbf``):
    the HSCT's TLIMIT tables (section 4.4), a throttle's limits times its gain, a rocket's eq. [RK 4] at its
    command limits while it burns.  Lookups here are not the model's: their excursions go to the scratch
    ``kd_counts``/``kd_seen``, not counted."""
    kind, o, n_engines = idata[MH_ENGINE_KIND], idata[MH_ENGINES], idata[MH_N_ENGINES]
    n_in, lim = idata[MH_N_ENGINE_INPUTS], idata[MH_ENGINE_LIMITS]
    thrust = np.zeros(max(n_engines, 2))
    if kind == ENGINES_REFH:
        refh_thrust_limits(fdata, idata, o, h, mach, idata[MH_TLIMIT] != 0, thrust, kd_counts, kd_seen)
        for k in range(n_engines):
            out[2 * k], out[2 * k + 1] = thrust[0], thrust[1]
        return
    for j in range(2):
        settled = states.copy()
        if kind == ENGINES_THROTTLE:
            for k in range(n_engines):
                settled[k] = fdata[lim + j * n_in + k]
        elif kind == ENGINES_ROCKET:
            settled[0] = fdata[lim + j * n_in]
        engines_thrust(kind, fdata, idata, o, settled, h, mach, idata[MH_TLIMIT] != 0, thrust, kd_counts, kd_seen)
        for k in range(n_engines):
            out[2 * k + j] = thrust[k]


def _evaluate_rows(x, u, wind_ned, gust_body, fdata, idata, dispersion, want_outputs, xdot, out, m_total, counts, seen,
                   status):
    """:func:`evaluate_aircraft` for each row of ``x``/``u``/``wind_ned``/``gust_body``.

    Returns how many table lookups fell outside their grids (``counts`` says which), or -1 if the model
    refused an aircraft's state (``status`` says which).
    """
    outside, refused = 0, 0
    for k in numba.prange(x.shape[0]):
        status[k] = evaluate_aircraft(x[k], u[k], wind_ned[k], gust_body[k], fdata, idata,
                                      dispersion[k % dispersion.shape[0]], want_outputs, xdot[k], out[k], m_total[k],
                                      counts[k], seen[k])
        outside += counts[k].sum()
        refused += status[k] != 0
    return -1 if refused else outside


#: One thread (few aircraft cost less than starting the threads) and all cores (large batches).
evaluate_serial, evaluate_batch = serial_and_parallel(
    "int64(float64[:, :], float64[:, :], float64[:, :], float64[:, :], float64[:], int64[:], float64[:, :], boolean, "
    "float64[:, :], float64[:, :], float64[:, :, :], int64[:, :], float64[:, :, :], int64[:])", _evaluate_rows, "evaluate")
