"""The baseline FCS on the approach (config/scenarios/approach.yaml: landing configuration, MFC, Mach 0.26 at
1,500 ft on a 3 deg glide path): the scenario is a trim, and the augmented aircraft's step and doublet responses on
the nonlinear model meet MIL-F-8785C Category C's Level 1 (config/qualities/mil_f_8785c_class_iii.yaml) as the
linear closed loop says they do."""
from __future__ import annotations

import math

import numpy as np
import pytest
from _law_paths import PythonPath

from hsct_sim.analysis.qualities import assess_operating_point, load_requirements
from hsct_sim.control.baseline_fcs import GAINS, PITCH_COMMAND_SHARE, baseline_fcs, gains_at_weight, load_schedule
from hsct_sim.core import state as S
from hsct_sim.sim.scenario import load_scenario, run_scenario

REQ = load_requirements()
CAP_C1 = REQ["short_period_cap"]["C"][1]                 # Level 1 CAP band, 1/(g s^2)
ZETA_C1 = REQ["short_period_damping"]["C"][1][0]         # Level 1 least short-period damping
TAU_R_C1 = REQ["roll_mode"]["C"][1]                      # Level 1 longest roll-mode time constant, s
ZETA_C1_DECAY = math.exp(-2.0 * math.pi * ZETA_C1 / math.sqrt(1.0 - ZETA_C1 ** 2))  # of the peak, a period later


@pytest.fixture(scope="module")
def approach():
    return load_scenario("approach")


def _fly(sc, **params):
    h = run_scenario(sc, controller=PythonPath(baseline_fcs(sc.law_setup(), weight_lbf=sc.model.mass.weight_lbf,
                                                          **params)))
    return h, (lambda name: h.states[:, 0, h.state_names.index(name)])


class _Recorded(PythonPath):
    """The law's Python path with its states recorded after each step (one aircraft)."""

    def __init__(self, law):
        super().__init__(law)
        self.states = []

    def __call__(self, t, y, state):
        cmd = super().__call__(t, y, state)
        self.states.append({k: float(v[0]) for k, v in state.items()})
        return cmd


def _short_period_s(sc) -> float:
    """One period of the short period (s) with the law's stability augmentation (the linear closed loop)."""
    setup = sc.law_setup()
    sas = assess_operating_point(sc.model, sc.x0, sc.u0, ("C",), law=baseline_fcs(
        setup, weight_lbf=sc.model.mass.weight_lbf, holds=False), setup=setup)["C"]
    return 2.0 * math.pi / sas.value("short_period_frequency")


def test_the_approach_is_a_trimmed_glide_in_the_landing_configuration(approach):
    """Gear down, 3 deg down the glide path at the public facts' approach lift coefficient (0.55 at 384,862 lb),
    every rate derivative zero; the law engaged with no command keeps the attitude and airspeed (to what 300 ft of
    descent into denser, warmer air moves them) and so, within 0.2 deg, the glide path (it holds attitude and
    Mach, not the flight path: -2.89 deg after 20 s)."""
    sc = approach
    assert sc.u0[sc.model.input_names.index("DGEAR")] == sc.model.input_max[sc.model.input_names.index("DGEAR")]
    ev = sc.model.evaluate(sc.x0[None], sc.u0[None])
    assert np.max(np.abs(ev.xdot[0][S.RATES])) < 1e-10
    assert math.degrees(ev.outputs["gamma_v_rad"][0]) == pytest.approx(-3.0, abs=1e-9)
    assert ev.outputs["CL"][0] == pytest.approx(0.55, abs=0.01)
    assert sc.model.mass.weight_lbf == 384862.0
    h, x = _fly(sc)
    assert np.ptp(np.degrees(x("theta"))) < 0.02
    assert np.ptp(h.outputs["vt_fps"][:, 0]) < 0.5
    assert np.degrees(h.outputs["gamma_v_rad"][-1, 0]) == pytest.approx(-3.0, abs=0.2)   # attitude, Mach held


