"""The DAVE-ML reader: the NESC F-16 files verify against their own check cases; bad files are refused with
the file, element and line named; the compiled program computes what the MathML and the tables say."""
from __future__ import annotations

import math

import numpy as np
import pytest

from hsct_sim.core.config_io import config_dir
from hsct_sim.vehicle.daveml import DaveMLError, conversion, read_daveml

F16 = config_dir() / "daveml" / "F16"


def test_shipped_f16_files_pass_every_static_shot():
    """S-119 check cases, evaluated by the compiled program at load: 16 in the aero file, 9 in the engine's."""
    assert len(read_daveml(F16 / "F16_aero.dml").shots) == 16
    assert len(read_daveml(F16 / "F16_prop.dml").shots) == 9
    for name in ("F16_inertia", "F16_control", "F16_gnc"):
        assert read_daveml(F16 / f"{name}.dml").shots == []


def test_a_changed_table_entry_is_refused_naming_shot_variable_expected_and_computed(tmp_path):
    text = (F16 / "F16_aero.dml").read_text()
    # CX(el = 0, alpha = 5 deg), the value the "Nominal" shot reads
    row = "-.022,-.020,-.021,-.004,.032,"
    assert text.count(row) == 1
    bad = tmp_path / "aero.dml"
    bad.write_text(text.replace(row, "-.022,-.020,-.021,-.005,.032,"))
    with pytest.raises(DaveMLError) as err:
        read_daveml(bad)
    msg = str(err.value)
    assert "'Nominal'" in msg and "aeroBodyForceCoefficient_X" in msg
    assert "expected -0.004" in msg and "computed -0.005" in msg and str(bad) in msg


def test_thrust_interpolates_between_the_tables_as_the_file_says():
    """PLA 75 % is halfway between MIL and MAX (12,680 and 20,000 lbf at Mach 0, sea level); PLA 25 % halfway
    between idle and MIL; a point between breakpoints is bilinear in the tables' own values."""
    prop = read_daveml(F16 / "F16_prop.dml")
    out = prop.evaluate({"powerLeverAngle": np.array([75.0, 25.0, 50.0]), "altitudeMSL": np.array([0.0, 0.0, 5000.0]),
                         "mach": np.array([0.0, 0.0, 0.1])}, rows=3)
    mil = 0.25 * (12680 + 9150 + 12680 + 9150)
    assert out["FEX"] == pytest.approx([(12680 + 20000) / 2, (1060 + 12680) / 2, mil], rel=1e-12)


def test_mass_model_moves_the_cg_from_the_mrc():
    inertia = read_daveml(F16 / "F16_inertia.dml")
    out = inertia.evaluate({"vrsPositionOfCM": 25.0})
    assert out["DXCG"] == pytest.approx(0.01 * 11.32 * (35 - 25), rel=1e-12)
    assert inertia.variable("totalMass").units == "slug"


def test_units_convert_by_dimension_and_refuse_across_dimensions():
    assert conversion("deg", "rad") == pytest.approx(math.pi / 180)
    assert conversion("ft_s", "nmi_h") == pytest.approx(3600 * 0.3048 / 1852)
    assert conversion("slugft2", "kgm2") == pytest.approx(14.593902937 * 0.3048 ** 2, rel=1e-9)
    assert conversion("pct", "frac") == pytest.approx(0.01)
    assert conversion("deg", "ft") is None and conversion("rad", "nd") is None and conversion("furlong", "ft") is None


# --- bad files ------------------------------------------------------------------------------------------

def _dml(tmp_path, body: str, name="m.dml"):
    path = tmp_path / name
    path.write_text('<?xml version="1.0"?>\n<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">\n'
                    '<fileHeader name="test"/>\n' + body + "\n</DAVEfunc>\n")
    return path


_M = '<math xmlns="http://www.w3.org/1998/Math/MathML">{}</math>'
_X = '<variableDef name="x" varID="x" units="deg"><isInput/></variableDef>\n'


def _calc(var_id, expr, units="nd"):
    return f'<variableDef name="{var_id}" varID="{var_id}" units="{units}"><calculation>{_M.format(expr)}' \
           f'</calculation></variableDef>\n'


def _refused(path, *parts):
    with pytest.raises(DaveMLError) as err:
        read_daveml(path)
    msg = str(err.value)
    for p in parts:
        assert p in msg, msg
    return err.value


def test_missing_variable_is_refused_with_file_element_and_line(tmp_path):
    path = _dml(tmp_path, _X + _calc("y", "<apply><plus/><ci>x</ci><ci>nosuch</ci></apply>"))
    err = _refused(path, str(path), "<ci>", "'nosuch'")
    assert err.line == 5


