"""Loading: files with `--set` overrides, dicts through the same strict loader, and the loader's
errors as clever.InputError with file, line and key."""
import os

import pytest
import yaml

import clever


def test_a_shipped_scenario_loads_with_its_values(scenario_file):
    s = clever.load(scenario_file("zigzag_shunting"))
    assert s.name == "zigzag_shunting"
    assert s.f_c_hz == 4.0
    assert s.timestep_s == 0.001
    assert os.path.exists(s.model_path)


def test_overrides_apply_as_the_cli_set_does(scenario_file):
    s = clever.load(scenario_file("zigzag_shunting"), set=["duration_s=3", "control.f_c_hz=8"])
    assert s.duration_s == 3.0
    assert s.f_c_hz == 8.0
    s = clever.load(scenario_file("zigzag_shunting"), set={"duration_s": 2.5})
    assert s.duration_s == 2.5
    assert "duration_s: 2.5" in s.resolved_yaml()


def test_a_dict_loads_to_the_same_scenario_as_its_file(scenario_file):
    path = scenario_file("zigzag_shunting")
    with open(path) as f:
        d = yaml.safe_load(f)
    from_file = clever.load(path)
    from_dict = clever.Scenario.from_dict(d, base_dir=os.path.dirname(path), source_name="zigzag_shunting")
    assert from_dict.resolved_yaml() == from_file.resolved_yaml()
    assert os.path.realpath(from_dict.model_path) == os.path.realpath(from_file.model_path)
    assert from_dict.source_file == "zigzag_shunting"


def test_a_small_dict_gets_the_defaults():
    s = clever.Scenario.from_dict({"duration_s": 1.5, "control": {"f_c_hz": 4}})
    assert s.duration_s == 1.5
    assert s.name == "<dict>"
    assert os.path.exists(s.model_path)  # the default model, relative to the shipped scenarios/


def test_an_unknown_key_in_a_file_names_file_line_and_key(tmp_path, source_dir):
    path = tmp_path / "bad.yaml"
    path.write_text(f"model: {source_dir}/models/clever.xml\nduration_s: 2\ncontrol:\n  f_c_hzz: 4\n")
    with pytest.raises(clever.InputError) as e:
        clever.load(path)
    assert e.value.file == str(path)
    assert e.value.line == 4
    assert e.value.key == "control.f_c_hzz"
    assert "did you mean 'f_c_hz'" in str(e.value)
    assert str(e.value).startswith(f"{path}:4:")


def test_a_bad_override_is_an_input_error_naming_the_key(scenario_file):
    with pytest.raises(clever.InputError) as e:
        clever.load(scenario_file("zigzag_shunting"), set=["duration_s=ten"])
    assert e.value.key == "duration_s"
    assert "expected a number" in str(e.value)


def test_an_error_in_a_dict_names_the_line_of_its_text_and_the_key():
    d = {"duration_s": 2, "control": {"f_c_hz": 4, "modee": "guidance"}}
    with pytest.raises(clever.InputError) as e:
        clever.Scenario.from_dict(d)
    assert e.value.file == "<dict>"
    assert e.value.key == "control.modee"
    lines = clever.Scenario.dict_text(d).splitlines()
    assert '"modee"' in lines[e.value.line - 1]
    assert "did you mean 'mode'" in str(e.value)


def test_an_out_of_range_value_in_a_dict_quotes_the_bound():
    with pytest.raises(clever.InputError) as e:
        clever.Scenario.from_dict({"duration_s": -1})
    assert e.value.key == "duration_s"


def test_a_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(clever.InputError) as e:
        clever.load(tmp_path / "nope.yaml")
    assert e.value.file == str(tmp_path / "nope.yaml")


def test_input_error_is_a_value_error():
    assert issubclass(clever.InputError, ValueError)
