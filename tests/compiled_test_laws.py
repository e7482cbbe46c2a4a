"""Compiled laws of the control-interface tests (tests/test_control_interface.py), at module level with numba's
cache on: the closed loop of a law whose functions numba caches is cached on disk too (hsct_sim.core.compiled.
keyed_jit), so these loops compile once per version of this file, not in every run of the suite (14 s and 6 s as
closures defined in the tests)."""
import numba
import numpy as np


@numba.njit(cache=True)
def nothing_init(t, y, u, params, state):
    pass


@numba.njit(cache=True)
def nan_after_a_quarter_second_step(t, y, params, state, cmd):
    cmd[0] = np.nan if t >= 0.25 else 0.0


@numba.njit(cache=True)
def sample_and_hold_init(t, y, u, params, state):
    state[0], state[1] = u[0], 0.0


@numba.njit(cache=True)
def sample_and_hold_step(t, y, params, state, cmd):
    """Every 4th step: the elevator from the normal load factor (gain params[0] per g off 1 g), held in between."""
    if state[1] % 4.0 == 0.0:
        cmd[0] = state[0] + params[0] * (y[0] - 1.0)
        state[2] = cmd[0]
    else:
        cmd[0] = state[2]
    state[1] += 1.0
