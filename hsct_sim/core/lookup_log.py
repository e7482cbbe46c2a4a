"""A log of the table lookups that fell outside their grids, owned by whoever made them.

A run's :class:`~hsct_sim.sim.stepper.Stepper` owns one; a trim or a linear model that wants its own
passes its own to the model's evaluations (``AircraftModel.evaluate(..., lookups=log)``), and lookups
made without a log are counted on the tables themselves (their lifetime counters, for the Python API).
So the trim and linearize requests the dynamics node serves on its analysis thread are never credited
to the simulation it is running, and two threads never write the same log.  A lookup outside a grid is
held at the edge or extrapolated along the edge segment, as each table's ``extrapolation`` says; the
report says which.
"""
from __future__ import annotations

import numpy as np


class LookupLog:
    """Which input of which table went how far outside its grid, how often, and in which steps.

    Kept per *slot* of a model's kernel data (one per table stack axis, see
    :mod:`hsct_sim.core.kernel_data`), as arrays, so that taking a compiled call's counts
    (:meth:`note_counts`, through ``KernelData.absorb``) and stamping a step (:meth:`mark`, one comparison
    when nothing went out) cost a few array operations, not a loop over the tables.
    """

    def __init__(self, kernel_data):
        self.kernel_data = kernel_data
        slots = max(kernel_data.n_slots, 1)
        self.counts = np.zeros(slots, dtype=np.int64)
        self.lowest, self.highest = np.full(slots, np.inf), np.full(slots, -np.inf)
        self.first_t, self.last_t = np.full(slots, np.nan), np.full(slots, np.nan)
        self.total = 0
        self._marked_total = 0
        self._marked = np.zeros(slots, dtype=np.int64)

    def note(self, stack, axis_counts, lowest, highest) -> None:
        """Lookups of ``stack`` outside its grid (count, lowest and highest coordinate per axis), as
        ``KernelData.absorb`` hands them over stack by stack."""
        for packed, slot in self.kernel_data.stacks:
            if packed is stack:
                axes = slice(slot, slot + len(stack.axis_names))
                self.counts[axes] += np.asarray(axis_counts, dtype=np.int64)
                np.minimum(self.lowest[axes], lowest, out=self.lowest[axes])
                np.maximum(self.highest[axes], highest, out=self.highest[axes])
                self.total = int(self.counts.sum())
                return

    def note_counts(self, counts, seen) -> None:
        """A compiled call's out-of-grid ``counts`` (n, slots) and ``seen`` (n, slots, 2) of this log's model."""
        self.counts += counts.sum(axis=0)
        np.minimum(self.lowest, seen[..., 0].min(axis=0), out=self.lowest)
        np.maximum(self.highest, seen[..., 1].max(axis=0), out=self.highest)
        self.total = int(self.counts.sum())

    def mark(self, t_s: float) -> None:
        """Stamp the lookups outside a grid noted since the last mark (in the step that starts at ``t_s``)."""
        if self.total == self._marked_total:
            return
        self._marked_total = self.total
        changed = self.counts != self._marked
        self.first_t[changed & np.isnan(self.first_t)] = t_s
        self.last_t[changed] = t_s
        self._marked[:] = self.counts

    def note_steps(self, kernel_data, slot_steps, t0_s: float, dt_s: float) -> None:
        """Take the first and last step (``slot_steps`` (slots, 2), -1 for none) of a compiled run's lookups
        outside a grid, per slot, as :meth:`mark` would have stamped them step by step."""
        went = slot_steps[:, 0] >= 0
        new = went & np.isnan(self.first_t)
        self.first_t[new] = t0_s + slot_steps[new, 0] * dt_s
        self.last_t[went] = t0_s + slot_steps[went, 1] * dt_s
        self._marked[:] = self.counts
        self._marked_total = self.total

    def _axes(self):
        """(stack, axis, slots) of every table input, each stack once (a stack packed twice has two slots)."""
        slots = {}
        for stack, slot in self.kernel_data.stacks:
            entry = slots.setdefault(id(stack), (stack, [[] for _ in stack.axis_names]))
            for d in range(len(stack.axis_names)):
                entry[1][d].append(slot + d)
        for stack, per_axis in sorted(slots.values(), key=lambda e: (e[0].source, e[0].names)):
            for d, axis in enumerate(stack.axis_names):
                yield stack, axis, per_axis[d]

    def by_tables(self) -> dict:
        """Lookups outside the grid per table group (its tables' names), the groups that had any."""
        out: dict = {}
        for stack, _, slots in self._axes():
            n = int(self.counts[slots].sum())
            if n:
                key = ", ".join(stack.names)
                out[key] = out.get(key, 0) + n
        return out

    def report(self) -> list:
        """One dict per (table group, input) that went outside its grid: tables, source, input, grid [lo, hi],
        seen [lowest, highest] outside, lookups, ``beyond`` ("clamped" or "extrapolated"), first and last
        step start time (s, None if not stamped)."""
        out = []
        for stack, axis, slots in self._axes():
            n = int(self.counts[slots].sum())
            if n:
                bp = stack.breakpoints[stack.axis_names.index(axis)]
                first, last = np.nanmin(self.first_t[slots]) if not np.isnan(self.first_t[slots]).all() else None, \
                    np.nanmax(self.last_t[slots]) if not np.isnan(self.last_t[slots]).all() else None
                out.append({"tables": ", ".join(stack.names), "source": stack.source, "input": axis,
                            "grid": [float(bp[0]), float(bp[-1])],
                            "seen": [float(self.lowest[slots].min()), float(self.highest[slots].max())],
                            "lookups": n, "beyond": "clamped" if stack.clamp else "extrapolated",
                            "first_t_s": None if first is None else float(first),
                            "last_t_s": None if last is None else float(last)})
        return out


def excursion_lines(report) -> list:
    """One line of text per entry of :meth:`LookupLog.report`, for warnings and run reports."""
    lines = []
    for r in report:
        lo, hi = r["grid"]
        seen_lo, seen_hi = r["seen"]
        parts = ([f"down to {seen_lo:.6g}"] if seen_lo < lo else []) + ([f"up to {seen_hi:.6g}"] if seen_hi > hi else [])
        when = ("" if r["first_t_s"] is None else
                f", in the steps from t = {r['first_t_s']:.4g} s to {r['last_t_s']:.4g} s")
        how = "held at the edge" if r["beyond"] == "clamped" else "extrapolated beyond the edge"
        lines.append(f"{r['input']} went {' and '.join(parts)} (grid {lo:g} to {hi:g}) in {r['tables']} "
                     f"[{r['source']}]: {r['lookups']} lookups {how}{when}")
    return lines
