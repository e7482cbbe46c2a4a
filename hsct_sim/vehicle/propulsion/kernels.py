"""The compiled engine models behind one entry point: thrust, forces and state rates of any engine kind.

Each engine set writes its data once into a
:class:`hsct_sim.core.kernel_data.KernelData` (``pack``) and names its kind
(``kernel_kind``); :func:`engines_evaluate` is what the compiled model
evaluation calls for one aircraft, and the engine sets' Python methods
(``thrust_lbf``, ``state_derivatives``, ``forces_arc``, ``filtered_pla_deg``)
run the same kernels through :func:`run_part`.

:func:`engines_evaluate` is the four parts in turn, each also a kernel of its
own: :func:`engines_thrust`, :func:`engines_forces` (of given thrusts, so a
caller may change the thrust in between), :func:`engines_rates` and
:func:`engines_filtered_pla`.  Every kind's forces are linear in its thrusts.
"""
from __future__ import annotations

import math

import numpy as np

from ...core.compiled import kernel
from .engine_set import (
    ENGINES_NONE,
    ENGINES_REFH,
    ENGINES_ROCKET,
    ENGINES_THROTTLE,
    PART_EVALUATE,
    PART_FILTERED_PLA,
    PART_FORCES,
    PART_RATES,
    PART_THRUST,
    packed,
)
from .refh_engines import pla_forces, refh_filtered_pla, refh_rates, refh_thrust
from .rocket_motor import rocket_filtered_pla, rocket_forces, rocket_rates, rocket_thrust
from .throttle_engine import throttle_filtered_pla, throttle_rates, throttle_thrust

__all__ = ["ENGINES_NONE", "ENGINES_REFH", "ENGINES_THROTTLE", "ENGINES_ROCKET", "engines_evaluate",
           "engines_thrust", "engines_forces", "engines_rates", "engines_filtered_pla", "packed", "run_part"]

@kernel("void(int64, float64[:], int64[:], int64, float64[:], float64, float64, boolean, float64[:], int64[:], "
        "float64[:, :])")
def engines_thrust(kind, fdata, idata, o, states, h_ft, mach, tlimit, thrust, counts, seen):
    """Thrust of each engine (lbf) of one aircraft at altitude ``h_ft`` (ft) and Mach; ``tlimit``: TLIMIT."""
    if kind == ENGINES_REFH:
        refh_thrust(fdata, idata, o, states, h_ft, mach, tlimit, thrust, counts, seen)
    elif kind == ENGINES_THROTTLE:
        throttle_thrust(fdata, idata, o, states, thrust)
    elif kind == ENGINES_ROCKET:
        rocket_thrust(fdata, idata, o, states, h_ft, thrust)


@kernel("void(int64, float64[:], int64[:], int64, float64[:], float64[:], float64[:])")
def engines_forces(kind, fdata, idata, o, thrust, states, f_arc):
    """Force and moment (6) about the ARC, body axes (lbf, ft-lbf), of the engines' thrusts (lbf)."""
    if kind == ENGINES_ROCKET:
        rocket_forces(fdata, idata, o, thrust, states, f_arc)
    elif kind == ENGINES_REFH or kind == ENGINES_THROTTLE:
        pla_forces(fdata, idata, o, thrust, f_arc)
    else:
        for i in range(6):
            f_arc[i] = 0.0


@kernel("void(int64, float64[:], int64[:], int64, float64[:], float64[:], float64[:])")
def engines_rates(kind, fdata, idata, o, states, inputs, state_dot):
    """d/dt of the engine states of one aircraft at its engine inputs."""
    if kind == ENGINES_REFH:
        refh_rates(fdata, idata, o, states, inputs, state_dot)
    elif kind == ENGINES_THROTTLE:
        throttle_rates(fdata, idata, o, states, inputs, state_dot)
    elif kind == ENGINES_ROCKET:
        rocket_rates(fdata, idata, o, states, inputs, state_dot)


@kernel("void(int64, float64[:], int64[:], int64, float64[:], float64[:])")
def engines_filtered_pla(kind, fdata, idata, o, states, plaf):
    """Each engine's filtered PLA (deg; the throttle or the motor's thrust command, %)."""
    if kind == ENGINES_REFH:
        refh_filtered_pla(fdata, idata, o, states, plaf)
    elif kind == ENGINES_THROTTLE:
        throttle_filtered_pla(fdata, idata, o, states, plaf)
    elif kind == ENGINES_ROCKET:
        rocket_filtered_pla(fdata, idata, o, states, plaf)


@kernel("void(int64, float64[:], int64[:], int64, float64[:], float64[:], float64, float64, boolean, float64[:], "
        "float64[:], float64[:], float64[:], int64[:], float64[:, :])")
