"""Benchmark of the hydro solvers: median wall time of repeated runs (docs/hydro-performance.md).

Run: ``PYTHONPATH=. python benchmarks/bench_hydro.py [--repeat 7]``
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from floatroad_runtime.hydro import sets
from floatroad_runtime.hydro.fem2d import solve_fem
from floatroad_runtime.hydro.natural_frequency import natural_frequency
from floatroad_runtime.hydro.strip import solve_strip
from floatroad_runtime.hydro.thesis_port import ThesisOptions, wavediffraction

OMEGA = 2 * np.pi / 2.0
GEOM = dict(width=5.4, height=1.6, density=102.5, depth=1.1)


def _median(fn, repeat: int, setup=None) -> float:
    times = []
    fn()  # warm-up (imports, Gauss-Legendre cache)
    for _ in range(repeat):
        if setup:
            setup()
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=7)
    r = parser.parse_args().repeat
    cases = {
        "strip, one frequency, N_m=50": lambda: solve_strip(OMEGA, 3.5, 0.164, 1.1, 50),
        "strip, one frequency, N_m=80": lambda: solve_strip(OMEGA, 3.5, 0.164, 1.1, 80),
        "thesis port, one period, N_m=80": lambda: wavediffraction(
            2.0, options=ThesisOptions(n_modes=80)),
        "FEM check, one frequency, h_fine=0.01 m": lambda: solve_fem(
            OMEGA, 3.5, 0.164, 1.1, h_fine=0.01),
        "natural frequency (heave), N_m=80": lambda: natural_frequency(
            "heave", 3.5, **GEOM),
        "strip_set, 20 pontoons of 4 lengths, N_m=80": lambda: sets.strip_set(
            np.r_[3.0, 3.5, np.full(16, 4.0), 4.5, 3.0], **GEOM),
    }
    print(f"median of {r} runs (after one warm-up)")
    for name, fn in cases.items():
        setup = sets._row.cache_clear if name.startswith("strip_set") else None
        print(f"  {name:48s} {_median(fn, r, setup) * 1e3:9.1f} ms")


if __name__ == "__main__":
    main()
