"""Simulation, Recording and load_scenario: scenario runs from Python, the recording's
arrays and files, the simulation's World, and scenario errors with their locations.

The example (scenarios/examples/tumbling_tug.toml) fires a 20 N jet 1 m off the centre of
mass for 10 s, then the opposite one for 10 s: the two angular impulses cancel exactly in
exact arithmetic (the same constant torque about the same principal axis for the same
exact time, the clock being integer nanoseconds and every burn starting and ending on the
step grid), so the final rate is round-off: ≈ 1e-17 rad/s here; asserted at 1e-9 rad/s as
asked, while the peak rate in between is ≈ 0.09 rad/s.
"""

import csv
import math
import pathlib
import textwrap

import dynbody
import numpy as np
import pytest
from dynbody import ScenarioError, UnknownNameError

REPO = pathlib.Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "scenarios" / "examples" / "tumbling_tug.toml"
RATE = "tug.composite_body.ang_vel"

MINIMAL = """\
[simulation]
duration = 1.0
step = 0.1

[[frames]]
name = "space"
inertial = true

[[bodies]]
name = "ball"
integration_frame = "space"
mass = 2.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [1.0, 1.0, 1.0]

[[states]]
body = "ball"
frame = "composite_body"
position = [0.0, 0.0, 0.0]
velocity = [1.0, 0.0, 0.0]
attitude = { quaternion = [1.0, 0.0, 0.0, 0.0] }
ang_vel = [0.0, 0.0, 0.0]
"""


@pytest.fixture(scope="module")
def tug():
    sim = dynbody.load_scenario(EXAMPLE)
    sim.run()
    return sim


# --- running the example ----------------------------------------------------------------


def test_example_runs_and_the_opposite_burns_cancel(tug):
    rec = tug.recording
    rate = rec.variable(RATE)
    assert np.max(np.abs(rate[-1])) < 1e-9
    assert np.max(np.abs(rate)) > 0.05  # it did spin in between
    assert tug.finished and tug.time == 60.0
    assert tug.steps_taken == 6000  # every event is on the 0.01 s grid
    assert tug.step == 0.01 and tug.duration == 60.0 and tug.interval == 1.0
    assert tug.event_times == [5.0, 15.0, 40.0, 50.0]
    assert tug.recording_file == "tumbling_tug.csv"
    assert tug.source == str(EXAMPLE)


def test_recording_shapes(tug):
    rec = tug.recording
    assert len(rec) == 61
    np.testing.assert_array_equal(rec.times, np.arange(61.0))
    assert (
        rec.variables
        == tug.variables
        == [
            "tug.composite_body.position",
            "tug.composite_body.velocity",
            "tug.composite_body.quaternion",
            "tug.composite_body.ang_vel",
            "tug.imu.non_grav_acceleration",
        ]
    )
    assert len(rec.columns) == 3 + 3 + 4 + 3 + 3
    assert rec.columns[6:10] == [f"tug.composite_body.quaternion[{k}]" for k in range(4)]
    assert rec.values.shape == (61, 16) and rec.values.dtype == np.float64
    assert rec.variable("tug.composite_body.quaternion").shape == (61, 4)
    assert rec.variable(RATE).shape == (61, 3)
    np.testing.assert_array_equal(rec.variable(RATE), rec.values[:, 10:13])
    np.testing.assert_array_equal(rec.column(f"{RATE}[2]"), rec.values[:, 12])
    np.testing.assert_allclose(np.linalg.norm(rec.variable("tug.composite_body.quaternion"), axis=1), 1.0, atol=1e-15)
    with pytest.raises(UnknownNameError, match="recorded variable 'tug.nothing'"):
        rec.variable("tug.nothing")
    with pytest.raises(UnknownNameError, match="recorded column"):
        rec.column(RATE)  # a variable, not a column
    assert "61 samples" in repr(rec)


