"""LINEAR's nondimensional derivatives (TP-2835 'Nondimensional Stability and Control Derivatives').

* on the F-15 example, whose aerodynamics ARE a linear model (appendix J ADATIN),
  extraction at a trimmed point returns ADATIN's numbers, the static margin is
  -CMA/CLFTA and the Mach derivative is a_h times the velocity derivative;
* the derivative file reads back to the same numbers;
* round trip: a vehicle built from the derivative file (LINEAR's read-back)
  gives the same linear model as the nonlinear vehicle at the same point --
  for the Reference H tabular model too.  Its residual differences come from
  angular accelerations, which LINEAR's linear equation has no term for: the
  model's Cm_qdot and Cl_pdot, and the lever-arm part of the ARC's alpha-dot
  and beta-dot (Reference H's ARC is 2 ft from the CG, so alpha_dot at the
  ARC contains q_dot).  With the unsteady terms removed from the nonlinear
  model the two agree to finite-difference accuracy.  The point is chosen off
  the tables' breakpoints (Mach 0.9 is one): at a kink of a piecewise-linear
  table two central differences of different step see different slope mixes.
"""
import dataclasses

import numpy as np
import pytest
import yaml

from hsct_sim.analysis.linearize import linearize
from hsct_sim.analysis.trim import TrimRequest, trim
from hsct_sim.core.config_io import config_dir
from hsct_sim.tp2835 import derivatives as D
from hsct_sim.tp2835.interface import default_interface, interface_for
from hsct_sim.vehicle.aero.refh import UNSTEADY_TABLES, RefHAero
from hsct_sim.vehicle.mass import mass_properties
from hsct_sim.vehicle.model import AircraftModel
from hsct_sim.vehicle.vehicle import load_vehicle

ADATIN = {("Cl", "beta"): -1.3345e-01, ("Cl", "p"): -0.2, ("Cl", "r"): 1.5099e-01, ("Cl", "DA"): 2.6356e-02,
          ("Cm", "0"): 4.2204e-02, ("Cm", "alpha"): -1.6882e-01, ("Cm", "q"): 3.8953, ("Cm", "alpha_dot"): -11.887,
          ("Cm", "ELEVATOR"): -6.9528e-01, ("Cm", "SPEED BRAKE"): -4.1750e-01, ("Cn", "beta"): 1.2996e-01,
          ("Cn", "r"): -4.0471e-01, ("Cn", "DR"): -6.9763e-02, ("CD", "0"): 1.0876e-02, ("CD", "alpha"): 3.7257e-01,
          ("CL", "0"): 1.5736e-01, ("CL", "alpha"): 4.8706, ("CL", "q"): -17.232, ("CL", "alpha_dot"): 17.232,
          ("CL", "ELEVATOR"): 5.7296e-01, ("CY", "beta"): -9.7403e-01, ("CY", "DT"): -7.9315e-02}


def _model(name, mass_set, vehicle=None):
    v = vehicle or load_vehicle(name)
    return AircraftModel(v, mass_properties(v.mass_sets, v.geometry, v.earth.g0_fps2, mass_set))


@pytest.fixture(scope="module")
def f15_turn():
    m = _model("f15_linear", "appendix_f")
    r = trim(m, TrimRequest("level_turn", {"mach": 0.9, "h_ft": 20000.0, "nz_g": 3.0}))
    assert r.converged
    itf = interface_for("f15_linear", m.input_names, m.input_units, config_dir())
    ctl = D.controls_from_interface(itf)
    for c in ctl:                          # the deck's names for DC(5) and DC(10)
        c.name = {5: "ELEVATOR", 10: "SPEED BRAKE", 12: "THROTTLE"}.get(c.location, c.name)
    return m, r, D.extract(m, r.x, r.u, ctl, "USER'S GUIDE", "1 WINDUP TURN")


def test_extraction_returns_adatin_derivatives(f15_turn):
    _, _, d = f15_turn
    for (coef, term), value in ADATIN.items():
        assert d.derivatives[coef][term] == pytest.approx(value, rel=1e-6, abs=1e-9), (coef, term)
    # No altitude or speed dependence in CCALC; the throttle is not aerodynamic.
    for coef in D.COEFFICIENTS:
        assert abs(d.derivatives[coef]["h"]) < 1e-12 and abs(d.derivatives[coef]["v"]) < 1e-9
        assert d.derivatives[coef]["THROTTLE"] == 0.0


