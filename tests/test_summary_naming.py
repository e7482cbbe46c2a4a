"""Issue 25: the [results] summary names the run from what was flown and gives a figure only where its manoeuvre
happened.  Measured on main 93fb286: a run that was not the doublet was titled as the doublet ("rudder doublet
... 20 s at 40 Hz") and printed a Dutch-roll period and damping measured on zero sideslip (10.9 s, 0.358; an
identical run 1.05 s, -0.851)."""
from __future__ import annotations

import dataclasses

import numpy as np

from hsct_sim.report.summary import summary
from hsct_sim.sim.scenario import load_scenario, run_scenario


def _dutch_roll(text: str) -> list:
    row = next(line for line in text.splitlines() if line.strip().startswith("run "))
    data = text.splitlines()[text.splitlines().index(row) + 1].split()
    return data[-2:]


def test_doublet_gives_dutch_roll_figures():
    sc = load_scenario("yaw_doublet")
    th = run_scenario(sc)
    text = summary(sc, {"euler": th})
    period, zeta = (float(v) for v in _dutch_roll(text))
    assert 2.0 < period < 20.0 and 0.0 < zeta < 1.0
    assert "20 s at 40 Hz" in text


def test_no_lateral_manoeuvre_no_dutch_roll_and_the_flown_duration():
    sc = dataclasses.replace(load_scenario("yaw_doublet"), maneuvers=[], duration_s=5.0)
    th = run_scenario(sc)
    assert np.ptp(np.degrees(th["beta_rad"][:, 0])) < 0.05          # no sideslip to measure a Dutch roll on
    text = summary(sc, {"ros": th})
    assert _dutch_roll(text) == ["-", "-"], text
    assert "5 s at 40 Hz" in text and "20 s" not in text.splitlines()[1]


def test_titled_with_the_scenario_flown():
    sc = load_scenario("yaw_doublet")
    th = run_scenario(dataclasses.replace(sc, duration_s=1.0))
    th.meta["scenario"] = "supersonic_cruise_stab_doublet"            # a ROS run's VehicleInfo says so
    first = summary(sc, {"ros": th}).splitlines()[0]
    assert first.startswith("supersonic_cruise_stab_doublet (flown")


def test_a_run_named_by_its_scenario_file_is_that_scenario():
    """`hsct-sim launch yaw_doublet`: VehicleInfo names the file (yaw_doublet), the scenario calls itself
    yaw_doublet_check_case; the title is the scenario's, not "flown" as if another had been."""
    sc = load_scenario("yaw_doublet")
    th = run_scenario(dataclasses.replace(sc, duration_s=1.0))
    th.meta["scenario"] = "yaw_doublet"
    first = summary(sc, {"ros": th}).splitlines()[0]
    assert sc.name != "yaw_doublet" and first == f"{sc.name}: {sc.description}"