def test_recording_is_a_snapshot_and_a_second_run_does_nothing(tug):
    rec = tug.recording
    values = rec.values
    values[:] = 0.0  # a copy: changes nothing
    assert np.max(np.abs(tug.recording.values)) > 0
    tug.run()
    assert len(tug.recording) == 61 and tug.steps_taken == 6000 and tug.time == 60.0


def test_to_csv_round_trip(tug, tmp_path):
    rec = tug.recording
    path = tmp_path / "out.csv"
    rec.to_csv(path)
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["time", *rec.columns]
    data = np.array([[float(x) for x in row] for row in rows[1:]])
    np.testing.assert_array_equal(data[:, 0], rec.times)  # exact: repr round-trips
    np.testing.assert_array_equal(data[:, 1:], rec.values)
    rec.to_csv(str(tmp_path / "again.csv"))  # str paths too
    assert (tmp_path / "again.csv").read_text(encoding="utf-8") == path.read_text(encoding="utf-8")
    with pytest.raises(OSError):
        rec.to_csv(tmp_path / "no" / "such" / "dir.csv")


def test_to_dataframe(tug):
    rec = tug.recording
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="pip install pandas"):
            rec.to_dataframe()
        return
    df = rec.to_dataframe()
    assert list(df.columns) == rec.columns and df.index.name == "time"
    np.testing.assert_array_equal(df.to_numpy(), rec.values)
    np.testing.assert_array_equal(df.index.to_numpy(), rec.times)


# --- the simulation's World -------------------------------------------------------------


def test_world_is_shared_and_changes_before_run_are_what_runs():
    sim = dynbody.load_scenario(EXAMPLE)
    world = sim.world
    assert world is sim.world
    assert world.bodies() == ["tug", "payload"] and world.integrator == "rk4"
    assert world.epoch == dynbody.Epoch("2026-12-12T00:00:00 UTC")
    [jet] = world.loads("tug")
    assert jet.name == "yaw_jet" and jet.kind == "wrench"
    world.set_load_active("tug", "yaw_jet", False)  # the events change its value, not this
    sim.run()
    np.testing.assert_array_equal(sim.recording.variable(RATE), 0.0)
    assert world.time == 60.0 and sim.world.state("tug.composite_body").position.tolist() == [0, 0, 0]


def test_world_after_run_continues_with_the_world_api(tug):
    world = tug.world
    before = world.state("tug.composite_body").position
    world.run(1.0, 0.01)
    assert world.time == 61.0
    v = world.state("tug.composite_body").velocity
    np.testing.assert_allclose(world.state("tug.composite_body").position, before + v, rtol=1e-12)


def test_events_off_the_step_grid_end_steps_exactly():
    """Explicit Euler (x₁ = x₀ + h v₀, v₁ = v₀ + h a) with a force switched on at t = 0.5 s
    and steps of 0.3 s: the steps end at 0.3, 0.5, 0.6, 0.9 and 1.0 s, so by hand
    x = 0.1·0 + 0.3·0.1a + 0.1·0.4a = 0.07a and v = 0.5a (a = 1 m/s²)."""
    text = MINIMAL.replace("step = 0.1", 'step = 0.3\nintegrator = "euler"').replace(
        "velocity = [1.0, 0.0, 0.0]", "velocity = [0.0, 0.0, 0.0]"
    )
    text += textwrap.dedent(
        """
        [[loads]]
        body = "ball"
        name = "push"
        category = "effector"
        force = [2.0, 0.0, 0.0]
        active = false

        [[events]]
        time = 0.5
        set_load = { body = "ball", name = "push", active = true }
        """
    )
    sim = dynbody.Simulation.from_toml(text, "grid.toml")
    sim.run()
    assert sim.steps_taken == 5 and sim.time == 1.0
    s = sim.world.state("ball.composite_body")
    np.testing.assert_allclose(s.position, [0.07, 0, 0], atol=1e-15)
    np.testing.assert_allclose(s.velocity, [0.5, 0, 0], atol=1e-15)


