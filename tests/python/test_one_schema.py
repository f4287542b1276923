"""One schema for scenario files and Python: body actions, initializers, attachments, mass
changes, loads, gravity controls, events, triggers and recording requests are read by the
same serde types from TOML and from Python dicts, with the same names, defaults and units.

Each test builds a World (or a Simulation) once from a scenario file and once from Python
calls that are given the scenario's own tables (parsed by ``tomllib``, unchanged), and
compares the two bit for bit: same conversions, same order of operations, so any difference
in spelling, default or unit would show as a difference in the bits."""

import math
import tomllib

import dynbody
import numpy as np
import pytest
from dynbody import InvalidValueError

# Two vehicles about a point-mass Earth (no rotation model: the comparisons need no EOP),
# a pod attached to the chaser, initial states by orbital elements and relative to the
# target's LVLH frame, loads of each kind, gravity controls, events of every kind that the
# World can take from Python, a trigger and a recording.
BASE = """
[simulation]
duration = 120.0
step = 2.0
integrator = "rk4"

[[environment.planets]]
name = "Earth"
rotation = "none"

[[bodies]]
name = "target"
integration_frame = "Earth.inertial"
mass = 20000.0
center_of_mass = [0.5, 0.0, 0.1]
principal_moments = [1.0e5, 2.0e5, 2.5e5]
gravity = [{ source = "Earth" }]
  [[bodies.points]]
  name = "dock"
  position = [3.0, 0.0, 0.0]

[[bodies]]
name = "chaser"
integration_frame = "Earth.inertial"
mass = 1500.0
center_of_mass = [0.2, 0.0, 0.0]
inertia = [[1500.0, 10.0, 0.0], [10.0, 2500.0, 0.0], [0.0, 0.0, 3000.0]]
gravity = [{ source = "Earth", spherical = true }]
  [[bodies.points]]
  name = "probe"
  position = [-1.5, 0.0, 0.0]

[[bodies]]
name = "pod"
integration_frame = "Earth.inertial"
mass = 80.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [5.0, 6.0, 7.0]
gravity = [{ source = "Earth" }]
"""

ACTIONS = """
[[attachments]]
child = "pod"
parent = "chaser"
position = [0.0, 0.0, 1.2]
orientation = { euler_sequence = "roll_pitch_yaw", euler_angles_deg = [0.0, 0.0, 90.0] }

[[initializers]]
name = "target_orbit"
body = "target"
reference = "Earth.inertial"
elements = { set = 2, semi_major_axis = 6778137.0, eccentricity = 0.0005, inclination_deg = 51.64, raan_deg = 45.0, arg_periapsis_deg = 30.0, mean_anomaly_deg = 10.0 }

[[initializers]]
name = "target_attitude"
body = "target"
reference = "Earth.inertial"
attitude = { euler_sequence = "yaw_pitch_roll", euler_angles_deg = [5.0, 10.0, -3.0] }
ang_vel = [0.0, -0.0011, 0.0]

[[initializers]]
name = "chaser_lvlh"
body = "chaser"
lvlh = { vehicle = "target", planet = "Earth" }
position = [-60.0, 1.0, 3.0]
velocity = [0.4, 0.0, -0.01]
attitude = { quaternion = [1.0, 0.0, 0.0, 0.0] }
ang_vel = [0.0, 0.001, 0.0]

[[loads]]
body = "chaser"
name = "main_engine"
category = "effector"
force = [25.0, 0.0, 0.0]

[[loads]]
body = "pod"
name = "vent"
category = "environmental"
force = [0.0, 0.5, 0.0]
point = [0.0, 0.0, 0.3]
torque = [0.0, 0.0, 0.01]

[[loads]]
body = "target"
name = "wheel"
category = "non_transmitted"
torque = [0.0, 0.0, 0.2]
active = false
"""

