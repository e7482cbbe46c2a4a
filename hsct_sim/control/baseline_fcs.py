"""The Reference H baseline flight control system: a gain-scheduled stability and command augmentation law of the
controller interface (:mod:`hsct_sim.control.interface`), compiled so it flies inside the compiled loop.

Four channels, each a deflection ``delta`` (deg) of a geared set of inputs, ``u_i = u0_i + g_i delta`` (u0: the
inputs held at engagement; the gearing is the vehicle's trim gearing, report section 9.2: the pitch channel is the
stabilizer with its elevator geared DELEV = 2 DSTAB, the speed channel the four throttles together)::

    pitch (pitch-rate command, attitude hold):   theta_ref' = q_cmd,   z_theta' = theta - theta_ref
        q_cmd' = the pilot's command q_pilot slewed at |q_cmd'| <= share R_pitch / |k_q|   (the command model)
        delta_pitch = -(k_alpha (alpha - alpha0) + k_q (q - q_cmd) + k_theta (theta - theta_ref) + k_ztheta z_theta)
    roll and yaw (roll-rate command, bank hold; yaw damper with washout and turn coordination):
        phi_ref' = p_cmd,   r_c = (g / VT) sin(phi) cos(theta)          (the coordinated turn's yaw rate)
        r_lp' = (r - r_c - r_lp) / tau_w,   r_w = r - r_c - r_lp        (washout: r_w -> 0 in a steady turn)
        delta_roll = -(k_lat_beta beta + k_lat_p (p - p_cmd) + k_lat_r r_w + k_lat_phi (phi - phi_ref))
        delta_yaw  = -(k_dir_beta beta + k_dir_p (p - p_cmd) + k_dir_r r_w + k_dir_phi (phi - phi_ref))
    speed (autothrottle, Mach or KEAS hold):     e_v = (s - s_ref) VT / s  (s: Mach or KEAS; e_v in ft/s)
        z_speed' = e_v,   delta_speed = -(k_vt e_v + k_zv z_speed)

Angles in deg, rates in deg/s inside (the signals' rad and rad/s converted); alpha0, theta_ref, phi_ref and the
speed reference are taken at engagement.  The gains are interpolated bilinearly in Mach and altitude (clamped at the
table's edges) from the schedule ``config/fcs/<name>.yaml`` that ``hsct-sim design`` writes
(:mod:`hsct_sim.analysis.fcs_design`: LQR at every trimmed point of a sweep), and linearly in the gross weight the
law is given (``weight_lbf``, a parameter: the weight is fixed for a run, so the law's table is the schedule's at
that weight).

Actuators: each channel's deflection is limited to the travel its inputs have left from u0 (the vehicle's limits)
and to the slowest of its inputs' rates (deg/s per unit gearing); the integrators are anti-windup: frozen while
their channel is limited in the direction the error would push it, and bounded by the schedule's
``integrator_limits``; the attitude reference likewise stops following q_cmd while the pitch channel is limited in
the direction the command pushes it (otherwise, slow and at low dynamic pressure, a 2 deg/s pitch-rate doublet on
the approach ran the attitude error up against a rate-limited stabilizer into a limit cycle).  Pilot commands:
``pitch_command`` and ``roll_command`` (``step``, ``doublet`` or ``pulse``, with amplitude deg/s, start and width s
after engagement) give doublet and step responses; none: hold.

The command model: the loop follows not the pilot's pitch-rate command but ``q_cmd`` (state ``q_cmd_dps``), which
moves toward it at a pitch acceleration of at most ``share R_pitch / |k_q|`` deg/s^2 (R_pitch the pitch channel's
rate, deg/s; k_q the scheduled pitch-rate gain, deg per deg/s, at the current Mach and altitude;
``pitch_command_share``, default 1/2), so the command's direct path k_q q_cmd moves the stabilizer at no more than
that share of its rate and leaves the rest to the feedback's answer (on the approach, share 0.7 rate-limits 8 % of the
steps of a 3 deg/s doublet, 0.8 21 % and leaves 72 % of the peak pitch rate a short-period period after it).  Why:
unshaped, a pilot step of dq asks the stabilizer for a jump of k_q dq at once.  On the approach (95 psf, k_q -2.7
deg/(deg/s)) a 3 deg/s doublet's reversal asked for 16 deg, the rate-limited stabilizer lagged the loop into a
sustained limit cycle (rate-limited 59 % of the steps, 0.8 deg/s still at 20 s); slewed at 3.7 deg/s^2 it is
rate-limited 0.6 % of the steps and settles.  Why a slew rather than a linear prefilter: a linear filter's output rate
grows with the command's amplitude, so no one time constant keeps every command within the rate (on the approach a
first-order prefilter settles the 3 deg/s doublet from about 0.4 s, which cuts the 2 deg/s doublet's peak pitch rate
to about 80 %, where the slew flies 97 % of it); the slew leaves small and slow commands as they are.  Its cost: a
doublet whose reversal (twice the amplitude over the slew rate) outlasts its half is flown lopsided, and the attitude
hold keeps the attitude where the shaped command leaves it (1.2 deg up after the approach's 2 deg/s doublet).
``pitch_command_share=inf``: no command model (the pilot's step reaches the loop as a step, as CAP's definition
wants).  With no pilot command q_cmd stays 0 and the law is what it was without the model, to the bit; at a trim the
model is no state of the linearized loop (the closed-loop poles are the feedback's).  The roll command is not shaped.

Signs follow the data: trailing edge down stabilizer and elevator pitch the nose down, the lateral gearing's positive
(left flaperons down) rolls right, the rudder's positive (trailing edge left) yaws left; the LQR gains carry them.
"""
from __future__ import annotations

