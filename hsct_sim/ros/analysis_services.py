"""Trim, linearization and flying qualities for the services: plain values in, plain values out (no ROS import).

Calls :func:`hsct_sim.analysis.trim.trim`, :func:`hsct_sim.analysis.linearize.linearize` and
:func:`hsct_sim.analysis.qualities.assess_operating_point`.
Every failure is an
:class:`AnalysisError` whose message says what was wrong; nothing non-finite
is returned as a success.
"""
from __future__ import annotations

import math

import numpy as np

from ..analysis import linearize as linearize_lib
from ..analysis import qualities as qualities_lib
from ..analysis import trim as trim_lib
from ..analysis.trim_options import OPTIONS as TRIM_OPTIONS
from ..core.errors import HsctSimError


class AnalysisError(HsctSimError, ValueError):
    pass


def _finite_numbers(pairs: dict, what: str) -> dict:
    out = {}
    for k, v in pairs.items():
        if not isinstance(k, str) or not k:
            raise AnalysisError(f"{what}: names must be non-empty text, got {k!r}")
        if isinstance(v, str):
            out[k] = v
            continue
        v = float(v)
        if not math.isfinite(v):
            raise AnalysisError(f"{what}: {k} = {v} is not finite")
        out[k] = v
    return out


def pairs(names, values, what: str) -> dict:
    """A dict from parallel name/value lists, checking sizes and duplicates."""
    names, values = list(names), list(values)
    if len(names) != len(values):
        raise AnalysisError(f"{what}: wrong size: {len(names)} names but {len(values)} values")
    if len(set(names)) != len(names):
        raise AnalysisError(f"{what}: a name is given twice in {names}")
    return dict(zip(names, values))


def run_trim(model, option: str, targets: dict, fixed_inputs: dict | None = None, limits: dict | None = None,
             tolerance: dict | None = None, max_iterations: int | None = None, time_limit_s: float | None = None,
             gearing: str | None = None, x_guess=None, u_guess=None) -> dict:
    """Trim; return a dict of the result's fields with x, u in model order, or raise AnalysisError.

    ``tolerance``: constraint name -> tolerance; ``x_guess``/``u_guess`` seed the solver (position, heading,
    initial values), as :func:`hsct_sim.analysis.trim.trim` takes them.
    """
    if option not in TRIM_OPTIONS:
        raise AnalysisError(f"unknown trim option {option!r}; options are {', '.join(TRIM_OPTIONS)}")
    targets = _finite_numbers(targets or {}, "targets")
    fixed = _finite_numbers(fixed_inputs or {}, "fixed inputs")
    for name in fixed:
        if name not in model.input_names:
            raise AnalysisError(f"fixed inputs: unknown input {name!r}; inputs are {', '.join(model.input_names)}")
    lims = {}
    for name, (lo, hi) in (limits or {}).items():
        lo, hi = float(lo), float(hi)
        if math.isnan(lo) or math.isnan(hi) or lo > hi:
            raise AnalysisError(f"limits: {name} = [{lo}, {hi}] is not an interval")
        lims[name] = (lo, hi)
    for name, tol in (tolerance or {}).items():
        if not (math.isfinite(tol) and tol > 0):
            raise AnalysisError(f"tolerance of {name} must be a positive number, got {tol}")
    if time_limit_s is not None and not (math.isfinite(time_limit_s) and time_limit_s > 0):
        raise AnalysisError(f"time_limit_s must be a positive number, got {time_limit_s}")
    for what, guess, n in (("state", x_guess, model.n_states), ("input", u_guess, model.n_inputs)):
        if guess is not None and (np.size(guess) != n or not np.all(np.isfinite(guess))):
            raise AnalysisError(f"{what} guess must be {n} finite numbers")
    kwargs = {"fixed_inputs": fixed, "limits": lims}
    if tolerance:
        kwargs["tolerance"] = dict(tolerance)
    if max_iterations is not None:
        kwargs["max_iterations"] = int(max_iterations)
    if time_limit_s is not None:
        kwargs["time_limit_s"] = float(time_limit_s)
    if gearing:
        kwargs["gearing"] = gearing
    try:
        request = trim_lib.TrimRequest(option, targets, **kwargs)
        result = trim_lib.trim(model, request, x_guess, u_guess)
    except Exception as exc:  # the library's own validation and numerical failures
        raise AnalysisError(f"trim failed: {type(exc).__name__}: {exc}") from None
    x = _in_model_order(np.asarray(result.x, float).reshape(-1), tuple(result.state_names), model.state_names, "state")
    u = _in_model_order(np.asarray(result.u, float).reshape(-1), tuple(result.input_names), model.input_names, "input")
    converged, message = result.converged, result.message
    if converged and not (np.all(np.isfinite(x)) and np.all(np.isfinite(u))):
        converged = False
        message = f"trim returned non-finite values; {message}"
    return {
        "converged": converged, "message": message, "x": x, "u": u,
        "iterations": result.iterations, "suboption": result.suboption,
        "residuals": _float_dict(result.residuals),
        "residual_units": {str(k): str(v) for k, v in result.residual_units.items()},
        "at_limits": [str(s) for s in result.at_limits], "ineffective": [str(s) for s in result.ineffective],
        "trim_parameters": _float_dict(result.trim_parameters), "outputs": _float_dict(result.outputs),
    }


