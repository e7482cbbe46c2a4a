"""Gymnasium environments of the simulator (``pip install hsct_sim[gym]``): :class:`HsctEnv` (one aircraft) and
:class:`HsctVectorEnv` (N aircraft stepped together in compiled calls)."""
from .env import DEFAULT_ACTIONS, DEFAULT_OBSERVATIONS, HsctEnv, HsctVectorEnv, Task, hold_task

__all__ = ["DEFAULT_ACTIONS", "DEFAULT_OBSERVATIONS", "HsctEnv", "HsctVectorEnv", "Task", "hold_task"]
