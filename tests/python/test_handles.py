"""World.body(name) and World.frame(name): handles whose attributes and methods are the
World's, with the body or frame filled in (checked against the World's own answers)."""

import dynbody
import numpy as np
import pytest
from dynbody import UnknownNameError


def world():
    w = dynbody.World()
    w.add_frame("space", inertial=True)
    for name, mass in [("station", 4.0e5), ("pod", 500.0)]:
        w.add_body(
            name, integration_frame="space", mass=mass, center_of_mass=[0.5, 0, 0], principal_moments=[1e3, 2e3, 3e3]
        )
    w.add_mass_point("station", "port", position=[10.0, 0.0, 0.0])
    w.register_vehicle_point("station", "port")
    w.set_state(
        "station",
        "station.composite_body",
        "all",
        position=[1.0, 2.0, 3.0],
        velocity=[0.1, 0, 0],
        quaternion=[1, 0, 0, 0],
        ang_vel=[0, 0, 0.01],
    )
    w.set_state(
        "pod",
        "pod.composite_body",
        "all",
        position=[12.0, 2.0, 3.0],
        velocity=[0.1, 0, 0],
        quaternion=[1, 0, 0, 0],
        ang_vel=[0, 0, 0.01],
    )
    for body in ("station", "pod"):
        w.propagate_state(body)
    return w


def same_state(a, b):
    return all(np.array_equal(getattr(a, f), getattr(b, f)) for f in ("position", "velocity", "quaternion", "ang_vel"))


def test_a_body_handle_answers_as_the_world_does():
    w = world()
    station = w.body("station")
    assert repr(station) == 'Body("station")' and station.name == "station" and station.world is w
    assert same_state(station.state(), w.state("station.composite_body"))
    assert same_state(station.state("structure"), w.state("station.structure"))
    assert same_state(station.state("station.port"), w.state("station.port"))
    assert same_state(
        station.relative_state("pod.structure", "port"), w.relative_state("station.port", "pod.structure")
    )
    assert station.frames == w.body_frames("station")
    assert station.core.mass == w.core("station").mass and station.composite.mass == w.composite("station").mass
    assert station.parent is None and station.children == [] and station.root == station
    assert station.integration_frame == w.frame("space")
    assert station.options == w.body_options("station")
    assert station.frame("port") == w.frame("station.port")
    with pytest.raises(UnknownNameError, match="no frame 'dock'"):
        station.state("dock")
    with pytest.raises(UnknownNameError):
        w.body("nobody")


def test_body_handle_operations_are_the_worlds():
    w = world()
    station, pod = w.body("station"), w.body("pod")
    station.attach_child("pod", position=[11.0, 0.0, 0.0])
    assert pod.parent == station and station.children == [pod] and pod.root == station
    assert w.composite("station").mass == 4.0e5 + 500.0
    pod.detach()
    assert pod.parent is None
    pod.attach_to("station", position=[11.0, 0.0, 0.0])
    assert w.parent_body("pod") == "station"
    pod.detach()
    station.add_load(name="thruster", category="effector", force=[1.0, 0.0, 0.0])
    assert [load.name for load in station.loads] == ["thruster"]
    assert np.array_equal(station.collected_loads.effector.force, [1.0, 0.0, 0.0])
    pod.initialize(reference="station.port", position=[1.0, 0.0, 0.0], velocity=[0.0, 0.0, 0.0])
    assert np.allclose(w.relative_state("pod.composite_body", "station.port").position, [1.0, 0.0, 0.0], atol=1e-12)
    pod.set_state("composite_body", "position", position=[20.0, 0.0, 0.0])
    w.propagate_state("pod")
    assert np.array_equal(w.state("pod.composite_body").position, [20.0, 0.0, 0.0])
    pod.attach_to_frame("station.port", position=[2.0, 0.0, 0.0])
    w.step(1.0)
    assert np.allclose(w.relative_state("pod.structure", "station.port").position, [2.0, 0.0, 0.0], atol=1e-9)
    pod.detach_from_frame()
    # A handle of a removed body raises, as the World does.
    w.remove_body("pod")
    with pytest.raises(UnknownNameError):
        pod.state()


def test_a_frame_handle_answers_as_the_world_does():
    w = world()
    port = w.frame("station.port")
    assert repr(port) == 'Frame("station.port")' and port.name == "station.port" and port.world is w
    assert port.parent == w.frame("space") and w.frame("space").parent is None
    assert same_state(port.state, w.state("station.port"))
    assert same_state(port.relative_to("pod.composite_body"), w.relative_state("station.port", "pod.composite_body"))
    assert len({w.frame("space"), w.frame("space"), port}) == 2
    with pytest.raises(UnknownNameError):
        w.frame("nowhere")