def run_linearize(model, x0, u0, states=None, inputs=None, outputs=None, formulation: str = "",
                  preferred: bool = False, degrees: bool = False, steps: dict | None = None,
                  one_sided: bool = False) -> dict:
    """Linearize; return matrices (2-D arrays) with names and units, or raise AnalysisError."""
    x0, u0 = _operating_point(model, x0, u0)
    for what, names, known in (("states", states, model.state_names), ("inputs", inputs, model.input_names)):
        unknown = [n for n in (names or ()) if n not in known]
        if unknown:
            raise AnalysisError(f"{what}: unknown {', '.join(map(repr, unknown))}; known are {', '.join(known)}")
    kwargs = dict(states=list(states) if states else None, inputs=list(inputs) if inputs else None,
                  outputs=list(outputs) if outputs else None, preferred=bool(preferred), degrees=bool(degrees),
                  one_sided=bool(one_sided))
    if steps:
        for name, h in steps.items():
            if name not in model.state_names and name not in model.input_names:
                raise AnalysisError(f"steps: unknown state or input {name!r}")
            if not (math.isfinite(h) and h > 0):
                raise AnalysisError(f"steps: {name} = {h} must be a positive finite number")
        kwargs["steps"] = {k: float(v) for k, v in steps.items()}
    if formulation:
        kwargs["formulation"] = formulation
    try:
        lm = linearize_lib.linearize(model, x0, u0, **kwargs)
    except Exception as exc:
        raise AnalysisError(f"linearize failed: {type(exc).__name__}: {exc}") from None
    out = {"formulation": lm.formulation}
    for key, v in (("A", lm.A), ("B", lm.B), ("C", lm.C), ("D", lm.D), ("E", lm.E), ("G", lm.G)):
        m = np.zeros((0, 0)) if v is None else np.atleast_2d(np.asarray(v, float))   # E, G: generalized form only
        if not np.all(np.isfinite(m)):
            raise AnalysisError(f"linearize returned a non-finite {key} matrix")
        out[key] = m
    for key, names in (("state_names", lm.state_names), ("input_names", lm.input_names),
                       ("output_names", lm.output_names), ("state_units", lm.state_units),
                       ("input_units", lm.input_units), ("output_units", lm.output_units)):
        out[key] = [str(s) for s in names]
    for key, v in (("x0", lm.x0), ("u0", lm.u0), ("y0", lm.y0)):
        out[key] = np.asarray(v, float).reshape(-1)
    n, m_, p = len(out["state_names"]), len(out["input_names"]), len(out["output_names"])
    if out["A"].size and out["A"].shape != (n, n):
        raise AnalysisError(f"linearize returned A of shape {out['A'].shape} for {n} states")
    out["shape"] = (n, m_, p)
    return out


def _operating_point(model, x0, u0):
    x0 = np.asarray(x0, float).reshape(-1)
    u0 = np.asarray(u0, float).reshape(-1)
    if x0.size != model.n_states:
        raise AnalysisError(f"x0: wrong size: {x0.size} values for {model.n_states} states")
    if u0.size != model.n_inputs:
        raise AnalysisError(f"u0: wrong size: {u0.size} values for {model.n_inputs} inputs")
    if not (np.all(np.isfinite(x0)) and np.all(np.isfinite(u0))):
        raise AnalysisError("operating point x0/u0 is not finite")
    return x0, u0


def run_qualities(model, x0, u0, category: str = "") -> dict:
    """Flying qualities at (x0, u0) for one Flight Phase Category ("" = "B"): parallel lists, levels 0 = not assessed."""
    category = category or "B"
    if category not in qualities_lib.CATEGORIES:
        raise AnalysisError(f"category must be one of {', '.join(qualities_lib.CATEGORIES)}, got {category!r}")
    x0, u0 = _operating_point(model, x0, u0)
    try:
        q = qualities_lib.assess_operating_point(model, x0, u0, (category,))[category]
    except Exception as exc:
        raise AnalysisError(f"qualities failed: {type(exc).__name__}: {exc}") from None
    figures, levels = list(q.figures.values()), list(q.assessments.values())
    return {"category": category, "figure_names": [f.name for f in figures], "figure_units": [f.unit for f in figures],
            "figure_values": [float(f.value) for f in figures], "criterion_names": [a.criterion for a in levels],
            "levels": [0 if a.level is None else int(a.level) for a in levels],
            "criterion_notes": [f"{a.requirement} [{a.reference}]" + (f"; {a.note}" if a.note else "") for a in levels],
            "identification": list(q.identification), "qualities": q}


def _in_model_order(values, names, model_names, what):
    if names == tuple(model_names) or not names:
        if values.size != len(model_names):
            raise AnalysisError(f"trim returned {values.size} {what} values for {len(model_names)} {what}s")
        return values
    if set(names) != set(model_names) or len(names) != values.size:
        raise AnalysisError(f"trim returned {what}s {names}, not the model's")
    return np.array([values[names.index(n)] for n in model_names])


def _float_dict(d: dict) -> dict:
    """The numeric entries of a result dict as floats (a dict of the library's may carry a text entry)."""
    out = {}
    for k, v in d.items():
        try:
            out[str(k)] = float(np.asarray(v, float).reshape(-1)[0])
        except (TypeError, ValueError, IndexError):
            continue
    return out
