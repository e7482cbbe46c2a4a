"""Tests of the compiled Dryden step (hsct_sim.core.turbulence.dryden_step) as a compiled loop uses it:
noise drawn ahead, filters packed into a vehicle's KernelData, states stepped in place."""
import numpy as np
import pytest

from hsct_sim.core.kernel_data import KernelData
from hsct_sim.core.turbulence import _LAT_COV, _LAT_OUT, DrydenTurbulence, dryden_step, zoh_lateral, zoh_longitudinal

FT = 0.3048
KM_FT = 1000.0 / FT


def _conditions(n_steps, n, seed=9):
    """Per-step, per-aircraft speeds (one aircraft stopped) and altitudes (some below and above Table 7.1)."""
    rng = np.random.default_rng(seed)
    v = rng.uniform(0.0, 2500.0, (n_steps, n))
    v[:, 0] = 0.0
    h = rng.uniform(-1000.0, 110000.0, (n_steps, n))
    return v, h


def test_drawn_noise_and_kernel_loop_reproduce_step_bit_for_bit():
    n, n_steps, dt = 3, 60, 0.025
    v, h = _conditions(n_steps, n)
    by_step = DrydenTurbulence(seed=21, n=n)
    expected = np.array([by_step.step(dt, v[k], h[k]) for k in range(n_steps)])

    looped = DrydenTurbulence(seed=21, n=n)
    kd = KernelData()
    kd.floats([1.0, 2.0, 3.0])          # other components' data first: the offsets must be honoured
    kd.ints([5, 6, 7])
    o = looped.pack(kd)
    fdata, idata = kd.finish()
    counts, seen = kd.scratch(n)
    noise = looped.draw_noise(n_steps)
    assert noise.shape == (n_steps, n, 3)
    z_u, s_lat = looped.state_arrays()
    got = np.empty((n_steps, n, 3))
    for k in range(n_steps):
        for i in range(n):
            dryden_step(fdata, idata, o, z_u[i:i + 1], s_lat[i], noise[k, i], dt, v[k, i], h[k, i], got[k, i],
                        counts[i], seen[i])
    np.testing.assert_array_equal(got, expected)
    np.testing.assert_array_equal(np.concatenate([z_u, s_lat.ravel()]),
                                  np.concatenate([by_step._z_u, by_step._s_lat.ravel()]))
    # The generator stands where the steps left it: stepping on gives the same gusts.
    np.testing.assert_array_equal(looped.step(dt, 1200.0, 30000.0), by_step.step(dt, 1200.0, 30000.0))
    # Lookups outside the altitude grids were counted by the kernel as by step().
    kd.absorb(counts, seen)
    assert looped._scales.out_of_range_count == by_step._scales.out_of_range_count > 0


def test_state_arrays_survive_reset():
    turb = DrydenTurbulence(seed=2, n=2)
    z_u, s_lat = turb.state_arrays()
    first = z_u.copy()
    turb.step(0.1, 2000.0, 20000.0)
    assert np.all(z_u != first)                      # stepped in place
    turb.reset()
    assert turb.state_arrays()[0] is z_u and turb.state_arrays()[1] is s_lat
    np.testing.assert_array_equal(z_u, first)


def test_gust_statistics_follow_a_change_of_flight_condition_at_once():
    # The scaled states keep their stationary covariance whatever V/L is, so
    # one step after a jump in altitude and speed the ensemble variance is the
    # new sigma^2 (times the exact one-step factor from the stationary
    # covariance P, 0.5 % low at x = V dt / L ~ 0.2), and the one-step
    # correlations are those of the exact ZOH at the new x.  50000 aircraft:
    # the variances are known to ~0.6 %, the correlations to ~0.002.
    n, dt, v = 50000, 0.5, 2300.0
    turb = DrydenTurbulence(seed=4, n=n)
    for _ in range(20):
        before = turb.step(dt, 800.0, 20.0 * KM_FT)
    after = turb.step(dt, v, 12.0 * KM_FT)
    su, sw, lu, lw = turb.parameters(12.0 * KM_FT)
    su0, sw0, _, _ = turb.parameters(20.0 * KM_FT)
    assert su / su0 > 1.5 and sw / sw0 > 1.5        # sigma jumps: the variance check discriminates

    phi_u, gamma_u = zoh_longitudinal(v * dt / lu)
    phi, coupling, gamma1, gamma2 = zoh_lateral(v * dt / lw)
    Phi, Gam = np.array([[phi, 0.0], [phi * coupling, phi]]), np.array([gamma1, gamma2])
    var_w = _LAT_OUT @ (Phi @ _LAT_COV @ Phi.T + np.outer(Gam, Gam)) @ _LAT_OUT
    np.testing.assert_allclose(after.var(axis=0), [su**2 * (phi_u**2 + gamma_u**2), sw**2 * var_w, sw**2 * var_w],
                               rtol=0.03)
    assert np.corrcoef(before[:, 0], after[:, 0])[0, 1] == pytest.approx(phi_u, abs=0.01)
    # Lateral and vertical: the one-step output correlation of the two-state filter, c' Phi P c.
    corr_w = _LAT_OUT @ Phi @ _LAT_COV @ _LAT_OUT
    assert abs(corr_w - phi) > 0.05                 # not a first-order filter's
    for k in (1, 2):
        assert np.corrcoef(before[:, k], after[:, k])[0, 1] == pytest.approx(corr_w, abs=0.01)
