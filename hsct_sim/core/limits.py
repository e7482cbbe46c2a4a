"""The one clamp of commanded inputs to their travel: an actuator (a surface, a throttle, a motor's command)
stops at its end.  NaN stays NaN, for the caller to name (``np.minimum(np.maximum(...))``, not ``np.clip``,
keeps that order of operations, which the compiled step's ``clip`` repeats to the bit)."""
from __future__ import annotations

import numpy as np


def clamp(u, u_min, u_max):
    """``u`` held within [``u_min``, ``u_max``], elementwise (arrays broadcast together)."""
    return np.minimum(np.maximum(u, u_min), u_max)
