"""Time integration of x_dot = f(t, x): Euler (the report's), RK4, and adaptive scipy.

Fixed-step methods run at any rate and step a whole batch of aircraft at once.
``f`` is called as ``f(t, x)`` with x of shape (n, n_states).
"""
from __future__ import annotations


def euler_step(f, t, x, dt):
    """Forward Euler, as the report ran the check case at 40 Hz (section 8.4)."""
    return x + dt * f(t, x)


def rk4_step(f, t, x, dt):
    """Classical fourth-order Runge-Kutta."""
    k1 = f(t, x)
    k2 = f(t + 0.5 * dt, x + 0.5 * dt * k1)
    k3 = f(t + 0.5 * dt, x + 0.5 * dt * k2)
    k4 = f(t + dt, x + dt * k3)
    return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def adaptive_step(f, t, x, dt, rtol=1e-8, atol=1e-8, method="DOP853"):
    """Advance by dt with scipy's error-controlled solver (inputs held over the interval)."""
    from scipy.integrate import solve_ivp  # here, not at the top: a fixed-step run starts without it (~0.2 s)

    shape = x.shape
    sol = solve_ivp(lambda tt, y: f(tt, y.reshape(shape)).ravel(), (t, t + dt), x.ravel(),
                    method=method, rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(f"adaptive integrator failed at t = {t:.6g} s: {sol.message}")
    return sol.y[:, -1].reshape(shape)


STEPPERS = {"euler": euler_step, "rk4": rk4_step, "adaptive": adaptive_step}


def get_stepper(name: str):
    try:
        return STEPPERS[name]
    except KeyError:
        raise ValueError(f"unknown integrator {name!r}; choose one of {sorted(STEPPERS)}") from None