import math

import numba
import numpy as np

from ..core.config_io import config_file, load_yaml
from ..core.units import DEG_PER_RAD, FT_M, G0_MPS2
from .interface import CompiledLaw, LawSetup

CHANNELS = ("pitch", "roll", "yaw", "speed")
_PITCH = CHANNELS.index("pitch")
#: The schedule's gains, in this order (deflection deg per unit of the state named after ``k_``; z: integrals).
GAINS = ("k_alpha", "k_q", "k_theta", "k_ztheta",
         "k_lat_beta", "k_lat_p", "k_lat_r", "k_lat_phi",
         "k_dir_beta", "k_dir_p", "k_dir_r", "k_dir_phi",
         "k_vt", "k_zv")
SIGNALS = ("alpha_rad", "q_rps", "theta_rad", "beta_rad", "p_rps", "r_rps", "phi_rad", "vt_fps", "mach", "qbar_psf",
           "altitude_ft")
_A, _Q, _TH, _B, _P, _R, _PHI, _VT, _M, _QBAR, _H = range(len(SIGNALS))
#: Internal states: ``q_cmd_dps`` the command model's pitch-rate command (the one the loop follows), the channels'
#: last deflections ``d_<channel>_deg`` carry the rate limits, ``lo_``/``hi_`` their travel from the inputs held at
#: engagement (each input's own limits divided by its gearing).
STATES = (("t_engage_s", "alpha0_deg", "theta_ref_deg", "z_theta_degs", "phi_ref_deg", "r_lp_dps", "speed_ref",
           "z_speed_fts", "q_cmd_dps") + tuple(f"d_{c}_deg" for c in CHANNELS) + tuple(f"lo_{c}_deg" for c in CHANNELS)
          + tuple(f"hi_{c}_deg" for c in CHANNELS))
_TE, _A0, _THR, _ZTH, _PHR, _RLP, _SREF, _ZV, _QCM, _D0 = range(10)
_LO, _HI = _D0 + len(CHANNELS), _D0 + 2 * len(CHANNELS)
_U0 = _D0 + 3 * len(CHANNELS)
COMMAND_KINDS = {"none": 0.0, "step": 1.0, "doublet": 2.0, "pulse": 3.0}
SPEED_HOLDS = {"mach": 0.0, "keas": 1.0}
G_FPS2 = G0_MPS2 / FT_M
RHO0_SLUG_FT3 = 0.0023769          # sea-level standard density (1962 Standard Atmosphere), slug/ft^3
KT_PER_FPS = 1.0 / 1.6878098571    # knots per ft/s
# Fixed parameter slots before the channel rates and the gain table.
_HEAD = ("speed_hold", "washout_s", "z_theta_max", "z_speed_max", "pitch_kind", "pitch_amp_dps", "pitch_t0_s",
         "pitch_width_s", "roll_kind", "roll_amp_dps", "roll_t0_s", "roll_width_s", "n_mach", "n_h",
         "pitch_command_share")
