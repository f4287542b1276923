"""errors found when a scenario is built or when its events fire (item 8), the
integrator names, numbers too large for a float, scenario files that are not UTF-8 and
removing a body a simulation still refers to (item 10), and accepted nonsense (item 11):
each raises the right DynbodyError subclass with a message naming the object, the rule and,
for a scenario, the place; nothing changes on error."""

import math

import dynbody
import numpy as np
import pytest
from dynbody import (
    InvalidValueError,
    NonFiniteError,
    ScenarioError,
    TopologyError,
    UnknownNameError,
)

# Two bodies at rest in empty space: `a` (point `port`) at the origin, `b` (point `dock`)
# 3 m along x; 10 s in 1 s steps.
BASE = """\
[simulation]
duration = 10.0
step = 1.0

[[frames]]
name = "space"
inertial = true

[[bodies]]
name = "a"
integration_frame = "space"
mass = 10.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [1.0, 1.0, 1.0]
  [[bodies.points]]
  name = "port"
  position = [1.0, 0.0, 0.0]

[[bodies]]
name = "b"
integration_frame = "space"
mass = 5.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [1.0, 1.0, 1.0]
  [[bodies.points]]
  name = "dock"
  position = [-1.0, 0.0, 0.0]

[[states]]
body = "a"
frame = "composite_body"
position = [0.0, 0.0, 0.0]
velocity = [0.0, 0.0, 0.0]
attitude = { quaternion = [1.0, 0.0, 0.0, 0.0] }
ang_vel = [0.0, 0.0, 0.0]

[[states]]
body = "b"
frame = "composite_body"
position = [3.0, 0.0, 0.0]
velocity = [0.0, 0.0, 0.0]
attitude = { quaternion = [1.0, 0.0, 0.0, 0.0] }
ang_vel = [0.0, 0.0, 0.0]
"""

MASS = {"mass": 1.0, "center_of_mass": [0.0, 0.0, 0.0], "principal_moments": [1.0, 1.0, 1.0]}
HUGE = 10**400


def with_events(*events):
    """BASE with one [[events]] entry per (time, action text)."""
    return BASE + "".join(f"\n[[events]]\ntime = {t!r}\n{action}\n" for t, action in events)


def line_of(text, header, n=0):
    """The 1-based line of the n-th line of `text` that is `header`."""
    return [k + 1 for k, line in enumerate(text.splitlines()) if line.strip() == header][n]


def world_snapshot(world):
    return (
        world.bodies(),
        world.frame_names(),
        world.time,
        {b: world.state(f"{b}.composite_body").position.tolist() for b in world.bodies()},
    )


# --- item 8: events and triggers checked when the scenario is built ------------------------


@pytest.mark.parametrize(
    "action, message",
    [
        (
            'attach = { child = "b", parent = "b", child_point = "dock", parent_point = "dock" }',
            "body 'b' cannot be attached to itself",
        ),
        (
            'attach = { child = "b", parent = "a", child_point = "nose", parent_point = "port" }',
            "mass body 'b' has no mass point 'nose'",
        ),
        ('detach = { child = "b", parent = "b" }', "body 'b' cannot be detached from itself"),
        ('switch_frame = { body = "b", frame = "a.structure" }', "frame 'a.structure' is not inertial"),
        ('attach_to_frame = { body = "b", frame = "b.dock" }', "cannot be held to frame 'b.dock'"),
        ('set_state = { body = "b", frame = "space", position = [0.0, 0.0, 0.0] }', "'space' is not a body frame"),
        (
            'initialize = { body = "b", reference = "b.dock", position = [1.0, 0.0, 0.0], velocity = [0.0, 0.0, 0.0] }',
            "the reference 'b.dock' is a frame of body 'b' itself",
        ),
        ('detach_from_frame = { body = "c" }', "unknown body 'c'"),
    ],
)
def test_item8_bad_events_are_rejected_at_build_time_at_their_line(action, message):
    text = with_events((1.0, action))
    with pytest.raises(ScenarioError) as info:
        dynbody.Simulation.from_toml(text, "s.toml")
    line = line_of(text, "[[events]]")
    assert (info.value.file, info.value.line, info.value.column) == ("s.toml", line, 1)
    assert str(info.value).startswith(f"s.toml:{line}:1: events[0] at t = 1 s: "), str(info.value)
    assert message in str(info.value)