def test_the_pitch_step_gives_the_linear_closed_loops_level_1_cap(approach):
    """The stability augmentation alone (holds open), a 1 deg/s pitch-rate command step: CAP by its definition,
    initial pitch acceleration over the short-term normal load factor (one short-period period after the step: the
    short period has settled, the 40 s phugoid not yet moved), is in Category C's Level 1 band and within 20 % of
    the linear closed loop's CAP; the linear closed loop is Level 1 in Category C for all five mode
    criteria, where the bare airframe's CAP is Level 2.  The step is flown without the command model
    (``pitch_command_share=inf``): CAP is the answer to a step, which the model would slew (CAP so measured then
    0.63 against 0.80), and the linear closed loop's CAP, from the actuator's input, has no command model either."""
    sc = approach
    setup = sc.law_setup()
    law = baseline_fcs(setup, weight_lbf=sc.model.mass.weight_lbf, holds=False)
    lin = assess_operating_point(sc.model, sc.x0, sc.u0, ("C",), law=law, setup=setup)["C"]
    assert [lin.level(c) for c in ("short_period_cap", "short_period_damping", "dutch_roll", "roll_mode",
                                   "spiral")] == [1] * 5
    assert assess_operating_point(sc.model, sc.x0, sc.u0, ("C",))["C"].level("short_period_cap") == 2
    h, x = _fly(sc, holds=False, pitch_command="step", pitch_amplitude_dps=1.0, pitch_start_s=1.0,
                pitch_command_share=math.inf)
    t = h.time_s
    q = x("q")
    q_dot0 = np.max(np.diff(q) / np.diff(t))                        # rad/s^2, the first half second's peak
    dnz = h.outputs["nz_g"][:, 0] - h.outputs["nz_g"][0, 0]
    cap = q_dot0 / dnz[np.searchsorted(t, 1.0 + 2.0 * math.pi / lin.value("short_period_frequency"))]
    assert CAP_C1[0] <= cap <= CAP_C1[1]
    assert cap == pytest.approx(lin.value("cap"), rel=0.2)


def test_the_pitch_doublet_settles_as_level_1_damping_requires_and_the_holds_hold(approach):
    """The scenario's own law and doublet (2 deg/s, 1 s each way): the pitch-rate oscillation left one
    short-period period after the doublet is below exp(-2 pi zeta / sqrt(1 - zeta^2)) of its peak with zeta
    Category C's Level 1 floor; the attitude hold holds the attitude the doublet leaves (1.2 deg up: the command
    model slews the doublet's 4 deg/s reversal at 3.7 deg/s^2, longer than the doublet's second half, so the shaped
    doublet is lopsided), the autothrottle the airspeed, and so the flight path moves with the attitude.
    Measured before the attitude reference waited for a limited stabilizer: this doublet ran the stabilizer into
    its rate limit 70 % of the time and its travel, a limit cycle of 3.6 deg/s still going at 20 s; with the
    waiting reference and before the command model, 10 % and the attitude left 0.85 deg up."""
    sc = approach
    h = run_scenario(sc)
    t = h.time_s
    q = np.degrees(h.states[:, 0, h.state_names.index("q")])
    theta = np.degrees(h.states[:, 0, h.state_names.index("theta")])
    after = t >= 3.0 + _short_period_s(sc)
    assert np.max(np.abs(q[after])) < ZETA_C1_DECAY * np.max(np.abs(q))
    assert np.max(np.abs(q)) > 1.6                                   # the doublet was flown
    assert np.ptp(theta[t >= 15.0]) < 0.05                          # held where the shaped doublet left it
    assert 0.5 < theta[-1] - theta[0] < 1.5
    assert abs(h.outputs["vt_fps"][-1, 0] - h.outputs["vt_fps"][0, 0]) < 1.5
    d_gamma = np.degrees(h.outputs["gamma_v_rad"][-1, 0] - h.outputs["gamma_v_rad"][0, 0])
    assert d_gamma == pytest.approx(theta[-1] - theta[0], abs=0.2)     # speed held: alpha back at its trim


