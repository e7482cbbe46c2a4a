"""A compiled control law inside the compiled fixed-step loop: closed-loop steps with no Python per step.

:func:`run_closed_loop` takes the steps :func:`hsct_sim.sim.simulation.simulate` takes for a
:class:`hsct_sim.control.interface.CompiledLaw`, with the same arithmetic and the sampling contract of
:mod:`hsct_sim.control.interface`: at step k the gust is drawn (as :mod:`hsct_sim.sim.fixed_step` does),
the outputs are evaluated at x_k with the inputs held from the step before (what the law measures; for a law
reading states only, on the recorded steps alone, the values being the same), the
law's ``step`` turns the signals into commands, the commands (with the scheduled inputs for those it does
not drive) are limited to the actuators' travel and held over the step, which
:func:`hsct_sim.sim.fixed_step.advance_aircraft` takes (from the law's measurement when the limited inputs are
those held before, the same evaluation).  It stops before a step that would fail (the model
refuses the state, a non-finite command or state); with ``engage`` the law's ``init`` takes its states from
the first step's signals and held inputs with the law's states and held inputs as they were at
that step's start, and returns how many steps it took: the caller takes that step through the Python path,
which names what went wrong.

The loop is built once per law ``step`` function (numba specialises it on the law), on one thread or over
the cores for batches, and cached on disk by what the law's functions compile from
(:func:`hsct_sim.core.compiled.source_digest`) where numba caches those (``cache=True``): building it took 7.5 s
of a process's first closed-loop run with the baseline FCS, loading it a fraction of a second.  A law not cached
by numba compiles its loop in every process that flies it.
"""
from __future__ import annotations

import numba
import numpy as np

from ..core.compiled import keyed_jit, source_digest
from ..vehicle.model_kernel import MH_AERO_KIND, MH_ENGINE_KIND, evaluate_aircraft, for_vehicle
from .fixed_step import advance_aircraft, draw_gust, record_sample

_BUILT: dict = {}


def closed_loop_kernel(law_init, law_step, parallel: bool, idata):
    """The compiled closed loop for the law's numba ``init`` and ``step`` and the vehicle ``idata`` packs (built at
    the first call for that law and vehicle's kinds)."""
    key = (law_init, law_step, bool(parallel), int(idata[MH_AERO_KIND]), int(idata[MH_ENGINE_KIND]))
    if key not in _BUILT:
        _BUILT[key] = _build(law_init, law_step, bool(parallel), idata)
    return _BUILT[key]


def _build(law_init, law_step, parallel, idata):
    def loop(x, u_held, u_sched, engage, timing, y_src, in_index, params, lstate, u_min, u_max, wind, turbulence, model,
             stepping, records, lookups, status, ws):
        # The groups as run_steps (hsct_sim.sim.fixed_step) takes them, and the law's: the first step's index
        # (in the run: a step is recorded when it is a multiple of record_every), t0 and dt_s; the records
        # from the call's first (states, outputs by output, applied and commanded inputs).
        k0, t0, dt_s = timing
        fdata, idata, dispersion = model
        turbulent, noise, z_u, s_lat, gust_scale, tf, ti, to, tcounts, tseen = turbulence
        method, record_every = stepping
        rec_x, rec_out, rec_u, rec_cmd = records
        counts, seen = lookups
        n, n_states = x.shape
        n_out, n_in, n_sig, n_law = rec_out.shape[0], u_held.shape[1], y_src.shape[0], in_index.shape[0]
        reads_outputs = False
        for i in range(n_sig):
            reads_outputs = reads_outputs or y_src[i] >= n_states
        x_new = np.empty((n, n_states))
        out = np.empty((n, n_out))
        spare = np.empty((n, n_out))
        xdot = np.empty((n, n_states))
        xdot_step = np.empty((n, n_states))
        m_total = np.empty((n, 6, 6))
        gust = np.zeros((n, 3))
        u = np.empty((n, n_in))
        u_cmd = np.empty((n, n_in))
        ys = np.empty((n, n_sig))           # each aircraft's signals and law commands: allocated once, not per step
        cmds = np.empty((n, n_law))
        lstate_before = np.empty_like(lstate)
        taken = 0                           # the records written in this call
        for k in range(u_sched.shape[0]):
            t = t0 + (k0 + k) * dt_s
            record = (k0 + k) % record_every == 0
            lstate_before[...] = lstate
            wind_k = wind[k % wind.shape[0]]             # this step's wind: one held over all, or its own
            for a in numba.prange(n):
                if turbulent:
                    draw_gust(x[a], gust_scale[a], tf, ti, to, z_u[a:a + 1], s_lat[a], noise[k, a], dt_s, gust[a],
                              tcounts[a], tseen[a])
                disp = dispersion[a % dispersion.shape[0]]
                evaluated = reads_outputs or record          # a law of states alone needs none here
                if evaluated:
                    status[a] = evaluate_aircraft(x[a], u_held[a], wind_k[a], gust[a], fdata, idata, disp, True,
                                                  xdot[a], out[a], m_total[a], counts[a], seen[a], ws[a])
                    if status[a] != 0:
                        continue
                y = ys[a]
                for i in range(n_sig):
                    j = y_src[i]
                    y[i] = x[a, j] if j < n_states else out[a, j - n_states]
                cmd = cmds[a]
                if engage and k == 0:
                    for i in range(n_law):
                        cmd[i] = u_held[a, in_index[i]]
                    law_init(t, y, cmd, params[a], lstate[a])
                law_step(t, y, params[a], lstate[a], cmd)
                for i in range(n_in):
                    u_cmd[a, i] = u_sched[k, a, i]
                for i in range(n_law):
                    u_cmd[a, in_index[i]] = cmd[i]
                for i in range(n_in):
                    if not np.isfinite(u_cmd[a, i]):
                        status[a] = -2
                    u[a, i] = min(max(u_cmd[a, i], u_min[i]), u_max[i])
                if status[a] != 0:
                    continue
                # Inputs held from the step before: the step starts from the evaluation the law measured.
                held = evaluated
                for i in range(n_in):
                    held = held and u[a, i] == u_held[a, i]
                if held:
                    status[a] = advance_aircraft(x[a], u[a], wind_k[a], gust[a], fdata, idata, disp, method, dt_s,
                                                 False, True, xdot[a], x_new[a], spare[a], m_total[a], counts[a],
                                                 seen[a], ws[a])
                else:
                    status[a] = advance_aircraft(x[a], u[a], wind_k[a], gust[a], fdata, idata, disp, method, dt_s,
                                                 False, False, xdot_step[a], x_new[a], spare[a], m_total[a],
                                                 counts[a], seen[a], ws[a])
            for a in range(n):
                if status[a] != 0:
                    lstate[...] = lstate_before
                    return k
            if record:
                record_sample(taken, x, out, rec_x, rec_out)
                for a in range(n):
                    for i in range(n_in):
                        rec_u[taken, a, i] = u[a, i]
                        rec_cmd[taken, a, i] = u_cmd[a, i]
                taken += 1
            for a in range(n):
                for i in range(n_states):
                    x[a, i] = x_new[a, i]
                for i in range(n_in):
                    u_held[a, i] = u[a, i]
        return u_sched.shape[0]

    digests = (source_digest(law_init), source_digest(law_step))
    return keyed_jit(for_vehicle(loop, idata), None if None in digests else "-".join(digests), parallel)
