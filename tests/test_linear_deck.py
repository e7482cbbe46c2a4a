"""LINEAR input decks (TP-2835 table 1) and the ``hsct-sim linear`` command.

* the appendix F deck, as the scan prints it, reads to the values the
  appendix's walk-through states (records 2-32), after the documented OCR
  restoration;
* the command runs both cases, prints LINEAR's listing and writes the
  analysis, derivative and JSON files; the JSON matrices carry LINEAR's names
  and agree with the analysis file;
* LINEAR's matrices are consistent physics: theta_dot = q cos(phi) in the
  turn, the throttle column is the engines' thrust over the mass, and the
  generalized formulation (C x' = A'x + B'u, y = H'x + Gx' + F'u) reduces to
  the standard one (A = C^-1 A', H = H' + G A);
* a NOTRIM case reproduces the point given.
"""
import json
from pathlib import Path

import numpy as np
import pytest

from hsct_sim.app.cli import main
from hsct_sim.core.config_io import config_dir
from hsct_sim.tp2835.case import run_deck
from hsct_sim.tp2835.deck import DeckError, match_option, parse_deck, read_deck, restore_numeric
from hsct_sim.tp2835.interface import interface_for
from hsct_sim.vehicle.mass import mass_properties
from hsct_sim.vehicle.model import AircraftModel
from hsct_sim.vehicle.vehicle import load_vehicle

DECK = Path(__file__).resolve().parent.parent / "config" / "linear_decks" / "appendix_f.deck"


def test_appendix_f_reads_as_the_appendix_describes_it():
    d = read_deck(DECK)
    assert d.title == "USER'S GUIDE"
    assert (d.s_ft2, d.b_ft, d.cbar_ft, d.weight_lbf) == (608.0, 42.8, 15.95, 45000.0)
    assert d.inertia_slugft2 == {"IX": 28700.0, "IY": 165100.0, "IZ": 187900.0, "IXZ": -520.0, "IXY": 0.0, "IYZ": 0.0}
    assert d.arc_offset_ft == (0.0, 0.0, 0.0) and not d.cg_corrections_by_linear
    assert d.alpha_range_deg == (-10.0, 40.0)
    assert d.state_equation == "standard" and d.derivative_units == "rad"
    assert [s.name for s in d.states] == ["ALPHA", "Q", "THETA", "VEL"]
    assert [(c.name, c.location) for c in d.controls] == [("ELEVATOR", 5), ("THROTTLE", 12), ("SPEED BRAKE", 10)]
    assert d.observation_equation == "standard" and [o.name for o in d.observations] == ["AN", "AY"]
    assert d.trim_limits == {"DES": (-2.9, 5.43), "DAS": (-4.0, 4.0), "DRS": (-3.25, 3.25), "THRSTX": (-1.0, 1.0)}
    assert d.additional_surfaces == []
    turn, level = d.cases
    assert (turn.option, turn.suboption) == ("level_turn", "alpha")
    assert turn.variables == [("H", 20000.0), ("MACH", 0.9), ("AN", 3.0), ("BETA", 0.0)]
    assert (level.option, level.suboption) == ("straight_level", "alpha")
    assert level.variables == [("H", 20000.0), ("MACH", 0.9), ("GAMMA", 10.0)]
    assert any("4.5000003+04" in r for r in d.restorations)


def test_restoration_rules():
    assert restore_numeric("4.5000003+04") == "4.500000E+04"
    assert restore_numeric("1.651OOOE+O5 1~879000E+05-5~20000OE+020. 0.") == "1.651000E+05 1.879000E+05-5.200000E+020. 0."
    assert restore_numeric("20000 .o") == "20000.0"
    assert restore_numeric("l.25*5") == "1.25.5"               # l is one, * a decimal point
    assert restore_numeric("1.2333+02") == "1.233E+02"          # only the 3 before the exponent is E
    assert match_option("WINDUP TURN") == "level_turn" and match_option("THRUST STABILIZED TURN") == \
        "thrust_stabilized_turn"
    assert match_option("UNTRIMMED") == "notrim" and match_option("SIDESLIP") == "beta"
    assert match_option("LEVEL FLIGHT") == "straight_level"


def test_unreadable_record_names_the_line():
    text = DECK.read_text().replace("-1.000000E+01 4.000000E+01", "ALPHA RANGE")
    with pytest.raises(DeckError, match="line 5"):
        parse_deck(text, "bad.deck")


