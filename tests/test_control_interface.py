"""The controller interface (hsct_sim.control.interface): one law, one sampling contract, Python or compiled."""
from __future__ import annotations

from pathlib import Path

import compiled_test_laws
import numpy as np
import pytest

from hsct_sim import load_scenario, run_scenario, simulate
from hsct_sim.control.attitude_hold import AttitudeHold, attitude_hold_compiled
from hsct_sim.control.interface import CompiledLaw, Controller, LawError, load_law
from hsct_sim.control.laws import example_law
from hsct_sim.core import state as S
from hsct_sim.core.turbulence import DrydenTurbulence


@pytest.fixture(scope="module")
def sc():
    return load_scenario("yaw_doublet")


def _rolled(sc, n=1):
    x0 = np.tile(sc.x0, (n, 1))
    x0[:, S.P] += np.radians(3.0) * np.arange(1, n + 1)
    return x0


def test_the_laws_are_controllers(sc):
    setup = sc.law_setup()
    for law in (AttitudeHold(setup), attitude_hold_compiled(setup), example_law(setup, sc.source)):
        assert isinstance(law, Controller)
        assert set(law.signals) <= set(setup.signal_names) and set(law.inputs) <= set(setup.input_names)
    assert "ny_pilot_g" in setup.signal_names and "nz_g" in setup.signal_names


def test_the_attitude_hold_levels_the_wings(sc):
    """A 3 deg/s roll-rate upset: open loop the aircraft stays banked 1 deg, the law holds the wings level."""
    from hsct_sim.control.maneuvers import InputSchedule
    x0 = _rolled(sc)[0]
    held = InputSchedule(sc.model.input_names, sc.u0)
    open_ = simulate(sc.model, x0, held, 10.0, sc.dt_s, sc.method)
    closed = simulate(sc.model, x0, held, 10.0, sc.dt_s, sc.method, controller=AttitudeHold(sc.law_setup()),
                      sensor_names=sc.sensor_names)
    late = open_.time_s >= 5.0
    assert np.abs(open_["phi"][late, 0]).min() > np.radians(0.5)          # the upset leaves it banked
    assert np.abs(closed["phi"][late, 0]).max() < np.radians(0.05)       # held level from 5 s on


def _python_and_compiled(sc, x0, turbulence):
    setup = sc.law_setup()
    runs = []
    for law in (AttitudeHold(setup, k_q_deg_per_dps=1.5), attitude_hold_compiled(setup, k_q_deg_per_dps=1.5)):
        runs.append(simulate(sc.model, x0, sc.schedule(), 4.0, sc.dt_s, sc.method, controller=law,
                             turbulence=DrydenTurbulence(seed=4, n=len(x0)) if turbulence else None,
                             sensor_names=sc.sensor_names))
    return runs


@pytest.mark.slow
def test_a_compiled_law_in_turbulence_flies_the_python_copy_to_the_bit(sc):
    """As below, in Dryden turbulence: the gusts drawn in the compiled loop are the Python path's."""
    py, comp = _python_and_compiled(sc, _rolled(sc, 2), True)
    assert np.array_equal(py.states, comp.states) and np.array_equal(py.inputs, comp.inputs)
    assert all(np.array_equal(py[k], comp[k]) for k in py.outputs)


def test_a_compiled_law_flies_the_python_copy_to_the_bit(sc):
    """The same law in Python (step by step) and compiled (inside the compiled loop), a batch of three:
    equal states, outputs and inputs, bit for bit."""
    setup = sc.law_setup()
    x0 = _rolled(sc, 3)
    py, comp = _python_and_compiled(sc, x0, False)
    assert np.array_equal(py.states, comp.states) and np.array_equal(py.inputs, comp.inputs)
    assert all(np.array_equal(py[k], comp[k]) for k in py.outputs)
    assert np.abs(py.inputs[:, 0] - py.inputs[0, 0]).max() > 0.01      # the law moved the surfaces
    # each aircraft its own gains (a Monte Carlo's dispersed parameters): aircraft 0 as flown alone
    p = np.tile(attitude_hold_compiled(setup).params, (3, 1))
    p[1:, 1] = 3.0
    mixed = simulate(sc.model, x0, sc.schedule(), 4.0, sc.dt_s, sc.method, controller=attitude_hold_compiled(setup, p),
                     sensor_names=sc.sensor_names)
    alone = simulate(sc.model, x0[:1], sc.schedule(), 4.0, sc.dt_s, sc.method,
                     controller=attitude_hold_compiled(setup), sensor_names=sc.sensor_names)
    assert np.array_equal(mixed.states[:, 0], alone.states[:, 0])
    assert not np.array_equal(mixed.states[:, 1], alone.states[:, 0])