EVENTS = """
[[events]]
time = 10.0
set_load = { body = "target", name = "wheel", active = true }

[[events]]
time = 30.0
set_load = { body = "chaser", name = "main_engine", force = [5.0, 0.0, 0.0] }

[[events]]
time = 40.0
detach = { child = "pod" }

[[events]]
time = 50.0
set_mass = { body = "chaser", mass = 1400.0, center_of_mass = [0.1, 0.0, 0.0], principal_moments = [1400.0, 2400.0, 2900.0], principal_axes = { euler_sequence = "yaw_pitch_roll", euler_angles_deg = [10.0, 0.0, 0.0] }, body_axes = { matrix = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]] } }

[[events]]
time = 60.0
initialize = { body = "pod", lvlh = { vehicle = "target", planet = "Earth" }, position = [-20.0, 0.0, 5.0], velocity = [0.0, 0.0, 0.0] }

[[events]]
time = 70.0
set_gravity = { body = "pod", source = "Earth", spherical = true }

[[events]]
time = 80.0
set_state = { body = "target", frame = "composite_body", ang_vel = [0.0, -0.0012, 0.0001] }

[[triggers]]
name = "cut_engine"
when = { frame = "chaser.probe", reference = "target.dock", below = 45.0 }
then = { set_load = { body = "chaser", name = "main_engine", active = false } }

[recording]
interval = 4.0
variables = [
  "chaser.composite_body@Earth.inertial.position",
  "chaser.composite_body@Earth.inertial.velocity",
  "chaser.composite_body.quaternion",
  "chaser.composite_body.ang_vel",
  "pod.composite_body@target.composite_body.position",
  "target.composite_body.ang_vel",
  "chaser.composite_body@target.lvlh_position",
]
"""


def tables(text: str) -> dict:
    return tomllib.loads(text)


def world_snapshot(w: dynbody.World) -> dict:
    """Everything the World reports, exactly (floats as their bytes)."""
    out = {}
    for name in w.frame_names():
        s = w.state(name)
        out[name] = (
            w.frame_parent(name),
            *(np.asarray(a).tobytes() for a in (s.position, s.velocity, s.quaternion, s.ang_vel)),
        )
    for body in w.bodies():
        for frame in w.body_frames(body):
            out[frame + " items"] = tuple(w.initialized_items(frame))
        out[body + " tree"] = (w.parent_body(body), tuple(w.child_bodies(body)), w.integration_frame(body))
        out[body + " options"] = repr(w.body_options(body))
        for which, p in (("core", w.core(body)), ("composite", w.composite(body))):
            out[f"{body} {which}"] = (
                p.mass,
                p.center_of_mass.tobytes(),
                p.t_struct_body.tobytes(),
                p.inertia.tobytes(),
            )
        out[body + " loads"] = repr(w.loads(body))
        out[body + " gravity"] = repr(w.gravity_controls(body))
    return out


def scenario_world() -> dynbody.World:
    return dynbody.Simulation.from_toml(BASE + ACTIONS, "one_schema.toml").world


def python_world() -> dynbody.World:
    """The World of BASE + ACTIONS built by Python calls, each given the scenario's own tables."""
    base, actions = tables(BASE), tables(ACTIONS)
    w = dynbody.World()
    w.set_environment(base["environment"]["planets"])
    for b in base["bodies"]:
        inertia = {k: b[k] for k in ("inertia", "principal_moments") if k in b}
        w.add_body(
            b["name"],
            integration_frame=b["integration_frame"],
            mass=b["mass"],
            center_of_mass=b["center_of_mass"],
            **inertia,
        )
        for p in b.get("points", []):
            w.add_mass_point(b["name"], p["name"], position=p["position"])
            w.register_vehicle_point(b["name"], p["name"])
        w.set_gravity_controls(b["name"], b["gravity"])
    report = w.apply_actions(
        [{"attach": a} for a in actions["attachments"]] + [{"initialize": i} for i in actions["initializers"]]
    )
    assert report.applied[0] == "actions[0]"  # the attachment first, by its default name
    assert report.applied[1:] == ["target_orbit", "target_attitude", "chaser_lvlh"]
    for load in actions["loads"]:
        w.add_load(load)
    return w


def test_a_world_from_python_calls_equals_the_world_of_the_scenario_bit_for_bit():
    a, b = scenario_world(), python_world()
    assert world_snapshot(a) == world_snapshot(b)
    # Not trivially: the actions did set states, attach the pod and add the loads.
    assert a.parent_body("pod") == "chaser" and len(a.loads("chaser")) == 1
    assert a.initialized_items("chaser.composite_body") == ["position", "velocity", "attitude", "rate"]


def python_simulation() -> dynbody.Simulation:
    """The Simulation of the whole scenario: bodies from the file, everything else from
    Python calls given the scenario's tables."""
    sim = dynbody.Simulation.from_toml(BASE, "base.toml")
    actions, events = tables(ACTIONS), tables(EVENTS)
    w = sim.world
    w.apply_actions(
        [{"attach": a} for a in actions["attachments"]] + [{"initialize": i} for i in actions["initializers"]]
    )
    for load in actions["loads"]:
        w.add_load(**load)  # keyword arguments are the same spelling
    for event in events["events"]:
        sim.add_event(event)
    for trigger in events["triggers"]:
        sim.add_trigger(trigger)
    sim.set_recording(events["recording"])
    return sim


