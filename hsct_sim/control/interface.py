"""The controller interface: a control law written once flies in the library, batches, campaigns, Gymnasium
and the ROS controller node (no ROS import).

A law is made by a factory from the vehicle's :class:`LawSetup` (the signals it can read, the input names,
units and limits, the step) and its own parameters::

    law = Factory(setup, **params)              # "package.module:Factory" names it everywhere (load_law)

and is an object of the :class:`Controller` protocol:

* ``law.name``, ``law.signals`` (the names of ``y`` it reads), ``law.inputs`` (the inputs it commands, by
  name; the others are held at what the runner holds), ``law.state_names`` (its internal states:
  integrators, filters, washouts, references);
* ``state = law.reset(t_s, y, u)``: its states at engagement, ``{name: (n,)}`` arrays, from time t (s), the
  signals y and the inputs held then u (``{input name: (n,)}``, each in its unit);
* ``cmd = law(t_s, y, state)``: the commands (n, len(law.inputs)) in each input's unit (deg; % for a rocket's
  TAU), updating ``state`` in place.  ``y`` is ``{signal name: (n,)}`` (leading axis: aircraft).

The sampling contract, the same for every runner (``simulate``, batches, campaigns, Gymnasium, the ROS
controller node in lockstep): at step k (t_k = t0 + k dt) the law sees the state x_k and the outputs
computed at x_k with the inputs held before the step, u_{k-1} (at k = 0 the inputs held at the start):
what a sensor measures at t_k, and what the dynamics node publishes for t_k before its command arrives.
The law's command, limited to the actuators' travel, is u_k, held over [t_k, t_k + dt).  A closed-loop run
records, at each step, x_k, those outputs (what the law saw) and u_k.

Signals (:mod:`hsct_sim.core.signals`): the FlightState fields (``altitude_ft``, ``theta_rad``, ``q_rps``,
``mach``, ``alpha_rad``, ...; body axes FRD, Euler angles of FRD from NED) and the accelerometers in g
(``nz_g`` at the CG, up +, includes 1 g; ``ny_pilot_g`` at a named sensor, right +).

A law may instead be a :class:`CompiledLaw`: numba functions ``init(t, y, u, params, state)`` and
``step(t, y, params, state, cmd)`` on one aircraft's arrays (y in ``signals`` order, u and cmd in
``inputs`` order, ``params`` and ``state`` float arrays); ``simulate`` then runs it inside the compiled
fixed-step loop, and everywhere else it is a Controller like any other.
"""
from __future__ import annotations

import hashlib
import importlib
import importlib.util
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol, runtime_checkable

import numpy as np

from ..core.errors import HsctSimError
from ..core.signals import measured_signals


class LawError(HsctSimError, ValueError):
    """A control law failed or broke the interface; ``t_s``, ``step`` and ``law`` say where and which."""

    def __init__(self, message: str, t_s: float = float("nan"), step: int = -1, law: str = ""):
        super().__init__(message)
        self.t_s, self.step, self.law = t_s, step, law
        self.partial = None          # a run's time history up to the failure (set by simulate)


#: The fastest step a law (and a simulation, :mod:`hsct_sim.sim.scenario`) takes, Hz: no dynamics of these models
#: needs more, and a law's continuous-time equivalent (a matrix logarithm over the step) loses its digits below it.
MAX_RATE_HZ = 1e6


@dataclass(frozen=True)
class LawSetup:
    """What a law's factory is given about the vehicle it flies."""

    signal_names: tuple          # every signal the runner measures (see :mod:`hsct_sim.core.signals`)
    input_names: tuple           # the vehicle's inputs, model order
    input_units: tuple           # each input's unit (deg; % for a rocket's TAU)
    input_min: np.ndarray        # actuator travel, each input's unit
    input_max: np.ndarray
    dt_s: float                  # the step, s (the law is called once a step)
    sensor_names: tuple = ()

    def __post_init__(self):
        # Was taken as given: a step of 0, -0.025 s or NaN gave closed-loop models of NaN or of the wrong sign.
        if not 1.0 / MAX_RATE_HZ <= self.dt_s < float("inf"):
            raise ValueError(f"a law's step dt_s must be a finite number of seconds from {1.0 / MAX_RATE_HZ:g} "
                             f"(a rate up to {MAX_RATE_HZ:g} Hz), got {self.dt_s!r}")

    @classmethod
    def of(cls, model, dt_s: float) -> LawSetup:
        """The setup of an :class:`~hsct_sim.vehicle.model.AircraftModel`, its sensors by their names."""
        return cls(tuple(measured_signals(model.sensor_names)), tuple(model.input_names), tuple(model.input_units),
                   np.asarray(model.input_min, float), np.asarray(model.input_max, float), float(dt_s),
                   tuple(model.sensor_names))

    def index(self, names) -> np.ndarray:
        return np.array([self.input_names.index(n) for n in names], dtype=np.int64)


