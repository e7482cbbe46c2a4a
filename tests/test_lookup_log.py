"""Table lookups outside their grids are logged by whoever made them: a run's stepper, not a trim beside it.

Measured before: the dynamics node's analysis thread trims and linearizes on the model the running
simulation steps, and the stepper's excursion report was read off the tables' shared counters (and a
process-global total), so a trim at 24 deg alpha showed up in the run's report as the run's own, written
from two threads at once.  Now each run's :class:`~hsct_sim.core.lookup_log.LookupLog` is fed only by its
own compiled calls.
"""
import threading

import numpy as np

from hsct_sim.analysis.linearize import linearize
from hsct_sim.analysis.trim import TrimRequest, trim
from hsct_sim.sim.scenario import load_scenario
from hsct_sim.sim.stepper import SimEngine


def _analysis_outside_the_grid(model, u):
    """A trim and a linear model at 24 deg alpha, above the aero tables' 20 deg edge."""
    try:
        point = trim(model, TrimRequest("straight_level", {"alpha_deg": 24.0, "h_ft": 20000.0, "gamma_deg": 0.0}),
                     u_guess=u)
        x = point.x
    except Exception:            # whether it converges is not the question here
        x = None
    if x is None or not np.all(np.isfinite(x)):
        return
    linearize(model, x, point.u)


def test_trim_and_linearize_on_another_thread_leave_the_runs_report_alone():
    engine = SimEngine(load_scenario("yaw_doublet"))
    model = engine.model
    before = sum(model.table_out_of_range_counts().values())
    analysis = threading.Thread(target=_analysis_outside_the_grid, args=(model, engine.initial_u))
    analysis.start()
    while analysis.is_alive() or engine.k < 200:
        engine.evaluation()
        engine.step()
    analysis.join()
    assert sum(model.table_out_of_range_counts().values()) > before      # the analysis did go outside the grid
    assert engine.stepper.excursions.report() == []                      # the check case stays inside it
    assert engine.stepper.excursions.total == 0


def test_the_runs_own_lookups_outside_the_grid_are_in_its_log_with_how_they_were_taken():
    sc = load_scenario("yaw_doublet")
    engine = SimEngine(sc)
    x = engine.x.copy()
    alpha = np.radians(24.0)
    vt = float(np.hypot(x[0, 0], x[0, 2]))
    x[0, 0], x[0, 2] = vt * np.cos(alpha), vt * np.sin(alpha)
    engine.reset(x[0], engine.initial_u)
    before = dict(engine.model.table_out_of_range_counts())
    for _ in range(3):
        engine.evaluation()
        engine.step()
    report = engine.stepper.excursions.report()
    alpha_rows = [r for r in report if r["input"].startswith("alpha") and "CL_basic" in r["tables"]]
    assert alpha_rows and alpha_rows[0]["seen"][1] > 20.0 and alpha_rows[0]["beyond"] == "clamped"
    assert alpha_rows[0]["first_t_s"] == 0.0
    assert engine.model.table_out_of_range_counts() == before             # nothing on the shared counters
