"""Gymnasium environments: the aircraft as a ``gymnasium.Env`` and N aircraft as a ``gymnasium.vector.VectorEnv``.

Observations are named signals of :mod:`hsct_sim.core.signals` (units in their names: ft, ft/s, rad, rad/s,
g), actions the named inputs in their units (deg; PLA deg 0..100), bounded by the actuators' travel; the
inputs not in the action are held at the start's.  Each ``step`` follows the sampling contract of
:mod:`hsct_sim.control.interface`: the action a_k is held over [t_k, t_k + dt) (limited to the travel),
and the observation returned is the one measured at x_{k+1} with a_k held, what a law would see at step k+1.
A step is one compiled call for all the aircraft (:func:`hsct_sim.sim.env_step.env_step_call`: the step and
the evaluation for the observations).

The task (reward, termination) is the user's (:class:`Task`, callables of the named observations: arrays (n,)
in the vector env, floats in the single env, so numpy expressions serve both); the
default, :func:`hold_task`, is altitude and heading hold from the yaw-doublet check case's condition
(Mach 0.9 class cruise at the scenario's altitude) with the normal load factor bounded.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv

from ..core import state as S
from ..core.signals import measured_signals
from ..sim.env_step import ENV_ACTION_NOT_FINITE, ENV_NO_EVALUATION, env_step_call, signal_columns
from ..sim.fixed_step import method_code, step_row_layout
from ..sim.scenario import load_scenario

DEFAULT_OBSERVATIONS = ("altitude_ft", "h_dot_fps", "theta_rad", "q_rps", "phi_rad", "p_rps", "psi_rad", "r_rps",
                        "mach", "nz_g")
DEFAULT_ACTIONS = ("DELEV", "DTE1", "DTE8", "DRUD1", "PLA1")


@dataclass
class Task:
    """``reward(obs, ref) -> (n,)``, ``terminated(obs, ref) -> (n,) bool``: callables of the named observations
    and the references at reset ``ref`` ({name: (n,)} in the vector env, {name: float} and scalars returned in
    the single env); ``max_steps`` truncates an episode."""

    reward: object
    terminated: object
    max_steps: int = 800

    def __post_init__(self):
        if not (isinstance(self.max_steps, (int, np.integer)) and self.max_steps >= 1):
            raise ValueError(f"Task.max_steps (steps before an episode is truncated) must be a whole number from 1, "
                             f"got {self.max_steps!r}")


_DEG = 180.0 / np.pi
_TWO_PI = 2.0 * np.pi


def hold_task(max_steps: int = 800, nz_limit_g: float = 1.0) -> Task:
    """Hold the altitude and heading of the reset: reward -((dh / 100 ft)^2 + (dpsi / 1 deg)^2 + (phi / 5 deg)^2),
    minus 10 while |nz - 1| exceeds ``nz_limit_g``; terminated when |dh| > 2,000 ft or |nz - 1| > 2.5 g."""
    # Plain arithmetic and abs(): the same expressions on the vector env's arrays and the single env's floats.
    def reward(o, ref):
        dh = (o["altitude_ft"] - ref["altitude_ft"]) / 100.0
        dpsi = ((o["psi_rad"] - ref["psi_rad"] + np.pi) % _TWO_PI - np.pi) * _DEG
        phi = o["phi_rad"] * (_DEG / 5.0)
        return -(dh * dh + dpsi * dpsi + phi * phi) - 10.0 * (abs(o["nz_g"] - 1.0) > nz_limit_g)

    def terminated(o, ref):
        return (abs(o["altitude_ft"] - ref["altitude_ft"]) > 2000.0) | (abs(o["nz_g"] - 1.0) > 2.5)
    return Task(reward, terminated, max_steps)


class _Aircraft:
    """N aircraft of a scenario stepped together: the states, the kernel's rows (commanded and applied
    inputs, wind, workspace), the observations (n, n_observations) and the references at reset."""

    def __init__(self, n, scenario, observations, actions, task, perturb_rps):
        self.sc = sc = load_scenario(scenario) if isinstance(scenario, str) else scenario
        self.model = model = sc.model
        # Were taken: 0 aircraft, 2.5 as 2, a NaN perturbation (NaN rates from the first reset), an input twice
        if not (isinstance(n, (int, np.integer)) and n >= 1):
            raise ValueError(f"num_envs (the number of aircraft) must be a whole number from 1, got {n!r}")
        if not 0.0 <= perturb_rps < np.inf:
            raise ValueError(f"perturb_rps (the reset's body-rate perturbation, rad/s) must be finite and >= 0, got "
                             f"{perturb_rps!r}")
        self.n, self.task = int(n), task
        self.observations, self.actions = tuple(observations), tuple(actions)
        twice = sorted({a for a in self.actions if self.actions.count(a) > 1})
        if twice:
            raise ValueError(f"actions name {twice} more than once: each input is one action")
        self.sources = measured_signals(sc.sensor_names)
        unknown = [o for o in self.observations if o not in self.sources] + [a for a in self.actions
                                                                              if a not in model.input_names]
        if unknown:
            raise ValueError(f"unknown observations or actions {unknown}; signals {tuple(self.sources)}, inputs "
                             f"{model.input_names}")
        self.method = method_code(sc.method)
        if self.method is None:
            raise ValueError(f"the environments step at a fixed step (euler or rk4), not {sc.method!r}")
        self.obs_src = signal_columns(model, [self.sources[o] for o in self.observations])
        self.a_index = np.array([model.input_index(a) for a in self.actions])
        self.a_shape = (self.n, len(self.actions))
        self.low = np.asarray(model.input_min, float)[self.a_index]
        self.high = np.asarray(model.input_max, float)[self.a_index]
        self.perturb_rps = float(perturb_rps)
        kd, _, self.fdata, self.idata = model.kernel_data
        u_cmd, wind, _, _, _, _, _, _, _, width = step_row_layout(self.idata)
        self.u_cols = slice(u_cmd, u_cmd + model.n_inputs)
        self.rows = np.zeros((self.n, width))
        if sc.wind_ned_fps is not None:
            self.rows[:, wind:wind + 3] = sc.wind_ned_fps
        self.x = np.tile(np.asarray(sc.x0, float), (self.n, 1))
        self.obs = np.zeros((self.n, len(self.observations)))
        self.ref = np.zeros_like(self.obs)
        self.status = np.full(self.n, ENV_NO_EVALUATION, np.int64)
        self.counts, self.seen = kd.scratch(self.n)
        self.k = np.zeros(self.n, np.int64)
        self._stepped = env_step_call(self.x, self.a_index, self.rows, self.fdata, self.idata, model.dispersion,
                                      self.method, sc.dt_s, self.obs_src, self.obs, self.status, self.counts,
                                      self.seen, self.k)
        self.call = self._not_reset      # reset() binds the step: no check a step for what happens once

    @staticmethod
    def _not_reset(_action):             # was a KeyError, or in the vector env rewards against references of 0
        raise gym.error.ResetNeeded("call reset() before step(): the episode's start and references are set there")

    @property
    def u(self) -> np.ndarray:
        """The inputs held (n, n_inputs), each in its unit, as commanded (the kernel limits them to the travel)."""
        return self.rows[:, self.u_cols]

    def reset(self, rng, mask=None) -> None:
        """Reset the aircraft of ``mask`` (all if None): the scenario's state with body rates perturbed by
        ``perturb_rps`` times unit normals drawn from ``rng`` (deterministic for a seed); their observations
        (``obs``, also their references ``ref``) at that state with the scenario's inputs held."""
        idx = np.arange(self.n) if mask is None else np.flatnonzero(mask)
        self.x[idx] = self.sc.x0
        self.x[idx, S.P:S.R + 1] += self.perturb_rps * rng.standard_normal((len(idx), 3))
        self.rows[idx, self.u_cols] = self.sc.u0
        self.status[idx] = ENV_NO_EVALUATION
        self.k[idx] = 0
        x = self.x[idx]
        outputs = self.model.evaluate(x, self.rows[idx, self.u_cols], self.sc.wind_ned_fps, None).outputs
        for i, o in enumerate(self.observations):
            src = self.sources[o]
            self.obs[idx, i] = x[:, src] if isinstance(src, int) else outputs[src]
        self.ref[idx] = self.obs[idx]
        self.call = self._stepped

    def step(self, action) -> None:
        """Hold ``action`` (n, n_actions) over the step (limited to the travel): one compiled call; ``obs`` is
        then the observations at the new state."""
        a = np.asarray(action, dtype=float)       # float64 of the call's declared dimensions (not checked there)
        if a.shape != self.a_shape:
            if self.n != 1 or a.shape != self.a_shape[1:]:       # was any shape of that size: (k, n) scrambled
                raise ValueError(f"an action of shape {a.shape}; expected {self.a_shape}: the actions {self.actions} "
                                 f"(columns) of {self.n} aircraft (rows)")
            a = a.reshape(self.a_shape)
        flags = self.call(a)
        if flags:
            bad = np.flatnonzero(self.status)
            if flags & ENV_ACTION_NOT_FINITE:
                raise ValueError(f"non-finite action for aircraft {bad[:5]} (actions {self.actions}): they were not "
                                 "stepped")
            raise RuntimeError(f"the step failed for aircraft {bad[:5]} (the state left the model's range); reset the "
                               "environment")