def test_sampling_contract_the_law_measures_with_the_inputs_held_before_the_step(sc):
    """The yaw doublet flown by the example law (what the ROS controller node flies in lockstep): its states
    equal the open-loop run's, and its outputs are those at x_k with u_{k-1}, what the node publishes: the
    pilot's ny peak is 2.256 g, where the open-loop run (outputs at x_k with u_k) reads 2.334 g."""
    open_ = run_scenario(sc)
    law = run_scenario(sc, controller=example_law(sc.law_setup(), sc.source))
    assert np.array_equal(open_.states, law.states) and np.array_equal(open_.inputs, law.inputs)
    assert np.abs(open_["ny_pilot_g"]).max() == pytest.approx(2.334, abs=5e-4)
    assert np.abs(law["ny_pilot_g"]).max() == pytest.approx(2.256, abs=5e-4)
    for k in (0, 40, 41, 120):
        u_before = law.inputs[max(k - 1, 0)]
        ev = sc.model.evaluate(law.states[k], u_before)
        assert ev.outputs["ny_pilot_g"][0] == law["ny_pilot_g"][k, 0]


def _bad(kind):
    class Bad:
        name = f"bad_{kind}"
        signals = ("q_rps",)
        inputs = ("DELEV",) if kind != "unknown" else ("AILERON",)
        state_names = ()

        def reset(self, t, y, u):
            return {}

        def __call__(self, t, y, state):
            if t < 0.5:
                return np.zeros((1, 1))
            if kind == "nan":
                return np.full((1, 1), np.nan)
            if kind == "shape":
                return np.zeros((1, 3))
            raise ZeroDivisionError("the law divided by zero")
    return Bad()


@pytest.mark.parametrize("kind,match", [("nan", "returned nan for DELEV"), ("shape", r"returned shape \(1, 3\)"),
                                        ("raise", "raised ZeroDivisionError: the law divided by zero")])
def test_a_bad_law_stops_the_run_with_time_step_and_name_output_kept(sc, kind, match):
    with pytest.raises(LawError, match=match) as err:
        simulate(sc.model, sc.x0, sc.schedule(), 2.0, sc.dt_s, sc.method, controller=_bad(kind))
    e = err.value
    assert e.law == f"bad_{kind}" and e.step == 20 and e.t_s == pytest.approx(0.5)
    assert f"control law bad_{kind}" in str(e) and "t = 0.5000 s (step 20)" in str(e)
    assert len(e.partial.time_s) == 20 and np.all(np.isfinite(e.partial.states))


def test_a_law_commanding_an_unknown_input_is_refused_by_name(sc):
    with pytest.raises(LawError, match=r"bad_unknown commands unknown inputs \['AILERON'\]"):
        simulate(sc.model, sc.x0, sc.schedule(), 1.0, sc.dt_s, sc.method, controller=_bad("unknown"))


def test_a_compiled_law_returning_nan_stops_where_the_python_path_names_it(sc):
    law = CompiledLaw("nan_after_a_quarter_second", ("q_rps",), ("DELEV",), (), compiled_test_laws.nothing_init,
                      compiled_test_laws.nan_after_a_quarter_second_step)
    with pytest.raises(LawError, match=r"nan_after_a_quarter_second returned nan for DELEV .* t = 0.2500 s \(step 10\)"):
        simulate(sc.model, sc.x0, sc.schedule(), 1.0, sc.dt_s, sc.method, controller=law)


