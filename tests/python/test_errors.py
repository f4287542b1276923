"""Every error: the right DynbodyError subclass, a message naming the offender, and an
unchanged tree afterwards (compared exactly: nothing may have been touched)."""

import math
import pickle

import dynbody
import numpy as np
import pytest
from dynbody import (
    ActionError,
    DataFileError,
    DuplicateNameError,
    DynbodyError,
    EphemerisError,
    InvalidInertiaError,
    InvalidMatrixError,
    InvalidQuaternionError,
    InvalidValueError,
    NonFiniteError,
    TimeError,
    TopologyError,
    UnknownNameError,
)

ALL_ERRORS = [
    NonFiniteError,
    InvalidQuaternionError,
    InvalidMatrixError,
    InvalidInertiaError,
    InvalidValueError,
    UnknownNameError,
    DuplicateNameError,
    TopologyError,
    TimeError,
    DataFileError,
    EphemerisError,
    ActionError,
]


@pytest.fixture
def tree():
    t = dynbody.FrameTree()
    t.add_frame("root", inertial=True)
    t.add_frame("inertial.child", "root", inertial=True)
    t.add_frame("body", "root")
    t.set_state(
        "body",
        position=[1.0, 2.0, 3.0],
        velocity=[0.1, 0.2, 0.3],
        quaternion=dynbody.left_quaternion_from_axis_angle([0, 0, 1], 0.5),
        ang_vel=[0.01, 0.02, 0.03],
    )
    t.add_frame("body.part", "body")
    t.set_state("body.part", position=[0.5, 0.0, 0.0])
    return t


def snapshot(tree):
    """Names, links and every local state, as plain Python values (compared exactly)."""
    out = {"names": tree.names()}
    for n in tree.names():
        s = tree.state(n)
        out[n] = (
            tree.parent(n),
            tuple(tree.children(n)),
            tree.is_inertial(n),
            *(tuple(a.ravel().tolist()) for a in (s.position, s.velocity, s.quaternion, s.ang_vel)),
        )
    return out


def raises_unchanged(tree, error, match, call):
    """`call()` raises `error` (a DynbodyError) whose message contains every string in
    `match`, and the tree is exactly as before."""
    before = snapshot(tree)
    with pytest.raises(error) as info:
        call()
    assert isinstance(info.value, DynbodyError)
    for text in [match] if isinstance(match, str) else match:
        assert text in str(info.value), f"{text!r} not in {str(info.value)!r}"
    assert snapshot(tree) == before
    return info.value


def test_hierarchy():
    for cls in ALL_ERRORS:
        assert issubclass(cls, DynbodyError) and cls is not DynbodyError
        assert cls.__module__ == "dynbody" and cls.__doc__
        assert getattr(dynbody.errors, cls.__name__) is cls
    assert issubclass(DynbodyError, Exception)
    for cls in [NonFiniteError, InvalidQuaternionError, InvalidMatrixError, InvalidValueError, InvalidInertiaError]:
        assert issubclass(cls, ValueError)
    assert issubclass(UnknownNameError, LookupError)
    assert issubclass(EphemerisError, ValueError)
    assert issubclass(DataFileError, OSError) and not issubclass(DataFileError, ValueError)
    err = pickle.loads(pickle.dumps(DataFileError("data file 'x.bsp': not found")))
    assert type(err) is DataFileError and str(err) == "data file 'x.bsp': not found"
    assert not issubclass(TopologyError, ValueError)
    assert not issubclass(ActionError, ValueError)
    err = pickle.loads(pickle.dumps(UnknownNameError("unknown frame 'x'")))
    assert type(err) is UnknownNameError and str(err) == "unknown frame 'x'"


def test_non_unit_quaternion(tree):
    e = raises_unchanged(
        tree,
        InvalidQuaternionError,
        ["frame 'body' quaternion", "not a unit quaternion"],
        # also sets a valid position: the whole call must be rejected
        lambda: tree.set_state("body", position=[9, 9, 9], quaternion=[1.0, 0.1, 0.0, 0.0]),
    )
    assert "1.00498" in str(e)  # the norm sqrt(1.01) is reported
    raises_unchanged(
        tree, InvalidQuaternionError, "right_quaternion", lambda: tree.set_state("body", right_quaternion=[2, 0, 0, 0])
    )
    raises_unchanged(
        tree, InvalidQuaternionError, "argument 'q'", lambda: dynbody.matrix_from_left_quaternion([0.5, 0, 0, 0])
    )


