"""The compiled aerodynamic models behind one entry point: coefficients of any model kind, one aircraft.

Each aerodynamic model class writes its data once into a
:class:`hsct_sim.core.kernel_data.KernelData` (``pack``) and names its kind
(``kernel_kind``); :func:`aero_coefficients` is what the compiled model
evaluation calls, and :func:`evaluate_coefficients` serves the Python API
(``coefficients(AeroInputs, rigid)`` of every model) through the same kernels.

The inputs of one aircraft are a vector in the order of ``AI_*`` of
:mod:`hsct_sim.vehicle.aero.coefficients` (table 3.3:
Mach, alpha and beta at the ARC in rad, airspeed at the ARC ft/s, qbar psf,
altitude ft, body rates relative to the air rad/s, weight lbf, total thrust
lbf); the coefficients come out in :class:`AeroCoefficients` field order.
"""
from __future__ import annotations

import numpy as np

from ...core.compiled import kernel
from ...core.kernel_data import KernelData
from .coefficients import (AERO_DATA_DEFINED, AERO_LINEAR_DERIVATIVES, AERO_REFH, AERO_ROCKET, AI_ALPHA, AI_BETA,
                           AI_H, AI_MACH, AI_P, AI_Q, AI_QBAR, AI_R, AI_THRUST, AI_VT, AI_WEIGHT, N_AERO_INPUTS,
                           N_COEFFICIENTS, AeroCoefficients, AeroInputs)
from .data_defined import data_defined_coefficients
from .derivative_aero import linear_coefficients
from .refh import refh_coefficients
from .rocket import rocket_coefficients

@kernel("void(int64, float64[:], int64[:], int64, float64[:], float64[:], boolean, float64[:], int64[:], "
        "float64[:, :])")
def aero_coefficients(kind, fdata, idata, o, ain, surfaces, rigid, coef, counts, seen):
    """Stability-frame coefficients about the ARC of one aircraft into ``coef`` (21), by model ``kind``."""
    if kind == AERO_REFH:
        refh_coefficients(fdata, idata, o, ain, surfaces, rigid, coef, counts, seen)
    elif kind == AERO_DATA_DEFINED:
        data_defined_coefficients(fdata, idata, o, ain, surfaces, rigid, coef, counts, seen)
    elif kind == AERO_LINEAR_DERIVATIVES:
        linear_coefficients(fdata, idata, o, ain, surfaces, rigid, coef, counts, seen)
    elif kind == AERO_ROCKET:
        rocket_coefficients(fdata, idata, o, ain, surfaces, rigid, coef, counts, seen)
    else:
        for c in range(coef.size):
            coef[c] = np.nan


@kernel("void(int64, float64[:], int64[:], int64, float64[:, :], float64[:, :], boolean, float64[:, :], "
        "int64[:, :], float64[:, :, :])")
def _coefficients_batch(kind, fdata, idata, o, ain, surfaces, rigid, coef, counts, seen):
    for k in range(ain.shape[0]):
        aero_coefficients(kind, fdata, idata, o, ain[k], surfaces[k], rigid, coef[k], counts[k], seen[k])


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


def evaluate_coefficients(model, inp: AeroInputs, rigid: bool) -> AeroCoefficients:
    """``model.coefficients`` for a batch of aircraft (arrays of any common shape), through the kernels."""
    kd, offset, fdata, idata = packed(model)
    shape, ain, surfaces = aero_input_vectors(model, inp)
    n = ain.shape[0]
    coef = np.empty((n, N_COEFFICIENTS))
    counts, seen = kd.scratch(n)
    _coefficients_batch(model.kernel_kind, fdata, idata, offset, ain, surfaces, bool(rigid), coef, counts, seen)
    kd.absorb(counts, seen)
    return AeroCoefficients(*(coef[:, k].reshape(shape) for k in range(N_COEFFICIENTS)))