def test_laws_are_named_in_scenarios_and_loaded_by_name(sc, tmp_path):
    setup = sc.law_setup()
    law = load_law("hsct_sim.control.attitude_hold:AttitudeHold", setup, {"k_q_deg_per_dps": 2.0})
    assert law.p[1] == 2.0
    with pytest.raises(LawError, match="cannot load"):
        load_law("hsct_sim.control.nowhere:Law", setup)
    with pytest.raises(LawError, match="refused the parameters"):
        load_law("hsct_sim.control.attitude_hold:AttitudeHold", setup, {"k_nonsense": 1.0})
    f = tmp_path / "held.yaml"
    f.write_text(Path(sc.source).read_text().replace(
        "maneuvers:", "controller:\n  law: hsct_sim.control.attitude_hold:AttitudeHold\n"
        "  params: {k_q_deg_per_dps: 2.0}\nmaneuvers:", 1))
    held = load_scenario(f)
    assert held.law == ("hsct_sim.control.attitude_hold:AttitudeHold", {"k_q_deg_per_dps": 2.0})
    flown = simulate(held.model, held.x0, held.schedule(), 2.0, held.dt_s, held.method, controller=held.controller(),
                     sensor_names=held.sensor_names)
    direct = simulate(sc.model, sc.x0, sc.schedule(), 2.0, sc.dt_s, sc.method, sensor_names=sc.sensor_names,
                      controller=AttitudeHold(setup, k_q_deg_per_dps=2.0))
    assert np.array_equal(flown.states, direct.states)
    f.write_text(f.read_text().replace("k_q_deg_per_dps: 2.0", "k_q: 2.0"))
    with pytest.raises(LawError, match="refused the parameters"):
        load_scenario(f).controller()


def test_the_run_command_flies_a_named_law_with_parameters(sc, tmp_path):
    from hsct_sim.app.cli import main
    assert main(["run", "yaw_doublet", "--out", str(tmp_path), "--controller",
                 "hsct_sim.control.attitude_hold:AttitudeHold", "--param", "k_r_deg_per_dps=2.5"]) == 0
    csv = np.genfromtxt(tmp_path / f"{sc.name}_euler.csv", delimiter=",", names=True)
    lib = simulate(sc.model, sc.x0, sc.schedule(), sc.duration_s, sc.dt_s, sc.method, sensor_names=sc.sensor_names,
                   controller=AttitudeHold(sc.law_setup(), k_r_deg_per_dps=2.5))
    r = csv["r_rads"] if "r_rads" in csv.dtype.names else csv["r"]
    np.testing.assert_allclose(r, lib["r"][:, 0], rtol=1e-9, atol=1e-12)
    assert main(["run", "yaw_doublet", "--out", str(tmp_path), "--controller", "no_such_module:Law"]) != 0


def test_a_compiled_law_holding_its_commands_flies_its_python_path_to_the_bit(sc):
    """A law reading the normal load factor (an output) that updates its elevator command every 4th step and
    holds it in between: inside the compiled loop a step whose inputs are those held before starts from the
    evaluation the law measured; states, inputs and outputs equal the law stepped by the Python path."""
    law = CompiledLaw("sample_and_hold_nz", ("nz_g",), ("DELEV",), ("u0", "count", "held"),
                      compiled_test_laws.sample_and_hold_init, compiled_test_laws.sample_and_hold_step,
                      np.array([-2.0]))

    class InPython:                   # the same law, seen as a Python law: stepped by the Python path
        name, signals, inputs, state_names = law.name, law.signals, law.inputs, law.state_names

        def reset(self, t_s, y, u):
            return law.reset(t_s, y, u)

        def __call__(self, t_s, y, state):
            return law(t_s, y, state)

    x0 = _rolled(sc, 2)
    runs = [simulate(sc.model, x0, sc.schedule(), 2.0, sc.dt_s, sc.method, controller=c, sensor_names=sc.sensor_names)
            for c in (law, InPython())]
    comp, py = runs
    assert np.array_equal(py.states, comp.states) and np.array_equal(py.inputs, comp.inputs)
    assert all(np.array_equal(py[k], comp[k]) for k in py.outputs)
    d = np.diff(comp["DELEV"][:, 0])
    assert np.count_nonzero(d) >= 5 and np.count_nonzero(d == 0) >= 3 * np.count_nonzero(d)   # changed, and held
