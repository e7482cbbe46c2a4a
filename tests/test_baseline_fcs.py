"""The baseline FCS (hsct_sim/control/baseline_fcs.py) and its design (hsct_sim/analysis/fcs_design.py): the LQR
gains solve their Riccati equations, the design command rebuilds the shipped schedule bit for bit, the closed loop
is stable with the goal margins and Level 1 where the design says, the integrators do not wind up at a saturated
surface, and the law holds and follows commands on the nonlinear model."""
from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from _law_paths import PythonPath

from hsct_sim.analysis import fcs_design as D
from hsct_sim.analysis.closed_loop_linear import linearize_closed_loop
from hsct_sim.analysis.linearize import LinearModel
from hsct_sim.campaign.database import database as sweep_database
from hsct_sim.campaign.runner import execute_batch
from hsct_sim.campaign.spec import parse_campaign
from hsct_sim.campaign.sweep import point_model
from hsct_sim.control.baseline_fcs import (
    GAINS,
    PITCH_COMMAND_SHARE,
    STATES,
    baseline_fcs,
    gains_at_weight,
    load_schedule,
)
from hsct_sim.control.interface import LawSetup
from hsct_sim.core.config_io import config_dir
from hsct_sim.sim.scenario import load_scenario, run_scenario

REPO = Path(__file__).resolve().parents[1]
SPEC = D.load_design_spec("refh_baseline")
SCHEDULE = load_schedule("refh_baseline_schedule")


DESIGN_SWEEP = config_dir() / "fcs" / "refh_design_sweep.yaml"
M01_LBF, MCR_LBF = 279080.0, 501324.0


def _sweep(grid: dict) -> dict:
    """The shipped design sweep over ``grid`` (its batch and database functions, in this process), as its
    database.json holds it."""
    raw = yaml.safe_load(DESIGN_SWEEP.read_text())
    raw["grid"] = grid
    spec = parse_campaign(raw, str(DESIGN_SWEEP), str(DESIGN_SWEEP.parent))
    rows, extra = execute_batch(spec.raw, spec.source, spec.base_dir, range(spec.size))
    return json.loads(json.dumps(sweep_database(spec, rows, extra)))


@pytest.fixture(scope="module")
def database():
    """The shipped design sweep at Mach 2.4, 45,000 and 60,000 ft, both masses (MCR does not trim at 60,000 ft)."""
    db = _sweep({"weight_lbf": [M01_LBF, MCR_LBF], "mach": [2.4], "h_ft": [45000.0, 60000.0]})
    assert [(p["point"]["weight_lbf"], p["point"]["h_ft"]) for p in db["points"]] == [
        (M01_LBF, 45000.0), (M01_LBF, 60000.0), (MCR_LBF, 45000.0)], db["failed"]
    return db


def test_design_rebuilds_the_shipped_schedule_bit_for_bit(database):
    """The design's gains at the sweep's points are the shipped table's rows, to the last bit."""
    rebuilt = D.design_schedule(database, SPEC)
    for p in database["points"]:
        assert D.point_gains(rebuilt, p).tobytes() == D.point_gains(SCHEDULE, p).tobytes(), p["point"]


def test_design_command_writes_its_schedule_whole_or_says_why(database, tmp_path, capsys):
    """The command's schedule is the library's, byte for byte; an output that cannot be written (a full disk) is
    one line, exit 2, and no part of a schedule is left (it is written under a temporary name, then renamed)."""
    from hsct_sim.app.cli import main
    from hsct_sim.campaign.database import write_json
    db = write_json(database, tmp_path / "database.json")
    out = tmp_path / "schedule.yaml"
    assert main(["design", str(db), "--out", str(out)]) == 0
    # MCR does not trim at 60,000 ft: that one grid point takes its nearest trimmed point's gains, and says so
    assert capsys.readouterr().out.strip() == (
        f"wrote the gain schedule {out} (3 points designed; 1 grid point(s) that did not trim take the gains of "
        "their nearest trimmed point)")
    D.write_schedule(D.design_schedule(database, SPEC), tmp_path / "library.yaml")
    assert out.read_bytes() == (tmp_path / "library.yaml").read_bytes()
    capsys.readouterr()
    assert main(["design", str(db), "--out", "/dev/full"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("hsct-sim design: error: not written: /dev/full: ") and "\n" not in err, err


def test_lqr_gains_solve_the_riccati_equation(database):
    """A'S + SA - S B R^-1 B'S + Q = 0 with K = R^-1 B'S, S > 0, and A - BK has the design's eigenvalues."""
    lm = LinearModel.from_dict(database["points"][1]["model"])
    k_all, eig = D.design_point(lm, SPEC)
    k_rows = {"pitch": k_all[0:4][None], "lateral": k_all[4:12].reshape(2, 4), "speed": k_all[12:14][None]}
    for loop, (a, b, q, r) in D.design_models(lm, SPEC).items():
        k = k_rows[loop]
        _, s, _ = D._lqr(a, b, q, r)
        residual = a.T @ s + s @ a - s @ b @ np.linalg.solve(r, b.T) @ s + q
        assert np.max(np.abs(residual)) < 1e-9 * np.max(np.abs(q)), loop
        np.testing.assert_allclose(k, np.linalg.solve(r, b.T @ s), rtol=1e-10, atol=1e-12)
        assert np.all(np.linalg.eigvalsh((s + s.T) / 2) > 0), loop
        np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(a - b @ k)), np.sort_complex(np.array(eig[loop])),
                                   rtol=1e-8)
        assert max(z.real for z in eig[loop]) < 0


