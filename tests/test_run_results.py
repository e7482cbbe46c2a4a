"""The results of a run on the ROS 2 nodes are written from the recorder's closed bag alone (no rclpy needed).

The library records the same topics and types as the recorder node (issue 13), so its bag of the yaw-doublet
check case, put where the recorder would have left it, must give back the library's own run: the CSV equals
run_scenario's states and inputs, and the comparison with the library reports a difference of exactly 0.
"""
from __future__ import annotations

import numpy as np

from hsct_sim.recording import record_time_history
from hsct_sim.ros.run_results import bag_dir, write_results
from hsct_sim.sim.scenario import load_scenario, run_scenario


def test_results_from_a_closed_bag_equal_the_run_it_recorded(tmp_path):
    sc = load_scenario("yaw_doublet")
    lib = run_scenario(sc)
    assert record_time_history(lib, sc, bag_dir(tmp_path, "yaw_doublet"), clock=True, commands=True).ok
    text = write_results({"out_dir": str(tmp_path), "scenario": "yaw_doublet", "compare_with_library": True})
    assert "801 steps, t = 0 .. 20 s" in text and "largest state difference 0 " in text, text
    csv = tmp_path / "yaw_doublet_ros.csv"
    header = [h.split(" [")[0] for h in csv.read_text().splitlines()[0].split(",")]
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    for name in sc.model.state_names + sc.model.input_names:
        assert np.allclose(data[:, header.index(name)], lib[name][:, 0], rtol=1e-9, atol=1e-12), name
    assert (tmp_path / "yaw_doublet_ros.png").exists() and (tmp_path / "yaw_doublet_ros.rrd").stat().st_size > 10_000
    assert bag_dir(tmp_path, "yaw_doublet").is_dir()


def test_without_mcap_the_bag_is_removed_once_the_results_are_written(tmp_path):
    sc = load_scenario("yaw_doublet")
    sc.duration_s = 1.0
    record_time_history(run_scenario(sc), sc, bag_dir(tmp_path, ""))
    text = write_results({"out_dir": str(tmp_path), "mcap": False})
    assert "41 steps" in text and (tmp_path / "run_ros.csv").exists() and not bag_dir(tmp_path, "").exists()
    assert write_results({"out_dir": str(tmp_path / "nothing")}).startswith("nothing recorded in ")