def test_unsupported_mathml_element_is_refused(tmp_path):
    path = _dml(tmp_path, _X + _calc("y", "<apply><factorial/><ci>x</ci></apply>"))
    err = _refused(path, "<factorial>", "not supported")
    assert err.line == 5


def _table(tmp_path, bp_units, bp_vals, data, extrapolate="neither"):
    """A one-table file: y(x) on breakpoints ``bp_vals`` in ``bp_units``; the table element is on line 8."""
    return _dml(tmp_path, _X + '<variableDef name="y" varID="y" units="nd"/>\n'
                f'<breakpointDef bpID="B" units="{bp_units}"><bpVals>{bp_vals}</bpVals></breakpointDef>\n'
                f'<function name="f"><independentVarRef varID="x" extrapolate="{extrapolate}"/>'
                '<dependentVarRef varID="y"/><functionDefn>\n<griddedTableDef name="T"><breakpointRefs>'
                f'<bpRef bpID="B"/></breakpointRefs><dataTable>{data}</dataTable></griddedTableDef></functionDefn>'
                '</function>')


def test_breakpoints_whose_units_do_not_convert_are_refused(tmp_path):
    err = _refused(_table(tmp_path, "ft", "0, 1", "1, 2"), "<breakpointDef>", "'ft'", "'deg'")
    assert err.line == 6


def test_breakpoints_in_other_units_are_converted(tmp_path):
    m = read_daveml(_table(tmp_path, "rad", "0, 0.5", "0, 1", extrapolate="both"))
    assert m.evaluate({"x": math.degrees(0.25)})["y"] == pytest.approx(0.5)
    assert m.evaluate({"x": math.degrees(1.0)})["y"] == pytest.approx(2.0)     # extrapolate="both"


def test_table_without_extrapolation_holds_its_edge(tmp_path):
    m = read_daveml(_table(tmp_path, "deg", "0, 10", "1, 2"))
    assert m.evaluate({"x": 30.0})["y"] == pytest.approx(2.0) and m.evaluate({"x": -5.0})["y"] == pytest.approx(1.0)


def test_table_size_not_matching_its_breakpoints_is_refused(tmp_path):
    err = _refused(_table(tmp_path, "deg", "0, 1, 2", "1, 2"), "<griddedTableDef>", "2 values", "call for 3")
    assert err.line == 8


def test_cycle_among_calculations_is_refused(tmp_path):
    path = _dml(tmp_path, _X + _calc("a", "<apply><plus/><ci>x</ci><ci>b</ci></apply>")
                + _calc("b", "<apply><times/><cn>2</cn><ci>a</ci></apply>"))
    _refused(path, "cycle", "a -> b -> a")


def test_undefined_variable_and_missing_units_are_refused(tmp_path):
    _refused(_dml(tmp_path, '<variableDef name="z" varID="z" units="nd"/>'), "'z' has no value")
    _refused(_dml(tmp_path, '<variableDef name="z" varID="z" initialValue="1"/>', "u.dml"), "no units attribute")


def test_mathml_subset_evaluates_as_mathematics(tmp_path):
    exprs = {
        "a": ("<apply><minus/><apply><power/><ci>x</ci><cn>2</cn></apply><cn>1</cn></apply>", lambda x: x * x - 1),
        "b": ("<apply><max/><apply><sin/><ci>x</ci></apply><apply><abs/><cn>-0.25</cn></apply></apply>",
              lambda x: max(math.sin(x), 0.25)),
        "c": ("<piecewise><piece><cn>1</cn><apply><and/><apply><gt/><ci>x</ci><cn>0</cn></apply>"
              "<apply><not/><apply><geq/><ci>x</ci><cn>2</cn></apply></apply></apply></piece>"
              "<otherwise><cn>-1</cn></otherwise></piecewise>", lambda x: 1.0 if 0 < x < 2 else -1.0),
        "d": ('<apply><csymbol definitionURL="http://daveml.org/function_spaces.html#atan2">atan2</csymbol>'
              "<ci>x</ci><cn>-1</cn></apply>", lambda x: math.atan2(x, -1)),
        "e": ("<apply><log/><logbase><cn>2</cn></logbase><apply><exp/><ci>x</ci></apply></apply>",
              lambda x: x / math.log(2)),
        "f": ("<apply><root/><degree><cn>3</cn></degree><apply><plus/><ci>x</ci><cn>10</cn></apply></apply>",
              lambda x: (x + 10) ** (1 / 3)),
    }
    body = _X.replace('units="deg"', 'units="nd"') + "".join(_calc(k, e) for k, (e, _) in exprs.items())
    m = read_daveml(_dml(tmp_path, body))
    for x in (-0.7, 0.3, 1.5, 2.5):
        out = m.evaluate({"x": x})
        for k, (_, fn) in exprs.items():
            assert out[k] == pytest.approx(fn(x), rel=1e-12, abs=1e-15), (k, x)
