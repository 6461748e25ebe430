"""Numbers for docs/bem.md: mesh convergence, Haskind, strip limit, coupling, thesis-final fit.

Usage::

    PYTHONPATH=. python benchmarks/bem_checks.py SECTION [SECTION ...] [--cache-dir DIR]

Sections: ``convergence``, ``convergence_y``, ``haskind``, ``strip``, ``coupling``, ``fit``.
``coupling`` and ``fit`` use the thesis-final sweep of ``benchmarks/bench_bem.py`` (pass the
same ``--cache-dir`` so they read it instead of solving again). Each section writes
``benchmarks/results/bem_<section>.json``.
"""

from __future__ import annotations

import argparse
import json
import logging
import time
from pathlib import Path

import numpy as np

from floatroad_runtime.hydro.bem.checks import (
    coupling_size,
    haskind_check,
    isolated_matrices,
    strip_check,
)
from floatroad_runtime.hydro.bem.geometry import RoadGeometry
from floatroad_runtime.hydro.bem.kinematics import dof_names, kinematic_map, reduce_matrix
from floatroad_runtime.hydro.bem.mesh import MeshSettings
from floatroad_runtime.hydro.bem.model import bem_model, per_pontoon_coefficients
from floatroad_runtime.hydro.bem.presets import THESIS_FINAL, default_omegas
from floatroad_runtime.hydro.bem.radiation_fit import FitSettings, r_squared
from floatroad_runtime.hydro.bem.solve import radiation_sweep

LOG = logging.getLogger("bem_checks")
OUT = Path("benchmarks/results")
P = THESIS_FINAL
DRAFT = P["density"] * P["height"] / 1000.0


def _json(name: str, data: dict) -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    path = OUT / f"bem_{name}.json"
    path.write_text(json.dumps(data, indent=1, default=lambda a: np.asarray(a).tolist()))
    LOG.info("wrote %s", path)


def convergence(args) -> None:
    panels = [0.6, 0.45, 0.35, 0.25]
    omegas = np.array([1.5, 2.5, 3.5, 5.0])
    out = {"panels": panels, "omegas": omegas}
    for label, lengths in (("single", (4.5,)), ("three", (4.5, 5.5, 4.5))):
        geometry = RoadGeometry(lengths, P["width"], DRAFT, P["depth"])
        rows = {}
        for h in panels:
            t0 = time.perf_counter()
            s = radiation_sweep(geometry, omegas, MeshSettings(h), cache_dir=None, progress=False)
            a, b = s.added_mass, s.damping
            if len(lengths) >= 3:
                t = kinematic_map(lengths)
                a, b = reduce_matrix(a, t), reduce_matrix(b, t)
            rows[h] = {"panels": s.panels, "seconds": time.perf_counter() - t0,
                       "a_diag": np.diagonal(a, axis1=1, axis2=2),
                       "b_diag": np.diagonal(b, axis1=1, axis2=2)}
            LOG.info("%s panel %.2f: %d panels, %.1f s", label, h, s.panels, rows[h]["seconds"])
        ref = rows[panels[-1]]
        for h in panels:
            rows[h]["a_change"] = rows[h]["a_diag"] / ref["a_diag"] - 1
            rows[h]["b_change"] = rows[h]["b_diag"] / ref["b_diag"] - 1
        out[label] = {str(h): v for h, v in rows.items()}
    _json("convergence", out)


def convergence_y(args) -> None:
    """3 pontoons: coarser panels across the road only, against square 0.25 m panels."""
    omegas = np.array([1.5, 2.5, 3.5, 5.0])
    lengths = (4.5, 5.5, 4.5)
    geometry = RoadGeometry(lengths, P["width"], DRAFT, P["depth"])
    t = kinematic_map(lengths)
    cases = {"0.25": MeshSettings(0.25), "0.35": MeshSettings(0.35),
             "0.35/y0.45": MeshSettings(0.35, panel_size_y=0.45),
             "0.35/y0.7": MeshSettings(0.35, panel_size_y=0.7),
             "0.25/y0.7": MeshSettings(0.25, panel_size_y=0.7),
             "0.35/y1.35": MeshSettings(0.35, panel_size_y=1.35)}
    rows = {}
    for label, settings in cases.items():
        s = radiation_sweep(geometry, omegas, settings, cache_dir=None, progress=False)
        rows[label] = {"panels": s.panels,
                       "a": np.diagonal(reduce_matrix(s.added_mass, t), axis1=1, axis2=2),
                       "b": np.diagonal(reduce_matrix(s.damping, t), axis1=1, axis2=2)}
    ref = rows["0.25"]
    out = {"omegas": omegas, "reference": "0.25"}
    for label, r in rows.items():
        out[label] = {"panels": r["panels"],
                      "a_change_pct": 100 * np.abs(r["a"] / ref["a"] - 1).max(axis=1),
                      "b_change_pct": 100 * np.abs(r["b"] / ref["b"] - 1).max(axis=1)}
        LOG.info("%s: %d panels, A %s, B %s", label, r["panels"], out[label]["a_change_pct"],
                 out[label]["b_change_pct"])
    _json("convergence_y", out)