def test_minimal_scenario_without_recording():
    sim = dynbody.Simulation.from_toml(MINIMAL)
    assert sim.source == "<string>" and sim.interval is None and sim.recording_file is None
    assert sim.variables == [] and sim.event_times == []
    sim.run()
    rec = sim.recording
    assert len(rec) == 0 and rec.values.shape == (0, 0) and rec.times.shape == (0,)
    assert sim.steps_taken == 10
    np.testing.assert_allclose(sim.world.state("ball.composite_body").position, [1.0, 0, 0], rtol=1e-14)
    assert "Simulation('<string>'" in repr(sim)


def test_run_error_keeps_the_last_good_state():
    """A body added from Python without a state stops the run at its first step."""
    sim = dynbody.Simulation.from_toml(MINIMAL)
    sim.world.add_body("ghost", integration_frame="space", mass=1.0, center_of_mass=[0, 0, 0], inertia=np.eye(3))
    with pytest.raises(dynbody.IncompleteStateError, match="ghost"):
        sim.run()
    assert not sim.finished and sim.time == 0.0 and sim.steps_taken == 0
    # The World is back in its Python object, usable.
    assert sim.world.bodies() == ["ball", "ghost"]


def test_resuming_after_an_error_mid_run():
    """A load switched by an event to a force the tiny mass turns into an infinite
    acceleration stops the run at t = 0.5 s with the samples up to there; with the load
    fixed from Python, run() resumes to the end with each sample time recorded once."""
    text = MINIMAL.replace("mass = 2.0", "mass = 1e-300") + textwrap.dedent(
        """
        [[loads]]
        body = "ball"
        name = "push"
        category = "effector"
        force = [0.0, 0.0, 0.0]

        [[events]]
        time = 0.5
        set_load = { body = "ball", name = "push", force = [1e300, 0.0, 0.0] }

        [recording]
        interval = 0.1
        variables = ["ball.composite_body.position"]
        """
    )
    sim = dynbody.Simulation.from_toml(text, "resume.toml")
    with pytest.raises(dynbody.NonFiniteError):
        sim.run()
    assert sim.time == 0.5 and sim.steps_taken == 5 and not sim.finished
    np.testing.assert_allclose(sim.recording.times, np.arange(6) * 0.1, atol=1e-15)
    sim.world.set_force("ball", "push", [0.0, 0.0, 0.0])
    sim.run()
    assert sim.finished and sim.time == 1.0 and sim.steps_taken == 10
    rec = sim.recording
    np.testing.assert_allclose(rec.times, np.arange(11) * 0.1, atol=1e-15)
    assert rec.values.shape == (11, 3)
    np.testing.assert_allclose(rec.variable("ball.composite_body.position")[:, 0], np.arange(11) * 0.1, atol=1e-14)


def test_simulation_is_documented():
    for obj in [dynbody.Simulation, dynbody.Recording, dynbody.load_scenario, dynbody.Simulation.run]:
        assert len(obj.__doc__ or "") > 60, obj
    assert "same object" in dynbody.Simulation.__doc__


# --- scenario errors ----------------------------------------------------------------------