#: The command model's default share of the pitch channel's rate (see the module docstring).
PITCH_COMMAND_SHARE = 0.5


def load_schedule(name_or_path="refh_baseline_schedule") -> dict:
    """The gain schedule (a name in config/fcs or a path), checked: its grid, gains and channel gearing."""
    path = config_file(name_or_path, "fcs", "gain schedule")
    data = load_yaml(path)
    for key in ("provenance", "grid", "gains", "table", "channels", "rate_limits_dps", "integrator_limits",
                "yaw_washout_s"):
        if key not in data:
            raise ValueError(f"{path}: gain schedule has no '{key}'")
    if tuple(data["gains"]) != GAINS:
        raise ValueError(f"{path}: gains must be {GAINS}, got {data['gains']}")
    if set(data["grid"]) != {"weight_lbf", "mach", "h_ft"}:
        raise ValueError(f"{path}: grid must give weight_lbf, mach and h_ft, got {list(data['grid'])}")
    ws, machs, hs = data["grid"]["weight_lbf"], data["grid"]["mach"], data["grid"]["h_ft"]
    if list(ws) != sorted(set(ws)):
        raise ValueError(f"{path}: grid.weight_lbf must increase, got {ws}")
    table = np.array(data["table"], dtype=float)
    if table.shape != (len(ws), len(machs), len(hs), len(GAINS)) or not np.all(np.isfinite(table)):
        raise ValueError(f"{path}: table must be finite, (weight_lbf {len(ws)}, mach {len(machs)}, h_ft {len(hs)}, "
                         f"gains {len(GAINS)}), got {table.shape}")
    data["_path"] = str(path)
    return data


def _channel_layout(setup: LawSetup, schedule: dict):
    """(input names, channel of each, gearing gain of each, channel rate limit deg/s) on this vehicle."""
    names, chan, gain = [], [], []
    rates = np.full(len(CHANNELS), np.inf)
    for c, channel in enumerate(CHANNELS):
        for inp, g in schedule["channels"][channel].items():
            if inp not in setup.input_names:
                raise ValueError(f"the baseline FCS's {channel} channel drives {inp}, which this vehicle does not have "
                                 f"(inputs {setup.input_names})")
            names.append(inp)
            chan.append(c)
            gain.append(float(g))
            rates[c] = min(rates[c], float(schedule["rate_limits_dps"][inp]) / abs(float(g)))
    return tuple(names), np.array(chan, dtype=np.int64), np.array(gain), rates


_JIT = {"nogil": True, "error_model": "numpy", "cache": True}
_NCH = len(CHANNELS)
_NHEAD = len(_HEAD)
_SHARE = _HEAD.index("pitch_command_share")
# After the head: dt (s), the number of driven inputs n, then each input's channel (n) and gearing (n), the channel
# rates (4, deg/s), the inputs' travel (min n, max n), the grid (Mach, ft) and the gain table.
_DT, _NIN = _NHEAD, _NHEAD + 1
_LAYOUT = _NHEAD + 2


@numba.njit(**_JIT)
def _command(kind, amp, t0, width, t):
    """A pilot command (deg/s) at time t after engagement."""
    if kind == 1.0:
        return amp if t >= t0 else 0.0
    if kind == 2.0:
        return amp if t0 <= t < t0 + width else (-amp if t0 + width <= t < t0 + 2.0 * width else 0.0)
    if kind == 3.0:
        return amp if t0 <= t < t0 + width else 0.0
    return 0.0


@numba.njit(**_JIT)
def _speed(y, hold):
    if hold == 1.0:
        return math.sqrt(2.0 * max(y[_QBAR], 0.0) / RHO0_SLUG_FT3) * KT_PER_FPS
    return y[_M]


