"""The contract between a vehicle's engines and the equations of motion (report chapter 4).

An engine set is ``count`` engines with states appended to the rigid-body state
and inputs appended to the surfaces; arrays carry the leading aircraft axis.
Every engine set's per-step physics (thrust, forces, state rates, filtered PLA)
is a compiled kernel of its kind (:mod:`hsct_sim.vehicle.propulsion.kernels`);
the methods here run those kernels over a batch of aircraft.
"""
from __future__ import annotations

from typing import Protocol

import numpy as np

from ...core.compiled import kernel
from ...core.kernel_data import KernelData

# The engine kinds the compiled model dispatches on (``kernel_kind`` of each engine set).
ENGINES_NONE, ENGINES_REFH, ENGINES_THROTTLE, ENGINES_ROCKET = -1, 0, 1, 2
# What one call of the batch kernel computes (kernels.run_part): everything, or one part.
PART_EVALUATE, PART_THRUST, PART_FORCES, PART_RATES, PART_FILTERED_PLA = range(5)
_RUN_PART = []


def packed(engines):
    """``(KernelData, offset, fdata, idata, (count, n_states, n_inputs))`` of an engine set alone, built once and
    kept on it."""
    pack = getattr(engines, "_kernel_pack", None)
    if pack is None:
        kd = KernelData()
        offset = engines.pack(kd)
        sizes = (engines.count, len(engines.state_names), len(engines.input_names))
        pack = engines._kernel_pack = (kd, offset) + kd.finish() + (sizes,)
    return pack


def _kernel_part(engines, part, *args, **kwargs) -> dict:
    """:func:`hsct_sim.vehicle.propulsion.kernels.run_part`, found once (that module imports the engine
    modules, which import this one; an import per call would cost more than the kernel)."""
    if not _RUN_PART:
        from .kernels import run_part as run
        _RUN_PART.append(run)
    return _RUN_PART[0](engines, part, *args, **kwargs)


@kernel("float64(float64, float64, float64)")
def clip(x, lo, hi):
    """``np.minimum(np.maximum(x, lo), hi)`` of one value (NaN stays NaN)."""
    y = lo if x < lo else x
    return hi if y > hi else y


class EngineSet(Protocol):
    """What :class:`hsct_sim.vehicle.model.AircraftModel` needs of a vehicle's engines.

    An engine set names its compiled kind (``kernel_kind``, one of ``ENGINES_*``) and writes its data into a
    :class:`hsct_sim.core.kernel_data.KernelData` (``pack(kd) -> header offset``); the per-step methods below
    run the kernels of that kind.
    """

    count: int
    state_names: tuple
    state_units: tuple
    input_names: tuple
    input_units: tuple
    input_min: np.ndarray
    input_max: np.ndarray
    propellant_states: tuple   # indices of the states holding propellant on board (slug); () if none
    kernel_kind: int

    def pack(self, kd) -> int:
        """Write the constants and tables into ``kd``; return the offset of the header in ``idata``."""

    def steady_states(self, inputs) -> np.ndarray:
        """Engine states (n, n_states) in equilibrium at the inputs (n, n_inputs)."""

    def state_derivatives(self, states, inputs) -> np.ndarray:
        """d(states)/dt (n, n_states) at the engine inputs (n, n_inputs)."""
        return _kernel_part(self, PART_RATES, states, inputs=inputs)["state_dot"]

    def thrust_lbf(self, states, h_ft, mach, tlimit: bool = True) -> np.ndarray:
        """Thrust of each engine (n, count), lbf, at altitude ``h_ft`` (ft) and Mach; ``tlimit`` is the
        report's TLIMIT flag."""
        return _kernel_part(self, PART_THRUST, states, h_ft=h_ft, mach=mach, tlimit=tlimit)["thrust"]

    def forces_arc(self, thrust_lbf, states=None) -> np.ndarray:
        """Propulsive force and moment about the ARC (n, 6), body axes, lbf and ft-lbf, of the thrusts
        ``thrust_lbf`` (n, count); ``states`` (n, n_states) only where the thrust line moves (a gimbal)."""
        return _kernel_part(self, PART_FORCES, states, thrust=thrust_lbf)["f_arc"]

    def filtered_pla_deg(self, states) -> np.ndarray:
        """Each engine's filtered power-lever angle (n, count), deg (or the motor's throttle, %)."""
        return _kernel_part(self, PART_FILTERED_PLA, states)["plaf"]

    def out_of_range_counts(self) -> dict[str, int]:
        """Table lookups clamped to a grid since load; engines without tables inherit this."""
        return {}