def write(tmp_path, text, name="file.toml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


def test_unknown_key_names_file_line_and_column(tmp_path):
    path = write(tmp_path, MINIMAL.replace("mass = 2.0", "mass = 2.0\nmas = 3.0"))
    with pytest.raises(ScenarioError) as info:
        dynbody.load_scenario(path)
    err = info.value
    line = MINIMAL.replace("mass = 2.0", "mass = 2.0\nmas = 3.0").splitlines().index("mas = 3.0") + 1
    assert f"file.toml:{line}:1:" in str(err) and "unknown field `mas`" in str(err)
    assert (err.file, err.line, err.column) == (str(path), line, 1)
    assert isinstance(err, dynbody.DynbodyError) and isinstance(err, ValueError)


def test_wrong_type_is_located(tmp_path):
    text = MINIMAL.replace("mass = 2.0", 'mass = "heavy"')
    line = text.splitlines().index('mass = "heavy"') + 1
    column = len("mass = ") + 1  # the value
    with pytest.raises(
        ScenarioError, match=rf'file\.toml:{line}:{column}: invalid type: string "heavy", expected f64'
    ) as info:
        dynbody.load_scenario(write(tmp_path, text))
    assert (info.value.line, info.value.column) == (line, column)


def test_missing_field_is_named(tmp_path):
    text = MINIMAL.replace("step = 0.1\n", "")
    with pytest.raises(ScenarioError, match="file.toml:1:1: missing field `step`"):
        dynbody.load_scenario(write(tmp_path, text))


def test_unknown_frame_names_the_entry():
    text = MINIMAL.replace('integration_frame = "space"', 'integration_frame = "spcae"')
    with pytest.raises(ScenarioError) as info:
        dynbody.Simulation.from_toml(text, "file.toml")
    # Located at the entry's [[bodies]] line.
    line = text.splitlines().index("[[bodies]]") + 1
    assert str(info.value) == f"file.toml:{line}:1: bodies[0] 'ball': unknown frame 'spcae'"
    assert (info.value.file, info.value.line, info.value.column) == ("file.toml", line, 1)


@pytest.mark.parametrize(
    "extra, entry",
    [
        (
            '[recording]\ninterval = 0.1\nvariables = ["ball.composite_body.speed"]\n',
            "recording.variables 'ball.composite_body.speed'",
        ),
        ('[recording]\ninterval = 0.1\nvariables = ["nowhere.position"]\n', "unknown frame 'nowhere'"),
        ("[recording]\ninterval = 0.15\nvariables = []\n", "recording.interval: must be a whole multiple"),
        (
            '[[events]]\ntime = 0.5\nset_load = { body = "ball", name = "nope" }\n',
            "events[0] at t = 0.5 s: unknown load 'ball.nope'",
        ),
        (
            '[[loads]]\nbody = "ball"\nname = "x"\ncategory = "thrust"\nforce = [1.0, 0.0, 0.0]\n',
            "loads[0] 'ball.x': unknown load category 'thrust'",
        ),
    ],
)
def test_build_errors_name_the_entry(extra, entry):
    # Located: an entry of an array of tables at its header, a recording variable at its
    # string, a setting at its value.
    with pytest.raises(ScenarioError, match=r"^s\.toml:\d+:\d+: ") as info:
        dynbody.Simulation.from_toml(MINIMAL + extra, "s.toml")
    assert entry in str(info.value)


def test_integrator_and_epoch_errors():
    with pytest.raises(
        ScenarioError, match=r"simulation.integrator: unknown integrator 'RK5' \(expected one of euler, "
    ):
        dynbody.Simulation.from_toml(MINIMAL.replace("step = 0.1", 'step = 0.1\nintegrator = "RK5"'), "s.toml")
    with pytest.raises(ScenarioError, match="simulation.epoch"):
        dynbody.Simulation.from_toml(MINIMAL.replace("step = 0.1", 'step = 0.1\nepoch = "yesterday"'), "s.toml")


def test_unreadable_files(tmp_path):
    missing = tmp_path / "missing.toml"
    with pytest.raises(ScenarioError, match="missing.toml: cannot read the file") as info:
        dynbody.load_scenario(missing)
    assert info.value.file == str(missing) and info.value.line is None
    binary = tmp_path / "binary.toml"
    binary.write_bytes(b"\xff\xfe[simulation]")
    with pytest.raises(ScenarioError, match="binary.toml:1:1: byte 0xFF at byte offset 0 is not valid UTF-8"):
        dynbody.load_scenario(binary)
    with pytest.raises(TypeError):
        dynbody.load_scenario(42)


def test_toml_syntax_error_is_located():
    with pytest.raises(ScenarioError, match=r"s\.toml:3:") as info:
        dynbody.Simulation.from_toml("[simulation]\nduration = 1.0\nstep = = 0.1\n", "s.toml")
    assert info.value.line == 3 and math.isfinite(info.value.column)