@numba.njit(**_JIT)
def law_init(t, y, u, p, s):
    """The states at engagement (see the module docstring): references from y, travel from the held inputs u."""
    n_in = int(p[_NIN])
    s[_TE] = t
    s[_A0] = y[_A] * DEG_PER_RAD
    s[_THR] = y[_TH] * DEG_PER_RAD
    s[_ZTH] = 0.0
    s[_PHR] = y[_PHI] * DEG_PER_RAD
    s[_RLP] = 0.0
    s[_SREF] = _speed(y, p[0])
    s[_ZV] = 0.0
    s[_QCM] = 0.0
    for c in range(_NCH):
        s[_D0 + c] = 0.0
        s[_LO + c] = -np.inf
        s[_HI + c] = np.inf
    travel = _LAYOUT + 2 * n_in + _NCH
    for i in range(n_in):
        c, g = int(p[_LAYOUT + i]), p[_LAYOUT + n_in + i]
        s[_U0 + i] = u[i]
        a = (p[travel + i] - u[i]) / g
        b = (p[travel + n_in + i] - u[i]) / g
        s[_LO + c] = max(s[_LO + c], min(a, b))
        s[_HI + c] = min(s[_HI + c], max(a, b))


@numba.njit(**_JIT)
def _gains_at(p, mach, h, k):
    """The gains at (Mach, ft), bilinear in the grid, clamped at its edges."""
    n_in = int(p[_NIN])
    nm, nh = int(p[12]), int(p[13])
    base = _LAYOUT + 4 * n_in + _NCH
    gm, gh = p[base:base + nm], p[base + nm:base + nm + nh]
    table = p[base + nm + nh:]
    i = 0
    while i < nm - 2 and mach > gm[i + 1]:
        i += 1
    j = 0
    while j < nh - 2 and h > gh[j + 1]:
        j += 1
    fm = 0.0 if nm == 1 else min(1.0, max(0.0, (mach - gm[i]) / (gm[i + 1] - gm[i])))
    fh = 0.0 if nh == 1 else min(1.0, max(0.0, (h - gh[j]) / (gh[j + 1] - gh[j])))
    i1, j1 = min(i + 1, nm - 1), min(j + 1, nh - 1)
    ng = k.size
    for g in range(ng):
        k[g] = ((1 - fm) * (1 - fh) * table[(i * nh + j) * ng + g] + fm * (1 - fh) * table[(i1 * nh + j) * ng + g]
                + (1 - fm) * fh * table[(i * nh + j1) * ng + g] + fm * fh * table[(i1 * nh + j1) * ng + g])


@numba.njit(**_JIT)
def _rate_dps(p, c):
    """Channel c's rate limit, deg/s of its deflection."""
    return p[_LAYOUT + 2 * int(p[_NIN]) + c]


@numba.njit(**_JIT)
def _limit(c, want, p, s):
    """The channel's deflection after its rate and travel limits, and +1/-1/0: limited high/low/not."""
    rate = _rate_dps(p, c) * p[_DT]
    prev = s[_D0 + c]
    d = min(max(want, prev - rate), prev + rate)
    d = min(max(d, s[_LO + c]), s[_HI + c])
    side = 1.0 if want > d + 1e-12 else (-1.0 if want < d - 1e-12 else 0.0)
    return d, side