def test_a_simulation_from_python_calls_records_what_the_scenario_records_bit_for_bit():
    a = dynbody.Simulation.from_toml(BASE + ACTIONS + EVENTS, "one_schema.toml")
    b = python_simulation()
    assert a.event_times == b.event_times
    a.run()
    b.run()
    ra, rb = a.recording, b.recording
    assert ra.columns == rb.columns and len(ra) == len(rb) == 31  # 0, 4, ..., 120 s
    assert np.array_equal(ra.times, rb.times)
    assert ra.values.tobytes() == rb.values.tobytes()
    assert world_snapshot(a.world) == world_snapshot(b.world)
    # The events and the trigger did happen (in both, as the bits say).
    assert a.triggers == b.triggers
    assert a.triggers[0].fired_at is not None
    assert b.world.parent_body("pod") is None and b.world.core("chaser").mass == 1400.0


def test_specs_are_refused_with_the_path_of_the_key_as_in_a_file():
    sim = dynbody.Simulation.from_toml(BASE, "base.toml")
    w = sim.world
    before = world_snapshot(w)
    cases = [
        (
            lambda: w.add_load(body="chaser", name="x", category="effector", forse=[1, 0, 0]),
            "load forse .*unknown field",
        ),
        (lambda: sim.add_event(time=5.0, detach={"chlid": "pod"}), r"event detach\.chlid .*unknown field `chlid`"),
        (lambda: sim.add_event(time=5.0), "exactly one of set_load"),
        (lambda: sim.add_event(time=500.0, detach={"child": "pod"}), "after the end of the run"),
        (
            lambda: sim.add_trigger(
                when={"frame": "chaser.probe", "reference": "target.dock"}, then={"detach": {"child": "pod"}}
            ),
            "exactly one of below, above",
        ),
        (
            lambda: sim.set_recording(interval=3.0, variables=["chaser.structure.position"]),
            "multiple of simulation.step",
        ),
        (
            lambda: w.apply_actions(
                [{"initialize": {"body": "chaser", "reference": "Earth.inertial", "elements": {"set": 2}}}]
            ),
            "set 2",
        ),
        (lambda: w.set_gravity_controls("chaser", [{"source": "Earth", "degree": -1}]), "integer ≥ 0"),
    ]
    for call, match in cases:
        with pytest.raises(InvalidValueError, match=match):
            call()
        assert world_snapshot(w) == before
    assert sim.event_times == [] and sim.triggers == []
    # Types are a scenario file's: a bool is only a bool.
    with pytest.raises(TypeError, match="expected a boolean"):
        w.add_load(body="chaser", name="x", category="effector", force=[1.0, 0.0, 0.0], active="no")
    # NumPy arrays and scalars stand for arrays and numbers.
    w.add_load(body="chaser", name="np", category="effector", force=np.array([1.0, 2.0, 3.0]), active=np.bool_(True))
    assert np.array_equal(w.loads("chaser")[-1].force, [1.0, 2.0, 3.0])


def test_an_event_added_after_a_partial_run_applies_at_its_time():
    """An event at the current time applies before the next step; one in the past is refused."""
    sim = dynbody.Simulation.from_toml(BASE + ACTIONS, "s.toml")
    sim.run_until(20.0)
    with pytest.raises(InvalidValueError, match="already"):
        sim.add_event(time=10.0, detach={"child": "pod"})
    sim.add_event(time=20.0, detach={"child": "pod"})
    assert sim.world.parent_body("pod") == "chaser"
    sim.run_until(22.0)
    assert sim.world.parent_body("pod") is None
    assert math.isclose(sim.time, 22.0)


def test_the_python_example_of_the_scenarios_page_runs():
    """docs/scenarios.md, "The same entries from Python"."""
    import pathlib
    import re

    page = pathlib.Path(dynbody.__file__).resolve().parent / "docs" / "scenarios.md"
    section = page.read_text(encoding="utf-8").split("## The same entries from Python", 1)[1]
    (code,) = re.findall(r"^```python\n(.*?)^```", section.split("\n## ", 1)[0], re.S | re.M)
    namespace: dict = {}
    exec(compile(code, str(page), "exec"), namespace)  # noqa: S102 - the page's own example
    sim = namespace["sim"]
    assert sim.finished
    loads = {load.name: load for load in sim.world.loads("visitor")}
    assert loads["nose_jet_left"].active is False
    assert [load.name for load in sim.world.loads("station")][-1] == "vent"
