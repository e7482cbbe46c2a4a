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