@runtime_checkable
class Controller(Protocol):
    """A control law (see the module's docstring for the contract, units and signs)."""

    name: str
    signals: tuple
    inputs: tuple
    state_names: tuple

    def reset(self, t_s: float, y: dict, u: dict) -> dict: ...

    def __call__(self, t_s: float, y: dict, state: dict): ...


@dataclass
class CompiledLaw:
    """A law as numba functions on one aircraft's arrays, with its parameters (see the module docstring).

    ``params`` (n_params,) for every aircraft or (n, n_params) one row each (a Monte Carlo's dispersed gains).
    """

    name: str
    signals: tuple
    inputs: tuple
    state_names: tuple
    init: object                 # numba: init(t, y, u, params, state) -> None
    step: object                 # numba: step(t, y, params, state, cmd) -> None
    params: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def param_rows(self, n: int) -> np.ndarray:
        p = np.asarray(self.params, dtype=float)
        return np.ascontiguousarray(np.broadcast_to(p if p.ndim == 2 else p[None, :], (n, p.shape[-1])))

    def _arrays(self, y):
        return np.ascontiguousarray(np.column_stack([np.asarray(y[s], dtype=float).reshape(-1) for s in self.signals])
                                    if self.signals else np.zeros((len(next(iter(y.values()))), 0)))

    def reset(self, t_s, y, u):
        ys = self._arrays(y)
        n = ys.shape[0]
        us = np.ascontiguousarray(np.column_stack([np.asarray(u[i], float).reshape(-1) for i in self.inputs]))
        st = np.zeros((n, len(self.state_names)))
        p = self.param_rows(n)
        for a in range(n):
            self.init(float(t_s), ys[a], us[a], p[a], st[a])
        return {name: st[:, j].copy() for j, name in enumerate(self.state_names)}

    def __call__(self, t_s, y, state):
        ys = self._arrays(y)
        n = ys.shape[0]
        st = np.ascontiguousarray(np.column_stack([state[s] for s in self.state_names]) if self.state_names
                                  else np.zeros((n, 0)))
        cmd = np.empty((n, len(self.inputs)))
        p = self.param_rows(n)
        for a in range(n):
            self.step(float(t_s), ys[a], p[a], st[a], cmd[a])
        for j, s in enumerate(self.state_names):
            state[s][...] = st[:, j]
        return cmd


def load_law(spec: str, setup: LawSetup, params: dict | None = None):
    """The law ``package.module:Factory`` (a file path ``path/to/file.py:Factory`` too) made for ``setup``
    with ``params``; LawError naming what is missing or refused."""
    if not isinstance(spec, str) or ":" not in spec:
        raise LawError(f"a law is named 'package.module:Factory', got {spec!r}", law=str(spec))
    module_name, _, attr = spec.rpartition(":")
    try:
        if module_name.endswith(".py"):
            # Named by its path, the same in every process, and in sys.modules: numba's disk cache of a function
            # (cache=True) imports its module by name to load it, and found none in the next process (a
            # ModuleNotFoundError for '<dynamic>' from a law file's second run).
            name = f"hsct_law_{hashlib.sha1(str(Path(module_name).resolve()).encode()).hexdigest()[:16]}"
            mod_spec = importlib.util.spec_from_file_location(name, module_name)
            if mod_spec is None:
                raise ImportError(f"no file {module_name}")
            module = importlib.util.module_from_spec(mod_spec)
            sys.modules[name] = module
            try:
                mod_spec.loader.exec_module(module)
            except BaseException:
                del sys.modules[name]
                raise
        else:
            module = importlib.import_module(module_name)
        factory = getattr(module, attr)
    except (ImportError, AttributeError, FileNotFoundError) as exc:
        raise LawError(f"law {spec}: cannot load it: {exc}", law=spec) from None
    except Exception as exc:      # a syntax error or a raise in the law's module: its traceback was all there was
        raise LawError(f"law {spec}: cannot load it: its module failed: {type(exc).__name__}: {exc}", law=spec) from None
    try:
        law = factory(setup, **dict(params or {}))
    except LawError:
        raise
    except (TypeError, ValueError, KeyError) as exc:
        raise LawError(f"law {spec}: its factory refused the parameters {dict(params or {})}: {exc}", law=spec) from None
    return law


