"""The baseline FCS on the controller node against the dynamics node in lockstep (config/ros/fcs_lockstep.yaml,
``hsct-sim launch``) equals the library run of the same law to the bit, in the states and the accelerometers.  The
library runs the compiled law from Python each step, the path the node's controller takes: the compiled loop flies
it the same to the bit (tests/test_baseline_fcs.py).

It did not, on some runs (a strict xfail that XPASSED in CI): a node waiting for its first commands repeats its state,
and the controller called the law again on the repeat.  The FCS's filters and integrators then took one step twice,
and the node flew the first or the second command as they happened to arrive (1e-18 in the lateral states, from
step 1 or 2).  The controller now answers a repeated step with the command it sent (the law called once a step):
a law whose first call outlasts the node's repeat shows it every run."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from ros_e2e_support import ROS_MISSING, fly_in_lockstep

if ROS_MISSING:
    pytest.skip(ROS_MISSING, allow_module_level=True)

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
from _law_paths import PythonPath  # noqa: E402 (tests/, on the path: tests/ros/conftest.py)


def test_the_baseline_fcs_on_the_nodes_equals_the_library_to_the_bit(nodes, tmp_path):
    from hsct_sim import load_scenario, simulate
    from hsct_sim.control.baseline_fcs import baseline_fcs
    from hsct_sim.control.maneuvers import InputSchedule
    from hsct_sim.recording.reader import time_histories
    proc = subprocess.run([sys.executable, "-m", "hsct_sim.app.cli", "launch", str(ROOT / "config" / "ros" /
                           "fcs_lockstep.yaml"), "--out", str(tmp_path)], env=nodes.env, cwd=ROOT, capture_output=True,
                          text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    bag = time_histories(tmp_path / "yaw_doublet_ros_bag")
    sc = load_scenario("yaw_doublet")
    law = baseline_fcs(sc.law_setup(), roll_command="doublet", roll_amplitude_dps=5.0, roll_start_s=1.0,
                       roll_width_s=1.0)
    n = len(bag["time_s"])
    lib = simulate(sc.model, sc.x0, InputSchedule(sc.model.input_names, sc.u0), bag["time_s"][-1] - bag["time_s"][0],
                   sc.dt_s, sc.method, controller=PythonPath(law), sensor_names=sc.sensor_names)
    assert n >= 150 and bag["time_s"][0] == 0.0, f"{n} steps, t = {bag['time_s'][0]} .. {bag['time_s'][-1]} s"
    assert np.degrees(np.max(np.abs(bag["phi"]))) > 3.0          # the roll doublet flew
    for i, name in enumerate(sc.model.state_names):
        assert np.array_equal(bag[name], lib.states[:n, 0, i]), name
    for name in ("nz_g", "ny_pilot_g"):
        assert np.array_equal(bag[name], lib.outputs[name][:n, 0]), name


def test_a_step_the_node_repeats_calls_the_law_once(nodes, client):
    from counting_law import CountingLaw

    from hsct_sim import load_scenario, simulate
    from hsct_sim.control.maneuvers import InputSchedule
    sc = load_scenario("yaw_doublet")
    seconds = 1.0
    run, _ = fly_in_lockstep(nodes, client, "yaw_doublet", {"law": f"{Path(__file__).with_name('counting_law.py')}"
                                                                    ":CountingLaw"}, seconds)
    steps = len(run) - 1
    assert steps == 40 and run[-1].commands_accepted >= 2 * steps + 2     # the step 0 repeat was answered too
    lib = simulate(sc.model, sc.x0, InputSchedule(sc.model.input_names, sc.u0), seconds, sc.dt_s, sc.method,
                   controller=CountingLaw(sc.law_setup(), first_call_s=0.0), sensor_names=sc.sensor_names)
    x_node = np.array([np.asarray(m.state_vector) for m in run])
    assert np.array_equal(x_node, lib.states[:, 0])
    delev = lib["DELEV"][:-1, 0] - sc.u0[sc.model.input_index("DELEV")]
    assert np.allclose(delev, 0.01 * np.arange(1, steps + 1), rtol=0, atol=1e-12)      # one call a step
