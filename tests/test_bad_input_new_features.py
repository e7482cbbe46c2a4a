"""Issue 27, the hostile pass over the features of the session before: each test feeds what gave a silent wrong
answer or a raw traceback (quoted) and asserts the one-line refusal naming what was wrong."""
import math
import re
from pathlib import Path

import numpy as np
import pytest

from hsct_sim.analysis.closed_loop_linear import linearize_closed_loop
from hsct_sim.analysis.linearize import linearize
from hsct_sim.app.cli import main
from hsct_sim.control.interface import LawSetup, load_law
from hsct_sim.sim.scenario import load_scenario

LAW = "hsct_sim.control.attitude_hold:AttitudeHold"


@pytest.fixture(scope="module")
def scenario():
    return load_scenario("yaw_doublet")


@pytest.mark.parametrize("dt_s", [0.0, -0.025, math.nan, math.inf, 1e-308])
def test_a_laws_step_must_be_a_usable_time(scenario, dt_s):
    """Were taken: a step of 0 or -0.025 s gave a closed loop of the wrong sense, NaN and inf matrices of NaN, and
    1e-308 s a law whose continuous equivalent (a matrix logarithm over the step) had lost every digit."""
    with pytest.raises(ValueError, match=r"a law's step dt_s must be a finite number of seconds from 1e-06"):
        LawSetup.of(scenario.model, dt_s)
    assert LawSetup.of(scenario.model, 1e-6).dt_s == 1e-6          # the simulation's own fastest rate, 1 MHz


@pytest.mark.parametrize("where, fix, words", [
    ("x0", lambda x, u: (x[:-1], u), "x0 has 19 values; the model's states are 20"),
    ("u0", lambda x, u: (x, u[:-1]), "u0 has 22 values; the model's inputs are 23"),
    ("x0", lambda x, u: (np.where(np.arange(x.size) == 10, np.nan, x), u), "x0 is not finite at theta = nan"),
    ("u0", lambda x, u: (x, np.where(np.arange(u.size) == 16, np.inf, u)), "u0 is not finite at DELEV = inf"),
])
def test_a_linear_model_about_an_impossible_point_is_refused(scenario, where, fix, words):
    """Were "operands could not be broadcast together with shapes (19,) (20,)", and for a NaN state a linear model
    of NaNs, open and closed loop alike, without a word."""
    x, u = fix(scenario.x0.copy(), scenario.u0.copy())
    with pytest.raises(ValueError, match=words.replace("(", r"\(")):
        linearize(scenario.model, x, u)
    setup = scenario.law_setup()
    with pytest.raises(ValueError, match=words.replace("(", r"\(")):
        linearize_closed_loop(scenario.model, x, u, load_law(LAW, setup, {}), setup)


def test_the_laws_time_at_the_point_must_be_finite(scenario):
    """t0_s = NaN was taken: a law's ``t >= step_at_s`` is then false for ever, a model of the law before its step."""
    setup = scenario.law_setup()
    with pytest.raises(ValueError, match=r"t0_s .* must be finite, got nan"):
        linearize_closed_loop(scenario.model, scenario.x0, scenario.u0, load_law(LAW, setup, {}), setup,
                              t0_s=math.nan)