@numba.njit(**_JIT)
def law_step(t, y, p, s, cmd):
    """The commands (the driven inputs, their units) at time t from the signals y (see the module docstring)."""
    dt = p[_DT]
    k = np.empty(len(GAINS))
    _gains_at(p, y[_M], y[_H], k)
    te = t - s[_TE]
    # the command model (module docstring); updated before it is read, so that at a trim, where nothing slews it,
    # it is no state of the linearized loop (as d_<channel>_deg) and theta_ref_deg stays a held reference
    q_accel_dps2 = p[_SHARE] * _rate_dps(p, _PITCH) / abs(k[1])
    to_go_dps = _command(p[4], p[5], p[6], p[7], te) - s[_QCM]
    s[_QCM] += min(max(to_go_dps, -q_accel_dps2 * dt), q_accel_dps2 * dt)
    q_cmd = s[_QCM]
    p_cmd = _command(p[8], p[9], p[10], p[11], te)
    alpha, q, theta = y[_A] * DEG_PER_RAD, y[_Q] * DEG_PER_RAD, y[_TH] * DEG_PER_RAD
    beta, pr, r, phi = y[_B] * DEG_PER_RAD, y[_P] * DEG_PER_RAD, y[_R] * DEG_PER_RAD, y[_PHI] * DEG_PER_RAD
    vt = max(y[_VT], 1.0)
    # pitch: rate command, attitude hold
    e_th = theta - s[_THR]
    want = -(k[0] * (alpha - s[_A0]) + k[1] * (q - q_cmd) + k[2] * e_th + k[3] * s[_ZTH])
    d_pitch, side = _limit(0, want, p, s)
    if not (side != 0.0 and side * (-k[3] * e_th) > 0.0):
        s[_ZTH] = min(max(s[_ZTH] + e_th * dt, -p[2]), p[2])
    if not (side != 0.0 and side * (k[2] * q_cmd) > 0.0):    # the reference waits for a limited stabilizer
        s[_THR] += q_cmd * dt
    # roll and yaw: roll-rate command, bank hold; washed-out, turn-coordinated yaw damping
    r_c = G_FPS2 / vt * math.sin(y[_PHI]) * math.cos(y[_TH]) * DEG_PER_RAD
    r_w = r - r_c - s[_RLP]
    e_phi = phi - s[_PHR]
    d_roll, _ = _limit(1, -(k[4] * beta + k[5] * (pr - p_cmd) + k[6] * r_w + k[7] * e_phi), p, s)
    d_yaw, _ = _limit(2, -(k[8] * beta + k[9] * (pr - p_cmd) + k[10] * r_w + k[11] * e_phi), p, s)
    a = math.exp(-dt / p[1])
    s[_RLP] = a * s[_RLP] + (1.0 - a) * (r - r_c)
    s[_PHR] += p_cmd * dt
    # speed: autothrottle
    sp = _speed(y, p[0])
    e_v = (sp - s[_SREF]) * vt / max(sp, 1e-6)
    d_speed, side = _limit(3, -(k[12] * e_v + k[13] * s[_ZV]), p, s)
    if not (side != 0.0 and side * (-k[13] * e_v) > 0.0):
        s[_ZV] = min(max(s[_ZV] + e_v * dt, -p[3]), p[3])
    s[_D0] = d_pitch
    s[_D0 + 1] = d_roll
    s[_D0 + 2] = d_yaw
    s[_D0 + 3] = d_speed
    n_in = int(p[_NIN])
    for i in range(n_in):
        cmd[i] = s[_U0 + i] + p[_LAYOUT + n_in + i] * s[_D0 + int(p[_LAYOUT + i])]


def _command_params(kind, amplitude_dps, start_s, width_s, what) -> list:
    if kind not in COMMAND_KINDS:
        raise ValueError(f"{what} must be one of {list(COMMAND_KINDS)}, got {kind!r}")
    values = [float(v) for v in (amplitude_dps, start_s, width_s)]
    if not all(math.isfinite(v) for v in values) or values[2] <= 0:
        raise ValueError(f"{what}: amplitude, start and width must be finite and the width positive, got {values}")
    return [COMMAND_KINDS[kind], *values]


#: The outer holds' gains (attitude and its integral, bank, the autothrottle's speed and its integral): ``holds=False``
#: opens them (the stability augmentation alone: alpha, pitch-rate, sideslip, roll- and yaw-rate feedback).
HOLD_GAINS = ("k_theta", "k_ztheta", "k_lat_phi", "k_dir_phi", "k_vt", "k_zv")


def gains_at_weight(schedule: dict, weight_lbf: float | None) -> np.ndarray:
    """The schedule's (Mach, altitude, gain) table at a gross weight (lbf): linear in the weight between the
    schedule's weights, clamped at its lightest and heaviest; None: the lightest."""
    ws = np.array(schedule["grid"]["weight_lbf"], dtype=float)
    table = np.array(schedule["table"], dtype=float)
    if weight_lbf is None:
        return table[0]
    w = float(weight_lbf)
    if not math.isfinite(w) or w <= 0:
        raise ValueError(f"weight_lbf must be a positive number of lbf, got {weight_lbf!r}")
    if len(ws) == 1:
        return table[0]
    x = float(np.interp(w, ws, np.arange(len(ws))))      # fractional index, clamped
    m = min(int(x), len(ws) - 2)
    return (1.0 - (x - m)) * table[m] + (x - m) * table[m + 1]


