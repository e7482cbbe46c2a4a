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

    Built on the table stacks of a model's kernel data (:class:`~hsct_sim.core.kernel_data.KernelData`):
    :meth:`note` takes what a compiled call counted (through ``KernelData.absorb``); :meth:`mark`, called
    at every step, stamps the steps, and costs one comparison when nothing went out.
    """

    def __init__(self, kernel_data):
        self.stacks = sorted({id(s): s for s, _ in kernel_data.stacks}.values(), key=lambda s: (s.source, s.names))
        self._index = {id(s): i for i, s in enumerate(self.stacks)}
        self.counts = [[0] * len(s.axis_names) for s in self.stacks]
        self.seen = [[[np.inf, -np.inf] for _ in s.axis_names] for s in self.stacks]
        self.first_t = [[None] * len(s.axis_names) for s in self.stacks]
        self.last_t = [[None] * len(s.axis_names) for s in self.stacks]
        self.total = 0
        self._marked_total = 0
        self._marked = [[0] * len(s.axis_names) for s in self.stacks]

    def note(self, stack, axis_counts, lowest, highest) -> None:
        """Lookups of ``stack`` outside its grid: count per axis, lowest and highest coordinate seen."""
        i = self._index.get(id(stack))
        if i is None:
            return
        for d, n in enumerate(axis_counts):
            if n:
                self.counts[i][d] += int(n)
                self.total += int(n)
                seen = self.seen[i][d]
                seen[0], seen[1] = min(seen[0], float(lowest[d])), max(seen[1], float(highest[d]))

    def mark(self, t_s: float) -> None:
        """Stamp the lookups outside a grid noted since the last mark (in the step that starts at ``t_s``)."""
        if self.total == self._marked_total:
            return
        self._marked_total = self.total
        for i, counts in enumerate(self.counts):
            for d, n in enumerate(counts):
                if n != self._marked[i][d]:
                    self._marked[i][d] = n
                    if self.first_t[i][d] is None:
                        self.first_t[i][d] = t_s
                    self.last_t[i][d] = t_s

    def note_steps(self, kernel_data, slot_steps, t0_s: float, dt_s: float) -> None:
        """Take the first and last step (``slot_steps`` (slots, 2), -1 for none) of a compiled run's lookups
        outside a grid, per slot of ``kernel_data``, as :meth:`mark` would have stamped them step by step."""
        for stack, slot in kernel_data.stacks:
            i = self._index.get(id(stack))
            if i is None:
                continue
            for d in range(len(stack.axis_names)):
                first, last = slot_steps[slot + d]
                if first >= 0:
                    if self.first_t[i][d] is None:
                        self.first_t[i][d] = t0_s + first * dt_s
                    self.last_t[i][d] = t0_s + last * dt_s
                self._marked[i][d] = self.counts[i][d]
        self._marked_total = self.total

    def by_tables(self) -> dict:
        """Lookups outside the grid per table group (its tables' names), the groups that had any."""
        return {", ".join(s.names): sum(c) for s, c in zip(self.stacks, self.counts) if sum(c)}

    def report(self) -> list:
        """One dict per (table group, input) that went outside its grid: tables, source, input, grid [lo, hi],
        seen [lowest, highest] outside, lookups, ``beyond`` ("clamped" or "extrapolated"), first and last
        step start time (s)."""
        out = []
        for i, s in enumerate(self.stacks):
            for d, axis in enumerate(s.axis_names):
                if self.counts[i][d]:
                    bp = s.breakpoints[d]
                    out.append({"tables": ", ".join(s.names), "source": s.source, "input": axis,
                                "grid": [float(bp[0]), float(bp[-1])], "seen": list(self.seen[i][d]),
                                "lookups": self.counts[i][d], "beyond": "clamped" if s.clamp else "extrapolated",
                                "first_t_s": self.first_t[i][d], "last_t_s": self.last_t[i][d]})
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
