"""Fixed-step integration in compiled code: many steps of a batch of aircraft in one call.

:func:`run_steps` takes the steps a :class:`hsct_sim.sim.stepper.Stepper` takes,
with the same arithmetic (the step rule is documented there): at each step the
Dryden gust is drawn (if on) from the run's pre-drawn noise, the model is
evaluated at the step's start with the step's (already limited) inputs, the
outputs are recorded every ``record_every`` steps, and the state advances by
Euler (reusing that evaluation) or RK4 (three more evaluations, inputs and gust
held).  It stops before a step whose result would not be finite or whose state
the model refuses, and returns how many steps it took, so the caller can
take that step through the Stepper, which names what went wrong.

Table lookups outside their grids are counted per slot (see
:mod:`hsct_sim.core.kernel_data`) with the first and last step they happened in.
"""
from __future__ import annotations

import numba
import numpy as np

from ..core import state as S
from ..core.compiled import part, serial_and_parallel
from ..core.turbulence import dryden_step
from ..vehicle.model_kernel import evaluate_aircraft

EULER, RK4 = 0, 1
_METHODS = {"euler": EULER, "rk4": RK4}


def method_code(name: str) -> int | None:
    """The compiled loop's code for an integrator name, or None if only the Stepper runs it (adaptive)."""
    return _METHODS.get(name)


@part("int64(float64[:], float64[:], float64[:], float64[:], float64[:], int64[:], float64[:], int64, float64, "
      "boolean, float64[:], float64[:], float64[:, :], int64[:], float64[:, :])")
def advance_aircraft(x, u, wind, gust, fdata, idata, dispersion, method, dt_s, want_outputs, x_new, out, m_total,
                     counts, seen):
    """One step of one aircraft from ``x`` into ``x_new``; outputs at the step's start into ``out``.

    Returns the model's status (non-zero: the state was refused), or -1 if the new state is not finite.
    """
    n = x.size
    k1 = np.empty(n)
    status = evaluate_aircraft(x, u, wind, gust, fdata, idata, dispersion, want_outputs, k1, out, m_total, counts, seen)
    if status != 0:
        return status
    if method == EULER:
        for i in range(n):
            x_new[i] = x[i] + dt_s * k1[i]
    else:
        k2, k3, k4, xs = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
        for i in range(n):
            xs[i] = x[i] + 0.5 * dt_s * k1[i]
        status = evaluate_aircraft(xs, u, wind, gust, fdata, idata, dispersion, False, k2, out, m_total, counts, seen)
        for i in range(n):
            xs[i] = x[i] + 0.5 * dt_s * k2[i]
        status |= evaluate_aircraft(xs, u, wind, gust, fdata, idata, dispersion, False, k3, out, m_total, counts, seen)
        for i in range(n):
            xs[i] = x[i] + dt_s * k3[i]
        status |= evaluate_aircraft(xs, u, wind, gust, fdata, idata, dispersion, False, k4, out, m_total, counts, seen)
        if status != 0:
            return -1
        for i in range(n):
            x_new[i] = x[i] + (dt_s / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
    for i in range(n):
        if not np.isfinite(x_new[i]):
            return -1
    return 0


def _run_steps(x, u_steps, wind, noise, z_u, s_lat, gust_scale, tf, ti, to, turbulent, fdata, idata, dispersion, method,
               dt_s, record_every, rec_x, rec_out, counts, seen, tcounts, tseen, slot_steps, status):
    """Take the steps of ``u_steps`` (steps, n, n_inputs) from ``x`` (n, n_states, updated); return how many.

    ``rec_x``/``rec_out`` get the state and outputs at the start of every ``record_every``-th step;
    ``slot_steps`` (slots, 2) the first and last step a lookup went outside a grid (-1: none);
    ``status`` the failing aircraft's status (see :func:`advance_aircraft`).
    """
    n, n_states = x.shape
    n_out = rec_out.shape[2]
    x_new = np.empty((n, n_states))
    out = np.empty((n, n_out))
    m_total = np.empty((n, 6, 6))
    gust = np.zeros((n, 3))
    n_slots = counts.shape[1]
    before = np.zeros(n_slots, np.int64)
    for k in range(u_steps.shape[0]):
        record = k % record_every == 0
        for a in numba.prange(n):
            if turbulent:
                vt = np.sqrt(x[a, S.U] ** 2 + x[a, S.V] ** 2 + x[a, S.W] ** 2)
                dryden_step(tf, ti, to, z_u[a:a + 1], s_lat[a], noise[k, a], dt_s, vt, x[a, S.H], gust[a],
                            tcounts[a], tseen[a])
                for i in range(3):
                    gust[a, i] *= gust_scale[a]
            status[a] = advance_aircraft(x[a], u_steps[k, a], wind[a], gust[a], fdata, idata,
                                         dispersion[a % dispersion.shape[0]], method, dt_s, record, x_new[a], out[a],
                                         m_total[a], counts[a], seen[a])
        for a in range(n):
            if status[a] != 0:
                return k
        if record:
            j = k // record_every
            for a in range(n):
                for i in range(n_states):
                    rec_x[j, a, i] = x[a, i]
                for i in range(n_out):
                    rec_out[j, a, i] = out[a, i]
        for a in range(n):
            for i in range(n_states):
                x[a, i] = x_new[a, i]
        for s in range(n_slots):
            total = 0
            for a in range(n):
                total += counts[a, s]
            if total != before[s]:
                if slot_steps[s, 0] < 0:
                    slot_steps[s, 0] = k
                slot_steps[s, 1] = k
                before[s] = total
    return u_steps.shape[0]



_SIGNATURE = ("int64(float64[:, :], float64[:, :, :], float64[:, :], float64[:, :, :], float64[:], float64[:, :, :], "
              "float64[:], float64[:], int64[:], int64, boolean, float64[:], int64[:], float64[:, :], int64, float64, "
              "int64, float64[:, :, :], "
              "float64[:, :, :], int64[:, :], float64[:, :, :], int64[:, :], float64[:, :, :], int64[:, :], int64[:])")


#: The loop on one thread, and with the aircraft of each step spread over the cores; a batch needs enough
#: aircraft to pay for starting the threads at every step (see :data:`PARALLEL_FROM`).
run_steps_serial, run_steps_parallel = serial_and_parallel(_SIGNATURE, _run_steps, "run_steps")
PARALLEL_FROM = 256


def run_steps(x, *args):
    """:func:`_run_steps` (its arguments), in parallel over aircraft for batches of :data:`PARALLEL_FROM` or more."""
    return (run_steps_parallel if x.shape[0] >= PARALLEL_FROM else run_steps_serial)(x, *args)