class LawRunner:
    """A law bound to a vehicle: checks the interface, calls it, and turns a failure into a :class:`LawError`
    naming the time, the step and the law.  The one way every runner calls a law."""

    def __init__(self, law, setup: LawSetup):
        self.law, self.setup = law, setup
        self.name = str(getattr(law, "name", type(law).__name__))
        for attr in ("signals", "inputs", "state_names"):
            if not hasattr(law, attr):
                raise LawError(f"law {self.name} has no '{attr}': not a Controller (hsct_sim.control.interface)",
                               law=self.name)
        self.signals, self.inputs = tuple(law.signals), tuple(law.inputs)
        self.state_names = tuple(law.state_names)
        unknown = [s for s in self.signals if s not in setup.signal_names]
        if unknown:
            raise LawError(f"law {self.name} reads unknown signals {unknown}; signals are {setup.signal_names}",
                           law=self.name)
        unknown = [i for i in self.inputs if i not in setup.input_names]
        if unknown:
            raise LawError(f"law {self.name} commands unknown inputs {unknown}; inputs are {setup.input_names}",
                           law=self.name)
        self.index = setup.index(self.inputs)
        self.state = None

    def _y(self, y):
        return {s: y[s] for s in self.signals}

    def _fail(self, what, t, k):
        return LawError(f"control law {self.name} {what} at t = {t:.4f} s (step {k})", t, k, self.name)

    def reset(self, t_s: float, y: dict, u_held) -> dict:
        """Engage the law at t with signals y and the held inputs u_held (n, n_inputs); returns its states."""
        u = {name: u_held[:, i] for name, i in zip(self.inputs, self.index)}
        try:
            state = self.law.reset(t_s, self._y(y), u)
        except Exception as exc:
            raise self._fail(f"raised {type(exc).__name__}: {exc} in reset", t_s, 0) from exc
        state = {} if state is None else state
        if set(state) != set(self.state_names):
            raise self._fail(f"reset gave states {sorted(state)}, not its state_names {list(self.state_names)}", t_s, 0)
        self.state = state
        return state

    def command(self, t_s: float, k: int, y: dict, u_held) -> np.ndarray:
        """The inputs (n, n_inputs) for step k: ``u_held`` with the law's inputs replaced by its commands."""
        try:
            cmd = self.law(t_s, self._y(y), self.state)
        except Exception as exc:
            raise self._fail(f"raised {type(exc).__name__}: {exc}", t_s, k) from exc
        n = u_held.shape[0]
        cmd = np.asarray(cmd, dtype=float)
        if cmd.shape == (len(self.inputs),) and n == 1:
            cmd = cmd[None, :]
        if cmd.shape != (n, len(self.inputs)):
            raise self._fail(f"returned shape {cmd.shape}, not ({n}, {len(self.inputs)}) (aircraft, its inputs "
                             f"{list(self.inputs)})", t_s, k)
        if not np.all(np.isfinite(cmd)):
            a, j = np.argwhere(~np.isfinite(cmd))[0]
            raise self._fail(f"returned {cmd[a, j]} for {self.inputs[j]} (aircraft {a})", t_s, k)
        u = np.array(u_held, dtype=float)
        u[:, self.index] = cmd
        return u


# Entries of a held or dead state's rows that count as zero (a copy s_{k+1} = s_k differences to 1 within round-off).
_CLASSIFY_TOL = 1e-7


