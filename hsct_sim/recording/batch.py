"""Record library runs (batch runs, trim sweeps) as the same bag the dynamics node would write."""
from __future__ import annotations

import heapq
import time

from .cdr import layout as cdr_layout
from .messages import time_history_tables
from .recorder import Recorder
from .run_config import run_metadata, vehicle_files


def record_time_history(th, scenario, path, extra_metadata: dict | None = None, aircraft: int = 0,
                        on_error=None, clock: bool = False, commands: bool = False, log_epoch_ns: int | None = None,
                        **recorder_options) -> Recorder:
    """Write a TimeHistory of ``scenario`` to a bag at ``path``; returns the closed Recorder (see ``.ok``, ``.error``).

    Header stamps are simulation time; log times are ``log_epoch_ns`` (default: now, on the system clock)
    plus simulation time, as rosbag2 stamps a bag from a real clock -- so a viewer's timeline shows the day
    the run was made, not 1970.

    Every topic the node publishes for the run is written, with the run's
    configuration as metadata and the vehicle's data files attached, so
    :func:`hsct_sim.app.workflows.reproduce` can re-run it from the file alone.
    Messages are interleaved in time order as a live recording would be.
    """
    meta = run_metadata(scenario, method=th.meta.get("method"), dt_s=th.meta.get("dt_s"),
                        duration_s=float(th.time_s[-1]) if len(th.time_s) else None,
                        x0=th.states[0, aircraft] if len(th.states) else None,
                        u0=th.inputs[0, aircraft] if len(th.inputs) else None, extra=extra_metadata)
    attachments = [(name, data) for name, data, _ in vehicle_files(scenario.vehicle)]
    options = dict(recorder_options)
    if on_error is not None:
        options["on_error"] = on_error
    rec = Recorder(path, meta, attachments, background_flush=False, **options)
    epoch = time.time_ns() if log_epoch_ns is None else int(log_epoch_ns)
    if rec.ok:
        streams = []
        for order, table in enumerate(time_history_tables(th, scenario, aircraft, clock, commands)):
            # The layout comes from the first row so the template carries its real strings and lengths.
            layout = cdr_layout(rec._schema(table.msgtype)[1], table.msgtype, table.message(0))
            rows = layout.fill(table.columns, len(table))
            streams.append(_stream(order, table, rows, epoch))
        rec.write_encoded((table.topic, table.msgtype, rows[k], t) for t, _, k, table, rows in heapq.merge(*streams))
    rec.close()
    return rec


def _stream(order, table, rows, epoch):
    # (time, topic order, row) keys: at equal times topics keep the node's publishing order
    for k, t in enumerate(table.stamps_ns.tolist()):
        yield t + epoch, order, k, table, rows
