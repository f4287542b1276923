"""MassTree errors: each raises the right DynbodyError subclass with a message naming the
offending body, point or argument, and leaves the tree exactly as it was (a snapshot of
names, links, poses, points and every core and composite property compared with ==)."""

import math

import dynbody
import numpy as np
import pytest
from dynbody import (
    DuplicateNameError,
    DynbodyError,
    InvalidInertiaError,
    InvalidMatrixError,
    InvalidQuaternionError,
    InvalidValueError,
    NonFiniteError,
    TopologyError,
    UnknownNameError,
)

FIELDS = ["mass", "center_of_mass", "t_struct_body", "inertia", "inverse_inertia", "inertia_in_structure_axes"]
PORT = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
GOOD = {"mass": 5.0, "center_of_mass": [0.0, 0.0, 1.0], "inertia": np.diag([1.0, 2.0, 2.5])}


@pytest.fixture
def tree():
    """hub ← arm (mated points) ← tip (explicit pose); loose is a separate root."""
    t = dynbody.MassTree()
    t.add_body(
        "hub",
        mass=100.0,
        center_of_mass=[0, 0, 0],
        principal_moments=[40.0, 50.0, 60.0],
        body_euler=("yaw_pitch_roll", [0.1, 0.2, 0.3]),
    )
    t.add_point("hub", "port", position=[0, 0, 2], matrix=PORT)
    t.add_body("arm", mass=10.0, center_of_mass=[1, 0, 0], inertia=np.diag([1.0, 5.0, 5.0]))
    t.add_point("arm", "base", position=[0, 0, 0])
    t.add_body("tip", mass=1.0, center_of_mass=[0.1, 0, 0], inertia=0.1 * np.eye(3))
    t.add_body("loose", **GOOD)
    t.add_point("loose", "dock", position=[0, 0, -1])
    t.attach_by_points("arm", "base", "hub", "port")
    t.attach("tip", "arm", position=[2, 0, 0], quaternion=dynbody.left_quaternion_from_axis_angle([0, 0, 1], 0.3))
    return t


def props(p):
    return tuple(p.mass if f == "mass" else tuple(np.asarray(getattr(p, f)).ravel().tolist()) for f in FIELDS)


def snapshot(tree):
    """Everything observable, as plain Python values (compared exactly)."""
    out = {"names": tree.names(), "len": len(tree)}
    for n in tree.names():
        pos, mat = tree.structure_pose(n)
        out[n] = (
            tree.parent(n),
            tuple(tree.children(n)),
            tuple(pos.tolist()),
            tuple(mat.ravel().tolist()),
            tuple((p, *(tuple(a.ravel().tolist()) for a in tree.point(n, p))) for p in tree.points(n)),
            props(tree.core(n)),
            props(tree.composite(n)),
        )
    return out


def raises_unchanged(tree, error, match, call):
    """`call()` raises `error` (a DynbodyError unless it is TypeError) whose message contains
    every string in `match`, and the tree is exactly as before."""
    before = snapshot(tree)
    with pytest.raises(error) as info:
        call()
    if error is not TypeError:
        assert isinstance(info.value, DynbodyError)
    for text in [match] if isinstance(match, str) else match:
        assert text in str(info.value), f"{text!r} not in {str(info.value)!r}"
    assert snapshot(tree) == before
    return info.value


def body(**changes):
    """Keyword arguments of a valid body, with `changes` applied (None removes a key)."""
    kw = dict(GOOD, **changes)
    return {k: v for k, v in kw.items() if v is not None}


# --- mass and inertia --------------------------------------------------------------------------


@pytest.mark.parametrize(
    "mass, error",
    [(0.0, InvalidValueError), (-1.0, InvalidValueError), (math.nan, NonFiniteError), (math.inf, NonFiniteError)],
)
def test_non_positive_or_non_finite_mass(tree, mass, error):
    e = raises_unchanged(tree, error, "mass body 'new' mass", lambda: tree.add_body("new", **body(mass=mass)))
    if error is InvalidValueError:
        assert "positive" in str(e)
    raises_unchanged(tree, error, "mass body 'tip' mass", lambda: tree.set_core_properties("tip", **body(mass=mass)))