def test_command_runs_appendix_f(tmp_path, capsys):
    out = tmp_path / "out.json"
    assert main(["linear", str(DECK), "--vehicle", "f15_linear", "--json", str(out), "--out", str(tmp_path)]) == 0
    listing = capsys.readouterr().out
    assert "CASE 1:  WINDUP TURN" in listing and "CASE 2:  LEVEL FLIGHT" in listing
    assert listing.count("TRIM ACHIEVED") == 2 and "STATIC MARGIN" in listing
    for ext in ("analysis", "der", "printer"):
        assert (tmp_path / f"appendix_f.{ext}").stat().st_size > 0
    data = json.loads(out.read_text())
    turn, level = data["cases"]
    assert turn["trim_achieved"] and level["trim_achieved"]
    assert set(turn["matrices"]) == {"A", "B", "D", "H", "F", "E"}
    a = turn["matrices"]["A"]
    assert a["rows"] == a["columns"] == ["ALPHA", "Q", "THETA", "V"]
    assert turn["matrices"]["B"]["columns"] == ["ELEVATOR", "THROTTLE", "SPEED BRAKE"]
    assert turn["matrices"]["H"]["rows"] == ["AN", "AY"]
    assert turn["trim"]["MACH"] == pytest.approx(0.9) and turn["trim"]["LOAD FACTOR"] == pytest.approx(3.0)
    assert np.degrees(turn["states"]["PHI"]) == pytest.approx(np.degrees(np.arccos(1 / 3.0)), abs=0.5)
    assert level["trim"]["GAMMA"] == pytest.approx(10.0, abs=1e-5)
    # LINEAR's trim-conditions block: every quantity under a named key with its unit, printed and in the JSON.
    from hsct_sim.tp2835.case import TRIM_CONDITIONS
    for case in (turn, level):
        assert set(case["trim_conditions"]) == set(case["trim_condition_units"]) == {k for k, *_ in TRIM_CONDITIONS}
        assert all(v is not None for v in case["trim_conditions"].values())
    blocks = [b.split("TRIM PARAMETERS")[0] for b in listing.split("TRIM CONDITIONS")[1:]]
    assert len(blocks) == 2
    for block in blocks:
        labels = [ln.split("=")[0].strip() for ln in block.splitlines() if " = " in ln]
        assert labels == [label for _, _, label, _ in TRIM_CONDITIONS]
    tc = turn["trim_conditions"]
    assert turn["trim_condition_units"]["equivalent_airspeed_kt"] == "kt"
    assert tc["load_factor"] == pytest.approx(3.0, abs=1e-8)                     # the deck's AN, as L / W
    assert tc["lift_lbf"] == pytest.approx(tc["CL"] * tc["dynamic_pressure_psf"] * 608.0, rel=1e-12)
    assert tc["lift_lbf"] / tc["weight_lbf"] == pytest.approx(tc["load_factor"], rel=1e-12)
    assert tc["weight_lbf"] < 45000.0 and tc["gravity_fps2"] < 32.17405        # weight and gravity at altitude
    assert tc["mach"] * tc["speed_of_sound_fps"] == pytest.approx(tc["true_velocity_fps"], rel=1e-12)
    assert tc["trim_sum_of_squares"] < 1e-12
    assert level["trim_conditions"]["gamma_deg"] == pytest.approx(10.0, abs=1e-5)
    # theta_dot = q cos(phi) - r sin(phi): the A row of THETA in the turn.
    ai = np.array(a["values"])
    assert ai[2, 1] == pytest.approx(np.cos(turn["states"]["PHI"]), rel=1e-6)
    # V_dot per unit throttle: two 24,000-lbf engines over the mass, along the body x axis.
    m = 45000.0 / 32.17405
    b = np.array(turn["matrices"]["B"]["values"])
    assert b[3, 1] == pytest.approx(48000.0 * np.cos(turn["states"]["ALPHA"]) * np.cos(turn["states"]["BETA"]) / m,
                                    rel=1e-5)
    # The analysis file holds the same A matrix.
    text = (tmp_path / "appendix_f.analysis").read_text().splitlines()
    k = text.index("A     4    4")
    assert np.array([[float(v) for v in row.split()] for row in text[k + 1:k + 5]]) == pytest.approx(ai, rel=1e-7)
    # The derivative file reads back with the deck's control names.
    from hsct_sim.tp2835.derivatives import read_derivative_file
    ders = read_derivative_file(tmp_path / "appendix_f.der")
    assert ders[0].derivatives["Cm"]["ELEVATOR"] == pytest.approx(-6.9528e-01, rel=1e-8)


@pytest.fixture(scope="module")
def f15():
    v = load_vehicle("f15_linear")
    m = AircraftModel(v, mass_properties(v.mass_sets, v.geometry, v.earth.g0_fps2, "appendix_f"))
    return m, interface_for("f15_linear", m.input_names, m.input_units, config_dir())