def test_a_3_dps_pitch_doublet_settles_without_a_limit_cycle(approach):
    """The scenario's doublet at 3 deg/s (1 s each way).  Measured before the command model: the stabilizer
    rate-limited (moving at its 20 deg/s) 59 % of the steps, also at its travel, the attitude hold in a limit
    cycle of 0.80 deg/s amplitude at 15-20 s, and one short-period period after the doublet 88 % of the peak pitch
    rate left.  With it the pilot's command reaches the loop slewed so its k_q path takes at most half the
    stabilizer's rate: 0.6 % of the steps rate-limited (none once the doublet has settled), the oscillation a
    period after the doublet within Category C's Level 1 damping (1.7 % of the peak against 9.6 %), none at 15-20 s
    (0.005 deg/s), and the attitude held at the law's reference, where the lopsided shaped doublet leaves it."""
    sc = approach
    setup = sc.law_setup()
    law = _Recorded(baseline_fcs(setup, weight_lbf=sc.model.mass.weight_lbf, pitch_command="doublet",
                                 pitch_amplitude_dps=3.0, pitch_start_s=1.0, pitch_width_s=1.0))
    h = run_scenario(sc, controller=law)
    t, dt = h.time_s, sc.dt_s
    q = np.degrees(h.states[:, 0, h.state_names.index("q")])
    theta = np.degrees(h.states[:, 0, h.state_names.index("theta")])
    rate_dps = load_schedule()["rate_limits_dps"]["DSTAB"]
    rate_limited = np.abs(np.diff(h["DSTAB"][:, 0])) >= rate_dps * dt * (1.0 - 1e-9)
    after = t >= 3.0 + _short_period_s(sc)
    assert np.mean(rate_limited) < 0.02
    assert not np.any(rate_limited[after[1:]])
    assert np.max(np.abs(q[after])) < ZETA_C1_DECAY * np.max(np.abs(q))
    assert 0.5 * np.ptp(q[t >= 15.0]) < 0.01                           # no limit cycle
    # the command model: the pilot's 3 deg/s reached, never faster than half the stabilizer's rate through k_q
    q_cmd = np.array([s["q_cmd_dps"] for s in law.states])
    k_q = gains_at_weight(load_schedule(), sc.model.mass.weight_lbf)[0, 0, GAINS.index("k_q")]   # the grid's corner
    assert np.max(q_cmd) == pytest.approx(3.0) and np.max(q) > 2.4
    assert np.max(np.abs(np.diff(q_cmd))) * abs(k_q) / dt <= PITCH_COMMAND_SHARE * rate_dps * (1.0 + 1e-12)
    assert np.ptp(theta[t >= 15.0]) < 0.05
    assert theta[-1] == pytest.approx(law.states[-1]["theta_ref_deg"], abs=0.05)


def test_the_roll_step_meets_the_level_1_roll_mode_and_the_bank_is_held_coordinated(approach):
    """A 3 deg/s roll-rate command for 5 s (holds in): the roll rate reaches 63 % of the command within Category
    C's Level 1 roll-mode time constant, the bank then holds at 15 deg, the sideslip stays within 1/8 of the
    bank (1.9 deg; 1.6 measured: slow and at 11.5 deg alpha, the roll about the body axis makes sideslip) and the
    Dutch roll it excites dies out to the turn's steady sideslip."""
    h, x = _fly(approach, roll_command="pulse", roll_amplitude_dps=3.0, roll_start_s=1.0, roll_width_s=5.0)
    t = h.time_s
    p, phi = np.degrees(x("p")), np.degrees(x("phi"))
    beta = np.degrees(h.outputs["beta_rad"][:, 0])
    t63 = t[np.argmax(p >= 0.632 * 3.0)] - 1.0
    assert 0.0 < t63 <= TAU_R_C1
    assert phi[t >= 12.0] == pytest.approx(15.0, abs=0.75)
    assert np.max(np.abs(beta)) < 15.0 / 8.0
    assert np.max(np.abs(beta[t >= 15.0])) < 0.25 * np.max(np.abs(beta))


def test_the_approach_flies_the_gains_interpolated_to_its_weight(approach):
    """MFC's 384,862 lb lies between the schedule's masses: the scenario's law has the interpolated table."""
    sched = load_schedule()
    law = approach.controller()
    table = gains_at_weight(sched, approach.model.mass.weight_lbf)
    assert np.array_equal(law.params[-table.size:], table.reshape(-1))
    w0, w1 = sched["grid"]["weight_lbf"]
    assert w0 < approach.model.mass.weight_lbf < w1
