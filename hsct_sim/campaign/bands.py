"""Percentile bands of a Monte Carlo campaign's time histories, computed from its batch files in bounded memory.

A batch's ``*.extra.parquet`` holds one row per run, each history signal a list column.  The bands are
read one signal and one batch file at a time, and of each file only a block of time samples is kept,
so at most ``budget_bytes`` of samples (every run at a block of times) are in memory whatever the
number of runs: at 100,000 runs of 201 samples a signal takes three blocks of 64 MB.  Each block's
percentiles are numpy's over the runs (``np.percentile(..., axis=0)``), column by column, so the
bands equal those of every history loaded at once, bit for bit.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pyarrow.compute as pc
import pyarrow.parquet as pq

BUDGET_BYTES = 64 * 2 ** 20     # samples held at once (np.percentile's partition copies them once more)


@dataclass
class Bands:
    """Per signal, over the runs flown to the end: percentiles (len(percentiles), n_times), min and max."""

    time_s: np.ndarray
    runs: int
    percentiles: tuple
    values: dict         # name -> (len(percentiles), n_times)
    minimum: dict        # name -> (n_times,)
    maximum: dict


def _column(path, name: str, length: int) -> np.ndarray:
    """(runs, length): the histories ``name`` of the file's runs that have ``length`` samples."""
    col = pq.read_table(path, columns=[name])[name].combine_chunks()
    keep = pc.equal(pc.list_value_length(col), length)
    kept = col.filter(keep)
    return kept.flatten().to_numpy(zero_copy_only=False).reshape(len(kept), length)


def history_bands(paths, names, percentiles, budget_bytes: int = BUDGET_BYTES) -> Bands:
    """The bands of the history columns ``names`` over the batch files ``paths`` (runs of full length only).

    A run's length is that of the first run with any samples; failed runs, whose histories are empty, and
    any shorter run are left out, as an in-memory ``np.array`` of equal-length rows would leave them out.
    """
    paths = [p for p in paths if pq.read_metadata(p).num_rows]
    time_s, counts = np.zeros(0), []
    for p in paths:
        col = pq.read_table(p, columns=["time_s"])["time_s"].combine_chunks()
        lengths = pc.list_value_length(col).to_numpy(zero_copy_only=False)
        if not len(time_s) and np.any(lengths > 0):
            time_s = np.asarray(col[int(np.argmax(lengths > 0))].values.to_numpy(zero_copy_only=False), dtype=float)
        counts.append(lengths)
    n_t = len(time_s)
    runs = int(sum(np.count_nonzero(c == n_t) for c in counts)) if n_t else 0
    out = Bands(time_s, runs, tuple(percentiles), {}, {}, {})
    if not runs:
        return out
    block = max(1, min(n_t, budget_bytes // (8 * runs)))
    for name in names:
        values = np.empty((len(percentiles), n_t))
        lo, hi = np.empty(n_t), np.empty(n_t)
        for t0 in range(0, n_t, block):
            t1 = min(n_t, t0 + block)
            y = np.empty((runs, t1 - t0))
            row = 0
            for p in paths:
                part = _column(p, name, n_t)[:, t0:t1]
                y[row:row + len(part)] = part
                row += len(part)
            values[:, t0:t1] = np.percentile(y, percentiles, axis=0)
            lo[t0:t1], hi[t0:t1] = y.min(axis=0), y.max(axis=0)
            del y
        out.values[name], out.minimum[name], out.maximum[name] = values, lo, hi
    return out