@dataclass
class LawLinearization:
    """A law linearized about an operating point, in the discrete time of its step (the sampling contract)::

        s_{k+1} = A s_k + B y_k + B_ref r_k          law states (those with dynamics)
        c_k     = C s_k + D y_k + D_ref r_k          its commands, ``command_names`` order, each input's unit

    perturbations about ``s0``, ``y0``, ``c0``; ``y`` the signals it reads (``signal_names``, each in its
    signal's unit: rad, rad/s, ft, g, ...).  Its states are sorted by how they move at the point:

    * dynamic (``state_names``): integrators, filters, washouts;
    * held (``reference_names``; s_{k+1} = s_k, moved by nothing): the references and base inputs taken at
      engagement (``h_ref_ft``, ``u_base_DELEV``): the law's reference/command inputs r, a change of one held
      from step k on;
    * dead (``dead_names``; s_{k+1} is the same whatever s_k and y_k are: clocks like ``t_last_s``): left
      out, as their perturbation is 0 from the first step on; so are states nothing reads at the point (no
      command, no other state, not themselves: a rate limiter's last output below the limit).

    ``meta``: the time and step of the point, ``dt_s``, the offset of the law's command from the trim inputs
    (``command_offset``: the law holds the trim when it is 0) and of its states from a fixed point.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    B_ref: np.ndarray
    D_ref: np.ndarray
    state_names: tuple
    signal_names: tuple
    command_names: tuple
    reference_names: tuple
    dead_names: tuple
    s0: np.ndarray
    y0: np.ndarray
    c0: np.ndarray
    r0: np.ndarray
    dt_s: float
    meta: dict = field(default_factory=dict)


def linearize_law(law, setup: LawSetup, y0: dict, u0, t0_s: float = 0.0, steps: dict | None = None
                  ) -> LawLinearization:
    """The law's :class:`LawLinearization` about the signals ``y0`` ({signal: float}) and inputs ``u0``
    (n_inputs,) held at engagement: engaged (``reset``) at ``t0_s``, stepped once at t0 (step 0), then
    differenced at step 1 (t0 + dt), its states those step 0 left, by central differences over ONE batched
    call of the law (one row per perturbation; ``steps``: {signal or state name: step}, default 1e-6 of the
    magnitude, at least 1e-6).  Exact for a law linear in its signals and states (to round-off)."""
    runner = law if isinstance(law, LawRunner) else LawRunner(law, setup)
    u0 = np.asarray(u0, dtype=float).reshape(1, -1)
    y = {s: np.array([float(y0[s])]) for s in runner.signals}
    runner.reset(t0_s, y, u0)
    c_start = runner.command(t0_s, 0, y, u0)[0, runner.index]
    s_names, sig = runner.state_names, runner.signals
    s1 = np.array([float(np.asarray(runner.state[s]).reshape(-1)[0]) for s in s_names])
    yv = np.array([float(y0[s]) for s in sig])
    steps = dict(steps or {})
    v = np.concatenate([s1, yv])
    names = s_names + sig
    h = np.array([float(steps.get(nm, max(1e-6, 1e-6 * abs(val)))) for nm, val in zip(names, v)])
    m = len(v)
    rows = np.concatenate([np.zeros((1, m)), np.diag(h), -np.diag(h)]) + v[None]
    ns = len(s_names)
    runner.state = {s: rows[:, j].copy() for j, s in enumerate(s_names)}
    t1 = t0_s + setup.dt_s
    cmd = runner.command(t1, 1, {s: rows[:, ns + j].copy() for j, s in enumerate(sig)},
                         np.repeat(u0, len(rows), axis=0))[:, runner.index]
    s_next = np.column_stack([np.asarray(runner.state[s], dtype=float).reshape(-1) for s in s_names]) \
        if ns else np.zeros((len(rows), 0))
    jac = lambda vals: ((vals[1:m + 1] - vals[m + 1:]) / (2.0 * h)[:, None]).T   # noqa: E731
    js, jc = jac(s_next), jac(cmd)                       # (ns, m), (n_cmd, m)
    a_all, b_all, c_all, d_all = js[:, :ns], js[:, ns:], jc[:, :ns], jc[:, ns:]
    eye = np.eye(ns)
    quiet_rows = [np.all(np.abs(b_all[i]) <= _CLASSIFY_TOL) for i in range(ns)]
    held = [i for i in range(ns) if quiet_rows[i] and np.all(np.abs(a_all[i] - eye[i]) <= _CLASSIFY_TOL)]
    # A state nothing reads at the point (a rate limiter's last output while the limit is not reached) moves no
    # command and no other state: left out with the dead ones (its root at z = 0 is no mode of the loop).
    unread = [i for i in range(ns) if np.all(np.abs(a_all[np.arange(ns) != i, i]) <= _CLASSIFY_TOL)
              and abs(a_all[i, i]) <= _CLASSIFY_TOL and np.all(np.abs(c_all[:, i]) <= _CLASSIFY_TOL)]
    dead = [i for i in range(ns) if (quiet_rows[i] and np.all(np.abs(a_all[i]) <= _CLASSIFY_TOL)) or i in unread]
    dyn = [i for i in range(ns) if i not in held and i not in dead]
    pick = lambda idx: tuple(s_names[i] for i in idx)   # noqa: E731
    u_cmd0 = u0[0, runner.index]
    return LawLinearization(
        a_all[np.ix_(dyn, dyn)], b_all[dyn], c_all[:, dyn], d_all, a_all[np.ix_(dyn, held)], c_all[:, held],
        pick(dyn), sig, runner.inputs, pick(held), pick(dead), s1[dyn], yv, cmd[0], s1[held], float(setup.dt_s),
        meta={"law": runner.name, "t_s": float(t1), "step": 1, "dt_s": float(setup.dt_s),
              "command_offset": dict(zip(runner.inputs, (cmd[0] - u_cmd0).tolist())),
              "command_offset_step0": dict(zip(runner.inputs, (c_start - u_cmd0).tolist())),
              "state_drift": dict(zip(pick(dyn), (s_next[0, dyn] - s1[dyn]).tolist()))})