ASYMMETRIC = np.array([[2.0, 0.1, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]])
INDEFINITE = np.diag([1.0, 1.0, -0.5])
TRIANGLE = np.diag([1.0, 1.0, 3.0])


@pytest.mark.parametrize(
    "kwargs, rule",
    [
        ({"inertia": ASYMMETRIC}, "must be symmetric"),
        ({"inertia": INDEFINITE}, "positive definite"),
        ({"inertia": TRIANGLE}, "triangle inequality"),
        ({"inertia": None, "principal_moments": [1.0, 1.0, 3.0]}, "triangle inequality"),
        ({"inertia": None, "principal_moments": [1.0, 1.0, 0.0]}, "positive definite"),
        # About the structural origin, an inertia smaller than the CoM offset implies
        # (m·|r|² = 5 here) leaves a non-positive inertia about the CoM.
        ({"inertia": None, "inertia_about_structure_origin": np.eye(3)}, "shifted to the center of mass"),
    ],
)
def test_invalid_inertia(tree, kwargs, rule):
    raises_unchanged(
        tree, InvalidInertiaError, ["mass body 'new'", rule], lambda: tree.add_body("new", **body(**kwargs))
    )
    raises_unchanged(
        tree, InvalidInertiaError, ["mass body 'arm'", rule], lambda: tree.set_core_properties("arm", **body(**kwargs))
    )


def test_inertia_forms_are_exclusive(tree):
    cases = [
        ({"principal_moments": [1, 2, 2.5]}, "got inertia and principal_moments"),
        ({"inertia_about_structure_origin": np.eye(3) * 10}, "got inertia and inertia_about_structure_origin"),
        ({"inertia": None}, "none was given"),
    ]
    for kwargs, text in cases:
        raises_unchanged(
            tree,
            InvalidValueError,
            ["mass body 'new'", "exactly one of", text],
            lambda: tree.add_body("new", **body(**kwargs)),
        )
        raises_unchanged(
            tree,
            InvalidValueError,
            ["mass body 'hub'", text],
            lambda: tree.set_core_properties("hub", **body(**kwargs)),
        )
    raises_unchanged(
        tree,
        InvalidValueError,
        ["mass body 'new' principal_axes", "principal_moments"],
        lambda: tree.add_body("new", **body(principal_axes=np.eye(3))),
    )
    raises_unchanged(
        tree,
        InvalidValueError,
        ["mass body 'new'", "t_struct_body, body_euler"],
        lambda: tree.add_body("new", **body(t_struct_body=np.eye(3), body_euler=("yaw_pitch_roll", [0, 0, 0]))),
    )


def test_invalid_axes(tree):
    reflection = np.diag([1.0, 1.0, -1.0])
    skewed = np.eye(3)
    skewed[0, 1] = 1e-6
    raises_unchanged(
        tree,
        InvalidMatrixError,
        ["mass body 'new' T_struct_body", "reflection"],
        lambda: tree.add_body("new", **body(t_struct_body=reflection)),
    )
    raises_unchanged(
        tree,
        InvalidMatrixError,
        ["mass body 'new' T_struct_body", "not orthonormal"],
        lambda: tree.add_body("new", **body(t_struct_body=skewed)),
    )
    raises_unchanged(
        tree,
        InvalidMatrixError,
        "mass body 'new' principal_axes",
        lambda: tree.add_body("new", **body(inertia=None, principal_moments=[1, 2, 2.5], principal_axes=skewed)),
    )
    raises_unchanged(
        tree,
        UnknownNameError,
        "'yaw_yaw_yaw'",
        lambda: tree.add_body("new", **body(body_euler=("yaw_yaw_yaw", [0, 0, 0]))),
    )
    raises_unchanged(
        tree,
        NonFiniteError,
        "mass body 'new' body_euler angles",
        lambda: tree.add_body("new", **body(body_euler=("yaw_pitch_roll", [0, math.nan, 0]))),
    )
    for bad in ["yaw_pitch_roll", ("yaw_pitch_roll",), (1, [0, 0, 0]), 3.0]:
        raises_unchanged(
            tree,
            TypeError,
            ["mass body 'new' body_euler", "sequence_name, angles_rad"],
            lambda: tree.add_body("new", **body(body_euler=bad)),
        )


