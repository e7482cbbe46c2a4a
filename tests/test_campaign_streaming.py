"""Campaigns that stream: the percentile bands come from the batch files in bounded memory and equal the bands
of every history loaded at once, to the bit; the memory they take does not grow with the number of batch files."""
from __future__ import annotations

import tracemalloc

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from test_campaign import mc_raw, short_scenario

from hsct_sim.campaign.bands import history_bands
from hsct_sim.campaign.metrics import HISTORY_SIGNALS
from hsct_sim.campaign.runner import batch_files, extra_table, run_campaign
from hsct_sim.campaign.spec import parse_campaign
from hsct_sim.campaign.summary_report import PERCENTILES

NAMES = [n for n, _, _ in HISTORY_SIGNALS]


def in_memory_bands(rows, names):
    """The bands as the finish step drew them before it streamed: every history at once."""
    runs = [h for h in rows if len(h["time_s"])]
    t = np.asarray(runs[0]["time_s"])
    out = {}
    for name in names:
        y = np.array([h[name] for h in runs if len(h[name]) == len(t)])
        out[name] = (np.percentile(y, PERCENTILES, axis=0), y.min(axis=0), y.max(axis=0))
    return t, len(runs), out


def write_batches(folder, n_files, runs_per_file, n_t, names, seed=1, failed_every=0):
    """Batch history files of random walks (a run every ``failed_every`` empty, as a failed run's is)."""
    rng = np.random.default_rng(seed)
    t = np.arange(n_t) * 0.1
    paths = []
    for b in range(n_files):
        rows = []
        for k in range(runs_per_file):
            i = b * runs_per_file + k
            empty = failed_every and i % failed_every == failed_every - 1
            rows.append({"index": i, "time_s": np.zeros(0) if empty else t,
                         **{n: np.zeros(0) if empty else np.cumsum(rng.normal(size=n_t)) for n in names}})
        path = folder / f"b{b:06d}.extra.parquet"
        pq.write_table(pa.Table.from_pylist(rows), path)
        paths.append(path)
    return paths


def test_streamed_bands_equal_in_memory_ones_in_any_block_size(tmp_path):
    names = NAMES[:3]
    paths = write_batches(tmp_path, 7, 13, 57, names, failed_every=9)
    rows = pa.concat_tables([pq.read_table(p) for p in paths]).to_pylist()
    t, runs, expected = in_memory_bands(rows, names)
    for budget in (1, 8 * 81 * 5, 2 ** 26):        # one sample per block, 5, all at once
        bands = history_bands(paths, names, PERCENTILES, budget_bytes=budget)
        assert bands.runs == runs == 91 - 10 and np.array_equal(bands.time_s, t)
        for name in names:
            values, lo, hi = expected[name]
            np.testing.assert_array_equal(bands.values[name], values)
            np.testing.assert_array_equal(bands.minimum[name], lo)
            np.testing.assert_array_equal(bands.maximum[name], hi)


def _peak_bytes(paths, budget):
    history_bands(paths[:1], NAMES[:1], PERCENTILES)        # what a first call sets up once
    tracemalloc.start()
    history_bands(paths, NAMES[:1], PERCENTILES, budget_bytes=budget)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return peak


def test_band_memory_does_not_grow_with_the_number_of_batch_files(tmp_path):
    (tmp_path / "few").mkdir()
    (tmp_path / "many").mkdir()
    n_t, per_file, budget = 201, 40, 256 * 1024
    few = write_batches(tmp_path / "few", 4, per_file, n_t, NAMES[:1])
    many = write_batches(tmp_path / "many", 40, per_file, n_t, NAMES[:1])
    one_signal_all_runs = 40 * per_file * n_t * 8                     # 2.6 MB: what loading it whole would take
    peak_few, peak_many = _peak_bytes(few, budget), _peak_bytes(many, budget)
    assert peak_many < 1.5 * peak_few + 64 * 1024, (peak_few, peak_many)
    assert peak_many < 3 * budget + 2 * per_file * n_t * 8 < one_signal_all_runs / 2, peak_many


@pytest.mark.slow
def test_streamed_bands_of_a_small_campaign_equal_the_in_memory_ones(tmp_path):
    spec = parse_campaign(mc_raw(short_scenario(tmp_path), runs=6, batch_size=2), "mc.yaml")
    run_campaign(spec, tmp_path / "c", workers=1)
    t, runs, expected = in_memory_bands(extra_table(spec, tmp_path / "c").to_pylist(), NAMES)
    bands = history_bands(batch_files(spec, tmp_path / "c", extra=True), NAMES, PERCENTILES, budget_bytes=8 * 6 * 3)
    assert runs == bands.runs == 6 and np.array_equal(bands.time_s, t)
    for name in NAMES:
        np.testing.assert_array_equal(bands.values[name], expected[name][0])
        np.testing.assert_array_equal(bands.minimum[name], expected[name][1])
        np.testing.assert_array_equal(bands.maximum[name], expected[name][2])
