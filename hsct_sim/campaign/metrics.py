"""Per-run metrics of a Monte Carlo run, from its time history (degrees and deg/s where named so)."""
from __future__ import annotations

import numpy as np

from ..core import state as S

DEG = np.degrees(1.0)
# Time histories kept for the percentile bands of the summary: (column, signal, scale to the named unit).
HISTORY_SIGNALS = (("alpha_deg", "alpha_rad", DEG), ("beta_deg", "beta_rad", DEG), ("phi_deg", "phi", DEG),
                   ("p_dps", "p", DEG), ("q_dps", "q", DEG), ("r_dps", "r", DEG), ("nz_g", "nz_g", 1.0),
                   ("ny_g", "ny_g", 1.0), ("h_ft", "h", 1.0))


def metric_names(sensor_names) -> list:
    """Every metric of a run, in column order."""
    names = ["alpha_max_deg", "alpha_min_deg", "beta_peak_deg", "nz_max_g", "nz_min_g", "ny_peak_g",
             "phi_peak_deg", "p_peak_dps", "q_peak_dps", "r_peak_dps", "h_min_ft", "vt_min_fps", "mach_min",
             "settle_time_s"]
    for s in sensor_names:
        names += [f"ny_peak_{s}_g", f"nz_max_{s}_g", f"nz_min_{s}_g"]
    return names


def batch_metrics(th, sensor_names, settle_band_dps: float) -> dict:
    """Peaks and extremes of every aircraft of a batch at once: {metric: (n,) array}.

    The k-th of ``sensor_names`` is the model's sensor k + 1 (each aircraft's at its own position).
    ``settle_time_s``: the last time any body rate exceeded ``settle_band_dps`` (0 if none ever did; the
    run's end if one still does).
    """
    col = lambda name: np.asarray(th[name], dtype=float)   # noqa: E731   (time, aircraft)
    rates = np.abs(th.states[:, :, S.P:S.R + 1]) * DEG
    moving = np.any(rates > settle_band_dps, axis=2)
    last = len(th.time_s) - 1 - np.argmax(moving[::-1], axis=0)
    settle = np.where(moving.any(axis=0), np.asarray(th.time_s, dtype=float)[last] if len(th.time_s) else 0.0, 0.0)
    m = {"alpha_max_deg": col("alpha_rad").max(axis=0) * DEG, "alpha_min_deg": col("alpha_rad").min(axis=0) * DEG,
         "beta_peak_deg": np.abs(col("beta_rad")).max(axis=0) * DEG, "nz_max_g": col("nz_g").max(axis=0),
         "nz_min_g": col("nz_g").min(axis=0), "ny_peak_g": np.abs(col("ny_g")).max(axis=0),
         "phi_peak_deg": np.abs(col("phi")).max(axis=0) * DEG, "p_peak_dps": rates[:, :, 0].max(axis=0),
         "q_peak_dps": rates[:, :, 1].max(axis=0), "r_peak_dps": rates[:, :, 2].max(axis=0),
         "h_min_ft": col("h").min(axis=0), "vt_min_fps": col("vt_fps").min(axis=0),
         "mach_min": col("mach").min(axis=0), "settle_time_s": settle}
    for k, s in enumerate(sensor_names):
        m[f"ny_peak_{s}_g"] = np.abs(col(f"ny_s{k + 1}_g")).max(axis=0)
        nz = col(f"nz_s{k + 1}_g")
        m[f"nz_max_{s}_g"], m[f"nz_min_{s}_g"] = nz.max(axis=0), nz.min(axis=0)
    return m


def histories(th, every: int) -> list:
    """The summary's time histories of every aircraft of a batch, every ``every``-th recorded sample:
    one dict per aircraft, the time and each of :data:`HISTORY_SIGNALS` in its unit."""
    time_s = np.asarray(th.time_s[::every], dtype=float)
    signals = {name: np.ascontiguousarray((np.asarray(th[signal][::every], dtype=float) * scale).T)
               for name, signal, scale in HISTORY_SIGNALS}
    return [{"time_s": time_s, **{name: v[a] for name, v in signals.items()}} for a in range(th.states.shape[1])]
