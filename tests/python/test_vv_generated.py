"""The verification scenarios written by tools/generate_vv.py are up to date."""

import importlib.util
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_force_torque_scenario_matches_its_generator():
    spec = importlib.util.spec_from_file_location("generate_vv", ROOT / "tools" / "generate_vv.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    on_disk = (ROOT / "scenarios" / "vv" / "force_torque.toml").read_text(encoding="utf-8")
    assert on_disk == module.force_torque_toml(), "run python3 tools/generate_vv.py"
    k = module.force_torque_constants()
    # The composite is spherical by construction (vv/force_torque.md): Ixx_c = Izz_c.
    ixx_c = k["ixx1"] + k["i2"] + k["m1"] * k["m2"] / k["mass_c"] * 6.0**2
    assert abs(ixx_c - k["izz_c"]) < 1e-12 * k["izz_c"]


def test_state_init_scenario_matches_its_generator():
    spec = importlib.util.spec_from_file_location("generate_vv", ROOT / "tools" / "generate_vv.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    on_disk = (ROOT / "scenarios" / "vv" / "state_init.toml").read_text(encoding="utf-8")
    assert on_disk == module.state_init_toml(), "run python3 tools/generate_vv.py"
    # Every class of vv/state_init.md is present: frame, LVLH and NED references, and every
    # element set.
    text = module.state_init_toml()
    for needle in ["lvlh = ", "ned = ", 'reference = "Earth.pfix"', 'frame = "probe"', 'frame = "structure"']:
        assert needle in text, needle
    for number in [1, 2, 3, 4, 5, 6, 10, 11]:
        assert f"set = {number}," in text, number