def test_closed_loop_is_stable_with_the_goal_margins_and_level_1(database):
    """Full law on the full model (engines, washout, turn coordination): stable, >= 6 dB and 45 deg at every
    channel's actuators; with the augmentation the Category B mode criteria are Level 1 where the bare airframe's
    CAP is Level 2 (Mach 2.4, 60,000 ft)."""
    for p in database["points"]:
        lm = LinearModel.from_dict(p["model"])
        r = D.assess_point(lm, D.point_gains(SCHEDULE, p), SCHEDULE, ("B",))
        assert r["max_real_part"] < 1e-6
        for channel, (gm, pm) in r["margins"].items():
            assert gm >= 6.0 and pm >= 45.0, (p["point"], channel, gm, pm)
        assert [r["augmented"]["B"].level(c) for c in D.MAP_CRITERIA] == [1] * 5, p["point"]
        if p["point"]["h_ft"] == 60000.0:
            break
    assert r["bare"]["B"].level("short_period_cap") == 2
    assert r["augmented"]["B"].value("dutch_roll_damping_ratio") > 3 * r["bare"]["B"].value("dutch_roll_damping_ratio")


def test_category_a_and_c_level_1_at_the_60000_ft_cruise_by_the_designs_damping_rule(database):
    """Measured last session: Category A short-period damping 1.36 (Level 2, bound 1.30) at Mach 2.4, 60,000 ft,
    the LQR's tight attitude hold overdamping the short period.  Without the design's damping rule that failure
    comes back; with it the augmented short period's damping is at most the spec's bound on the design model and
    on the full closed loop alike, the hold is loosened only where the spec's weights exceed the bound (M01 at
    45,000 ft keeps them), and Categories A and C are Level 1 for all five criteria at the cruise points."""
    zmax = float(SPEC["short_period_damping_max"])
    assert zmax < 1.30
    unruled = {**SPEC, "short_period_damping_max": float("inf")}
    for p in database["points"]:
        lm = LinearModel.from_dict(p["model"])
        m, h = p["point"]["mach"], p["point"]["h_ft"]
        k = D.point_gains(SCHEDULE, p)
        a, b, q, _ = D.design_models(lm, SPEC)["pitch"]
        assert D.augmented_short_period_damping(a, b, k[:4]) <= zmax
        loosened = q[2, 2] ** -0.5 / SPEC["weights"]["pitch"]["excursion"]["theta_deg"]
        k_spec = D.design_point(lm, unruled)[0]
        assert (loosened > 1.0) == (D.augmented_short_period_damping(a, b, k_spec[:4]) > zmax), (m, h, loosened)
        r = D.assess_point(lm, k, SCHEDULE, ("A", "C"))
        for c in ("A", "C"):
            assert [r["augmented"][c].level(x) for x in D.MAP_CRITERIA] == [1] * 5, (m, h, c)
            assert r["augmented"][c].value("short_period_damping_ratio") <= zmax + 0.01
        if h == 60000.0:
            bare_rule = D.assess_point(lm, D.design_point(lm, unruled)[0], SCHEDULE, ("A",))["augmented"]["A"]
            assert bare_rule.value("short_period_damping_ratio") > 1.30
            assert bare_rule.level("short_period_damping") == 2