def test_item8_bad_triggers_are_rejected_at_build_time_at_their_line():
    trigger = (
        '\n[[triggers]]\nname = "dock"\nwhen = {{ frame = "b.dock", reference = "{reference}", below = 0.5 }}\n'
        'then = {{ attach = {{ child = "b", parent = "a", child_point = "dock", parent_point = "{point}" }} }}\n'
    )
    for reference, point, message in [
        ("a.port", "tail", "mass body 'a' has no mass point 'tail'"),
        ("b.dock", "port", "distance of frame 'b.dock' to itself"),
    ]:
        text = BASE + trigger.format(reference=reference, point=point)
        with pytest.raises(ScenarioError) as info:
            dynbody.Simulation.from_toml(text, "s.toml")
        assert info.value.line == line_of(text, "[[triggers]]")
        assert "triggers[0] 'dock': " in str(info.value) and message in str(info.value)


def test_item8_an_event_that_fails_when_it_fires_names_the_event_its_line_and_the_time():
    text = with_events((2.0, 'detach = { child = "b" }'))
    sim = dynbody.Simulation.from_toml(text, "s.toml")
    with pytest.raises(TopologyError) as info:
        sim.run()
    line = line_of(text, "[[events]]")
    assert str(info.value) == (
        f"s.toml:{line}: events[0] at t = 2 s: cannot detach body 'b': it is not attached to a parent"
    )
    assert sim.time == 2.0 and not sim.finished


def test_item8_a_trigger_that_fails_when_it_fires_names_the_trigger_its_line_and_the_time():
    text = (
        BASE
        + '\n[[triggers]]\nwhen = { frame = "b.composite_body", reference = "a.composite_body", below = 10.0 }\n'
        + 'then = { detach = { child = "b" } }\n'
    )
    sim = dynbody.Simulation.from_toml(text, "t.toml")
    with pytest.raises(TopologyError, match=rf"^t\.toml:{line_of(text, '[[triggers]]')}: triggers\[0\] at t = 1 s: "):
        sim.run()


# --- item 10: integrator names --------------------------------------------------------------


def test_item10_integrator_names_ignore_case():
    w = dynbody.World()
    for name in ["RK4", "Rkf78", "VELOCITY_VERLET"]:
        w.set_integrator(name)
        assert w.integrator == name.lower()
    sim = dynbody.Simulation.from_toml(BASE.replace("step = 1.0\n", 'step = 1.0\nintegrator = "ABM4"\n'), "s.toml")
    assert sim.world.integrator == "abm4"


def test_item10_an_unknown_integrator_lists_the_valid_names():
    w = dynbody.World()
    with pytest.raises(UnknownNameError) as info:
        w.set_integrator("RK5")
    assert str(info.value).startswith("unknown integrator 'RK5' (expected one of euler, symplectic_euler, ")
    assert "rk4" in str(info.value) and "beeman" in str(info.value)
    assert w.integrator == "rk4"
    text = BASE.replace("step = 1.0\n", 'step = 1.0\nintegrator = "rk5"\n')
    with pytest.raises(ScenarioError, match=r"^s\.toml:4:14: simulation\.integrator: unknown integrator 'rk5' \("):
        dynbody.Simulation.from_toml(text, "s.toml")


# --- item 10: numbers too large for a float -------------------------------------------------


@pytest.fixture
def world():
    w = dynbody.World()
    w.add_frame("space", inertial=True)
    w.add_body("a", integration_frame="space", **MASS)
    return w


@pytest.mark.parametrize(
    "call, argument",
    [
        (lambda w: w.add_body("b", integration_frame="space", **{**MASS, "mass": HUGE}), "argument 'mass'"),
        (lambda w: w.set_core_properties("a", **{**MASS, "mass": -HUGE}), "argument 'mass'"),
        (lambda w: w.set_gravity("point_mass", mu=HUGE), "argument 'mu'"),
        (lambda w: w.step(HUGE), "argument 'seconds'"),
        (lambda w: w.run(HUGE, 1.0), "argument 'duration'"),
        (lambda w: w.run(1.0, HUGE), "argument 'step'"),
        (lambda w: w.set_orientation_update_interval(HUGE), "argument 'seconds'"),
        (lambda w: w.set_user_states("a", [0.0, HUGE], lambda *args: [0.0, 0.0]), "argument 'initial'[1]"),
        (lambda w: w.add_mass_point("a", "p", position=[HUGE, 0.0, 0.0]), "mass point 'a.p' position"),
        (lambda w: w.add_force("a", "jet", [0.0, HUGE, 0.0]), "force 'a.jet'"),
    ],
)
def test_item10_a_number_too_large_for_a_float_is_an_invalid_value_error_naming_the_argument(world, call, argument):
    before = world_snapshot(world)
    with pytest.raises(InvalidValueError) as info:
        call(world)
    assert not isinstance(info.value, OverflowError)
    assert argument in str(info.value) and "does not fit a 64-bit float" in str(info.value), str(info.value)
    assert world_snapshot(world) == before


