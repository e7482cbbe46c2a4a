"""Campaigns: Monte Carlo dispersions and envelope sweeps, in batches on local cores or as Ray tasks.

A layer above ``report`` (its summaries use the report's plotting) and below ``ros``:
:mod:`.spec` reads a campaign file, :mod:`.dispersions` draws each run's dispersions from
its own seed, :mod:`.montecarlo` and :mod:`.sweep` evaluate one batch, :mod:`.runner` runs
the batches and keeps their results on disk, :mod:`.database` exports a sweep's linear
models, :mod:`.bands` computes the percentile bands from the batch files in bounded memory,
:mod:`.summary_report` draws the summary.
"""
