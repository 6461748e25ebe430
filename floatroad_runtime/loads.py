"""Generalized load vector F(t) = sum_a P_a b(x_a(t)) of moving axles (eqs 7.1-7.7, III.65).

On pontoon i the load vector of a unit load is linear in the local coordinate xi,
b(x) = e0_i + xi e1_i (generated ``pontoon_*_load``), so F(t) is evaluated for many times at once
from two small per-pontoon tables. ``thesis_literal=True`` reproduces App. V.3 (rigid_sv.m,
rigid_mv.m) including its two slips on the last pontoon (docs/errata.md, E5/E6).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from floatroad_runtime.model import Model, pontoon_dofs
from floatroad_runtime.traffic import Axles, Traffic


@dataclass(frozen=True)
class LoadTable:
    """Per-pontoon DOF indices (-1 = none) and coefficients: b = c0 + xi c1 on those DOFs."""

    dofs: np.ndarray   # (N, 2) int
    c0: np.ndarray     # (N, 2)
    c1: np.ndarray     # (N, 2)


def load_table(model: Model, thesis_literal: bool = False) -> LoadTable:
    n = model.road.n_pontoons
    dofs = np.full((n, 2), -1)
    c0 = np.zeros((n, 2))
    c1 = np.zeros((n, 2))
    starts = model.road.pontoon_starts
    for i, d in enumerate(pontoon_dofs(n)):
        b0 = model.load_matrix([starts[i]]).toarray()[0, d]
        b1 = model.load_matrix([starts[i] + 1e-3 * model.road.lengths[i]]).toarray()[0, d]
        dofs[i, : d.size] = d
        c0[i, : d.size] = b0
        c1[i, : d.size] = (b1 - b0) / (1e-3 * model.road.lengths[i])
    if thesis_literal:  # E5: moment of the last pontoon about its centre, with a minus sign
        c0[n - 1, 0] = 0.5 * model.road.lengths[-1]
        c1[n - 1, 0] = -1.0
    return LoadTable(dofs, c0, c1)


class LoadEvaluator:
    """Evaluates F(t) (shape (len(t), n_dofs)) for a model and traffic."""

    def __init__(self, model: Model, traffic: Traffic, thesis_literal: bool = False) -> None:
        self.model = model
        self.traffic = traffic
        self.axles: Axles = traffic.axles()
        self.table = load_table(model, thesis_literal)
        self.thesis_literal = thesis_literal
        road = model.road
        self.boundaries = np.concatenate(([0.0], np.cumsum(road.lengths)))

    def events(self) -> np.ndarray:
        """Times of load discontinuities (axles crossing pontoon boundaries)."""
        ev = self.traffic.events(self.boundaries)
        if self.thesis_literal:  # E6: the last time window is not divided by c
            ev = np.union1d(ev, self.axles.start_times + self.boundaries[-2])
        return ev

    def __call__(self, t: np.ndarray) -> np.ndarray:
        t = np.atleast_1d(np.asarray(t, dtype=float))
        road = self.model.road
        x = self.axles.positions(t, road.total_length)
        rows, axle = np.nonzero(~np.isnan(x))          # only the axles that are on the road
        idx, xi = self.model.locate(x[rows, axle])
        weight = self.axles.loads[axle]
        if self.thesis_literal:
            since_entry = t[rows] - self.axles.start_times[axle]
            last = idx == road.n_pontoons - 1
            weight = np.where(last & (since_entry < self.boundaries[-2]), 0.0, weight)
        n_dofs = self.model.n_dofs
        out = np.zeros(t.size * n_dofs + 1)
        for j in range(2):
            d = self.table.dofs[idx, j]
            val = weight * (self.table.c0[idx, j] + xi * self.table.c1[idx, j])
            flat = np.where(d >= 0, rows * n_dofs + d, t.size * n_dofs)
            out += np.bincount(flat, weights=val, minlength=out.size)
        return out[:-1].reshape(t.size, n_dofs)