def test_item10_too_large_numbers_in_functions_and_dicts():
    cases = [
        (lambda: dynbody.true_from_mean(HUGE, 0.1), "argument 'mean_anomaly'"),
        (lambda: dynbody.orbital_elements(HUGE, [7e6, 0, 0], [0, 7.5e3, 0]), "argument 'mu'"),
        (lambda: dynbody.left_quaternion_from_axis_angle([0, 0, 1], HUGE), "argument 'angle'"),
        (lambda: dynbody.GravityField.point_mass(HUGE, 1.0), "argument 'mu'"),
        (lambda: dynbody.SimClock(dynbody.World().epoch).advance(HUGE), "argument 'step_seconds'"),
        (
            lambda: dynbody.state_from_elements(
                2,
                {
                    "semi_major_axis": HUGE,
                    "eccentricity": 0.0,
                    "inclination": 0.0,
                    "raan": 0.0,
                    "arg_periapsis": 0.0,
                    "mean_anomaly": 0.0,
                },
                3.986e14,
            ),
            "semi_major_axis",
        ),
    ]
    for call, argument in cases:
        with pytest.raises(InvalidValueError) as info:
            call()
        assert argument in str(info.value) and "does not fit a 64-bit float" in str(info.value), str(info.value)
    # Ordinary ints, numpy scalars and large but representable ints still work.
    assert dynbody.true_from_mean(np.float32(0.5), 0) == pytest.approx(0.5)
    assert math.isfinite(dynbody.true_from_mean(10**300, 0.0))
    with pytest.raises(TypeError):
        dynbody.true_from_mean("0.5", 0.1)


def test_item10_a_simulation_time_too_large_is_an_invalid_value_error():
    sim = dynbody.Simulation.from_toml(BASE, "s.toml")
    with pytest.raises(InvalidValueError, match="argument 'seconds'"):
        sim.run_until(HUGE)
    with pytest.raises(InvalidValueError, match="frame switch distance .*too large for a float"):
        sim.add_frame_switch("a", "space", HUGE)
    assert sim.time == 0.0 and sim.frame_switches == []


# --- item 10: scenario files that are not UTF-8 ---------------------------------------------


def test_item10_a_scenario_that_is_not_utf8_names_the_line_column_and_byte_offset(tmp_path):
    path = tmp_path / "latin1.toml"
    path.write_bytes("[simulation]\nduration = 1.0\nstep = 0.1\n# fin de la pièce\n".encode("latin-1"))
    with pytest.raises(ScenarioError) as info:
        dynbody.load_scenario(path)
    err = info.value
    assert (err.file, err.line, err.column) == (str(path), 4, 15)
    assert (
        str(err) == f"{path}:4:15: byte 0xE8 at byte offset 53 is not valid UTF-8: a scenario file must be UTF-8 text"
    )
    # A multi-byte character cut off at the end of the file.
    path.write_bytes(b"[simulation]\n# \xe2\x82")
    with pytest.raises(ScenarioError, match=r":2:3: byte 0xE2 at byte offset 15 starts a UTF-8 sequence"):
        dynbody.load_scenario(path)


# --- item 10: removing a body the simulation still refers to --------------------------------

RECORDED = BASE + '\n[recording]\ninterval = 1.0\nvariables = ["b.dock.position"]\n'


def test_item10_remove_body_refuses_a_body_the_recording_refers_to():
    sim = dynbody.Simulation.from_toml(RECORDED, "s.toml")
    before = world_snapshot(sim.world)
    with pytest.raises(TopologyError) as info:
        sim.world.remove_body("b")
    assert str(info.value) == (
        "cannot remove body 'b': recording variable 'b.dock.position' of the simulation still refers to it "
        "(its frame 'b.dock')"
    )
    assert world_snapshot(sim.world) == before
    sim.world.remove_body("a")  # nothing refers to it
    sim.run()
    assert sim.finished
    sim.world.remove_body("b")  # the run is over
    assert sim.world.bodies() == []