def _spaces(air):
    obs = spaces.Box(-np.inf, np.inf, (len(air.observations),), np.float64)
    act = spaces.Box(air.low, air.high, dtype=np.float64)
    return obs, act


class HsctEnv(gym.Env):
    """One aircraft; with no arguments the default task (:func:`hold_task`) from the yaw-doublet check case.

    Observation: :data:`DEFAULT_OBSERVATIONS` (or ``observations``), float64; action: :data:`DEFAULT_ACTIONS`
    (or ``actions``), each input in its unit, bounded by its travel.  The task's callables get floats.
    """

    metadata: ClassVar[dict] = {"render_modes": []}

    def __init__(self, scenario="yaw_doublet", observations=DEFAULT_OBSERVATIONS, actions=DEFAULT_ACTIONS,
                 task: Task | None = None, perturb_rps: float = np.radians(0.5)):
        self._air = _Aircraft(1, scenario, observations, actions, task or hold_task(), perturb_rps)
        self.observation_space, self.action_space = _spaces(self._air)
        self._ref = {}
        self._obs = self._air.obs[0]            # a view: the kernel writes the observations in place

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        air = self._air
        air.reset(self.np_random)
        self._ref = dict(zip(air.observations, air.ref[0].tolist()))
        return air.obs[0].copy(), {}

    def step(self, action):
        air, obs = self._air, self._obs
        air.step(action)
        named = dict(zip(air.observations, obs.tolist()))
        task, ref = air.task, self._ref
        return (obs.copy(), float(task.reward(named, ref)), bool(task.terminated(named, ref)),
                bool(air.k[0] >= task.max_steps), {})


