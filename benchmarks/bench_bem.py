"""BEM sweep of the thesis-final road (20 pontoons), cache cold and warm.

Usage::

    PYTHONPATH=. python benchmarks/bench_bem.py [--panel 0.35] [--repeat 5] [--out FILE]
        [--cache-dir DIR] [--jobs N]

The cold run uses an empty cache directory (a fresh temporary one unless ``--cache-dir`` names
an empty folder); the warm runs read the same directory and are repeated, the median reported.
Results (seconds, per-frequency solve seconds, panels, frequencies, worker processes, load
average before and after) are written as JSON to ``--out``.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import statistics
import tempfile
import time
from pathlib import Path

from floatroad_runtime.hydro.bem.geometry import RoadGeometry
from floatroad_runtime.hydro.bem.mesh import MeshSettings, fore_aft_symmetric
from floatroad_runtime.hydro.bem.presets import THESIS_FINAL, default_omegas
from floatroad_runtime.hydro.bem.solve import radiation_sweep


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--panel", type=float, default=MeshSettings().panel_size)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--depth", type=float, default=THESIS_FINAL["depth"])
    parser.add_argument("--cache-dir", type=Path, default=None)
    parser.add_argument("--jobs", type=int, default=None,
                        help="worker processes (default: radiation_sweep's choice)")
    parser.add_argument("--out", type=Path, default=Path("benchmarks/results/bench_bem.json"))
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    logging.getLogger("capytaine").setLevel(logging.WARNING)
    p = THESIS_FINAL
    geometry = RoadGeometry.from_road(p["lengths"], p["width"], p["height"], p["density"],
                                      args.depth)
    omegas = default_omegas()
    settings = MeshSettings(args.panel)
    cache_dir = args.cache_dir or Path(tempfile.mkdtemp(prefix="floatroad_bem_bench_"))
    if cache_dir.exists() and any(cache_dir.iterdir()):
        parser.error(f"--cache-dir {cache_dir} is not empty: the cold run needs an empty cache")
    load_before = os.getloadavg()
    t0 = time.perf_counter()
    cold = radiation_sweep(geometry, omegas, settings, cache_dir=cache_dir, n_jobs=args.jobs)
    cold_s = time.perf_counter() - t0
    load_after = os.getloadavg()
    warm = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        radiation_sweep(geometry, omegas, settings, cache_dir=cache_dir, progress=False)
        warm.append(time.perf_counter() - t0)
    result = {
        "road": "thesis-final", "n_pontoons": geometry.n_pontoons, "depth": args.depth,
        "panel_size": args.panel, "panels": cold.panels, "n_omegas": int(omegas.size),
        "omega_min": float(omegas[0]), "omega_max": float(omegas[-1]),
        "symmetry": "y, fore-aft" if fore_aft_symmetric(geometry, settings) else "y",
        "cpus": os.cpu_count(), "n_jobs": cold.n_jobs,
        "cold_seconds": cold_s, "cold_seconds_per_omega": cold_s / omegas.size,
        "solve_seconds_per_omega": dict(zip(map(float, omegas),
                                            map(float, cold.solve_seconds), strict=True)),
        "load_average_before": load_before, "load_average_after_cold": load_after,
        "load_average_after_warm": os.getloadavg(),
        "warm_seconds_median": statistics.median(warm), "warm_seconds_all": warm,
        "cache_dir": str(cache_dir), "cache_key": cold.meta["cache_key"],
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1))
    logging.getLogger("bench_bem").info("%s", json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