def test_a_mid_mass_flies_the_gains_interpolated_between_the_designed_masses_and_is_level_1(database):
    """The schedule has a weight axis (M01 and MCR, designed each from its own trims).  The law's table at a weight
    is the masses' tables linear in it: bit for bit at a designed weight (and clamped beyond them, and M01's when no
    weight is given), the average at the mid weight, 3:1 at a quarter.  Every designed point of both masses is
    Level 1 in Categories A, B and C; a point trimmed at the mid weight (390,202 lb, designed at neither mass) with
    the interpolated gains is Level 1 too, stable, with the goal margins."""
    setup = load_scenario("supersonic_cruise").law_setup()
    t0, t1 = np.array(SCHEDULE["table"], dtype=float)
    n = t0.size
    table = lambda w: baseline_fcs(setup, weight_lbf=w).params[-n:]     # noqa: E731
    mid, quarter = 0.5 * (M01_LBF + MCR_LBF), M01_LBF + 0.25 * (MCR_LBF - M01_LBF)
    for w, t in ((M01_LBF, t0), (None, t0), (100000.0, t0), (MCR_LBF, t1), (700000.0, t1)):
        assert table(w).tobytes() == t.reshape(-1).tobytes(), w
    np.testing.assert_allclose(table(mid), (0.5 * (t0 + t1)).reshape(-1), rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(table(quarter), (0.75 * t0 + 0.25 * t1).reshape(-1), rtol=1e-13, atol=1e-13)
    assert np.max(np.abs(t1 - t0)) > 0.1 * np.max(np.abs(t0))          # the masses' gains differ
    with pytest.raises(ValueError, match="weight_lbf"):
        baseline_fcs(setup, weight_lbf=float("nan"))
    for p in database["points"]:
        r = D.assess_point(LinearModel.from_dict(p["model"]), D.point_gains(SCHEDULE, p), SCHEDULE)
        for c in ("A", "B", "C"):
            assert [r["augmented"][c].level(x) for x in D.MAP_CRITERIA] == [1] * 5, (p["point"], c)
    p = _sweep({"weight_lbf": [mid], "mach": [2.4], "h_ft": [45000.0]})["points"][0]
    i, j = SCHEDULE["grid"]["mach"].index(2.4), SCHEDULE["grid"]["h_ft"].index(45000.0)
    r = D.assess_point(LinearModel.from_dict(p["model"]), gains_at_weight(SCHEDULE, mid)[i, j], SCHEDULE)
    for c in ("A", "B", "C"):
        assert [r["augmented"][c].level(x) for x in D.MAP_CRITERIA] == [1] * 5, c
    assert r["max_real_part"] < 1e-6
    assert all(g >= 6.0 and ph >= 45.0 for g, ph in r["margins"].values()), r["margins"]


def test_design_closed_loop_is_the_closed_loop_linearization_of_the_compiled_law(database):
    """The assessment's closed loop (database model + the law's linear form) has the eigenvalues of the nonlinear
    model linearized with the compiled law in the loop (analysis.closed_loop_linear, continuous equivalent at the
    law's 40 Hz step): the law's arithmetic and its linear form are one law."""
    spec = parse_campaign(yaml.safe_load(DESIGN_SWEEP.read_text()), str(DESIGN_SWEEP), str(DESIGN_SWEEP.parent))
    p = database["points"][1]
    model = point_model(spec, p["point"])
    setup = LawSetup.of(model, 1.0 / 40.0)
    cl = linearize_closed_loop(model, p["x_trim"], p["u_trim"], baseline_fcs(setup, weight_lbf=M01_LBF), setup,
                               preferred=True, degrees=True)
    theirs = np.linalg.eigvals(cl.continuous.A)
    k = D.point_gains(SCHEDULE, p)
    mine = np.linalg.eigvals(D.closed_loop(LinearModel.from_dict(p["model"]), k, SCHEDULE["yaw_washout_s"],
                                           SCHEDULE["channels"]).A)
    moving = [lam for lam in mine if abs(lam) > 1e-3]
    assert len(moving) >= 18
    for lam in moving:
        assert np.min(np.abs(theirs - lam)) < 2e-3 * abs(lam), lam


def test_anti_windup_keeps_the_attitude_integral_bounded_at_a_saturated_stabilizer():
    """A 10 deg attitude error held 5 s with the stabilizer at its travel limit: the integral does not move; a
    0.1 deg error with room to move integrates it, but for the first steps, while the stabilizer's rate limit holds
    the deflection back (anti-windup counts a rate-limited channel as limited)."""
    scenario = load_scenario("yaw_doublet")
    setup = scenario.law_setup()
    law = baseline_fcs(setup)
    ib = setup.input_names.index("DSTAB")
    y = {"alpha_rad": 0.03, "q_rps": 0.0, "theta_rad": 0.03, "beta_rad": 0.0, "p_rps": 0.0, "r_rps": 0.0,
         "phi_rad": 0.0, "vt_fps": 1000.0, "mach": 1.0, "qbar_psf": 600.0, "altitude_ft": 20000.0}
    y = {k: np.array([v, v]) for k, v in y.items()}
    u = {n: np.array([0.0, 0.0]) for n in law.inputs}
    u["DSTAB"] = np.array([setup.input_max[ib], 0.0])     # aircraft 0 at the travel limit the error pushes toward
    u["DELEV"] = np.array([2 * setup.input_max[ib], 0.0])
    st = law.reset(0.0, y, u)
    y["theta_rad"] = y["theta_rad"] + np.radians([10.0, 0.1])
    dt = setup.dt_s
    d_pitch = []
    for k in range(int(round(5.0 / dt))):
        cmd = law(k * dt, y, st)
        d_pitch.append(float(st["d_pitch_deg"][1]))
    assert st["z_theta_degs"][0] == 0.0
    assert cmd[0, law.inputs.index("DSTAB")] == setup.input_max[ib]
    rate_steps = sum(abs(b - a) == pytest.approx(SCHEDULE["rate_limits_dps"]["DSTAB"] * dt, rel=1e-12)
                     for a, b in zip([0.0] + d_pitch[:-1], d_pitch))
    assert rate_steps <= 10 and st["d_pitch_deg"][1] < st["hi_pitch_deg"][1]
    assert st["z_theta_degs"][1] == pytest.approx(0.1 * (round(5.0 / dt) - rate_steps) * dt, rel=1e-9)


def test_the_pitch_command_model_slews_the_pilots_step_at_its_share_of_the_stabilizers_rate():
    """A 1 deg/s pitch-rate step at a grid point (Mach 1.2, 30,000 ft: M01's k_q exactly): the loop's q_cmd climbs
    by the same increment each step, the one at which k_q q_cmd moves the stabilizer at half its rate, until it
    lands on 1 deg/s; with the model opened (share inf) it is 1 deg/s from the first step, with no pilot command 0
    throughout; a share that is not positive is refused."""
    setup = load_scenario("yaw_doublet").law_setup()
    y = {"alpha_rad": 0.03, "q_rps": 0.0, "theta_rad": 0.03, "beta_rad": 0.0, "p_rps": 0.0, "r_rps": 0.0,
         "phi_rad": 0.0, "vt_fps": 1200.0, "mach": 1.2, "qbar_psf": 600.0, "altitude_ft": 30000.0}
    y = {k: np.array([v]) for k, v in y.items()}
    dt = setup.dt_s
    k_q = SCHEDULE["table"][0][SCHEDULE["grid"]["mach"].index(1.2)][SCHEDULE["grid"]["h_ft"].index(30000.0)][
        GAINS.index("k_q")]

    def q_cmd(**params):
        law = baseline_fcs(setup, **params)
        st = law.reset(0.0, y, {n: np.array([0.0]) for n in law.inputs})
        out = []
        for k in range(40):
            law(k * dt, y, st)
            out.append(float(st["q_cmd_dps"][0]))
        return np.array(out)

    step = {"pitch_command": "step", "pitch_amplitude_dps": 1.0, "pitch_start_s": 0.0}
    shaped = q_cmd(**step)
    slew = PITCH_COMMAND_SHARE * SCHEDULE["rate_limits_dps"]["DSTAB"] / abs(k_q) * dt     # deg/s a step
    n = int(1.0 // slew)
    np.testing.assert_allclose(np.diff(np.r_[0.0, shaped[:n]]), slew, rtol=1e-12)
    assert 0.0 < 1.0 - shaped[n - 1] <= slew and np.all(shaped[n:] == 1.0)
    assert np.all(q_cmd(**step, pitch_command_share=math.inf) == 1.0)
    assert np.all(q_cmd() == 0.0)
    for bad in (0.0, -0.5, math.nan):
        with pytest.raises(ValueError, match="pitch_command_share"):
            baseline_fcs(setup, pitch_command_share=bad)


def test_pitch_rate_command_then_attitude_hold_and_mach_hold_on_the_nonlinear_model():
    """A 1 deg/s pitch-rate pulse of 2 s at the report's check case raises the attitude 2 deg and holds it; the
    autothrottle holds Mach; no lateral motion appears."""
    sc = load_scenario("yaw_doublet")
    law = baseline_fcs(sc.law_setup(), pitch_command="pulse", pitch_amplitude_dps=1.0, pitch_start_s=1.0,
                       pitch_width_s=2.0)
    h = run_scenario(sc, controller=PythonPath(law))
    th = np.degrees(h.states[:, 0, h.state_names.index("theta")])
    t = h.time_s
    assert th[t >= 15.0] - th[0] == pytest.approx(2.0, abs=0.15)
    assert np.ptp(th[t >= 15.0]) < 0.05
    assert abs(h.outputs["mach"][-1, 0] - h.outputs["mach"][0, 0]) < 2e-3
    assert np.max(np.abs(np.degrees(h.outputs["beta_rad"][:, 0]))) < 0.05
    assert set(STATES) <= set(law.state_names) and len(GAINS) == np.asarray(SCHEDULE["table"]).shape[-1]


@pytest.mark.slow
def test_design_command_on_the_full_sweep_writes_the_shipped_schedule(tmp_path):
    """`hsct-sim campaign sweep config/fcs/refh_design_sweep.yaml` then `hsct-sim design`: the shipped file, byte
    for byte."""
    run = lambda *a: subprocess.run([sys.executable, "-m", "hsct_sim.app.cli", *a], capture_output=True, text=True,  # noqa: E731
                                    timeout=1200, cwd=REPO)
    proc = run("campaign", "sweep", str(DESIGN_SWEEP), "--workers", "1", "--out", str(tmp_path))
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = tmp_path / "schedule.yaml"
    proc = run("design", str(tmp_path / "refh_fcs_design_sweep" / "database.json"), "--out", str(out))
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert out.read_bytes() == (config_dir() / "fcs" / "refh_baseline_schedule.yaml").read_bytes()


@pytest.mark.slow
def test_reduced_monte_carlo_with_the_law_stays_within_limits():
    """Ten dispersed runs of the shipped FCS campaign (the compiled law in the compiled batch loop): every run within
    every limit, the sideslip a fraction of the bare check case's 6.2 deg, the pilot's 5 deg/s roll doublet flown."""
    from hsct_sim.campaign.spec import load_campaign
    spec = load_campaign("check_case_fcs_montecarlo", "montecarlo")
    assert spec.size == 1000
    rows, _ = execute_batch(spec.raw, spec.source, spec.base_dir, range(10))
    assert [r["status"] for r in rows] == ["ok"] * 10
    assert sum(r["passed"] for r in rows) / len(rows) >= 0.99
    assert max(r["beta_peak_deg"] for r in rows) < 1.5
    assert all(4.0 < r["phi_peak_deg"] < 6.0 for r in rows)


def test_roll_rate_command_then_bank_hold_coordinated_at_supersonic_cruise():
    """At the Mach 2.4 cruise (between the schedule's grid points; MCR's gains) a 5 deg/s roll-rate pulse of 2 s banks the
    aircraft 10 deg and holds it; the turn is coordinated (sideslip a small fraction of the bank), the attitude
    and Mach held."""
    sc = load_scenario("supersonic_cruise")
    law = baseline_fcs(sc.law_setup(), roll_command="pulse", roll_amplitude_dps=5.0, roll_start_s=1.0, roll_width_s=2.0,
                       weight_lbf=sc.model.mass.weight_lbf)
    h = run_scenario(sc, controller=PythonPath(law))
    t = h.time_s
    phi = np.degrees(h.states[:, 0, h.state_names.index("phi")])
    late = t >= t[-1] - 3.0
    assert phi[late] == pytest.approx(10.0, abs=0.5)
    assert np.max(np.abs(np.degrees(h.outputs["beta_rad"][:, 0]))) < 0.1 * 10.0
    assert abs(h.outputs["mach"][-1, 0] - h.outputs["mach"][0, 0]) < 5e-3


@pytest.mark.slow
def test_the_compiled_loop_flies_the_law_as_its_python_path_does():
    """The compiled law inside the compiled loop and called from Python each step: the same run, to the bit (the
    pitch doublet through the command model too)."""
    sc = load_scenario("yaw_doublet")
    law = baseline_fcs(sc.law_setup(), roll_command="doublet", roll_amplitude_dps=5.0, pitch_command="doublet",
                       pitch_amplitude_dps=1.0)
    a = run_scenario(sc, controller=law)
    b = run_scenario(sc, controller=PythonPath(law))
    assert np.array_equal(a.states, b.states) and np.array_equal(a.inputs, b.inputs)