def test_non_finite_center_of_mass(tree):
    raises_unchanged(
        tree,
        NonFiniteError,
        "mass body 'new' center of mass",
        lambda: tree.add_body("new", **body(center_of_mass=[0, math.nan, 0])),
    )
    raises_unchanged(
        tree,
        NonFiniteError,
        "mass body 'new' principal_moments",
        lambda: tree.add_body("new", **body(inertia=None, principal_moments=[1, math.inf, 1])),
    )


# --- array shapes and types --------------------------------------------------------------------


@pytest.mark.parametrize(
    "kwargs, argument, shape",
    [
        ({"center_of_mass": [0, 0]}, "mass body 'new' center_of_mass", "got shape (2,)"),
        ({"inertia": [1, 2, 3]}, "mass body 'new' inertia", "must have shape (3, 3)"),
        ({"inertia": None, "principal_moments": np.eye(3)}, "mass body 'new' principal_moments", "got shape (3, 3)"),
        (
            {"inertia": None, "principal_moments": [1, 2, 2.5], "principal_axes": np.eye(2)},
            "mass body 'new' principal_axes",
            "(2, 2)",
        ),
        (
            {"inertia": None, "inertia_about_structure_origin": np.ones(9)},
            "mass body 'new' inertia_about_structure_origin",
            "(9,)",
        ),
        ({"t_struct_body": np.eye(4)}, "mass body 'new' t_struct_body", "(4, 4)"),
        ({"body_euler": ("yaw_pitch_roll", [0, 0])}, "mass body 'new' body_euler angles", "(2,)"),
    ],
)
def test_wrong_array_shapes_in_add_body(tree, kwargs, argument, shape):
    raises_unchanged(tree, InvalidValueError, [argument, shape], lambda: tree.add_body("new", **body(**kwargs)))


def test_wrong_shapes_and_types_elsewhere(tree):
    raises_unchanged(
        tree,
        InvalidValueError,
        ["mass point 'hub.p' position", "(4,)"],
        lambda: tree.add_point("hub", "p", position=[0, 0, 0, 0]),
    )
    raises_unchanged(
        tree,
        InvalidValueError,
        ["mass point 'hub.p' matrix", "(3,)"],
        lambda: tree.add_point("hub", "p", position=[0, 0, 0], matrix=[1, 0, 0]),
    )
    raises_unchanged(
        tree,
        InvalidValueError,
        ["mass point 'hub.p' quaternion", "(3,)"],
        lambda: tree.add_point("hub", "p", position=[0, 0, 0], quaternion=[1, 0, 0]),
    )
    raises_unchanged(
        tree,
        InvalidValueError,
        ["pose of mass body 'loose' in 'hub' quaternion", "(3,)"],
        lambda: tree.attach("loose", "hub", position=[0, 0, 0], quaternion=[1, 0, 0]),
    )
    raises_unchanged(
        tree,
        InvalidValueError,
        ["pose of mass body 'loose' in 'hub' position", "(1, 3)"],
        lambda: tree.attach("loose", "hub", position=[[0, 0, 0]]),
    )
    raises_unchanged(
        tree, TypeError, "mass body 'new' center_of_mass", lambda: tree.add_body("new", **body(center_of_mass="abc"))
    )
    raises_unchanged(
        tree, TypeError, "mass body 'new' inertia", lambda: tree.add_body("new", **body(inertia=[["a"] * 3] * 3))
    )
    # A scalar argument of the wrong type: PyO3 names it in a note on the TypeError.
    e = raises_unchanged(tree, TypeError, "real number", lambda: tree.add_body("new", **body(mass="heavy")))
    assert any("'mass'" in note for note in getattr(e, "__notes__", []))


# --- names -------------------------------------------------------------------------------------