def test_static_margin_and_mach_derivative(f15_turn):
    m, r, d = f15_turn
    assert d.static_margin == pytest.approx(0.16882 / 4.8706, rel=1e-6)
    for coef in D.COEFFICIENTS:
        assert d.derivatives[coef]["mach"] == pytest.approx(d.speed_of_sound_fps * d.derivatives[coef]["v"], abs=1e-14)
    # The point values are the coefficients that balance the 3-g turn: L = n W cos-ish, CL = qS-normalised lift.
    assert d.values["CL"] * d.qbar0_psf * 608.0 == pytest.approx(r.outputs["n_load_g"] * m.mass.mass_slug
                                                                  * r.outputs["gravity_fps2"], rel=0.01)


def test_derivative_file_round_trip(f15_turn, tmp_path):
    _, _, d = f15_turn
    d.angle_units = "deg"                  # alpha, beta derivatives written per degree, read back per radian
    D.write_derivative_file(tmp_path / "f15.der", [d, d])
    back = D.read_derivative_file(tmp_path / "f15.der")
    assert len(back) == 2
    text = (tmp_path / "f15.der").read_text()
    assert f"{-0.16882 * np.pi / 180:.9E}" in text
    for coef in D.COEFFICIENTS:
        for term, v in d.derivatives[coef].items():
            assert back[0].derivatives[coef][term] == pytest.approx(v, rel=1e-8, abs=1e-15), (coef, term)
    assert back[0].static_margin == pytest.approx(d.static_margin, rel=1e-8)
    d.angle_units = "rad"


def _round_trip(model, x, u, tmp_path, name):
    itf = default_interface(model.input_names, model.input_units)
    d = D.extract(model, x, u, D.controls_from_interface(itf), name, "1")
    D.write_derivative_file(tmp_path / f"{name}.der", d)
    back = D.read_derivative_file(tmp_path / f"{name}.der")[0]
    spec = D.vehicle_spec(back, model.vehicle, model.mass)
    (tmp_path / f"{name}.yaml").write_text(yaml.safe_dump(spec))
    v2 = load_vehicle(tmp_path / f"{name}.yaml")
    m2 = AircraftModel(v2, mass_properties(v2.mass_sets, v2.geometry, v2.earth.g0_fps2, model.mass_set_name))
    l1, l2 = linearize(model, x, u, preferred=True), linearize(m2, x, u, preferred=True)
    rows = lambda a: np.maximum(np.abs(a).max(axis=1, keepdims=True), 1e-12)   # noqa: E731
    return np.abs(l1.A - l2.A) / rows(l1.A), np.abs(l1.B - l2.B) / rows(l1.B), l1


def test_round_trip_f15_is_exact(f15_turn, tmp_path):
    m, r, _ = f15_turn
    m.mass_set_name = "appendix_f"
    ea, eb, _ = _round_trip(m, r.x, r.u, tmp_path, "f15")
    assert ea.max() < 1e-6 and eb.max() < 1e-6


def _steady_only(aero):
    """Reference H aerodynamics without its unsteady derivatives (see the module docstring): the same data,
    the unsteady tables zero."""
    tables = {name: dataclasses.replace(t, values=np.zeros_like(t.values)) if name in UNSTEADY_TABLES else t
              for name, t in aero.tables.items()}
    return RefHAero(tables, {"S_ft2": aero.S_ft2, "b_ft": aero.b_ft, "cbar_ft": aero.cbar_ft}, aero.flex_groups,
                    aero.source)


def test_round_trip_reference_h(tmp_path):
    m = _model("refh", "MCR")
    m.mass_set_name = "MCR"
    r = trim(m, TrimRequest("straight_level", {"mach": 0.87, "h_ft": 31000.0}))
    assert r.converged
    ea, eb, lm = _round_trip(m, r.x, r.u, tmp_path, "refh")
    # Within 4 % of each row's scale; the largest differences are the roll row (Cl_pdot is missing in LINEAR's form).
    assert ea.max() < 0.04 and eb.max() < 0.04
    assert lm.state_names[np.unravel_index(np.argmax(ea), ea.shape)[0]] == "p"
    # Without the unsteady terms the read-back reproduces the model.
    v = dataclasses.replace(load_vehicle("refh"), aero=_steady_only(load_vehicle("refh").aero))
    m0 = _model("refh", "MCR", v)
    m0.mass_set_name = "MCR"
    r0 = trim(m0, TrimRequest("straight_level", {"mach": 0.87, "h_ft": 31000.0}))
    ea0, eb0, _ = _round_trip(m0, r0.x, r0.u, tmp_path, "refh0")
    assert ea0.max() < 2e-3 and eb0.max() < 2e-3
