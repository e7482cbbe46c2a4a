"""The compiled engine models behind one entry point: thrust, forces and state rates of any engine kind.

Each engine set writes its data once into a
:class:`hsct_sim.core.kernel_data.KernelData` (``pack``) and names its kind
(``kernel_kind``); :func:`engines_evaluate` is what the compiled model
evaluation calls for one aircraft, and the engine sets' Python methods
(``thrust_lbf``, ``state_derivatives``, ``forces_arc``, ``filtered_pla_deg``)
go through the same kernels.
"""
from __future__ import annotations

from ...core.compiled import kernel

ENGINES_NONE, ENGINES_REFH, ENGINES_THROTTLE, ENGINES_ROCKET = -1, 0, 1, 2


@kernel("void(int64, float64[:], int64[:], int64, float64[:], float64[:], float64, float64, boolean, float64[:], "
        "float64[:], float64[:], float64[:], int64[:], float64[:, :])")
def engines_evaluate(kind, fdata, idata, o, states, inputs, h_ft, mach, tlimit, thrust, f_arc, state_dot, plaf,
                     counts, seen):
    """One aircraft's engines of ``kind``: ``thrust`` per engine (lbf), ``f_arc`` force and moment about the ARC
    (lbf, ft-lbf, body axes), ``state_dot`` the engine states' rates, ``plaf`` the filtered PLA (deg) per engine."""
    for i in range(thrust.size):
        thrust[i] = 0.0
        plaf[i] = 0.0
    for i in range(6):
        f_arc[i] = 0.0
    for i in range(state_dot.size):
        state_dot[i] = 0.0
