"""Issue 25 (campaign results): one definition of a figure, and grid values as the grid has them.

Measured on main 93fb286: sweep point 0 of cruise_envelope_sweep had sp_wn_rps = NaN but
q_short_period_frequency = 1.339 rad/s (its short period is two real roots: the flying qualities take the
equivalent second-order mode, the sweep took none), and its mach column read 0.600000000000011.
"""
from __future__ import annotations

import numpy as np

from hsct_sim.campaign.spec import load_campaign
from hsct_sim.campaign.sweep import run_points


def test_point_zero_short_period_is_the_qualities_one_and_the_grid_value_is_exact():
    spec = load_campaign("cruise_envelope_sweep")
    (row,), (entry,) = run_points(spec, [0])
    assert row["status"] == "ok" and entry is not None
    point = spec.grid_point(0)
    for key, value in point.items():
        assert row[key] == value, (key, row[key], value)         # 0.6, not 0.600000000000011
    # The same definition; the qualities' model is put in radians first (round-off apart).
    assert np.isfinite(row["sp_wn_rps"]) and np.isclose(row["sp_wn_rps"], row["q_short_period_frequency"], rtol=1e-9)
    assert np.isclose(row["sp_zeta"], row["q_short_period_damping_ratio"], rtol=1e-9) and row["sp_zeta"] >= 1.0


def test_results_parquet_carries_every_columns_unit(tmp_path):
    """Units were only name suffixes, none for the q_* and trim_* columns: each is in its Arrow field metadata."""
    import pyarrow.parquet as pq

    from hsct_sim.campaign.runner import run_campaign
    from hsct_sim.campaign.spec import parse_campaign
    from hsct_sim.campaign.units import column_unit
    raw = {"kind": "sweep", "name": "units_test", "vehicle": "refh", "mass": {"mass_set": "M01"},
           "flags": {"rigid": False, "tlimit": True, "rotation": False},
           "trim": {"option": "report_level", "targets": {"gamma_deg": 0.0, "psi_deg": 0.0}},
           "grid": {"mach": [0.9], "h_ft": [30000.0]}, "linmod": {"preferred": True, "degrees": True},
           "batch_size": 1, "point_metrics": "hsct_sim.analysis.qualities:sweep_point_metrics"}
    spec = parse_campaign(raw, "units.yaml")
    out = run_campaign(spec, tmp_path / "u", workers=1)
    schema = pq.read_schema(out)
    unit = {f.name: (f.metadata or {}).get(b"unit", b"").decode() for f in schema}
    assert unit["q_short_period_frequency"] == "rad/s" and unit["q_cap"] == "1/(g s^2)"
    assert unit["trim_DSTAB"] == "deg" and unit["trim_PLA1"] == "deg"
    assert unit["h_ft"] == "ft" and unit["sp_wn_rps"] == "rad/s" and unit["mach"] == "-" and unit["sp_zeta"] == "-"
    assert unit["static_margin_pmac"] == "% MAC" and unit["status"] == ""
    assert all(unit[n] for n in schema.names if n.startswith(("q_", "trim_"))), \
        [n for n in schema.names if n.startswith(("q_", "trim_")) and not unit[n]]
    assert column_unit("q_level_short_period_cap_A", {}) == "-"
    # The linear models: list columns, not YAML text (queryable as they are), read back whole.
    import pyarrow as pa

    from hsct_sim.campaign.runner import extra_table
    from hsct_sim.campaign.sweep import entry_of, point_linear_model
    extra = extra_table(spec, tmp_path / "u")
    assert extra.schema.field("model_A").type == pa.list_(pa.list_(pa.float64()))
    assert extra.schema.field("model_state_names").type == pa.list_(pa.string())
    (row,) = extra.to_pylist()
    entry = entry_of(row)
    model = point_model_of(spec)
    lm = point_linear_model(spec, model, np.array(entry["x"]), np.array(entry["u"]))
    assert np.array_equal(np.array(entry["model"]["A"]), lm.A) and entry["point"] == spec.grid_point(0)


def point_model_of(spec):
    from hsct_sim.campaign.sweep import point_model
    return point_model(spec, spec.grid_point(0))
