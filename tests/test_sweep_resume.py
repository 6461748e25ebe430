"""The store is written case by case; an interrupted sweep resumes without recomputing."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr
from _roads import small_data

from floatroad_runtime.errors import InputError
from floatroad_runtime.sweep import run_sweep
from floatroad_runtime.sweep_spec import parse_sweep

OUTPUTS = {"value": ("1", "a cheap function of the case"), "speed": ("km/h", "speed")}
CALLS: list[int] = []


class Interrupted(RuntimeError):
    pass


def cheap_case(case):
    CALLS.append(case["index"])
    return {"value": case["values"]["c_int"] * 1e-3 + case["scenario"]["speed_kmh"],
            "speed": case["scenario"]["speed_kmh"]}


def interrupted_case(case):
    if len(CALLS) == 4:
        raise Interrupted
    return cheap_case(case)


@pytest.fixture
def spec():
    return parse_sweep(small_data(sweep={"parameters": {"c_int": {"logspace": [3, 6, 7]}},
                                         "speeds_kmh": [80, 120]}))


def test_resume_computes_only_the_missing_cases(spec, tmp_path):
    path = tmp_path / "s.nc"
    CALLS.clear()
    with pytest.raises(Interrupted):
        run_sweep(spec, path, interrupted_case, OUTPUTS, workers=1, progress=False)
    with xr.open_dataset(path, engine="h5netcdf") as partial:
        assert int(partial["done"].sum()) == 4
        assert np.isnan(partial["value"].values).sum() == spec.n_cases - 4
    first = list(CALLS)
    ds = run_sweep(spec, path, cheap_case, OUTPUTS, workers=1, resume=True, progress=False)
    assert sorted(CALLS[len(first):]) == sorted(set(range(spec.n_cases)) - set(first))
    CALLS.clear()
    fresh = run_sweep(spec, tmp_path / "fresh.nc", cheap_case, OUTPUTS, workers=1,
                      progress=False)
    xr.testing.assert_identical(ds, fresh)
    with xr.open_dataset(path, engine="h5netcdf") as stored:
        xr.testing.assert_identical(stored.load(), fresh)
    assert stored["c_int"].attrs["parameter"] == "c_int"


def test_existing_store_needs_resume_or_overwrite(spec, tmp_path):
    path = tmp_path / "s.nc"
    run_sweep(spec, path, cheap_case, OUTPUTS, workers=1, progress=False)
    with pytest.raises(InputError, match="--resume or --overwrite"):
        run_sweep(spec, path, cheap_case, OUTPUTS, workers=1, progress=False)


def test_resume_refuses_a_different_sweep(spec, tmp_path):
    path = tmp_path / "s.nc"
    run_sweep(spec, path, cheap_case, OUTPUTS, workers=1, progress=False)
    other = parse_sweep(small_data(sweep={"parameters": {"c_int": [1e3, 1e4]},
                                          "speeds_kmh": [80, 120]}))
    with pytest.raises(InputError, match="same sweep"):
        run_sweep(other, path, cheap_case, OUTPUTS, workers=1, resume=True, progress=False)