METHODS_TAKING_A_BODY = [
    lambda t: t.core("nope"),
    lambda t: t.composite("nope"),
    lambda t: t.structure_pose("nope"),
    lambda t: t.points("nope"),
    lambda t: t.point("nope", "port"),
    lambda t: t.parent("nope"),
    lambda t: t.children("nope"),
    lambda t: t.root("nope"),
    lambda t: t.remove_body("nope"),
    lambda t: t.detach("nope"),
    lambda t: t.add_point("nope", "p", position=[0, 0, 0]),
    lambda t: t.set_core_properties("nope", **GOOD),
    lambda t: t.attach("nope", "hub", position=[0, 0, 0]),
    lambda t: t.attach("loose", "nope", position=[0, 0, 0]),
    lambda t: t.attach_by_points("nope", "dock", "hub", "port"),
    lambda t: t.attach_by_points("loose", "dock", "nope", "port"),
]


@pytest.mark.parametrize("call", METHODS_TAKING_A_BODY)
def test_unknown_body(tree, call):
    e = raises_unchanged(tree, UnknownNameError, "unknown mass body 'nope'", lambda: call(tree))
    assert isinstance(e, LookupError)


def test_unknown_point(tree):
    e = raises_unchanged(
        tree,
        UnknownNameError,
        ["'loose'", "no mass point 'nope'"],
        lambda: tree.attach_by_points("loose", "nope", "hub", "port"),
    )
    assert isinstance(e, LookupError)
    raises_unchanged(
        tree,
        UnknownNameError,
        ["'hub'", "no mass point 'nope'"],
        lambda: tree.attach_by_points("loose", "dock", "hub", "nope"),
    )
    raises_unchanged(tree, UnknownNameError, ["'arm'", "no mass point 'port'"], lambda: tree.point("arm", "port"))


def test_duplicate_names(tree):
    raises_unchanged(tree, DuplicateNameError, ["mass body", "'arm'"], lambda: tree.add_body("arm", **GOOD))
    raises_unchanged(
        tree,
        DuplicateNameError,
        ["mass point", "'hub.port'"],
        lambda: tree.add_point("hub", "port", position=[1, 1, 1]),
    )


@pytest.mark.parametrize("name", ["", " x", "x ", "\tx"])
def test_invalid_names(tree, name):
    # Control characters (the tab) are shown escaped.
    shown = "'" + name.replace("\t", "\\t") + "'"
    raises_unchanged(tree, InvalidValueError, ["mass body", shown], lambda: tree.add_body(name, **GOOD))
    raises_unchanged(
        tree, InvalidValueError, ["mass point", shown], lambda: tree.add_point("hub", name, position=[0, 0, 0])
    )


# --- mass points -------------------------------------------------------------------------------


def test_invalid_point_orientation(tree):
    raises_unchanged(
        tree,
        InvalidValueError,
        ["mass point 'hub.p'", "at most one of matrix, quaternion, euler"],
        lambda: tree.add_point("hub", "p", position=[0, 0, 0], matrix=np.eye(3), euler=("yaw_pitch_roll", [0, 0, 0])),
    )
    raises_unchanged(
        tree,
        InvalidMatrixError,
        ["mass point 'hub.p' matrix", "reflection"],
        lambda: tree.add_point("hub", "p", position=[0, 0, 0], matrix=-np.eye(3)),
    )
    raises_unchanged(
        tree,
        InvalidQuaternionError,
        ["mass point 'hub.p' quaternion", "not a unit quaternion"],
        lambda: tree.add_point("hub", "p", position=[0, 0, 0], quaternion=[1, 0.1, 0, 0]),
    )
    raises_unchanged(
        tree,
        UnknownNameError,
        "'roll_roll_roll'",
        lambda: tree.add_point("hub", "p", position=[0, 0, 0], euler=("roll_roll_roll", [0, 0, 0])),
    )
    raises_unchanged(
        tree,
        NonFiniteError,
        "mass point 'hub.p' position",
        lambda: tree.add_point("hub", "p", position=[math.inf, 0, 0]),
    )


# --- topology ----------------------------------------------------------------------------------