def test_non_orthonormal_and_reflection_matrices(tree):
    skewed = np.eye(3)
    skewed[0, 1] = 1e-6
    raises_unchanged(
        tree,
        InvalidMatrixError,
        ["frame 'body' matrix", "not orthonormal"],
        lambda: tree.set_state("body", velocity=[5, 5, 5], matrix=skewed),
    )
    raises_unchanged(
        tree,
        InvalidMatrixError,
        ["frame 'body' matrix", "reflection"],
        lambda: tree.set_state("body", matrix=np.diag([1.0, 1.0, -1.0])),
    )
    raises_unchanged(
        tree, InvalidMatrixError, "argument 'm'", lambda: dynbody.left_quaternion_from_matrix(2 * np.eye(3))
    )
    raises_unchanged(
        tree, InvalidMatrixError, "argument 'm'", lambda: dynbody.euler_from_matrix("yaw_pitch_roll", skewed)
    )


@pytest.mark.parametrize(
    "field, value",
    [
        ("position", [math.nan, 0, 0]),
        ("velocity", [0, math.inf, 0]),
        ("ang_vel", [0, 0, -math.inf]),
        ("quaternion", [math.nan, 0, 0, 0]),
        ("matrix", np.full((3, 3), math.nan)),
    ],
)
def test_nan_and_inf_inputs(tree, field, value):
    e = raises_unchanged(tree, NonFiniteError, "frame 'body'", lambda: tree.set_state("body", **{field: value}))
    # the engine's words for the field ("ang_vel" is the "angular velocity")
    assert {"ang_vel": "angular velocity"}.get(field, field) in str(e)
    assert "NaN or infinity" in str(e)
    assert isinstance(e, ValueError)


def test_nan_in_functions_and_clock(tree):
    raises_unchanged(
        tree, NonFiniteError, "argument 'angles'", lambda: dynbody.matrix_from_euler("yaw_pitch_roll", [0, math.nan, 0])
    )
    raises_unchanged(
        tree, NonFiniteError, "axis-angle", lambda: dynbody.left_quaternion_from_axis_angle([0, 0, 1], math.inf)
    )
    raises_unchanged(
        tree,
        NonFiniteError,
        "argument 'ang_vel'",
        lambda: dynbody.left_quaternion_derivative([1, 0, 0, 0], [math.nan, 0, 0]),
    )
    raises_unchanged(
        tree,
        NonFiniteError,
        "argument mass",
        lambda: dynbody.inertia_shifted_from_center_of_mass(np.eye(3), math.nan, [0, 0, 1]),
    )


@pytest.mark.parametrize(
    "call",
    [
        lambda t: t.state("nope"),
        lambda t: t.set_state("nope", position=[0, 0, 0]),
        lambda t: t.add_frame("new", "nope"),
        lambda t: t.remove_frame("nope"),
        lambda t: t.reparent("body", "nope"),
        lambda t: t.reparent("nope", "root"),
        lambda t: t.relative_state("nope", "root"),
        lambda t: t.relative_state("root", "nope"),
        lambda t: t.parent("nope"),
        lambda t: t.children("nope"),
        lambda t: t.is_inertial("nope"),
    ],
)
def test_unknown_frame_name(tree, call):
    raises_unchanged(tree, UnknownNameError, "unknown frame 'nope'", lambda: call(tree))


def test_unknown_sequence_and_time_scale(tree):
    raises_unchanged(
        tree, UnknownNameError, "'yaw_yaw_yaw'", lambda: dynbody.matrix_from_euler("yaw_yaw_yaw", [0, 0, 0])
    )
    raises_unchanged(tree, UnknownNameError, "'XYZ'", lambda: dynbody.Epoch("2026-01-01T00:00:00 UTC").iso("XYZ"))


def test_duplicate_name(tree):
    raises_unchanged(tree, DuplicateNameError, "'body'", lambda: tree.add_frame("body", "root"))
    raises_unchanged(tree, DuplicateNameError, "'root'", lambda: tree.add_frame("root"))


@pytest.mark.parametrize("name", ["", " body2", "body2 ", "\tx"])
def test_invalid_name(tree, name):
    # Control characters (the tab) are shown escaped.
    shown = "'" + name.replace("\t", "\\t") + "'"
    raises_unchanged(tree, InvalidValueError, shown, lambda: tree.add_frame(name, "root"))


def test_reparent_making_a_cycle(tree):
    raises_unchanged(
        tree, TopologyError, ["'body.part'", "'body'", "cycle"], lambda: tree.reparent("body", "body.part")
    )
    raises_unchanged(tree, TopologyError, ["'body'", "cycle"], lambda: tree.reparent("body", "body"))
    raises_unchanged(
        tree, TopologyError, "cycle", lambda: tree.reparent("root", "body.part", preserve_world_state=False)
    )


def test_removing_a_frame_with_children(tree):
    raises_unchanged(tree, TopologyError, ["'body'", "'body.part'"], lambda: tree.remove_frame("body"))


