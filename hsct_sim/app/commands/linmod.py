"""hsct-sim linmod: linear model of the Reference H model at a scenario point or a trimmed case (report chapter 10)."""
from __future__ import annotations

import warnings

import numpy as np

from ...core.config_io import InputWarning

HELP = "linear model (central differences, preferred states, degrees) at a scenario or trimmed case; print modes"


def _names(text):
    return None if text is None else [s.strip() for s in text.split(",") if s.strip()]


def add_arguments(parser) -> None:
    src = parser.add_mutually_exclusive_group()
    src.add_argument("--scenario", help="linearize at a scenario's initial state and controls (e.g. supersonic_cruise)")
    src.add_argument("--case", help="trim a case file (config/cases) first, then linearize at the trim")
    parser.add_argument("--preferred", action="store_true", help="preferred states and outputs, eqs. [RH 10.1-10.20]")
    parser.add_argument("--degrees", action="store_true", help="angles in degrees, eqs. [RH 10.21-10.34]")
    parser.add_argument("--generalized", action="store_true", help="LINEAR's generalized form E x' = A'x + B'u")
    parser.add_argument("--one-sided", action="store_true", help="forward differences like the unmodified linmod")
    parser.add_argument("--states", help="comma-separated states to keep (default all)")
    parser.add_argument("--inputs", help="comma-separated inputs to keep (default all)")
    parser.add_argument("--outputs", help="comma-separated outputs (states, '<state>_dot' or model outputs)")
    parser.add_argument("--mat", help="write A, B, C, D and the names to a MATLAB .mat file")
    parser.add_argument("--json", help="write the linear model as JSON")
    parser.add_argument("--print-matrices", action="store_true", help="print A and B with row/column names")


# Beyond these the point is not an equilibrium: the linear model describes a transient, not small motions about
# a flight condition (trim tolerances are far tighter; these allow a hand-set scenario point).
_MAX_ACCEL_FPS2, _MAX_ANGULAR_ACCEL_RPS2 = 0.05, 1e-3


def equilibrium_report(model, x0, u0) -> dict:
    """The state derivatives of the rigid body's velocities and rates at (x0, u0), and a warning text when
    they are too large for an equilibrium ("" when not)."""
    ev = model.evaluate(np.asarray(x0, float)[None], np.asarray(u0, float)[None], want_outputs=False)
    names = ("u", "v", "w", "p", "q", "r")
    units = ("ft/s^2",) * 3 + ("rad/s^2",) * 3
    xd = {n: float(ev.xdot[0, model.state_index(n)]) for n in names}
    residuals = {f"{n}_dot [{un}]": xd[n] for n, un in zip(names, units)}
    big = [f"{n}_dot = {xd[n]:.4g} {un}" for n, un in zip(names, units)
           if abs(xd[n]) > (_MAX_ACCEL_FPS2 if un == "ft/s^2" else _MAX_ANGULAR_ACCEL_RPS2)]
    warning = (f"the point is not an equilibrium ({', '.join(big)}): the linear model is of a transient; trim first "
               "(--case, or hsct-sim trim)" if big else "")
    return {"residuals": residuals, "warning": warning}


def _matrix(m, rows, cols) -> str:
    w = 11
    lines = [" " * 12 + "".join(f"{c[:w - 1]:>{w}}" for c in cols)]
    for r, row in zip(rows, m):
        lines.append(f"{r[:11]:<12}" + "".join(f"{v:{w}.4g}" for v in row))
    return "\n".join(lines)


def run(args) -> int:
    from ...analysis.linearize import linearize
    from ...analysis.modes import mode_table
    from ..workflows import operating_point
    point = operating_point(args.case, None if args.case else (args.scenario or "supersonic_cruise"))
    if point.trim_summary:
        print(point.trim_summary)
    if not point.converged:
        print(point.message)
        return 1
    model, x0, u0, opts, where = point.model, point.x, point.u, dict(point.linmod), point.where
    opts.setdefault("preferred", False)
    opts.setdefault("degrees", False)
    opts["preferred"] = opts["preferred"] or args.preferred
    opts["degrees"] = opts["degrees"] or args.degrees
    if args.generalized:
        opts["formulation"] = "generalized"
    for key, text in (("states", args.states), ("inputs", args.inputs), ("outputs", args.outputs)):
        if text is not None:
            opts[key] = _names(text)
    before = model.table_out_of_range_counts()
    point = equilibrium_report(model, x0, u0)
    lm = linearize(model, x0, u0, one_sided=args.one_sided, **opts)
    clamped = {k: v - before.get(k, 0) for k, v in model.table_out_of_range_counts().items() if v - before.get(k, 0)}
    lm.meta = {**lm.meta, "residual_accelerations": point["residuals"], "table_lookups_outside": clamped}
    print(f"linear model at {where}: {len(lm.state_names)} states, {len(lm.input_names)} inputs, "
          f"{len(lm.output_names)} outputs, {lm.formulation} form, "
          f"{'preferred' if opts['preferred'] else 'body-axis'} states, {'degrees' if opts['degrees'] else 'radians'}")
    print("states: " + ", ".join(f"{n} [{u}]" for n, u in zip(lm.state_names, lm.state_units)))
    print("outputs: " + ", ".join(f"{n} [{u}]" for n, u in zip(lm.output_names, lm.output_units)))
    if args.print_matrices:
        print("A =\n" + _matrix(lm.A, lm.state_names, lm.state_names))
        print("B =\n" + _matrix(lm.B, lm.state_names, lm.input_names))
    print("residual accelerations at the point: " + ", ".join(f"{k} = {v:.4g}" for k, v in point["residuals"].items()))
    if point["warning"]:
        warnings.warn(point["warning"], InputWarning, stacklevel=1)
    if clamped:
        warnings.warn(f"data tables were evaluated outside their grids at the point or its "
                      f"perturbations: {clamped}; the derivatives there are those of the tables' edge or extrapolation",
                      InputWarning, stacklevel=1)
    print("modes:")
    print(mode_table(lm))
    if args.mat:
        lm.to_mat(args.mat)
    if args.json:
        lm.to_json(args.json)
    return 0
