"""After the batches: the results, the database of a sweep, the summary and the bags of the selected runs."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pyarrow.parquet as pq

from .bands import history_bands
from .database import database, write_json, write_mat
from .metrics import HISTORY_SIGNALS
from .runner import RESULTS_NAME, batch_files, extra_table
from .single_run import write_runs
from .summary_report import (
    PERCENTILES,
    montecarlo_summary,
    plot_bands,
    plot_metrics,
    plot_sweep_maps,
    sweep_summary,
    worst_runs,
)

MAX_LIMIT_BAGS = 5     # bags of runs outside their limits, besides the worst runs


def finish(spec, folder, bags: bool = True) -> tuple:
    """(summary text, written paths) of a finished campaign in ``folder``.

    Monte Carlo: metric histograms/CDFs, percentile bands, and an MCAP bag (with CSV and PNG)
    of the ``worst`` runs and of the first runs outside their limits (``bags``), in ``folder/runs``.
    Sweep: ``database.json`` and ``database.mat`` and the maps over Mach and altitude.

    A Monte Carlo's histories stay in the batch files: the bands are computed from them in bounded
    memory (:mod:`hsct_sim.campaign.bands`), the metrics from the results' columns (8 bytes a run each).
    """
    folder = Path(folder)
    written = [folder / RESULTS_NAME]
    if spec.kind == "sweep":
        rows = pq.read_table(folder / RESULTS_NAME).to_pylist()
        db = database(spec, rows, extra_table(spec, folder).to_pylist())
        written += [write_json(db, folder / "database.json"), write_mat(db, folder / "database.mat"),
                    plot_sweep_maps(spec, rows, folder / "sweep_maps.png")]
        text = sweep_summary(spec, rows)
    else:
        results = pq.read_table(folder / RESULTS_NAME)
        bands = history_bands(batch_files(spec, folder, extra=True), [n for n, _, _ in HISTORY_SIGNALS], PERCENTILES)
        written += [plot_metrics(spec, results, folder / "metrics.png"), plot_bands(spec, bands, folder / "bands.png")]
        text = montecarlo_summary(spec, results, folder)
        if bags:
            status = results["status"].to_numpy(zero_copy_only=False)
            outside = results["index"].to_numpy()[(status == "ok") & ~results["passed"].to_numpy(zero_copy_only=False)]
            chosen = [r["index"] for r in worst_runs(spec, results)] + [int(i) for i in outside[:MAX_LIMIT_BAGS]]
            written += write_runs(spec, list(dict.fromkeys(chosen)), folder / "runs")[0]
            diverged = int(np.count_nonzero(status != "ok"))
            if diverged:
                text += (f"\nno bags for the {diverged} runs that diverged (the integration stopped); "
                         "their reasons are in results.parquet")
    (folder / "summary.txt").write_text(text + "\n")
    written.append(folder / "summary.txt")
    return text, written
