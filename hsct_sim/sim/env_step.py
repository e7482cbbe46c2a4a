"""One environment step of N aircraft in one compiled call: the Gymnasium environments' step (:mod:`hsct_sim.gym`).

An environment step, under the sampling contract of :mod:`hsct_sim.control.interface`, holds the action a_k
over [t_k, t_k + dt) and returns what a law would see at step k+1: the state x_{k+1} and the outputs computed
at x_{k+1} with a_k held.  :func:`env_step_call` does both for every aircraft in one call: the commanded
inputs (the action in its inputs, the others held) limited to their travel, the step taken
(:func:`hsct_sim.sim.fixed_step.advance_aircraft`, Euler or RK4), the model evaluated at the new state with
the same inputs, and the observed signals gathered.  The inputs, wind and gust go in and out of the rows of
:func:`hsct_sim.sim.fixed_step.step_row_layout`, so that the call takes few arguments (numba unboxes each)
and allocates nothing.
"""
from __future__ import annotations

import numba
import numpy as np

from ..core.compiled import bound_call, serial_and_parallel
from ..vehicle.model_kernel import (
    MH_INPUT_LIMITS,
    MH_N_OUTPUTS,
    MH_N_STATES,
    PARALLEL_FROM_AIRCRAFT,
    evaluate_aircraft,
    for_vehicle,
)
from ..vehicle.propulsion.kernels import clip
from .fixed_step import advance_aircraft, step_row_layout


def signal_columns(model, sources) -> np.ndarray:
    """The kernels' column of each signal source (:func:`hsct_sim.core.signals.measured_signals`' values): a
    state index as is, a model output n_states plus its column in the model's output rows."""
    columns = model.output_dict(np.arange(model.n_outputs, dtype=float)[None, :])
    return np.array([s if isinstance(s, int) else model.n_states + int(columns[s][0]) for s in sources],
                    dtype=np.int64)


#: What :func:`_env_step` returns (bits): an aircraft's step failed; an action was not finite.
ENV_STEP_FAILED, ENV_ACTION_NOT_FINITE = 1, 2
#: An aircraft's status that says its row holds no evaluation to start from (set at reset).
ENV_NO_EVALUATION = -3


def _env_step(x, a_index, rows, fdata, idata, dispersion, method, dt_s, obs_src, obs, status, counts, seen, steps,
              action):
    """Step each aircraft ``x`` (n, n_states) with its row of ``rows``' commanded inputs, ``action`` (n, n_actions)
    in the inputs ``a_index``; then ``obs`` (n, len(obs_src)) holds the signals at the new state: ``obs_src[i]``
    a state index, or n_states plus an output column.  ``status`` (n,): 0, or the aircraft's failure
    (:func:`advance_aircraft`; -2: an action not finite), its state then left at the step's start; given non-zero,
    the row's evaluation is not taken (:data:`ENV_NO_EVALUATION`, after a reset).  ``steps`` (n,): each
    aircraft's count of steps taken, one added for each that stepped.  Returns the ``ENV_*`` bits.

    An aircraft whose applied inputs are those of its last step, from the state that step ended in (its status 0),
    starts from that step's evaluation for the observations, which is the model at this state and inputs: one
    evaluation a step while the inputs are held, two when they change.
    """
    u_cmd, wind, gust, u, xdot, x_new, out, m_total, ws, _ = step_row_layout(idata)
    n_in, n_st, n_out = u - u_cmd - 6, idata[MH_N_STATES], idata[MH_N_OUTPUTS]
    lim = idata[MH_INPUT_LIMITS]
    failed = 0
    not_finite = 0
    for a in numba.prange(x.shape[0]):
        row = rows[a]
        s = 0
        for i in range(a_index.shape[0]):
            row[u_cmd + a_index[i]] = action[a, i]
            if not np.isfinite(action[a, i]):
                s = -2
        evaluated = status[a] == 0          # the row's evaluation is at (x, u) if neither changed
        for i in range(n_in):
            v = clip(row[u_cmd + i], fdata[lim + i], fdata[lim + n_in + i])
            evaluated = evaluated and v == row[u + i]
            row[u + i] = v
        for i in range(n_st):
            evaluated = evaluated and x[a, i] == row[x_new + i]
        disp = dispersion[a % dispersion.shape[0]]
        m = row[m_total:m_total + 36].reshape((6, 6))
        if s == 0:
            s = advance_aircraft(x[a], row[u:u + n_in], row[wind:wind + 3], row[gust:gust + 3], fdata, idata, disp,
                                 method, dt_s, False, evaluated, row[xdot:xdot + n_st], row[x_new:x_new + n_st],
                                 row[out:out + n_out], m, counts[a], seen[a], row[ws:])
        if s == 0:
            s = evaluate_aircraft(row[x_new:x_new + n_st], row[u:u + n_in], row[wind:wind + 3], row[gust:gust + 3],
                                  fdata, idata, disp, True, row[xdot:xdot + n_st], row[out:out + n_out], m,
                                  counts[a], seen[a], row[ws:])
        status[a] = s
        if s != 0:
            failed += 1
            not_finite += s == -2
            continue
        for i in range(n_st):
            x[a, i] = row[x_new + i]
        steps[a] += 1
        for i in range(obs_src.shape[0]):
            j = obs_src[i]
            obs[a, i] = x[a, j] if j < n_st else row[out + j - n_st]
    return (ENV_STEP_FAILED if failed else 0) | (ENV_ACTION_NOT_FINITE if not_finite else 0)


_SIGNATURE = ("int64(float64[:, ::1], int64[:], float64[:, ::1], float64[:], int64[:], float64[:, :], int64, float64, "
              "int64[:], float64[:, ::1], int64[:], int64[:, :], float64[:, :, :], int64[:], float64[:, :])")
env_step_serial, env_step_parallel = serial_and_parallel(_SIGNATURE, _env_step, "env_step")


def env_step_call(x, a_index, rows, fdata, idata, dispersion, method, dt_s, obs_src, obs, status, counts, seen,
                  steps):
    """The compiled :func:`_env_step` for the aircraft ``x`` of the vehicle ``idata`` packs (over the cores from
    :data:`PARALLEL_FROM_AIRCRAFT` aircraft) with these arrays, which it updates in place: ``call(action)`` once a
    step, ``action`` a float64 array (n, n_actions); returns the ``ENV_*`` bits."""
    kernel = env_step_parallel if x.shape[0] >= PARALLEL_FROM_AIRCRAFT else env_step_serial
    return bound_call(for_vehicle(kernel, idata).compiled(), x, a_index, rows, fdata, idata, dispersion, method, dt_s,
                      obs_src, obs, status, counts, seen, steps)