def haskind(args) -> None:
    omegas = [1.5, 2.5, 3.5, 5.0]
    out = {}
    for depth in (P["depth"], np.inf):
        r = haskind_check(RoadGeometry((4.5,), P["width"], DRAFT, depth), omegas,
                          MeshSettings(args.panel))
        r["relative"] = r["haskind"] / r["radiation"] - 1
        out["inf" if np.isinf(depth) else str(depth)] = r
    out["panel"] = args.panel
    _json("haskind", out)


def strip(args) -> None:
    omegas = [1.0, 2.0, 3.0, 4.0, 5.0]
    out = {}
    for length in (4.5,):
        out[str(length)] = strip_check(length, P["width"], DRAFT, P["depth"], omegas,
                                       MeshSettings(0.45))
    _json("strip", out)


def _thesis_final(args):
    geometry = RoadGeometry.from_road(P["lengths"], P["width"], P["height"], P["density"],
                                      P["depth"])
    return geometry, default_omegas()


def coupling(args) -> None:
    geometry, omegas = _thesis_final(args)
    settings = MeshSettings(args.panel)
    coupled = radiation_sweep(geometry, omegas, settings, cache_dir=args.cache_dir)
    iso_a, iso_b = isolated_matrices(geometry, omegas, settings, cache_dir=args.cache_dir)
    out = {"omegas": omegas, "dofs": dof_names(geometry.n_pontoons),
           "added_mass": coupling_size(coupled.added_mass, iso_a, geometry.lengths),
           "damping": coupling_size(coupled.damping, iso_b, geometry.lengths)}
    coeffs, freqs = per_pontoon_coefficients(
        _reduced(coupled, geometry), P["lengths"], P["width"], P["height"], P["density"])
    iso = coupled.__class__(omegas, iso_a, iso_b, coupled.dof_names)
    iso_coeffs, iso_freqs = per_pontoon_coefficients(
        _reduced(iso, geometry), P["lengths"], P["width"], P["height"], P["density"])
    out["bem_set_coupled"] = coeffs.__dict__ | freqs
    out["bem_set_isolated"] = iso_coeffs.__dict__ | iso_freqs
    _json("coupling", out)


def _reduced(sweep, geometry):
    from floatroad_runtime.hydro.bem.model import reduce_sweep

    sweep.meta = {}
    return reduce_sweep(sweep, geometry)


def fit(args) -> None:
    t0 = time.perf_counter()
    model = bem_model(P["lengths"], P["width"], P["height"], P["density"], P["depth"],
                      panel_size=args.panel, cache_dir=args.cache_dir, progress=False,
                      fit_settings=FitSettings(max_poles=args.max_poles))
    seconds = time.perf_counter() - t0
    r = model.radiation
    ds = model.coefficients
    om = ds.omega.values
    b_fit, a_fit = r.damping(om), r.added_mass(om)
    diag_b = np.abs(np.diagonal(b_fit - ds.damping.values, axis1=1, axis2=2)).max(axis=0) / \
        np.abs(np.diagonal(ds.damping.values, axis1=1, axis2=2)).max(axis=0)
    b_bem = 0.5 * (ds.damping.values + np.swapaxes(ds.damping.values, 1, 2))
    info = model.fit_info
    _json("fit", {"states": r.order, "poles": len(info["resonances"]),
                  "resonances": info["resonances"], "zetas": info["zetas"],
                  "ranks": info["ranks"], "cut": info["cut"],
                  "r2_target": FitSettings().r2_target, "r2_kernel": r.r2_kernel,
                  "r2_damping": r_squared(ds.damping.values, b_fit),
                  "r2_added_mass": r_squared(ds.added_mass.values, a_fit),
                  "passive": r.passive, "min_eig_re": r.min_eig_re,
                  "max_abs_b": float(np.abs(ds.damping.values).max()),
                  "bem_min_eig_b": np.linalg.eigvalsh(b_bem)[:, 0],
                  "hamiltonian_crossings": info["hamiltonian_crossings"],
                  "a_inf_min_eig": float(np.linalg.eigvalsh(r.a_inf)[0]),
                  "a_inf_spread": info["a_inf_spread"],
                  "max_pole_real": float(np.linalg.eigvals(r.a_r).real.max()),
                  "diag_b_max_err_rel_peak": diag_b, "seconds_total": seconds,
                  "poles_tried": {str(k): v for k, v in info["poles_tried"].items()}})
    if args.write:
        from floatroad_runtime.hydro.bem.io import save_bem_model

        save_bem_model(model, args.write)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sections", nargs="+",
                        choices=["convergence", "convergence_y", "haskind", "strip", "coupling",
                                 "fit"])
    parser.add_argument("--panel", type=float, default=MeshSettings().panel_size)
    parser.add_argument("--cache-dir", type=Path, default=None)
    parser.add_argument("--max-poles", type=int, default=FitSettings().max_poles)
    parser.add_argument("--write", type=Path, default=None, help="fit: also write bem.nc here")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    logging.getLogger("capytaine").setLevel(logging.ERROR)
    for section in args.sections:
        globals()[section](args)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