class HsctVectorEnv(VectorEnv):
    """``num_envs`` aircraft stepped together (one compiled call a step, all cores from 256); an aircraft whose
    episode ended is reset in the same step (``autoreset_mode`` SAME_STEP)."""

    metadata: ClassVar[dict] = {"autoreset_mode": AutoresetMode.SAME_STEP}

    def __init__(self, num_envs: int = 16, scenario="yaw_doublet", observations=DEFAULT_OBSERVATIONS,
                 actions=DEFAULT_ACTIONS, task: Task | None = None, perturb_rps: float = np.radians(0.5)):
        self._air = _Aircraft(num_envs, scenario, observations, actions, task or hold_task(), perturb_rps)
        self.num_envs = self._air.n
        self.single_observation_space, self.single_action_space = _spaces(self._air)
        self.observation_space = gym.vector.utils.batch_space(self.single_observation_space, self.num_envs)
        self.action_space = gym.vector.utils.batch_space(self.single_action_space, self.num_envs)
        self._rng = np.random.default_rng()

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self._rng, _ = gym.utils.seeding.np_random(seed)     # the seed checked as the single env's is
        self._air.reset(self._rng)
        return self._air.obs.copy(), {}

    def step(self, actions):
        air = self._air
        air.step(actions)
        named, ref = dict(zip(air.observations, air.obs.T)), dict(zip(air.observations, air.ref.T))
        r = np.asarray(air.task.reward(named, ref), dtype=float).reshape(air.n)
        term = np.asarray(air.task.terminated(named, ref), dtype=bool).reshape(air.n)
        trunc = air.k >= air.task.max_steps
        done = term | trunc
        infos = {}
        if np.any(done):
            infos = {"final_obs": air.obs.copy(), "_final_obs": done}
            air.reset(self._rng, done)
        return air.obs.copy(), r, term, trunc, infos
