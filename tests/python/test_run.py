"""Running: the summary dict, the trajectory as NumPy arrays and as a pandas DataFrame, the columns
against the contract documented in scenarios/README.md."""
import json
import os

import numpy as np
import pytest

import clever
from trajectory_contract import documented_columns, matches_contract


@pytest.fixture(scope="module")
def short_zigzag():
    """The shunting zigzag cut to 3 s (its expectations are the full run's, so none is kept)."""
    s = clever.load(
        os.path.join(os.path.dirname(__file__), "..", "..", "scenarios", "zigzag_shunting.yaml"),
        set=["duration_s=3", "expect=[]"],
    )
    return clever.run(s)


def test_the_summary_is_a_dict_of_the_runs_result(short_zigzag):
    s = short_zigzag.summary
    assert s["complete"] is True
    assert s["passed"] is True
    assert s["failure"] == ""
    assert s["scenario"] == "zigzag_shunting"
    assert s["sim_time_s"] == pytest.approx(3.0)
    assert s["steps"] == 3000
    assert s["wall_time_s"] > 0
    assert "base_lateral_displacement_m" in s["metrics"]
    assert s["expectations"] == []


def test_the_trajectory_has_one_row_per_control_tick(short_zigzag):
    t = short_zigzag.trajectory["t"]
    assert isinstance(t, np.ndarray) and t.dtype == np.float64
    # 4 Hz over 3 s, and the row at t = 0.
    np.testing.assert_allclose(t, np.arange(13) * 0.25, atol=1e-9)
    assert all(len(v) == 13 for v in short_zigzag.trajectory.values())


def test_the_columns_are_the_documented_contract(short_zigzag, source_dir):
    documented = documented_columns(source_dir)
    assert len(documented) > 40, documented  # the README was read
    ok, why = matches_contract(list(short_zigzag.trajectory), documented)
    assert ok, why


def test_the_dataframe_has_the_documented_columns_and_the_arrays_values(short_zigzag, source_dir):
    df = short_zigzag.dataframe()
    ok, why = matches_contract(list(df.columns), documented_columns(source_dir))
    assert ok, why
    assert len(df) == 13
    np.testing.assert_array_equal(df["kappa"].to_numpy(), short_zigzag.trajectory["kappa"])


def test_a_run_into_a_directory_writes_the_clis_outputs(tmp_path, scenario_file):
    s = clever.load(scenario_file("demo_push"), set=["duration_s=1", "expect=[]"])
    r = clever.run(s, out_dir=tmp_path / "run")
    assert r.out_dir == str(tmp_path / "run")
    for name in ("trajectory.csv", "summary.json", "scenario.resolved.yaml"):
        assert (tmp_path / "run" / name).exists(), name
    with open(tmp_path / "run" / "summary.json") as f:
        written = json.load(f)
    assert written["passed"] == r.summary["passed"]
    assert written["metrics"]["base_forward_displacement_m"] == pytest.approx(
        r.summary["metrics"]["base_forward_displacement_m"], rel=1e-9, abs=1e-12)


def test_the_same_run_twice_gives_the_same_trajectory(scenario_file):
    s = clever.load(scenario_file("demo_push"), set=["duration_s=1", "expect=[]"])
    a, b = clever.run(s), clever.run(s)
    for name in a.trajectory:
        np.testing.assert_array_equal(a.trajectory[name], b.trajectory[name], err_msg=name)


def test_a_failed_expectation_is_reported_not_raised(scenario_file):
    s = clever.load(scenario_file("demo_push"),
                    set=["duration_s=1", "expect=[{metric: base_forward_displacement_m, op: gt, value: 5}]"])
    r = clever.run(s, write_outputs=False)
    assert r.summary["complete"] is True
    assert r.passed is False
    (e,) = r.summary["expectations"]
    assert e["metric"] == "base_forward_displacement_m" and e["op"] == "gt" and e["passed"] is False
    assert r.trajectory == {}


def test_a_misspelled_expectation_metric_is_an_input_error_before_the_run(scenario_file):
    s = clever.load(scenario_file("demo_push"),
                    set=["duration_s=1", "expect=[{metric: base_forward_displacment_m, op: gt, value: 5}]"])
    with pytest.raises(clever.InputError) as e:
        clever.run(s, write_outputs=False)
    assert "base_forward_displacement_m" in str(e.value)  # the "did you mean"


def test_the_contract_check_itself_catches_a_missing_an_extra_and_a_moved_column(short_zigzag, source_dir):
    documented = documented_columns(source_dir)
    columns = list(short_zigzag.trajectory)
    assert not matches_contract([c for c in columns if c != "kappa"], documented)[0]
    assert not matches_contract(columns + ["extra"], documented)[0]
    assert not matches_contract(columns[1:] + columns[:1], documented)[0]
    assert not matches_contract([c for c in columns if not c.startswith("tcp_goal_")], documented)[0]