def test_other_topology_rules(tree):
    tree.add_frame("island")
    raises_unchanged(
        tree, TopologyError, ["'island'", "'body'", "not connected"], lambda: tree.relative_state("island", "body")
    )
    raises_unchanged(tree, TopologyError, "'island'", lambda: tree.reparent("island", "body"))  # other tree
    raises_unchanged(
        tree, TopologyError, ["'inertial.child'", "'body'"], lambda: tree.reparent("inertial.child", "body")
    )
    raises_unchanged(
        tree, TopologyError, "'new.inertial'", lambda: tree.add_frame("new.inertial", "body", inertial=True)
    )
    raises_unchanged(
        tree, TopologyError, "'inertial.child'", lambda: tree.set_state("inertial.child", ang_vel=[0, 0, 1e-9])
    )


def test_root_state_and_root_reparent_rules(tree):
    raises_unchanged(tree, InvalidValueError, "root frame 'root'", lambda: tree.set_state("root", position=[1, 0, 0]))
    raises_unchanged(tree, InvalidValueError, "'body'", lambda: tree.reparent("body", None))


@pytest.mark.parametrize(
    "field, value, shape",
    [
        ("position", [1.0, 2.0], "(3,)"),
        ("velocity", np.zeros((3, 1)), "(3,)"),
        ("ang_vel", 1.0, "(3,)"),
        ("quaternion", [1.0, 0.0, 0.0], "(4,)"),
        ("right_quaternion", np.zeros((2, 2)), "(4,)"),
        ("matrix", np.eye(2), "(3, 3)"),
        ("matrix", np.eye(3).ravel(), "(3, 3)"),
    ],
)
def test_wrong_array_shape(tree, field, value, shape):
    e = raises_unchanged(
        tree, InvalidValueError, [f"frame 'body' {field}", shape], lambda: tree.set_state("body", **{field: value})
    )
    assert "got shape" in str(e)


def test_wrong_types(tree):
    before = snapshot(tree)
    # (None is not among them: it means "keep the current value")
    for value in ["abc", b"abc", {"x": 1}, [1, "a", 2], [[1, 2], [3]], object()]:
        with pytest.raises((TypeError, InvalidValueError)) as info:
            tree.set_state("body", position=value)
        assert "frame 'body' position" in str(info.value)
    with pytest.raises(TypeError, match="'m'"):
        dynbody.inertia_principal_moments("eye")
    with pytest.raises(TypeError):
        tree.set_state("body", [1, 2, 3])  # keyword-only
    with pytest.raises(TypeError):
        tree.add_frame(42)
    assert snapshot(tree) == before


def test_more_than_one_attitude_form(tree):
    raises_unchanged(
        tree,
        InvalidValueError,
        ["attitude of frame 'body'", "at most one"],
        lambda: tree.set_state("body", quaternion=[1, 0, 0, 0], matrix=np.eye(3)),
    )


def test_invalid_inertia_and_mass():
    with pytest.raises(InvalidInertiaError, match="argument 'm'.*symmetric"):
        dynbody.inertia_principal_moments([[2, 0.1, 0], [0, 2, 0], [0, 0, 2]])
    with pytest.raises(InvalidInertiaError, match="positive definite"):
        dynbody.inertia_principal_moments(np.diag([1.0, 1.0, -0.5]))
    with pytest.raises(InvalidInertiaError, match="triangle"):
        dynbody.inertia_principal_moments(np.diag([1.0, 1.0, 3.0]))
    with pytest.raises(InvalidValueError, match="argument mass"):
        dynbody.inertia_shifted_from_center_of_mass(np.eye(3), -1.0, [0, 0, 1])
    with pytest.raises(InvalidMatrixError, match="argument 't_old_new'"):
        dynbody.inertia_in_axes(np.eye(3), np.diag([1.0, -1.0, 1.0]))
    with pytest.raises(InvalidValueError, match="non-zero"):
        dynbody.left_quaternion_from_axis_angle([0, 0, 0], 1.0)


def test_time_errors():
    with pytest.raises(TimeError, match="'not a date'"):
        dynbody.Epoch("not a date")
    clock = dynbody.SimClock(dynbody.Epoch("2026-01-01T00:00:00 UTC"))
    clock.advance(1.0)
    for bad, error in [
        (0.0, TimeError),
        (-1.0, TimeError),
        (1e-10, TimeError),
        (1e11, TimeError),
        (math.nan, NonFiniteError),
    ]:
        with pytest.raises(error, match="step_seconds"):
            clock.advance(bad)
    assert clock.elapsed_nanoseconds == 1_000_000_000  # rejected steps changed nothing


def test_wrong_scalar_and_object_types_name_the_argument():
    # PyO3 reports the argument of a failed scalar/object conversion in a note
    # ("while processing 'angle'"), which tracebacks print after the message.
    for call, argument in [
        (lambda: dynbody.left_quaternion_from_axis_angle([0, 0, 1], "x"), "angle"),
        (lambda: dynbody.SimClock("2026-01-01T00:00:00 UTC"), "start"),
        (lambda: dynbody.FrameTree().add_frame(42), "name"),
    ]:
        with pytest.raises(TypeError) as info:
            call()
        assert any(f"'{argument}'" in note for note in getattr(info.value, "__notes__", [])), argument