def parameters(setup: LawSetup, schedule: dict, speed_hold="mach", pitch=("none", 0.0, 1.0, 1.0),
               roll=("none", 0.0, 1.0, 1.0), holds: bool = True, weight_lbf: float | None = None,
               pitch_command_share: float = PITCH_COMMAND_SHARE) -> np.ndarray:
    """The compiled law's parameter array: head (:data:`_HEAD`), the step dt (s) and the number of driven inputs,
    each input's channel and gearing, the channel rates (deg/s), the driven inputs' travel (min then max, their
    units), the grid (Mach, ft) and the gain table at the weight (:func:`gains_at_weight`; Mach, altitude, gain;
    C order)."""
    if speed_hold not in SPEED_HOLDS:
        raise ValueError(f"speed_hold must be one of {list(SPEED_HOLDS)}, got {speed_hold!r}")
    try:        # text or a boolean was float()'s bare error, naming neither parameter nor value
        share = math.nan if isinstance(pitch_command_share, bool) else float(pitch_command_share)
    except (TypeError, ValueError):
        share = math.nan
    if not share > 0.0:
        raise ValueError(f"pitch_command_share must be a positive share of the stabilizer's rate (inf: no command "
                         f"model), got {pitch_command_share!r}")
    names, chan, gain, rates = _channel_layout(setup, schedule)
    idx = setup.index(names)
    machs, hs = schedule["grid"]["mach"], schedule["grid"]["h_ft"]
    head = [SPEED_HOLDS[speed_hold], float(schedule["yaw_washout_s"]),
            float(schedule["integrator_limits"]["z_theta_degs"]), float(schedule["integrator_limits"]["z_speed_fts"])]
    head += _command_params(*pitch, "pitch_command") + _command_params(*roll, "roll_command")
    head += [len(machs), len(hs), share, float(setup.dt_s), len(names)]
    table = gains_at_weight(schedule, weight_lbf)
    if not holds:
        table[..., [GAINS.index(g) for g in HOLD_GAINS]] = 0.0
    return np.concatenate([head, chan, gain, rates, setup.input_min[idx], setup.input_max[idx], machs, hs,
                           table.reshape(-1)])


def baseline_fcs(setup: LawSetup, schedule: str = "refh_baseline_schedule", speed_hold: str = "mach",
                 holds: bool = True, pitch_command: str = "none", pitch_amplitude_dps: float = 0.0,
                 pitch_start_s: float = 1.0, pitch_width_s: float = 1.0, roll_command: str = "none",
                 roll_amplitude_dps: float = 0.0, roll_start_s: float = 1.0, roll_width_s: float = 1.0,
                 weight_lbf: float | None = None, pitch_command_share: float = PITCH_COMMAND_SHARE) -> CompiledLaw:
    """The baseline FCS for a vehicle's setup: the gain schedule (a name in config/fcs or a path), the aircraft's
    gross weight ``weight_lbf`` (the gains linear in it between the schedule's weights, clamped; None: the
    schedule's lightest, M01), the autothrottle's hold (``mach`` or ``keas``), ``holds`` (False: the attitude,
    bank and speed holds opened, the rate, alpha and sideslip feedback alone), the pilot's pitch- and
    roll-rate commands (``none``, ``step``, ``doublet``, ``pulse``; amplitude deg/s, start s after engagement,
    width s), and the pitch command model's share of the stabilizer's rate ``pitch_command_share`` (> 0; inf: no
    command model; module docstring).  Flat parameters, so a campaign spec, the command line (``--param``) and the
    controller node (``law_params.*``) set them alike."""
    if not isinstance(holds, bool):
        raise ValueError(f"holds must be true or false, got {holds!r}")
    sched = load_schedule(schedule)
    names = _channel_layout(setup, sched)[0]
    return CompiledLaw("hsct_sim.control.baseline_fcs:baseline_fcs", SIGNALS, names,
                       STATES + tuple(f"u0_{n}" for n in names), law_init, law_step,
                       parameters(setup, sched, speed_hold,
                                  (pitch_command, pitch_amplitude_dps, pitch_start_s, pitch_width_s),
                                  (roll_command, roll_amplitude_dps, roll_start_s, roll_width_s), holds,
                                  weight_lbf, pitch_command_share))
