"""World errors: each raises the right DynbodyError subclass with a message naming the
offending body, frame, point or argument, and leaves the world exactly as it was (a
snapshot of every frame's parent and local state, every body frame's initialized items,
every body's links, integration frame, frames, options and core and composite mass
properties, compared with ==)."""

import math
import pickle

import dynbody
import numpy as np
import pytest
from dynbody import (
    DuplicateNameError,
    DynbodyError,
    IncompleteStateError,
    InvalidMatrixError,
    InvalidQuaternionError,
    InvalidValueError,
    NonFiniteError,
    TopologyError,
    UnknownNameError,
)

Q = dynbody.left_quaternion_from_axis_angle([1.0, 2.0, -0.5], 0.7)
W = [0.01, -0.02, 0.03]
MASS = {"mass": 5.0, "center_of_mass": [0.0, 0.0, 0.5], "inertia": np.diag([1.0, 2.0, 2.5])}
FULL = {"position": [10.0, -2.0, 3.0], "velocity": [0.1, 0.2, -0.3], "quaternion": Q, "ang_vel": W}
SKEWED = np.eye(3) + np.array([[0.0, 1e-6, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
REFLECTION = np.diag([1.0, 1.0, -1.0])


@pytest.fixture
def world():
    """root (inertial) → A (inertial, offset), spin (not inertial, rotating).
    hub (in root, vehicle point 'port') ← arm (mated base ↔ port, vehicle point 'tip'), with a
    full state set on arm.tip and propagated; loose (in A, vehicle point 'dock') and pod (in
    root, mass point 'latch' not registered), both without state."""
    w = dynbody.World()
    w.add_frame("root", inertial=True)
    w.add_frame("A", "root", inertial=True)
    w.set_frame_state("A", position=[100.0, 0.0, 0.0])
    w.add_frame("spin", "root")
    w.set_frame_state("spin", ang_vel=[0.0, 0.0, 0.1])
    w.add_body(
        "hub", integration_frame="root", mass=100.0, center_of_mass=[0.1, 0, 0], principal_moments=[40.0, 50.0, 60.0]
    )
    w.add_mass_point("hub", "port", position=[0, 0, 2], euler=("yaw_pitch_roll", [0.3, 0, 0]))
    w.register_vehicle_point("hub", "port")
    w.add_body("arm", integration_frame="root", mass=10.0, center_of_mass=[1, 0, 0], inertia=np.diag([1.0, 5.0, 5.0]))
    w.add_mass_point("arm", "base", position=[0, 0, 0])
    w.add_mass_point("arm", "tip", position=[2, 0, 0])
    w.register_vehicle_point("arm", "tip")
    w.attach_at_initialization("arm", "hub", child_point="base", parent_point="port")
    w.set_state("arm", "arm.tip", "all", **FULL)
    w.propagate_full_state("hub")
    w.add_body("loose", integration_frame="A", **MASS)
    w.add_mass_point("loose", "dock", position=[0, 0, -1])
    w.register_vehicle_point("loose", "dock")
    w.add_body("pod", integration_frame="root", **MASS)
    w.add_mass_point("pod", "latch", position=[0, 0, 1])
    return w


PROPS = ["mass", "center_of_mass", "t_struct_body", "inertia", "inverse_inertia"]


def props(p):
    return tuple(p.mass if f == "mass" else tuple(np.asarray(getattr(p, f)).ravel().tolist()) for f in PROPS)


def snapshot(w):
    """Everything observable, as plain Python values (compared exactly)."""
    out = {"frames": w.frame_names(), "bodies": w.bodies(), "repr": repr(w)}
    for f in w.frame_names():
        s = w.state(f)
        out[f] = (
            w.frame_parent(f),
            *(tuple(a.ravel().tolist()) for a in (s.position, s.velocity, s.quaternion, s.ang_vel)),
        )
    for b in w.bodies():
        out[b] = (
            w.parent_body(b),
            tuple(w.child_bodies(b)),
            w.root_body(b),
            w.integration_frame(b),
            w.integrated_frame(b),
            repr(w.body_options(b)),
            props(w.core(b)),
            props(w.composite(b)),
            tuple((f, tuple(w.initialized_items(f))) for f in w.body_frames(b)),
        )
    return out


def raises_unchanged(w, error, match, call):
    """`call()` raises `error` (a DynbodyError unless it is TypeError) whose message contains
    every string in `match`, and the world is exactly as before."""
    before = snapshot(w)
    with pytest.raises(error) as info:
        call()
    if error is not TypeError:
        assert isinstance(info.value, DynbodyError)
    for text in [match] if isinstance(match, str) else match:
        assert text in str(info.value), f"{text!r} not in {str(info.value)!r}"
    assert snapshot(w) == before
    return info.value


def test_incomplete_state_error_class():
    assert issubclass(IncompleteStateError, DynbodyError)
    assert not issubclass(IncompleteStateError, ValueError) and not issubclass(IncompleteStateError, LookupError)
    assert IncompleteStateError.__module__ == "dynbody" and "not initialized" in IncompleteStateError.__doc__
    assert dynbody.errors.IncompleteStateError is IncompleteStateError is dynbody._core.IncompleteStateError
    err = pickle.loads(pickle.dumps(IncompleteStateError("body 'x': needs rate")))
    assert type(err) is IncompleteStateError and str(err) == "body 'x': needs rate"


# --- the integration frame ---------------------------------------------------------------------


def test_non_inertial_integration_frame(world):
    e = raises_unchanged(
        world,
        TopologyError,
        ["'spin'", "'new'", "must be inertial"],
        lambda: world.add_body("new", integration_frame="spin", **MASS),
    )
    assert not isinstance(e, ValueError)
    raises_unchanged(
        world,
        TopologyError,
        ["'spin'", "'hub'", "must be inertial"],
        lambda: world.switch_integration_frame("hub", "spin"),
    )
    raises_unchanged(
        world, TopologyError, ["'spin'", "'hub'"], lambda: world.switch_integration_frame("arm", "spin")
    )  # the tree's root is named
    # A body frame is not inertial either.
    raises_unchanged(
        world,
        TopologyError,
        ["'hub.structure'", "'new'"],
        lambda: world.add_body("new", integration_frame="hub.structure", **MASS),
    )
    raises_unchanged(
        world,
        TopologyError,
        ["'pod.structure'", "'loose'"],
        lambda: world.switch_integration_frame("loose", "pod.structure"),
    )


def test_switch_to_an_unconnected_frame_or_with_a_partial_state(world):
    world.add_frame("island", inertial=True)
    raises_unchanged(
        world, TopologyError, ["'island'", "not connected"], lambda: world.switch_integration_frame("hub", "island")
    )
    world.set_attitude("loose", "loose.dock", quaternion=Q)  # a partial (pending) state
    e = raises_unchanged(
        world,
        IncompleteStateError,
        ["'loose'", "integration-frame switch", "position", "velocity", "rate"],
        lambda: world.switch_integration_frame("loose", "root"),
    )
    assert "(initialized: attitude)" in str(e)


# --- names -------------------------------------------------------------------------------------

UNKNOWN_BODY = [
    lambda w: w.add_mass_point("nope", "p", position=[0, 0, 0]),
    lambda w: w.register_vehicle_point("nope", "port"),
    lambda w: w.set_core_properties("nope", **MASS),
    lambda w: w.attach_at_initialization("nope", "hub", position=[0, 0, 0]),
    lambda w: w.attach_at_initialization("pod", "nope", position=[0, 0, 0]),
    lambda w: w.set_position("nope", "hub.structure", [0, 0, 0]),
    lambda w: w.set_velocity("nope", "hub.structure", [0, 0, 0]),
    lambda w: w.set_attitude("nope", "hub.structure", quaternion=[1, 0, 0, 0]),
    lambda w: w.set_attitude_rate("nope", "hub.structure", [0, 0, 0]),
    lambda w: w.set_state("nope", "hub.structure", "position", position=[0, 0, 0]),
    lambda w: w.set_state_source("nope", "hub.structure", "position"),
    lambda w: w.propagate_state("nope"),
    lambda w: w.propagate_full_state("nope"),
    lambda w: w.switch_integration_frame("nope", "A"),
    lambda w: w.body_frames("nope"),
    lambda w: w.integration_frame("nope"),
    lambda w: w.integrated_frame("nope"),
    lambda w: w.body_options("nope"),
    lambda w: w.parent_body("nope"),
    lambda w: w.child_bodies("nope"),
    lambda w: w.root_body("nope"),
    lambda w: w.core("nope"),
    lambda w: w.composite("nope"),
]


@pytest.mark.parametrize("call", UNKNOWN_BODY)
def test_unknown_body(world, call):
    e = raises_unchanged(world, UnknownNameError, "unknown body 'nope'", lambda: call(world))
    assert isinstance(e, LookupError)


UNKNOWN_FRAME = [
    lambda w: w.add_frame("new", "nope"),
    lambda w: w.set_frame_state("nope", position=[0, 0, 0]),
    lambda w: w.add_body("new", integration_frame="nope", **MASS),
    lambda w: w.set_position("hub", "nope", [0, 0, 0]),
    lambda w: w.set_velocity("hub", "nope", [0, 0, 0]),
    lambda w: w.set_attitude("hub", "nope", matrix=np.eye(3)),
    lambda w: w.set_attitude_rate("hub", "nope", [0, 0, 0]),
    lambda w: w.set_state("hub", "nope", "rate", ang_vel=[0, 0, 0]),
    lambda w: w.set_state_source("hub", "nope", "rate"),
    lambda w: w.initialized_items("nope"),
    lambda w: w.switch_integration_frame("hub", "nope"),
    lambda w: w.state("nope"),
    lambda w: w.relative_state("nope", "root"),
    lambda w: w.relative_state("root", "nope"),
    lambda w: w.frame_parent("nope"),
]


@pytest.mark.parametrize("call", UNKNOWN_FRAME)
def test_unknown_frame(world, call):
    raises_unchanged(world, UnknownNameError, "unknown frame 'nope'", lambda: call(world))


def test_unknown_point(world):
    raises_unchanged(
        world, UnknownNameError, ["'pod'", "no mass point 'nope'"], lambda: world.register_vehicle_point("pod", "nope")
    )
    raises_unchanged(
        world,
        UnknownNameError,
        ["'loose'", "no mass point 'nope'"],
        lambda: world.attach_at_initialization("loose", "pod", child_point="nope", parent_point="latch"),
    )
    raises_unchanged(
        world,
        UnknownNameError,
        ["'pod'", "no mass point 'nope'"],
        lambda: world.attach_at_initialization("loose", "pod", child_point="dock", parent_point="nope"),
    )


def test_duplicate_and_invalid_names(world):
    raises_unchanged(
        world, DuplicateNameError, ["body", "'hub'"], lambda: world.add_body("hub", integration_frame="root", **MASS)
    )
    raises_unchanged(world, DuplicateNameError, ["frame", "'root'"], lambda: world.add_frame("root"))
    raises_unchanged(
        world, DuplicateNameError, ["'hub.port'"], lambda: world.add_mass_point("hub", "port", position=[0, 0, 0])
    )
    raises_unchanged(
        world, DuplicateNameError, ["vehicle point", "'hub.port'"], lambda: world.register_vehicle_point("hub", "port")
    )
    # A body whose frame names are taken, and a vehicle point whose frame name is taken.
    world.add_frame("new.core_body", "root")
    world.add_frame("pod.latch", "root")
    raises_unchanged(
        world,
        DuplicateNameError,
        ["frame", "'new.core_body'"],
        lambda: world.add_body("new", integration_frame="root", **MASS),
    )
    raises_unchanged(
        world, DuplicateNameError, ["frame", "'pod.latch'"], lambda: world.register_vehicle_point("pod", "latch")
    )
    for name in ["", " x", "x "]:
        raises_unchanged(
            world,
            InvalidValueError,
            ["body", f"'{name}'"],
            lambda: world.add_body(name, integration_frame="root", **MASS),
        )
        raises_unchanged(
            world,
            InvalidValueError,
            ["mass point", f"'{name}'"],
            lambda: world.add_mass_point("pod", name, position=[0, 0, 0]),
        )


# --- frames of other bodies and non-body frames --------------------------------------------------

SETTERS = {
    "set_position": lambda w, b, f: w.set_position(b, f, [1, 2, 3]),
    "set_velocity": lambda w, b, f: w.set_velocity(b, f, [1, 2, 3]),
    "set_attitude": lambda w, b, f: w.set_attitude(b, f, quaternion=Q),
    "set_attitude_rate": lambda w, b, f: w.set_attitude_rate(b, f, W),
    "set_state": lambda w, b, f: w.set_state(b, f, "all", **FULL),
    "set_state_source": lambda w, b, f: w.set_state_source(b, f, "position"),
}


@pytest.mark.parametrize("setter", SETTERS)
def test_a_frame_of_another_unattached_body(world, setter):
    call = SETTERS[setter]
    e = raises_unchanged(
        world,
        TopologyError,
        ["'hub.structure'", "'loose'", "belongs to body 'hub'", "not attached"],
        lambda: call(world, "loose", "hub.structure"),
    )
    assert not isinstance(e, ValueError)
    raises_unchanged(
        world,
        TopologyError,
        ["'loose.dock'", "'arm'", "belongs to body 'loose'"],
        lambda: call(world, "arm", "loose.dock"),
    )
    raises_unchanged(world, TopologyError, ["'A'", "'hub'", "not a body frame"], lambda: call(world, "hub", "A"))


def test_body_frames_are_not_set_as_frames_and_other_frames_have_no_items(world):
    raises_unchanged(
        world,
        InvalidValueError,
        ["'hub.port'", "body frame of 'hub'"],
        lambda: world.set_frame_state("hub.port", position=[1, 2, 3]),
    )
    raises_unchanged(world, InvalidValueError, ["'A'", "not a body frame"], lambda: world.initialized_items("A"))


# --- numbers -----------------------------------------------------------------------------------

NON_FINITE = [
    ("set_position", lambda w, v: w.set_position("hub", "hub.port", v), "position"),
    ("set_velocity", lambda w, v: w.set_velocity("hub", "hub.port", v), "velocity"),
    ("set_attitude_rate", lambda w, v: w.set_attitude_rate("hub", "hub.port", v), "angular velocity"),
    ("set_attitude quaternion", lambda w, v: w.set_attitude("hub", "hub.port", quaternion=[*v, 0.0]), "quaternion"),
    (
        "set_attitude right_quaternion",
        lambda w, v: w.set_attitude("hub", "hub.port", right_quaternion=[*v, 0.0]),
        "right quaternion",
    ),
    ("set_attitude matrix", lambda w, v: w.set_attitude("hub", "hub.port", matrix=np.diag(v)), "matrix"),
    ("set_state position", lambda w, v: w.set_state("hub", "hub.port", "all", **dict(FULL, position=v)), "position"),
    ("set_state velocity", lambda w, v: w.set_state("hub", "hub.port", "all", **dict(FULL, velocity=v)), "velocity"),
    (
        "set_state ang_vel",
        lambda w, v: w.set_state("hub", "hub.port", "all", **dict(FULL, ang_vel=v)),
        "angular velocity",
    ),
    (
        "set_state quaternion",
        lambda w, v: w.set_state("hub", "hub.port", "attitude", quaternion=[*v, 0.0]),
        "quaternion",
    ),
    ("set_state matrix", lambda w, v: w.set_state("hub", "hub.port", "attitude", matrix=np.diag(v)), "matrix"),
]


@pytest.mark.parametrize(
    "bad", [[math.nan, 1.0, 1.0], [1.0, math.inf, 1.0], [1.0, 1.0, -math.inf]], ids=["nan", "inf", "-inf"]
)
@pytest.mark.parametrize("name, call, field", NON_FINITE, ids=[n for n, _, _ in NON_FINITE])
def test_nan_and_inf_in_every_setter(world, name, call, field, bad):
    e = raises_unchanged(
        world, NonFiniteError, ["frame 'hub.port'", field, "NaN or infinity"], lambda: call(world, bad)
    )
    assert isinstance(e, ValueError)


def test_nan_elsewhere(world):
    nan = [0.0, math.nan, 0.0]
    raises_unchanged(world, NonFiniteError, "frame 'A' velocity", lambda: world.set_frame_state("A", velocity=nan))
    raises_unchanged(
        world, NonFiniteError, "mass point 'pod.p' position", lambda: world.add_mass_point("pod", "p", position=nan)
    )
    raises_unchanged(
        world,
        NonFiniteError,
        "mass body 'new' center of mass",
        lambda: world.add_body("new", integration_frame="root", **dict(MASS, center_of_mass=nan)),
    )
    raises_unchanged(
        world,
        NonFiniteError,
        "mass body 'pod' mass",
        lambda: world.set_core_properties("pod", **dict(MASS, mass=math.nan)),
    )
    raises_unchanged(
        world,
        NonFiniteError,
        "pose of body 'loose' in 'pod' position",
        lambda: world.attach_at_initialization("loose", "pod", position=nan),
    )


def test_non_unit_quaternion(world):
    bad = [1.0, 0.1, 0.0, 0.0]
    e = raises_unchanged(
        world,
        InvalidQuaternionError,
        ["frame 'hub.port' quaternion", "not a unit quaternion"],
        lambda: world.set_attitude("hub", "hub.port", quaternion=bad),
    )
    assert "1.00498" in str(e)
    raises_unchanged(
        world,
        InvalidQuaternionError,
        ["frame 'hub.port' right quaternion"],
        lambda: world.set_attitude("hub", "hub.port", right_quaternion=bad),
    )
    # set_state rejects the whole call: the valid items given with it are not set either.
    raises_unchanged(
        world,
        InvalidQuaternionError,
        ["frame 'hub.port' quaternion"],
        lambda: world.set_state("hub", "hub.port", "all", **dict(FULL, quaternion=bad)),
    )
    raises_unchanged(
        world,
        InvalidQuaternionError,
        ["frame 'hub.port' right_quaternion"],
        lambda: world.set_state("hub", "hub.port", "attitude", right_quaternion=bad),
    )
    raises_unchanged(
        world,
        InvalidQuaternionError,
        ["frame 'A' quaternion"],
        lambda: world.set_frame_state("A", position=[1, 1, 1], quaternion=bad),
    )
    raises_unchanged(
        world,
        InvalidQuaternionError,
        ["mass point 'pod.p' quaternion"],
        lambda: world.add_mass_point("pod", "p", position=[0, 0, 0], quaternion=bad),
    )
    raises_unchanged(
        world,
        InvalidQuaternionError,
        ["pose of body 'loose' in 'pod' quaternion"],
        lambda: world.attach_at_initialization("loose", "pod", position=[0, 0, 0], quaternion=bad),
    )


def test_non_orthonormal_and_reflection_matrices(world):
    for m, rule in [(SKEWED, "not orthonormal"), (REFLECTION, "reflection")]:
        raises_unchanged(
            world,
            InvalidMatrixError,
            ["frame 'hub.port' attitude matrix", rule],
            lambda: world.set_attitude("hub", "hub.port", matrix=m),
        )
        raises_unchanged(
            world,
            InvalidMatrixError,
            ["frame 'hub.port' matrix", rule],
            lambda: world.set_state("hub", "hub.port", ["attitude", "rate"], matrix=m, ang_vel=W),
        )
        raises_unchanged(
            world, InvalidMatrixError, ["frame 'A' matrix", rule], lambda: world.set_frame_state("A", matrix=m)
        )
        raises_unchanged(
            world,
            InvalidMatrixError,
            ["mass point 'pod.p' matrix", rule],
            lambda: world.add_mass_point("pod", "p", position=[0, 0, 0], matrix=m),
        )
        raises_unchanged(
            world,
            InvalidMatrixError,
            ["pose of body 'loose' in 'pod' orientation", rule],
            lambda: world.attach_at_initialization("loose", "pod", position=[0, 0, 0], matrix=m),
        )
        raises_unchanged(
            world,
            InvalidMatrixError,
            ["mass body 'new' T_struct_body", rule],
            lambda: world.add_body("new", integration_frame="root", **MASS, t_struct_body=m),
        )
        raises_unchanged(
            world,
            InvalidMatrixError,
            ["mass body 'pod' T_struct_body", rule],
            lambda: world.set_core_properties("pod", **MASS, t_struct_body=m),
        )


def test_wrong_shapes_and_types(world):
    raises_unchanged(
        world,
        InvalidValueError,
        ["frame 'hub.port' position", "got shape (2,)"],
        lambda: world.set_position("hub", "hub.port", [1, 2]),
    )
    raises_unchanged(
        world,
        InvalidValueError,
        ["frame 'hub.port' velocity", "(3, 1)"],
        lambda: world.set_velocity("hub", "hub.port", np.zeros((3, 1))),
    )
    raises_unchanged(
        world,
        InvalidValueError,
        ["frame 'hub.port' ang_vel", "(4,)"],
        lambda: world.set_attitude_rate("hub", "hub.port", [0, 0, 0, 0]),
    )
    raises_unchanged(
        world,
        InvalidValueError,
        ["frame 'hub.port' quaternion", "(3,)"],
        lambda: world.set_attitude("hub", "hub.port", quaternion=[1, 0, 0]),
    )
    raises_unchanged(
        world,
        InvalidValueError,
        ["frame 'hub.port' matrix", "(9,)"],
        lambda: world.set_attitude("hub", "hub.port", matrix=np.eye(3).ravel()),
    )
    raises_unchanged(
        world,
        InvalidValueError,
        ["frame 'hub.port' velocity", "(2,)"],
        lambda: world.set_state("hub", "hub.port", "all", **dict(FULL, velocity=[1, 2])),
    )
    raises_unchanged(
        world, TypeError, "frame 'hub.port' position", lambda: world.set_position("hub", "hub.port", "abc")
    )
    raises_unchanged(
        world,
        TypeError,
        "frame 'hub.port' position",
        lambda: world.set_state("hub", "hub.port", "position", position=[1, "a", 2]),
    )
    raises_unchanged(
        world,
        InvalidValueError,
        ["argument 'integrated'", "'body'"],
        lambda: world.add_body("new", integration_frame="root", integrated="body", **MASS),
    )
    raises_unchanged(
        world,
        InvalidValueError,
        ["inertia of mass body 'new'", "none was given"],
        lambda: world.add_body("new", integration_frame="root", mass=1.0, center_of_mass=[0, 0, 0]),
    )
    with pytest.raises(TypeError):
        world.add_body("new", **MASS)  # the integration frame is required
    assert "new" not in world.bodies()


# --- state items -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "items, error, text",
    [
        ("pos", InvalidValueError, "'pos' is not a state item"),
        (["position", "speed"], InvalidValueError, "'speed' is not a state item"),
        ([], InvalidValueError, "names no state item"),
        ("", InvalidValueError, "'' is not a state item"),
        ([1], TypeError, "not int"),
        (b"position", TypeError, "not bytes"),
        (3, TypeError, "not int"),
        (None, TypeError, "not NoneType"),
    ],
)
def test_bad_item_names(world, items, error, text):
    e = raises_unchanged(
        world, error, ["argument 'items'", text], lambda: world.set_state_source("hub", "hub.port", items)
    )
    if error is InvalidValueError:
        assert "position, velocity, attitude, rate" in str(e)
    raises_unchanged(
        world, error, ["argument 'items'", text], lambda: world.set_state("hub", "hub.port", items, position=[0, 0, 0])
    )


@pytest.mark.parametrize(
    "items, values, texts",
    [
        ("all", dict(FULL, ang_vel=None), ["item 'rate' is named in items but no ang_vel was given"]),
        (
            "position",
            {"position": [1, 2, 3], "velocity": [0, 0, 0]},
            ["velocity was given but item 'velocity' is not named"],
        ),
        (
            "rotational",
            {"ang_vel": W},
            ["item 'attitude' is named in items but no quaternion, matrix or right_quaternion was given"],
        ),
        ("rate", {"ang_vel": W, "matrix": np.eye(3)}, ["matrix was given but item 'attitude' is not named"]),
        (["position", "velocity"], {}, ["item 'position'", "item 'velocity'", "no position", "no velocity"]),
        (
            "translational",
            {"position": [1, 2, 3], "quaternion": Q},
            ["no velocity was given", "quaternion was given but item 'attitude'"],
        ),
    ],
)
def test_set_state_with_a_missing_or_an_extra_value(world, items, values, texts):
    values = {k: v for k, v in values.items() if v is not None}
    raises_unchanged(
        world,
        InvalidValueError,
        ["set_state of frame 'hub.port'", *texts],
        lambda: world.set_state("hub", "hub.port", items, **values),
    )


def test_attitude_forms(world):
    raises_unchanged(
        world,
        InvalidValueError,
        ["attitude of frame 'hub.port'", "exactly one", "none was given"],
        lambda: world.set_attitude("hub", "hub.port"),
    )
    raises_unchanged(
        world,
        InvalidValueError,
        ["attitude of frame 'hub.port'", "got quaternion and matrix"],
        lambda: world.set_attitude("hub", "hub.port", quaternion=Q, matrix=np.eye(3)),
    )
    raises_unchanged(
        world,
        InvalidValueError,
        ["attitude of frame 'hub.port'", "at most one"],
        lambda: world.set_state("hub", "hub.port", "attitude", quaternion=Q, right_quaternion=Q),
    )
    raises_unchanged(
        world,
        InvalidValueError,
        ["attitude of frame 'A'", "at most one"],
        lambda: world.set_frame_state("A", quaternion=Q, matrix=np.eye(3)),
    )


def test_state_source_needs_initialized_items(world):
    raises_unchanged(
        world,
        IncompleteStateError,
        ["'loose'", "set_state_source", "loose.dock", "position", "(initialized: none)"],
        lambda: world.set_state_source("loose", "loose.dock", "position"),
    )
    world.set_velocity("loose", "loose.dock", [1, 0, 0])
    e = raises_unchanged(
        world,
        IncompleteStateError,
        ["'loose'", "loose.dock", "(initialized: velocity)"],
        lambda: world.set_state_source("loose", "loose.dock", "translational"),
    )
    assert "needs position initialized" in str(e)


# --- attachment --------------------------------------------------------------------------------


def test_attach_after_states_exist(world):
    # The parent's tree has a state.
    e = raises_unchanged(
        world,
        InvalidValueError,
        ["'pod'", "'hub'", "already has initialized state"],
        lambda: world.attach_at_initialization("pod", "hub", position=[0, 0, 5]),
    )
    assert "momentum" in str(e)
    # The child's tree has a state.
    raises_unchanged(
        world,
        InvalidValueError,
        ["'hub'", "'pod'", "already has initialized state"],
        lambda: world.attach_at_initialization("hub", "pod", position=[0, 0, 5]),
    )
    # One item set (not even propagated) is enough.
    world.set_attitude_rate("loose", "loose.dock", W)
    raises_unchanged(
        world,
        InvalidValueError,
        ["'loose'", "'pod'", "loose.dock", "rate"],
        lambda: world.attach_at_initialization("loose", "pod", child_point="dock", parent_point="latch"),
    )


def test_attaching_a_body_that_already_has_a_parent(world):
    e = raises_unchanged(
        world,
        TopologyError,
        ["'arm'", "'pod'", "already attached to 'hub'", "detach it first"],
        lambda: world.attach_at_initialization("arm", "pod", position=[0, 0, 0]),
    )
    assert not isinstance(e, ValueError)
    # The attach rules are checked first: a bad geometry does not hide them.
    raises_unchanged(
        world,
        TopologyError,
        "already attached to 'hub'",
        lambda: world.attach_at_initialization("arm", "pod", position=[0, 0, 0], matrix=REFLECTION),
    )
    raises_unchanged(
        world,
        TopologyError,
        "already attached to 'hub'",
        lambda: world.attach_at_initialization("arm", "pod", child_point="nope", parent_point="latch"),
    )
    raises_unchanged(
        world, TopologyError, "already attached to 'hub'", lambda: world.attach_at_initialization("arm", "pod")
    )


def test_cycles_and_self_attachment(world):
    raises_unchanged(
        world,
        TopologyError,
        ["'hub'", "'arm'", "cycle"],
        lambda: world.attach_at_initialization("hub", "arm", position=[0, 0, 0]),
    )
    raises_unchanged(
        world,
        TopologyError,
        ["'pod'", "cycle"],
        lambda: world.attach_at_initialization("pod", "pod", position=[0, 0, 0]),
    )


@pytest.mark.parametrize(
    "kwargs, text",
    [
        ({}, "give either position"),
        ({"child_point": "dock"}, "both child_point and parent_point"),
        ({"parent_point": "latch"}, "both child_point and parent_point"),
        ({"position": [0, 0, 0], "child_point": "dock", "parent_point": "latch"}, "give either position"),
        ({"matrix": np.eye(3), "child_point": "dock", "parent_point": "latch"}, "give either position"),
        ({"quaternion": [1, 0, 0, 0]}, "needs the position"),
    ],
)
def test_attach_geometry_forms(world, kwargs, text):
    raises_unchanged(
        world,
        InvalidValueError,
        ["geometry of the attachment of body 'loose' to 'pod'", text],
        lambda: world.attach_at_initialization("loose", "pod", **kwargs),
    )


def test_two_pose_orientations(world):
    raises_unchanged(
        world,
        InvalidValueError,
        ["pose of body 'loose' in 'pod'", "at most one of matrix, quaternion"],
        lambda: world.attach_at_initialization(
            "loose", "pod", position=[0, 0, 0], matrix=np.eye(3), quaternion=[1, 0, 0, 0]
        ),
    )


# --- all-or-nothing after failures -------------------------------------------------------------


def test_the_world_stays_usable_after_failed_calls(world):
    raises_unchanged(
        world,
        NonFiniteError,
        "'loose.dock'",
        lambda: world.set_state("loose", "loose.dock", "all", **dict(FULL, velocity=[0, math.nan, 0])),
    )
    assert world.initialized_items("loose.dock") == []
    raises_unchanged(
        world,
        InvalidValueError,
        "'new'",
        lambda: world.add_body("new", integration_frame="root", **dict(MASS, mass=-1.0)),
    )
    world.add_body("new", integration_frame="root", **MASS)  # the names are still free
    assert world.body_frames("new") == ["new.structure", "new.core_body", "new.composite_body"]
    world.attach_at_initialization("loose", "pod", child_point="dock", parent_point="latch")
    world.set_state("pod", "loose.dock", "all", **FULL)
    world.propagate_full_state("loose")
    assert all(
        world.initialized_items(f) == ["position", "velocity", "attitude", "rate"] for f in world.body_frames("pod")
    )