def test_generalized_formulation_reduces_to_standard(f15):
    m, itf = f15
    text = DECK.read_text()
    gen_deck = parse_deck(text.replace("4STAN RADI", "4NONS RADI").replace("2 STAN", "2 NONS"))
    gen = run_deck(m, gen_deck, itf)[0].matrices
    c, a1, b1 = gen["C"][2], gen["A"][2], gen["B"][2]
    # Selection without reduction: compare on the full LINEAR state set to invert C.
    full = parse_deck(text.replace("4STAN RADI\nALPHA\n, Q\nTHETA\nVEL",
                                   "12NONS RADI\nP\nQ\nR\nVEL\nALPHA\nBETA\nPHI\nTHETA\nPSI\nH\nX\nY")
                      .replace("2 STAN", "2 NONS"))
    fs = parse_deck(text.replace("4STAN RADI\nALPHA\n, Q\nTHETA\nVEL",
                                 "12STAN RADI\nP\nQ\nR\nVEL\nALPHA\nBETA\nPHI\nTHETA\nPSI\nH\nX\nY"))
    g_full, s_full = run_deck(m, full, itf)[0].matrices, run_deck(m, fs, itf)[0].matrices
    a = np.linalg.solve(g_full["C"][2], g_full["A"][2])
    assert a == pytest.approx(s_full["A"][2], abs=1e-9 * np.abs(s_full["A"][2]).max())
    h = g_full["H"][2] + g_full["G"][2] @ s_full["A"][2]
    assert h == pytest.approx(s_full["H"][2], abs=1e-9)
    assert g_full["F"][2] + g_full["G"][2] @ s_full["B"][2] == pytest.approx(s_full["F"][2], abs=1e-9)
    # C is the mass matrix: identity on the attitude and position rows.
    assert c.shape == a1.shape == (4, 4) and b1.shape == (4, 3)
    assert c[2, 2] == 1.0


def test_notrim_case_keeps_the_given_point(f15):
    m, itf = f15
    text = DECK.read_text()
    head = text[:text.index("I WINDUP TURN")]
    deck = parse_deck(head + "UNTRIMMED\nH 15000.0\nMACH 0.7\nALPHA 4.0\nTHETA 4.0\nELEVATOR -0.05\nTHROTTLE 0.4\nEND\n")
    r = run_deck(m, deck, itf)[0]
    assert r.trim.option == "notrim"
    assert np.degrees(r.state_values["ALPHA"]) == pytest.approx(4.0)
    assert r.state_values["H"] == 15000.0
    assert r.control_values["ELEVATOR"] == pytest.approx(-0.05) and r.control_values["THROTTLE"] == pytest.approx(0.4)


def test_control_step_cntinc_is_used_and_leaves_a_linear_model_unchanged(f15, monkeypatch):
    """A control record's CNTINC becomes that control's perturbation step (DC units / per_input); the
    F-15 example's aerodynamics are linear in the controls, so its B column must not change."""
    from hsct_sim.analysis import linearize as lin_mod
    m, itf = f15
    text = DECK.read_text()
    seen, original = [], lin_mod.linearize

    def spy(*args, **kwargs):
        seen.append(dict(kwargs.get("steps") or {}))
        return original(*args, **kwargs)
    monkeypatch.setattr(lin_mod, "linearize", spy)
    base = run_deck(m, parse_deck(text), itf)[0].matrices["B"][2]
    stepped = run_deck(m, parse_deck(text.replace("ELEVATOR 5", "ELEVATOR 5 DEGR 0.5")), itf)[0].matrices["B"][2]
    elevator = itf.location(5)
    assert any(s.get(elevator.inputs[0]) == pytest.approx(0.5 / abs(elevator.per_input)) for s in seen)
    np.testing.assert_allclose(stepped, base, rtol=1e-6, atol=1e-12)


def test_deck_weight_is_the_sea_level_weight_of_the_mass_set(tmp_path, capsys):
    """Record 2 is the sea-level weight (TP-2835 "Data Input"): a deck for another weight is refused, not run."""
    text = DECK.read_text().replace("4.5000003+04", "4.0000000E+04")
    bad = tmp_path / "heavy.deck"
    bad.write_text(text)
    assert main(["linear", str(bad), "--vehicle", "f15_linear", "--out", str(tmp_path)]) != 0
    assert "sea-level weight of 40000 lbf" in capsys.readouterr().err


@pytest.mark.parametrize("old, new, words", [
    ("6.080000E+02 4.280000E+01", "7.080000E+02 4.280000E+01", "record 2, S: the deck gives 708"),
    ("2.8700003+04 1.651OOOE+O5", "3.8700003+04 1.651OOOE+O5", "record 3, IX: the deck gives 38700"),
    ("-5~20000OE+020. 0.", "-5~20000OE+025. 0.", "record 3, IXY: the deck gives 5"),
    ("I 0. 0. 0. CCALC WILL CALCULATE CG CORRECTIONS", "I 0.5 0. 0.2 CG CORRECTIONS BY LINEAR",
     "record 4, DELX: the deck gives 0.5"),
    ("\nAN\n", "\nAN 10.0 0.0 -2.0\n", "record 8, observation AN: PARAM [10.0, 0.0, -2.0] is given"),
])
def test_deck_values_the_vehicle_contradicts_are_refused(tmp_path, capsys, old, new, words):
    """Issue 27: a deck with another S, Ix, Ixy, DELX or a sensor position on AN gave byte-identical .der files
    while the listing printed the deck's values."""
    text = DECK.read_text()
    assert old in text
    deck = tmp_path / "changed.deck"
    deck.write_text(text.replace(old, new, 1))
    assert main(["linear", str(deck), "--vehicle", "f15_linear", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert str(deck) in err and words in err, err
    assert not (tmp_path / "changed.der").exists()