def engines_evaluate(kind, fdata, idata, o, states, inputs, h_ft, mach, tlimit, thrust, f_arc, state_dot, plaf,
                     counts, seen):
    """One aircraft's engines of ``kind``: ``thrust`` per engine (lbf), ``f_arc`` force and moment about the ARC
    (lbf, ft-lbf, body axes), ``state_dot`` the engine states' rates, ``plaf`` the filtered PLA (deg) per engine."""
    engines_thrust(kind, fdata, idata, o, states, h_ft, mach, tlimit, thrust, counts, seen)
    engines_forces(kind, fdata, idata, o, thrust, states, f_arc)
    engines_rates(kind, fdata, idata, o, states, inputs, state_dot)
    engines_filtered_pla(kind, fdata, idata, o, states, plaf)


@kernel("void(int64, int64, float64[:], int64[:], int64, float64[:, :], float64[:, :], float64[:], float64[:], "
        "boolean, float64[:, :], float64[:, :], float64[:, :], float64[:, :], int64[:, :], float64[:, :, :])")
def engines_batch(kind, part, fdata, idata, o, states, inputs, h_ft, mach, tlimit, thrust, f_arc, state_dot, plaf,
                  counts, seen):
    """``part`` (PART_*) of every aircraft's engines, one row each; PART_FORCES takes ``thrust`` as given."""
    for a in range(states.shape[0]):
        if part == PART_EVALUATE:
            engines_evaluate(kind, fdata, idata, o, states[a], inputs[a], h_ft[a], mach[a], tlimit, thrust[a],
                             f_arc[a], state_dot[a], plaf[a], counts[a], seen[a])
        elif part == PART_THRUST:
            engines_thrust(kind, fdata, idata, o, states[a], h_ft[a], mach[a], tlimit, thrust[a], counts[a], seen[a])
        elif part == PART_FORCES:
            engines_forces(kind, fdata, idata, o, thrust[a], states[a], f_arc[a])
        elif part == PART_RATES:
            engines_rates(kind, fdata, idata, o, states[a], inputs[a], state_dot[a])
        else:
            engines_filtered_pla(kind, fdata, idata, o, states[a], plaf[a])


_NO_AIR = np.zeros(1)
_NO_COUNTS = (np.zeros((1, 1), dtype=np.int64), np.zeros((1, 1, 2)))


def _rows(value, shape, n, width):
    """``value`` broadcast to ``shape + (width,)``, as (n, width) float rows the kernel can take (numba's
    signatures want writable arrays; the kernels write nothing into these)."""
    a = np.asarray(value, dtype=float)
    if a.shape[:-1] != shape or a.shape[-1:] != (width,):
        a = np.broadcast_to(a, shape + (width,))
    rows = a.reshape(n, width)
    return rows if rows.flags.writeable else rows.copy()


def run_part(engines, part, states=None, inputs=None, h_ft=0.0, mach=0.0, tlimit=True, thrust=None) -> dict:
    """``part`` of the engine set's kernels over a batch: arrays with any common leading shape.

    Returns the outputs it computed with that leading shape: ``thrust`` (..., count) lbf, ``f_arc`` (..., 6),
    ``state_dot`` (..., n_states), ``plaf`` (..., count); all four for PART_EVALUATE.
    """
    kd, offset, fdata, idata, (k, ns, ni) = packed(engines)
    with_air = part in (PART_EVALUATE, PART_THRUST)
    leading = [np.shape(a)[:-1] for a in (states, inputs, thrust) if a is not None]
    if with_air:
        leading += [np.shape(h_ft), np.shape(mach)]
    shape = leading[0]
    if any(s != shape for s in leading[1:]):
        shape = np.broadcast_shapes(*leading)
    n = math.prod(shape)
    x = np.zeros((n, ns)) if states is None else _rows(states, shape, n, ns)
    u = np.zeros((n, ni)) if inputs is None else _rows(inputs, shape, n, ni)
    t = np.empty((n, k)) if thrust is None else _rows(thrust, shape, n, k)
    if with_air:
        h = _rows(np.asarray(h_ft, dtype=float)[..., None], shape, n, 1)[:, 0]
        m = _rows(np.asarray(mach, dtype=float)[..., None], shape, n, 1)[:, 0]
        counts, seen = kd.scratch(n)
    else:   # no table lookups: the kernels read none of these
        h = m = _NO_AIR
        counts, seen = _NO_COUNTS
    f_arc, state_dot, plaf = np.empty((n, 6)), np.empty((n, ns)), np.empty((n, k))
    engines_batch(engines.kernel_kind, part, fdata, idata, offset, x, u, h, m, bool(tlimit), t, f_arc, state_dot,
                  plaf, counts, seen)
    if with_air:
        kd.absorb(counts, seen)
    if part == PART_THRUST:
        return {"thrust": t.reshape(shape + (k,))}
    if part == PART_FORCES:
        return {"f_arc": f_arc.reshape(shape + (6,))}
    if part == PART_RATES:
        return {"state_dot": state_dot.reshape(shape + (ns,))}
    if part == PART_FILTERED_PLA:
        return {"plaf": plaf.reshape(shape + (k,))}
    return {"thrust": t.reshape(shape + (k,)), "f_arc": f_arc.reshape(shape + (6,)),
            "state_dot": state_dot.reshape(shape + (ns,)), "plaf": plaf.reshape(shape + (k,))}
