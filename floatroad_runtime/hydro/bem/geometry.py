"""Geometry of the pontoon chain as the BEM sees it: boxes in a row on the x axis.

Pontoon ``i`` (0-based) occupies ``x_start[i] <= x <= x_start[i] + L_i``, ``|y| <= B/2`` and
``-d <= z <= 0`` with z upward and the still water level at z = 0 (Capytaine's frame). The draft
is ``d = rho_0 h / rho`` (thesis §5). Consecutive pontoons are ``gap`` apart; with ``gap = 0`` the
fluid sees one continuous hull whose bottom is split into the pontoons' panels (the thesis
situation of hinged pontoons with negligible slits), so no two walls coincide.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from floatroad_runtime.errors import InputError


@dataclass(frozen=True)
class RoadGeometry:
    """Boxes of the road and the water they float on.

    Attributes
    ----------
    lengths : tuple of float, m
        L_i, one per pontoon (N >= 1; the model needs N >= 3, single boxes are for checks).
    width : float, m
        B, across the road (y).
    draft : float, m
        d = rho_0 h / rho.
    depth : float, m
        Water depth H0; ``inf`` for deep water.
    gap : float, m
        Clear distance between consecutive pontoons (0 = one continuous hull).
    """

    lengths: tuple[float, ...]
    width: float
    draft: float
    depth: float = float("inf")
    gap: float = 0.0

    def __post_init__(self) -> None:
        lengths = tuple(float(v) for v in np.atleast_1d(self.lengths))
        object.__setattr__(self, "lengths", lengths)
        if not lengths or min(lengths) <= 0.0:
            raise InputError("lengths", lengths, "one positive length per pontoon")
        if self.width <= 0.0:
            raise InputError("width", self.width, "a positive width in m")
        if self.draft <= 0.0:
            raise InputError("draft", self.draft, "a positive draft in m")
        if not self.depth > self.draft:
            raise InputError("depth", self.depth, f"more than the draft {self.draft} m (or inf)")
        if self.gap < 0.0:
            raise InputError("gap", self.gap, "a gap >= 0 m")

    @classmethod
    def from_road(cls, lengths, width: float, height: float, density: float, depth: float,
                  water_density: float = 1000.0, gap: float = 0.0) -> RoadGeometry:
        """Geometry from the model's road parameters (draft from Archimedes, thesis §5)."""
        if water_density <= 0.0 or density <= 0.0 or density >= water_density:
            raise InputError("density", density,
                             f"0 < density < water density {water_density} kg/m^3")
        return cls(tuple(lengths), float(width), float(density) * float(height) / water_density,
                   float(depth), float(gap))

    @property
    def n_pontoons(self) -> int:
        return len(self.lengths)

    @property
    def x_start(self) -> np.ndarray:
        """Left end of each pontoon, m."""
        lengths = np.asarray(self.lengths)
        return np.concatenate([[0.0], np.cumsum(lengths[:-1] + self.gap)])

    @property
    def x_centre(self) -> np.ndarray:
        """Centre of each pontoon (also its BEM rotation centre, at z = 0), m."""
        return self.x_start + 0.5 * np.asarray(self.lengths)

    @property
    def total_length(self) -> float:
        return float(self.x_start[-1] + self.lengths[-1])

    def key(self) -> dict:
        """Plain-data description used for cache keys and dataset attributes."""
        return {"lengths": list(self.lengths), "width": self.width, "draft": self.draft,
                "depth": "inf" if np.isinf(self.depth) else self.depth, "gap": self.gap}
