"""The Qualities service over DDS (loopback): the library's figures and Levels; bad requests get clear errors."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from ros_e2e_support import ROS_MISSING

if ROS_MISSING:
    pytest.skip(ROS_MISSING, allow_module_level=True)

from hsct_msgs.srv import Qualities, Trim

from hsct_sim.analysis.qualities import assess_operating_point
from hsct_sim.sim.scenario import load_scenario

pytestmark = pytest.mark.slow


def test_qualities_service_equals_the_library(nodes, client):
    nodes.start("dynamics", {"scenario": "supersonic_cruise", "start_paused": True})
    sc = load_scenario("supersonic_cruise")
    ref = assess_operating_point(sc.model, sc.x0, sc.u0, ("A",))["A"]
    res = client.call(Qualities, "qualities", Qualities.Request(category="A"))
    assert res.success, res.message
    assert res.category == "A" and list(res.figure_names) == list(ref.figures)
    for name, unit, value in zip(res.figure_names, res.figure_units, res.figure_values):
        f = ref.figures[name]
        assert unit == f.unit and (value == pytest.approx(f.value, rel=1e-12) or (math.isnan(value) and math.isnan(f.value)))
    assert list(res.criterion_names) == list(ref.assessments)
    assert [lv or None for lv in res.levels] == [a.level for a in ref.assessments.values()]
    assert json.loads(res.json)["levels"]["dutch_roll"]["level"] == ref.level("dutch_roll")
    assert any("dutch roll" in s for s in res.identification)
    # the last trim as the operating point, once there is one
    r = client.call(Qualities, "qualities", Qualities.Request(operating_point="trim"))
    assert not r.success and "no trim" in r.message
    t = client.call(Trim, "trim", Trim.Request(option="straight_level", target_names=["mach", "h_ft", "gamma_deg"],
                                               target_values=[2.4, 57794.0, 0.0]))
    assert t.converged, t.message
    r = client.call(Qualities, "qualities", Qualities.Request(operating_point="trim"))
    lib = assess_operating_point(sc.model, np.array(t.x), np.array(t.u), ("B",))["B"]
    assert r.success and r.category == "B"
    assert r.figure_values[list(r.figure_names).index("cap")] == pytest.approx(lib.value("cap"), rel=1e-12)
    for req, text in ((Qualities.Request(category="D"), "category"),
                      (Qualities.Request(operating_point="given", x0=[1.0], u0=[0.0]), "wrong size"),
                      (Qualities.Request(operating_point="somewhere"), "operating_point")):
        bad = client.call(Qualities, "qualities", req)
        assert not bad.success and text in bad.message, (text, bad.message)
    assert client.call(Qualities, "qualities", Qualities.Request()).success      # still serving