@pytest.mark.parametrize("rate", ["0", "2e6"])
def test_qualities_law_rate_out_of_range(capsys, rate):
    """--rate-hz 0 was read as "not given" (the scenario's 40 Hz, without a word); 1e308 Hz was flown as a step
    of 1e-308 s and reported "no crossover" for every loop."""
    assert main(["qualities", "--scenario", "yaw_doublet", "--controller", LAW, "--rate-hz", rate]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"hsct-sim qualities: error: --rate-hz must be a number of Hz above 0 and up to 1e+06, got {float(rate):g}"


gym = pytest.importorskip("gymnasium")


@pytest.mark.parametrize("kwargs, words", [
    ({"num_envs": 0}, "num_envs (the number of aircraft) must be a whole number from 1, got 0"),     # was 0 aircraft
    ({"num_envs": 2.5}, "must be a whole number from 1, got 2.5"),                                  # was 2
    ({"num_envs": -1}, "must be a whole number from 1, got -1"),             # "negative dimensions are not allowed"
    ({"perturb_rps": math.nan}, "perturb_rps (the reset's body-rate perturbation, rad/s) must be finite"),
    ({"actions": ("DELEV", "DELEV")}, "actions name ['DELEV'] more than once"),   # was two columns, the last flown
])
def test_gym_environments_refuse_what_they_cannot_fly(kwargs, words):
    from hsct_sim.gym.env import HsctVectorEnv
    with pytest.raises(ValueError) as err:
        HsctVectorEnv(**kwargs)
    assert words in str(err.value)


def test_gym_actions_of_another_shape_and_steps_before_reset():
    """A (n_actions, n) action was reshaped to (n, n_actions) without a word: aircraft 0 flew actions of several
    aircraft.  A step before reset was a KeyError in the single env and, in the vector env, rewards against
    references of 0 ft.  Seeds are checked as the single env checks them (was numpy's "SeedSequence expects int")."""
    from hsct_sim.gym.env import HsctEnv, HsctVectorEnv, Task, hold_task
    venv = HsctVectorEnv(num_envs=4, perturb_rps=0.0)
    with pytest.raises(gym.error.ResetNeeded, match="call reset"):
        venv.step(venv.action_space.sample())
    with pytest.raises(gym.error.ResetNeeded, match="call reset"):
        HsctEnv().step(np.zeros(5))
    venv.reset(seed=1)
    a = np.tile(np.asarray(venv._air.sc.u0)[venv._air.a_index], (4, 1))
    a[:, 0] += np.arange(4.0)                        # each aircraft its own elevator
    for wrong in (a.T, a.ravel(), a[0]):
        with pytest.raises(ValueError, match=r"expected \(4, 5\): the actions .* \(columns\) of 4 aircraft"):
            venv.step(wrong)
    obs, *_ = venv.step(a)
    for i in range(4):                               # each row is the aircraft that flew that row's actions
        single = HsctEnv(perturb_rps=0.0)
        single.reset(seed=0)
        np.testing.assert_allclose(single.step(a[i])[0], obs[i], rtol=1e-12, atol=1e-12)
    with pytest.raises(gym.error.Error, match="Seed must be a python integer"):
        venv.reset(seed=1.5)
    one = HsctVectorEnv(num_envs=2)
    assert np.array_equal(one.reset(seed=7)[0], one.reset(seed=7)[0])
    with pytest.raises(ValueError, match=r"Task.max_steps .* must be a whole number from 1, got 0"):
        Task(hold_task().reward, hold_task().terminated, max_steps=0)


def test_a_runs_bag_holds_its_log_under_its_own_name(tmp_path, capsys):
    """The outputs' temporary name went into the finished bag: its only .mcap was the hidden
    ".partial-<pid>.<name>_bag_0.mcap" (an empty-looking folder, a name a clean-up of leftovers deletes), listed so
    in metadata.yaml.  Now the bag reads back the run it logged, from a file named after the bag."""
    import yaml

    from hsct_sim.recording import read_log, time_histories
    sc = tmp_path / "short.yaml"
    data = yaml.safe_load((Path(__file__).parent.parent / "config" / "scenarios" / "yaw_doublet.yaml").read_text())
    data.setdefault("integration", {})["duration_s"] = 1.0
    sc.write_text(yaml.safe_dump(data))
    out = tmp_path / "out"
    assert main(["run", str(sc), "--out", str(out), "--method", "euler"]) == 0
    bag = next(out.glob("*_bag"))
    assert {p.name for p in bag.iterdir()} == {f"{bag.name}_0.mcap", "metadata.yaml"}
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["relative_file_paths"] == [f"{bag.name}_0.mcap"]
    logged = time_histories(read_log(bag))
    assert logged["time_s"][-1] == pytest.approx(1.0) and not list(out.glob(".partial*"))
    capsys.readouterr()

    # run --from-log of that bag cut in half, then with 4 bytes overwritten near its start: was "vehicle data file
    # refh/earth.yaml is not attached" and "not a log hsct_sim wrote"
    mcap = bag / f"{bag.name}_0.mcap"
    whole = mcap.read_bytes()
    for damaged, words in ((whole[:len(whole) // 2], "is not attached in the part read: the log is cut short"),
                           (whole[:3000] + b"\xff" * 4 + whole[3004:], "metadata record in the part read: the log is")):
        mcap.write_bytes(damaged)
        assert main(["run", "--from-log", str(bag)]) == 2
        err = capsys.readouterr().err.strip()
        assert words in err and "stopped at byte" in err and "\n" not in err, err


def test_a_campaign_law_file_that_is_not_there(tmp_path, capsys):
    """Was "error: [Errno 2] No such file or directory: '.../nosuch.py'": no spec file, no field."""
    import yaml
    examples = Path(__file__).parent.parent / "examples"
    data = yaml.safe_load((examples / "pitch_hold_montecarlo.yaml").read_text())
    data["controller"]["law"] = "nosuch.py:PitchHold"
    spec = tmp_path / "mc.yaml"
    spec.write_text(yaml.safe_dump(data))
    assert main(["campaign", "montecarlo", str(spec), "--out", str(tmp_path / "out"), "--workers", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == (f"hsct-sim campaign: error: {spec}: field 'controller.law': no law file 'nosuch.py' (in the spec's "
                   f"folder {tmp_path} or the working folder)")
    assert not (tmp_path / "out" / data["name"] / "results.parquet").exists()


@pytest.mark.parametrize("change, field, words", [
    (lambda d: d["points"][0]["point"].update(mach=math.nan), "points[0].point.mach", "nan is not on the grid's mach"),
    (lambda d: d["points"][0]["point"].update(h_ft=50000.0), "points[0].point.h_ft", "50000.0 is not on the grid's"),
    (lambda d: d["points"][0]["point"].pop("h_ft"), "points[0].point", "must give the grid's ['mach', 'h_ft']"),
    (lambda d: d["points"].append(dict(d["points"][0])), "points[2].point", "is points[0] again"),
])
def test_design_refuses_a_database_whose_points_are_off_its_grid(tmp_path, capsys, change, field, words):
    """A NaN Mach was "error: nan is not in list"; a point given twice was designed twice, the last one kept."""
    import json
    point = {"index": 0, "point": {"mach": 2.4, "h_ft": 45000.0}, "condition": {}, "model": {}}
    db = {"name": "s", "grid": {"mach": [2.4], "h_ft": [45000.0, 60000.0]}, "failed": [],
          "points": [point, {**point, "index": 1, "point": {"mach": 2.4, "h_ft": 60000.0}}]}
    change(db)
    path = tmp_path / "database.json"
    path.write_text(json.dumps(db))
    assert main(["design", str(path), "--out", str(tmp_path / "schedule.yaml")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"hsct-sim design: error: {path}: field '{field}': ") and words in err, err
    assert not (tmp_path / "schedule.yaml").exists()


def test_design_refuses_an_assessment_folder_that_is_a_file_before_writing_the_schedule(tmp_path, capsys):
    """`--assess FILE` wrote the schedule, then ended on "FILE: File exists": a schedule without its assessment."""
    taken = tmp_path / "taken"
    taken.write_text("mine\n")
    schedule = tmp_path / "schedule.yaml"
    assert main(["design", str(tmp_path / "database.json"), "--out", str(schedule), "--assess", str(taken)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"hsct-sim design: error: --assess {taken}: not a folder (it names the folder of the assessment's files)"
    assert not schedule.exists() and taken.read_text() == "mine\n"


def test_run_refuses_two_runs_to_re_fly(tmp_path, capsys):
    """--from-log with --from-campaign said "--index picks a run of a campaign" or flew the campaign's run alone."""
    assert main(["run", "--from-log", str(tmp_path / "bag"), "--from-campaign", str(tmp_path / "mc")]) == 2
    err = capsys.readouterr().err.strip()
    assert err == ("hsct-sim run: error: --from-campaign and --from-log each name the run to re-fly: give one or the "
                   "other")


def test_only_a_specific_impulse_is_spelt_in_newton_seconds_per_kilogram():
    """A wind ``north_Nspkg`` was allowed as an SI ``north_fps`` (N s/kg is m/s dimensionally), and a wind given
    in SI (``north_mps``, ``altitude_m``) passed the key check and was then dropped: no wind, without a word. N s/kg
    is the SI spelling of a specific impulse only; winds in SI blow at their speed in ft/s."""
    from hsct_sim.core.tables import DataFileError
    from hsct_sim.core.wind import wind_history_from_dict, wind_profile_from_dict
    profile = wind_profile_from_dict({"provenance": "test", "altitude_m": [0.0, 3048.0], "east_mps": [0.0, 3.048]},
                                     "ok.yaml")
    assert profile(5000.0)[1] == pytest.approx(5.0, rel=1e-12)               # half-way up 10,000 ft to 10 ft/s
    rows = {"provenance": "test", "time_s": [0.0, 10.0], "east_fps": [0.0, 30.0]}
    with pytest.raises(DataFileError, match=r"wind_history\.north_Nspkg.*unknown key"):
        wind_history_from_dict({**rows, "north_Nspkg": [1.0, 1.0]}, "hostile.yaml")
    history = wind_history_from_dict({**rows, "north_mps": [3.048, 3.048]}, "ok.yaml")
    assert history(5.0)[0] == pytest.approx(10.0, rel=1e-12)                 # 3.048 m/s = 10 ft/s north
    from hsct_sim.core.config_io import si_alternatives
    assert [name for name, _ in si_alternatives("specific_impulse_fps")] == ["specific_impulse_mps",
                                                                             "specific_impulse_Nspkg"]


@pytest.mark.parametrize("values, words", [
    ([float("nan"), 1.0], "field 'wind_history.north_mps': must be finite, got nan$"),
    ([1.0e308, 1.0], r"must be finite, got 1e\+308 \(north_mps times 3.28084 is beyond the largest float\)"),
    (["45:30", 1.0], r"must be a number, got '45:30' \(text: quoted values, base-60"),
    ([True, 1.0], "must be a number, got True"),
    ("3", "must be a list of numbers, got '3'"),
])
def test_a_wind_in_si_that_is_no_list_of_finite_numbers_is_refused_naming_its_key(values, words):
    """The SI spelling is named in the refusal, as given (not the English table it becomes), and a value finite in
    m/s but not in ft/s is said to be so."""
    from hsct_sim.core.tables import DataFileError
    from hsct_sim.core.wind import wind_history_from_dict
    with pytest.raises(DataFileError, match=words):
        wind_history_from_dict({"provenance": "test", "time_s": [0.0, 10.0], "north_mps": values}, "hostile.yaml")


def test_run_params_without_a_controller_go_to_the_scenarios_own_law_or_are_refused(tmp_path, capsys):
    """Were dropped without a word: `hsct-sim run approach --param pitch_command_share=-1` flew the scenario's law
    with its own parameters, exit 0.  Now they go over the scenario's own law's (the refusal of -1 shows they reach
    it), and a scenario with no law for them is refused naming the parameters."""
    assert main(["run", "approach", "--out", str(tmp_path), "--param", "pitch_command_share=-1"]) == 2
    assert "pitch_command_share must be a positive share of the stabilizer's rate" in capsys.readouterr().err
    assert main(["run", "yaw_doublet", "--out", str(tmp_path), "--param", "k_phi=1"]) == 2
    assert "--param ['k_phi']: scenario 'yaw_doublet' names no law" in capsys.readouterr().err
    assert not any(tmp_path.iterdir())                      # refused before anything was flown or written


@pytest.mark.parametrize("share", ["yes", True, [1], 0.0, -0.5, math.nan])
def test_the_pitch_command_models_share_must_be_a_positive_number(scenario, share):
    """Text was float()'s bare "could not convert string to float: 'yes'", naming neither parameter nor value."""
    from hsct_sim.control.baseline_fcs import baseline_fcs
    with pytest.raises(ValueError, match=r"pitch_command_share must be a positive share .* got"):
        baseline_fcs(scenario.law_setup(), pitch_command_share=share)


@pytest.mark.parametrize("body, words", [("def law(:\n", r"SyntaxError: .*line 1"),
                                         ("raise RuntimeError('boom at import')\n", "RuntimeError: boom at import")])
def test_a_law_file_that_fails_to_import_is_one_line_naming_it(tmp_path, capsys, body, words):
    """Was the module's raw traceback, exit 1 (`hsct-sim run yaw_doublet --controller bad.py:law`)."""
    law = tmp_path / "bad_law.py"
    law.write_text(body)
    assert main(["run", "yaw_doublet", "--out", str(tmp_path / "out"), "--controller", f"{law}:law"]) == 2
    err = capsys.readouterr().err
    assert re.search(rf"law {re.escape(str(law))}:law: cannot load it: its module failed: {words}", err), err
    assert "Traceback" not in err and not (tmp_path / "out").exists()
