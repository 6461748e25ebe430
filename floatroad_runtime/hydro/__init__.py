"""Hydrodynamic parameters of a pontoon (thesis §8, §9.2, App. IV, V.4); see docs/hydro.md.

Modules and what each depends on (no module imports a later one except ``tables``/``sets``):

* ``coefficients`` — the contract with the model (``HydroCoefficients``)
* ``dispersion``   — roots of the dispersion relations (scipy)
* ``thesis_port``  — literal port of wavediffraction.m, ``method="thesis"`` (dispersion)
* ``strip``        — rigid strip by eigenfunction matching, ``method="strip"`` (dispersion)
* ``fem2d``        — independent P1 FEM check of ``strip`` (dispersion, scipy.sparse)
* ``radiation``    — conversion to the model's units (strip)
* ``natural_frequency`` — fixed point omega^2 = k/(m + a(omega)) (radiation)
* ``sets``         — set ``strip`` and CasADi interpolants (natural_frequency, coefficients)
* ``tables``, ``plots`` — period tables per method and their figures (used by the CLI)
"""
