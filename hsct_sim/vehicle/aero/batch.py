"""The Python API of every aerodynamic model over a batch of aircraft, through the model's own compiled kernel.

``model.coefficients(AeroInputs, rigid)`` of each model is
:func:`evaluate_coefficients` with that model's per-aircraft kernel: the batch
becomes the kernels' vectors (:func:`aero_input_vectors`), the model's data
are packed once (:func:`packed`), and one compiled loop
(:func:`coefficients_batch`) calls the kernel for each aircraft.  The kernel is
passed to the loop as a first-class function, so the loop is compiled once for
every model and this module needs none of them: the models import it, and the
dispatcher of the compiled model evaluation
(:mod:`hsct_sim.vehicle.aero.kernels`) imports the models.
"""
from __future__ import annotations

import numpy as np
from numba import types

from ...core.compiled import kernel
from ...core.kernel_data import KernelData
from .coefficients import (
    AI_ALPHA,
    AI_BETA,
    AI_H,
    AI_MACH,
    AI_P,
    AI_Q,
    AI_QBAR,
    AI_R,
    AI_THRUST,
    AI_VT,
    AI_WEIGHT,
    N_AERO_INPUTS,
    N_COEFFICIENTS,
    AeroCoefficients,
    AeroInputs,
)

#: What every model's per-aircraft kernel is: (fdata, idata, offset, ain, surfaces, rigid, coef, counts, seen).
PER_AIRCRAFT = types.FunctionType(types.void(types.float64[:], types.int64[:], types.int64, types.float64[:],
                                             types.float64[:], types.boolean, types.float64[:], types.int64[:],
                                             types.float64[:, :]))


@kernel(types.void(PER_AIRCRAFT, types.float64[:], types.int64[:], types.int64, types.float64[:, :],
                   types.float64[:, :], types.boolean, types.float64[:, :], types.int64[:, :], types.float64[:, :, :]))
def coefficients_batch(per_aircraft, fdata, idata, o, ain, surfaces, rigid, coef, counts, seen):
    """``per_aircraft`` for each aircraft (row) of the batch."""
    for k in range(ain.shape[0]):
        per_aircraft(fdata, idata, o, ain[k], surfaces[k], rigid, coef[k], counts[k], seen[k])


def packed(model):
    """``(KernelData, offset, fdata, idata)`` of an aerodynamic model alone, built once and kept on it."""
    pack = getattr(model, "_kernel_pack", None)
    if pack is None:
        kd = KernelData()
        offset = model.pack(kd)
        pack = model._kernel_pack = (kd, offset) + kd.finish()
    return pack


def aero_input_vectors(model, inp: AeroInputs):
    """``(batch shape, ain (n, N_AERO_INPUTS), surfaces (n, max(n_surfaces, 1)))``: a batch as the kernels take it."""
    shape = np.broadcast_shapes(*(np.shape(getattr(inp, f)) for f in
                                  ("mach", "alpha_rad", "beta_rad", "vt_fps", "qbar_psf", "h_ft", "p_rps", "q_rps",
                                   "r_rps", "weight_lbf")))
    n = int(np.prod(shape))
    ain = np.zeros((n, N_AERO_INPUTS))
    for col, value in ((AI_MACH, inp.mach), (AI_ALPHA, inp.alpha_rad), (AI_BETA, inp.beta_rad), (AI_VT, inp.vt_fps),
                       (AI_QBAR, inp.qbar_psf), (AI_H, inp.h_ft), (AI_P, inp.p_rps), (AI_Q, inp.q_rps),
                       (AI_R, inp.r_rps), (AI_WEIGHT, inp.weight_lbf),
                       (AI_THRUST, 0.0 if inp.thrust_lbf is None else inp.thrust_lbf)):
        ain[:, col] = np.broadcast_to(value, shape).reshape(-1)
    n_surf = len(model.surface_names)
    surfaces = np.zeros((n, max(n_surf, 1)))
    if n_surf:
        surfaces[:, :n_surf] = np.broadcast_to(inp.surfaces_deg, shape + (n_surf,)).reshape(n, n_surf)
    return shape, ain, surfaces


def evaluate_coefficients(model, inp: AeroInputs, rigid: bool, per_aircraft) -> AeroCoefficients:
    """``model.coefficients`` for a batch of aircraft (arrays of any common shape), through its kernel
    ``per_aircraft`` (signature :data:`PER_AIRCRAFT`)."""
    kd, offset, fdata, idata = packed(model)
    shape, ain, surfaces = aero_input_vectors(model, inp)
    n = ain.shape[0]
    coef = np.empty((n, N_COEFFICIENTS))
    counts, seen = kd.scratch(n)
    coefficients_batch(per_aircraft, fdata, idata, offset, ain, surfaces, bool(rigid), coef, counts, seen)
    kd.absorb(counts, seen)
    return AeroCoefficients(*(coef[:, k].reshape(shape) for k in range(N_COEFFICIENTS)))