def test_item10_remove_body_refuses_a_body_a_pending_event_or_trigger_refers_to():
    text = with_events((5.0, 'set_state = { body = "b", frame = "composite_body", velocity = [0.0, 0.1, 0.0] }'))
    sim = dynbody.Simulation.from_toml(text, "s.toml")
    line = line_of(text, "[[events]]")
    with pytest.raises(TopologyError, match=rf"events\[0\] \(line {line}, at t = 5 s\) of the simulation"):
        sim.world.remove_body("b")
    sim.run_until(5.0)  # the event has fired
    sim.world.remove_body("b")
    sim.run()
    assert sim.finished

    text = BASE + (
        '\n[[triggers]]\nname = "far"\nwhen = { frame = "b.dock", reference = "a.port", above = 100.0 }\n'
        'then = { detach_from_frame = { body = "a" } }\n'
    )
    sim = dynbody.Simulation.from_toml(text, "s.toml")
    with pytest.raises(TopologyError, match=r"triggers\[0\] 'far' of the simulation still refers to it \(its frame"):
        sim.world.remove_body("b")


def test_item10_remove_body_refuses_a_body_an_unfired_frame_switch_refers_to():
    sim = dynbody.Simulation.from_toml(BASE, "s.toml")
    sim.add_frame_switch("a", "space", 50.0)
    with pytest.raises(TopologyError, match="^cannot remove body 'a': frame switch 0 of the simulation still refers"):
        sim.world.remove_body("a")
    sim.clear_frame_switches()
    sim.world.remove_body("a")
    assert sim.world.bodies() == ["b"]


def test_item10_a_world_of_its_own_removes_bodies_as_before(world):
    world.remove_body("a")
    assert world.bodies() == []


# --- item 11: accepted nonsense -------------------------------------------------------------


@pytest.mark.parametrize("mu, error", [(-1.0, InvalidValueError), (0.0, InvalidValueError), (math.nan, NonFiniteError)])
def test_item11_a_point_mass_needs_a_positive_finite_mu(world, mu, error):
    world.set_gravity("uniform", acceleration=[0.0, 0.0, -9.8])
    with pytest.raises(error, match="mu|gravity field"):
        world.set_gravity("point_mass", mu=mu)
    text = BASE.replace("step = 1.0\n", f'step = 1.0\ngravity = {{ kind = "point_mass", mu = {mu!r} }}\n')
    with pytest.raises(ScenarioError, match=r"^s\.toml:4:11: simulation\.gravity: "):
        dynbody.Simulation.from_toml(text, "s.toml")
    world.set_gravity("point_mass", mu=3.986e14)


def test_item11_a_planet_needs_a_positive_mu(world):
    with pytest.raises(InvalidValueError, match="planet 'X' mu"):
        world.set_environment([{"name": "X", "mu": -1.0}])
    assert world.planet_names() == []


@pytest.mark.parametrize("name", ["a\0b", "a\nb", "tab\there", "del\x7f", "c1\x85"])
def test_item11_names_with_control_characters_are_rejected(world, name):
    shown = name.encode("unicode_escape").decode()
    shown = {"a\\x00b": "a\\u{0}b", "del\\x7f": "del\\u{7f}", "c1\\x85": "c1\\u{85}"}.get(shown, shown)
    before = world_snapshot(world)
    for kind, call in [
        ("frame", lambda: world.add_frame(name)),
        ("body", lambda: world.add_body(name, integration_frame="space", **MASS)),
        ("mass point", lambda: world.add_mass_point("a", name, position=[0.0, 0.0, 0.0])),
        ("load", lambda: world.add_force("a", name, [1.0, 0.0, 0.0])),
        ("mass body", lambda: world.add_mass_body(name, **MASS)),
    ]:
        with pytest.raises(InvalidValueError) as info:
            call()
        assert str(info.value).startswith(f"invalid {kind} name '{shown}': "), str(info.value)
        assert "no control characters" in str(info.value)
        assert world_snapshot(world) == before
    tree = dynbody.FrameTree()
    with pytest.raises(InvalidValueError, match="invalid frame name"):
        tree.add_frame(name)
    assert tree.names() == []


def test_item11_a_scenario_name_with_a_control_character_is_rejected_at_its_entry():
    text = BASE.replace('name = "space"', 'name = "sp\\u0000ace"').replace('"space"', '"sp\\u0000ace"')
    with pytest.raises(ScenarioError) as info:
        dynbody.Simulation.from_toml(text, "s.toml")
    assert info.value.line == line_of(text, "[[frames]]")
    assert "frames[0]" in str(info.value) and "invalid frame name 'sp\\u{0}ace'" in str(info.value)