def test_attaching_a_body_that_already_has_a_parent(tree):
    e = raises_unchanged(
        tree,
        TopologyError,
        ["'arm'", "'loose'", "already attached to 'hub'", "detach it first"],
        lambda: tree.attach("arm", "loose", position=[0, 0, 0]),
    )
    assert not isinstance(e, ValueError)
    # The attach rules are checked before the pose: the topology error wins over a bad matrix.
    raises_unchanged(
        tree,
        TopologyError,
        "already attached",
        lambda: tree.attach("arm", "loose", position=[0, 0, 0], matrix=-np.eye(3)),
    )
    raises_unchanged(
        tree,
        TopologyError,
        ["'tip'", "already attached to 'arm'"],
        lambda: tree.attach("tip", "hub", position=[0, 0, 0]),
    )
    tree.add_point("tip", "end", position=[0, 0, 0])
    raises_unchanged(
        tree,
        TopologyError,
        ["'tip'", "already attached to 'arm'"],
        lambda: tree.attach_by_points("tip", "end", "loose", "dock"),
    )


def test_cycles_and_self_attachment(tree):
    raises_unchanged(
        tree, TopologyError, ["'hub'", "'tip'", "cycle"], lambda: tree.attach("hub", "tip", position=[0, 0, 0])
    )
    raises_unchanged(
        tree, TopologyError, ["'hub'", "'arm'", "cycle"], lambda: tree.attach_by_points("hub", "port", "arm", "base")
    )
    raises_unchanged(
        tree, TopologyError, ["'loose'", "cycle"], lambda: tree.attach("loose", "loose", position=[0, 0, 0])
    )
    raises_unchanged(
        tree, TopologyError, ["'loose'", "cycle"], lambda: tree.attach_by_points("loose", "dock", "loose", "dock")
    )


def test_detaching_a_root_and_removing_attached_bodies(tree):
    raises_unchanged(tree, TopologyError, ["'loose'", "not attached"], lambda: tree.detach("loose"))
    raises_unchanged(tree, TopologyError, ["'hub'", "child", "'arm'"], lambda: tree.remove_body("hub"))
    raises_unchanged(tree, TopologyError, ["'arm'", "child", "'tip'"], lambda: tree.remove_body("arm"))
    raises_unchanged(tree, TopologyError, ["'tip'", "attached to 'arm'"], lambda: tree.remove_body("tip"))


def test_invalid_attach_pose(tree):
    raises_unchanged(
        tree,
        InvalidValueError,
        ["pose of mass body 'loose' in 'hub'", "at most one of matrix, quaternion"],
        lambda: tree.attach("loose", "hub", position=[0, 0, 0], matrix=np.eye(3), quaternion=[1, 0, 0, 0]),
    )
    raises_unchanged(
        tree,
        InvalidMatrixError,
        ["pose of mass body 'loose' in 'hub' orientation", "reflection"],
        lambda: tree.attach("loose", "hub", position=[0, 0, 0], matrix=-np.eye(3)),
    )
    raises_unchanged(
        tree,
        InvalidQuaternionError,
        "pose of mass body 'loose' in 'hub' quaternion",
        lambda: tree.attach("loose", "hub", position=[0, 0, 0], quaternion=[2, 0, 0, 0]),
    )
    raises_unchanged(
        tree,
        NonFiniteError,
        "pose of mass body 'loose' in 'hub' position",
        lambda: tree.attach("loose", "hub", position=[0, math.nan, 0]),
    )
    with pytest.raises(TypeError):
        tree.attach("loose", "hub")  # the position is required


def test_a_failed_call_after_successful_ones_changes_nothing(tree):
    """All-or-nothing: a body whose last argument is invalid is not added, a core property
    set whose inertia is invalid keeps the old one, and the tree stays usable."""
    raises_unchanged(tree, InvalidInertiaError, "'new'", lambda: tree.add_body("new", **body(inertia=INDEFINITE)))
    assert "new" not in tree
    tree.add_body("new", **GOOD)  # the name is still free
    raises_unchanged(
        tree, InvalidMatrixError, "'tip'", lambda: tree.set_core_properties("tip", **body(t_struct_body=2 * np.eye(3)))
    )
    tree.attach("new", "tip", position=[0, 0, 1])
    assert tree.composite("hub").mass == pytest.approx(100.0 + 10.0 + 1.0 + 5.0, rel=1e-15)
