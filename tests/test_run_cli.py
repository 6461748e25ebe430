"""`floatroad-sim run`: the per-speed table, the JSON and the results files."""

import json

import pytest
import xarray as xr

from floatroad_runtime.cli import main

KEYS = {"speed_kmh", "max_abs_acc_m_s2", "max_abs_acc_x_m", "max_abs_acc_t_s",
        "max_abs_acc_thesis_m_s2", "max_abs_acc_under_axle_m_s2", "max_abs_gradient_deg",
        "max_joint_force_N", "max_joint_internal_displacement_m", "a_limit_m_s2",
        "theta_limit_deg", "comfort_pass"}


def test_run_writes_results_and_prints_the_table(tmp_path, capsys):
    out = tmp_path / "res"
    assert main(["run", "--preset", "thesis-n5-superimposed", "--speed", "80", "120",
                 "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "verdict" in text and text.count("PASS") + text.count("FAIL") == 2
    for name in ("run_80kmh.nc", "run_120kmh.nc", "summary.json", "summary.csv",
                 "time_histories_80kmh.png", "joint_maxima.png"):
        assert (out / name).stat().st_size > 0, name
    ds = xr.open_dataset(out / "run_120kmh.nc", engine="h5netcdf")
    assert ds["w_acc"].attrs["units"] == "m/s^2" and ds.sizes["pontoon"] == 5
    summary = json.loads((out / "summary.json").read_text())
    assert summary[1]["max_abs_acc_m_s2"] == float(ds.attrs["max_abs_acc_m_s2"])


def test_run_json_has_the_documented_keys(capsys):
    assert main(["run", "--preset", "thesis-n5-superimposed", "--speed", "50", "--json",
                 "--no-files"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert len(data) == 1 and KEYS <= set(data[0])
    assert data[0]["a_limit_m_s2"] == pytest.approx((80 / 50) ** 2 * 0.1 * 9.81, rel=1e-12)
