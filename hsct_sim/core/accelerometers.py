"""Accelerometer positions (report section 6.1); the outputs themselves are computed in the model
kernel (:func:`hsct_sim.vehicle.model_kernel.evaluate_aircraft`, eqs. [RH 6.1-6.3]).

Sign convention of the report: axial positive forward, lateral positive right,
vertical positive UP.
"""
from __future__ import annotations

import numpy as np


def sensor_offsets_ft(sensors_bs_bl_wl_in, cg_bs_bl_wl_in) -> np.ndarray:
    """Sensor positions relative to the CG in body axes (ft), eq. [RH 6.3].

    x forward, y right, z down; body station grows aft, waterline grows up.
    ``sensors_bs_bl_wl_in`` is (k, 3); the result broadcasts to (..., k, 3).
    """
    d = np.asarray(sensors_bs_bl_wl_in, dtype=float) - np.asarray(cg_bs_bl_wl_in, dtype=float)[..., None, :]
    return np.stack([-d[..., 0], d[..., 1], -d[..., 2]], axis=-1) / 12.0
