"""Helpers of test_stateful.py: bit-exact snapshots of FrameTree, MassTree and World, their
diff, the call checker every rule goes through, and the value strategies (good, bad and
wrongly typed arguments, each tagged with what the call must do with it).

Snapshots are flat dicts ``key -> frozen value``; a float is frozen as its 64-bit pattern and
an array as (dtype, shape, bytes), so -0.0 differs from 0.0 and one NaN payload from another.
"""

from __future__ import annotations

import math
import os
import struct

import dynbody
import numpy as np
from hypothesis import strategies as st
from reference_impl import hamilton_matrix

# Known engine bugs whose inputs the machines can leave out, to look for further bugs while
# they are open: DYNBODY_STATEFUL_AVOID=surrogate,overflow,overflow_sums,inertia_inverse,clock_span
# (comma-separated ids, each naming the test_regression_* tests of test_stateful.py it
# stands for: surrogate_names, overflow_error, the *_overflow ones (composite, mated pose,
# reparent, integration-frame switch, vehicle point, attach in flight), inertia_inverse,
# step_past_the_clock_span). The default, empty, leaves every
# input in.
AVOID = {a.strip() for a in os.environ.get("DYNBODY_STATEFUL_AVOID", "").split(",") if a.strip()}


def unless(bug, values):
    """`values`, or [] while the known bug `bug` is avoided."""
    return [] if bug in AVOID else list(values)


# --- freezing values bit for bit -----------------------------------------------------------


def fbits(x: float) -> int:
    return struct.unpack("<Q", struct.pack("<d", x))[0]


# The frozen result classes and their fields.
RESULT_CLASSES_FIELDS = {
    dynbody.ActionReport: ("applied", "passes"),
    dynbody.Load: ("name", "category", "kind", "active", "force", "torque", "point"),
    dynbody.GravityControl: ("source", "active", "spherical", "degree", "order", "gradient"),
    dynbody.FrameDerivatives: ("acceleration", "non_gravitational_acceleration", "angular_acceleration"),
    dynbody.ForceAndTorque: ("force", "torque"),
    dynbody.CollectedLoads: ("effector", "environmental", "non_transmitted", "total_force", "total_torque"),
    dynbody.BodyOptions: ("integrated", "translational_dynamics", "rotational_dynamics", "compute_point_derivatives"),
}
RESULT_CLASSES = tuple(RESULT_CLASSES_FIELDS)


def freeze(obj):
    """A hashable, bit-exact image of a query result."""
    if obj is None or isinstance(obj, (bool, str)):
        return obj
    if isinstance(obj, float):  # np.float64 too
        return ("f", fbits(obj))
    if isinstance(obj, int):
        return ("i", obj)
    if isinstance(obj, np.ndarray):
        return ("a", obj.dtype.str, obj.shape, obj.tobytes())
    if isinstance(obj, dict):
        return ("d", tuple(sorted((k, freeze(v)) for k, v in obj.items())))
    if isinstance(obj, (list, tuple)):
        return ("l", tuple(freeze(v) for v in obj))
    if isinstance(obj, dynbody.FrameState):
        return ("S", b"".join(getattr(obj, f).tobytes() for f in STATE_FIELDS))
    if isinstance(obj, dynbody.MassProperties):
        return ("M", fbits(obj.mass), b"".join(getattr(obj, f).tobytes() for f in PROPERTY_FIELDS[1:]))
    if isinstance(obj, RESULT_CLASSES):
        fields = RESULT_CLASSES_FIELDS[type(obj)]
        return (type(obj).__name__, tuple(freeze(getattr(obj, f)) for f in fields))
    if isinstance(obj, dynbody.Epoch):
        return ("E", obj.iso("TAI"), *(freeze(f()) for f in (obj.tai_seconds, obj.tdb_seconds, obj.tt_seconds)))
    raise TypeError(f"cannot freeze {type(obj).__name__}")


def thaw(frozen):
    """Readable form of a frozen value (for failure messages)."""
    if isinstance(frozen, tuple) and frozen:
        tag = frozen[0]
        if tag == "f":
            return struct.unpack("<d", struct.pack("<Q", frozen[1]))[0]
        if tag == "a":
            return np.frombuffer(frozen[3], dtype=np.dtype(frozen[1])).reshape(frozen[2]).tolist()
        if tag in ("S", "M"):
            return [thaw(("f", frozen[1])) if tag == "M" else None] + np.frombuffer(frozen[-1]).tolist()
        if tag in ("l", "E"):
            return [thaw(v) for v in (frozen[1] if tag == "l" else frozen[1:])]
        if tag == "d":
            return {k: thaw(v) for k, v in frozen[1]}
        if tag == "i":
            return frozen[1]
    return frozen


STATE_FIELDS = ("position", "velocity", "quaternion", "right_quaternion", "matrix", "ang_vel")
PROPERTY_FIELDS = (
    "mass",
    "center_of_mass",
    "t_struct_body",
    "inertia",
    "inverse_inertia",
    "inertia_in_structure_axes",
    "principal_moments",
)


def guarded(call):
    """The frozen result of a query, or the exception it raised (type and message)."""
    try:
        return freeze(call())
    except Exception as e:  # noqa: BLE001 - recorded, compared like a value
        return ("raised", type(e).__name__, str(e))


# --- snapshots -------------------------------------------------------------------------------


def frame_tree_snapshot(t: dynbody.FrameTree) -> dict:
    names = t.names()
    out = {("names",): freeze(names), ("len",): len(t), ("repr",): repr(t)}
    for n in names:
        out[("frame", n)] = (
            t.parent(n),
            tuple(t.children(n)),
            t.is_inertial(n),
            n in t,
            freeze(t.state(n)),
        )
    return out


def mass_tree_snapshot(m: dynbody.MassTree) -> dict:
    names = m.names()
    out = {("names",): freeze(names), ("len",): len(m), ("repr",): repr(m)}
    for n in names:
        out[("body", n)] = (
            m.parent(n),
            tuple(m.children(n)),
            m.root(n),
            n in m,
            freeze(m.structure_pose(n)),
            freeze(m.core(n)),
            freeze(m.composite(n)),
            tuple((p, freeze(m.point(n, p))) for p in m.points(n)),
        )
    return out


def world_snapshot(w: dynbody.World) -> dict:
    frames = w.frame_names()
    bodies = w.bodies()
    out = {
        ("frames",): freeze(frames),
        ("bodies",): freeze(bodies),
        ("repr",): repr(w),
        ("time",): (freeze(w.time), w.time_nanoseconds),
        ("epoch",): (freeze(w.epoch), freeze(w.now())),
        ("integrator",): w.integrator,
        ("planets",): freeze(w.planet_names()),
        ("orientation_update_interval",): freeze(w.orientation_update_interval),
    }
    body_frames = set()
    for b in bodies:
        bf = w.body_frames(b)
        body_frames.update(bf)
        out[("body", b)] = (
            tuple(bf),
            w.parent_body(b),
            tuple(w.child_bodies(b)),
            w.root_body(b),
            w.integration_frame(b),
            w.integrated_frame(b),
            freeze(w.body_options(b)),
            freeze(w.core(b)),
            freeze(w.composite(b)),
        )
        out[("loads", b)] = freeze(w.loads(b))
        out[("collected_loads", b)] = guarded(lambda: w.collected_loads(b))
        out[("gravity", b)] = (
            freeze(w.gravity_controls(b)),
            w.gravity_gradient_torque(b),
            guarded(lambda: w.gravity_at_center_of_mass(b)),
        )
        out[("user_states", b)] = freeze(w.user_states(b))
    for f in frames:
        out[("frame", f)] = (
            w.frame_parent(f),
            freeze(w.state(f)),
            guarded(lambda: w.frame_derivatives(f)),
            tuple(w.initialized_items(f)) if f in body_frames else None,
        )
    for p in w.planet_names():
        out[("planet", p)] = (guarded(lambda: w.planet_mu(p)), guarded(lambda: w.planet_frames(p)))
    return out


def snapshot_diff(before: dict, after: dict, limit: int = 6) -> str:
    """The first differences between two snapshots, readable."""
    lines = []
    for k in sorted(set(before) | set(after), key=repr):
        if k not in before:
            lines.append(f"  new {k}: {thaw(after[k])!r}")
        elif k not in after:
            lines.append(f"  gone {k}: {thaw(before[k])!r}")
        elif before[k] != after[k]:
            lines.append(f"  {k}:\n    before {thaw(before[k])!r}\n    after  {thaw(after[k])!r}")
        if len(lines) >= limit:
            lines.append("  ...")
            break
    return "\n".join(lines)


# --- the call checker ------------------------------------------------------------------------

GOOD, EDGE, LOOSE, BAD, TYPE = "good", "edge", "loose", "bad", "type"
_RANK = {GOOD: 0, EDGE: 1, LOOSE: 2, BAD: 3, TYPE: 4}


def worst(*tags: str) -> str:
    """The tag of a call from those of its arguments: TYPE (a wrongly typed argument: it must
    raise, TypeError allowed), BAD (an invalid value: it must raise a DynbodyError), LOOSE (a
    value of a neighbouring type, such as True for a float: it may raise, TypeError allowed),
    EDGE or GOOD (it may raise a DynbodyError, e.g. a topology rule, never anything else)."""
    if LOOSE in tags and BAD in tags:
        return TYPE  # it must raise, and may raise TypeError
    return max(tags, key=_RANK.__getitem__, default=GOOD)


class CallFailure(AssertionError):
    pass


def check_call(label, call, tag, before_snapshot, take_snapshot, allowed=()):
    """Runs `call()`; returns (ok, result_or_exception, after_snapshot).

    A raised exception must be a DynbodyError (or TypeError when an argument was wrongly
    typed, or one of `allowed`), and the snapshot after it must be bit-identical to
    `before_snapshot`. A call with a BAD or TYPE argument must raise."""
    try:
        result = call()
    except Exception as e:
        after = take_snapshot()
        if not (
            isinstance(e, dynbody.DynbodyError)
            or (tag in (TYPE, LOOSE) and type(e) is TypeError)
            or isinstance(e, tuple(allowed))
            # A str with a lone surrogate cannot be encoded as UTF-8: Python's own
            # UnicodeEncodeError (a ValueError) with a note naming the argument, raised by the
            # argument conversion before the engine runs (documented in dynbody.errors).
            or (isinstance(e, UnicodeEncodeError) and e.reason == "surrogates not allowed")
        ):
            raise CallFailure(
                f"{label} raised {type(e).__module__}.{type(e).__qualname__} (mro "
                f"{[c.__name__ for c in type(e).__mro__]}), not a DynbodyError"
                f"{' or TypeError' if tag in (TYPE, LOOSE) else ''}: {e}"
            ) from e
        if after != before_snapshot:
            raise CallFailure(
                f"{label} raised {type(e).__name__}({e}) but changed the snapshot:\n"
                + snapshot_diff(before_snapshot, after)
            ) from e
        return False, e, after
    if tag in (BAD, TYPE):
        raise CallFailure(f"{label} accepted an invalid argument (tag {tag}) and returned {result!r}")
    return True, result, None


# --- value strategies ------------------------------------------------------------------------
# Each strategy draws (tag, value).


TAG_ROLL = st.integers(0, 19)


def weighted(good, bad, typ=None, edge=None):
    """(tag, value): mostly good values (16 in 20), some bad (2), edge (1) and wrongly typed
    (1) ones. The good values alone are the strategy's `.good`."""
    table = [(GOOD, good)] * 16 + [(BAD, bad)] * 2 + [(EDGE, edge if edge is not None else good)]
    table.append((TYPE, typ) if typ is not None else (BAD, bad))

    @st.composite
    def draw_tagged(draw):
        tag, strategy = table[draw(TAG_ROLL)]
        return tag, draw(strategy)

    strategy = draw_tagged()
    strategy.good = good
    return strategy


NAN_PAYLOAD = struct.unpack("<d", struct.pack("<Q", 0x7FF8_0000_DEAD_BEEF))[0]
NEG_NAN = -math.nan
NON_FINITE = st.sampled_from([math.nan, NEG_NAN, NAN_PAYLOAD, math.inf, -math.inf])
SMALL = st.one_of(
    st.floats(-100.0, 100.0, allow_nan=False, allow_infinity=False),
    st.sampled_from([0.0, -0.0, 1.0, -1.0, 0.5]),
)
# Finite but extreme: valid inputs whose sums and products overflow (the bugs of
# test_bug_reparent_overflow, test_bug_composite_overflow, test_bug_attach_in_flight_overflow
# and the like), and subnormal ones.
MAX = 1.7976931348623157e308
EXTREME = st.sampled_from(
    unless("overflow_sums", [MAX, -MAX, MAX, 1e300, -1e300, 1e200]) + [5e-324, -5e-324, 1e-300, 2.2250738585072014e-308]
)
# Not None: None means "not given" for the optional arguments.
WRONG_TYPES = st.sampled_from(["abc", "1.0", b"123", object(), {"x": 1}, [1.0, "a", 2.0], [[1.0, 2.0], [3.0]]])


def _as_form(values: list[float], form: int):
    """The same numbers in several array-like forms."""
    if form == 0:
        return list(values)
    if form == 1:
        return tuple(values)
    if form == 2:
        return np.array(values, dtype=np.float64)
    if form == 3:  # a strided (non-contiguous) view
        return np.repeat(np.array(values, dtype=np.float64), 2)[::2]
    if form == 4:
        return np.array(values, dtype=np.float32) if all(abs(v) < 1e30 for v in values) else np.array(values)
    ro = np.array(values, dtype=np.float64)
    ro.setflags(write=False)
    return ro


def with_element(v, i, x, form):
    """`v` with element i replaced by x, in array-like form `form`."""
    return _as_form(v[:i] + [x] + v[i + 1 :], form)


def vectors(n: int = 3, magnitude=SMALL, allow_extreme=True):  # noqa: B008
    """(tag, vector of shape (n,))."""
    elem = st.one_of([magnitude] * 3 + [EXTREME]) if allow_extreme else magnitude
    good = st.builds(_as_form, st.lists(elem, min_size=n, max_size=n), st.integers(0, 5))
    bad_values = st.builds(
        with_element,
        st.lists(magnitude, min_size=n, max_size=n),
        st.integers(0, n - 1),
        NON_FINITE,
        st.integers(0, 2),
    )
    bad_shapes = st.sampled_from(
        [[], [1.0] * (n - 1), [1.0] * (n + 1), np.zeros((n, 1)), np.zeros((1, n)), np.float64(1.0), np.zeros((0,))]
    )
    return weighted(good, st.one_of(bad_values, bad_shapes), WRONG_TYPES)


def unit_quaternion(v):
    v = np.asarray(v, dtype=float)
    n = np.linalg.norm(v)
    if not np.isfinite(n) or n < 1e-3:
        return np.array([1.0, 0.0, 0.0, 0.0])
    return v / n


QUATERNION_SEEDS = st.lists(st.floats(-1.0, 1.0), min_size=4, max_size=4)


def unit_quaternion_as(v, form):
    return _as_form(unit_quaternion(v).tolist(), form)


def scaled_quaternion(v, scale):
    return (unit_quaternion(v) * scale).tolist()


def quaternion_with(x, i):
    return [x if j == i else 0.5 for j in range(4)]


def quaternions():
    """(tag, left quaternion [s, x, y, z])."""
    good = st.one_of(
        st.builds(unit_quaternion_as, QUATERNION_SEEDS, st.integers(0, 3)),
        st.sampled_from([[1.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]),
        # within the 1e-9 unit-norm tolerance: accepted (and normalized)
        st.builds(scaled_quaternion, QUATERNION_SEEDS, st.just(1 + 1e-12)),
    )
    bad = st.one_of(
        st.builds(scaled_quaternion, QUATERNION_SEEDS, st.sampled_from([1.1, 1 + 1e-6])),
        st.sampled_from([[0.0, 0.0, 0.0, 0.0], [1.0, 0.1, 0.0, 0.0], [1e-300, 0.0, 0.0, 0.0], [1e300, 0.0, 0.0, 0.0]]),
        st.builds(quaternion_with, NON_FINITE, st.integers(0, 3)),
        st.sampled_from([[1.0, 0.0, 0.0], np.eye(2), [1.0, 0.0, 0.0, 0.0, 0.0], np.zeros((4, 1))]),
    )
    return weighted(good, bad, WRONG_TYPES)


def rotation_matrix(v):
    return hamilton_matrix(unit_quaternion(v))


def rotation_matrix_as(v, form):
    """A rotation matrix as an array, a list, a Fortran-ordered array or a transposed view."""
    m = rotation_matrix(v)
    return [m, m.tolist(), np.asfortranarray(m), m.T.copy().T][form]


def identity_with(x, i):
    return np.where(np.arange(9).reshape(3, 3) == i, x, np.eye(3))


def matrices():
    """(tag, rotation matrix (3, 3))."""
    good = st.one_of(
        st.builds(rotation_matrix_as, QUATERNION_SEEDS, st.integers(0, 3)),
        st.just(np.eye(3)),
        st.just(np.diag([1.0, -1.0, -1.0])),
    )
    bad = st.one_of(
        st.sampled_from(
            [
                np.diag([1.0, 1.0, -1.0]),  # a reflection
                np.eye(3) + np.array([[0.0, 1e-6, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]),
                np.zeros((3, 3)),
                2.0 * np.eye(3),
                np.eye(3).ravel(),
                np.eye(4),
                np.eye(3)[:, :2],
                np.zeros((3, 3, 1)),
            ]
        ),
        st.builds(identity_with, NON_FINITE, st.integers(0, 8)),
    )
    return weighted(good, bad, WRONG_TYPES)


def _inertia(moments, v):
    r = rotation_matrix(v)
    i = r.T @ np.diag(moments) @ r
    return (i + i.T) / 2.0


def triangle(m):
    """Ascending moments made to satisfy the triangle inequality."""
    return [m[0], m[1], min(m[2], m[0] + m[1])]


PRINCIPAL_GOOD = st.lists(st.floats(1.0, 10.0), min_size=3, max_size=3).map(sorted).map(triangle)


def scaled_identity(s):
    return np.eye(3) * s


def diagonal_with(x):
    return np.diag([1.0, x, 1.5])


def three_with(x):
    return [1.0, x, 1.0]


def inertia_tensors():
    """(tag, inertia tensor about the CoM, body axes)."""
    good = st.one_of(
        st.builds(_inertia, PRINCIPAL_GOOD, QUATERNION_SEEDS),
        st.builds(scaled_identity, st.floats(1e-3, 1e3)),
    )
    edge = st.sampled_from(
        [
            np.diag([1.0, 1.0, 2.0]),  # the triangle inequality with equality (a thin plate)
            np.diag([1e-20, 1.0, 1.0]),
        ]
        # positive definite, but the determinant under- or overflows (test_bug_inertia_inverse)
        + unless("inertia_inverse", [np.eye(3) * 1e-300, np.eye(3) * 5e-324, np.eye(3) * 1e-120, np.eye(3) * 1e300])
    )
    bad = st.one_of(
        st.sampled_from(
            [
                np.diag([1.0, 1.0, 3.0]),  # triangle inequality
                np.diag([-1.0, 2.0, 2.0]),
                np.zeros((3, 3)),
                np.array([[2.0, 0.5, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]]),  # not symmetric
                np.diag([1.0, 1.0, 1.0])[:2],
                np.ones(3),
            ]
        ),
        st.builds(diagonal_with, NON_FINITE),
    )
    return weighted(good, bad, WRONG_TYPES, edge)


def moments():
    good = PRINCIPAL_GOOD
    bad = st.one_of(
        st.sampled_from([[1.0, 1.0, 3.0], [-1.0, 1.0, 1.0], [0.0, 0.0, 0.0], [1.0, 2.0]]),
        st.builds(three_with, NON_FINITE),
    )
    return weighted(
        good,
        bad,
        WRONG_TYPES,
        st.sampled_from([[1.0, 1.0, 2.0]] + unless("inertia_inverse", [[1e-300] * 3, [1e200] * 3])),
    )


def masses():
    good = st.one_of(st.floats(1e-2, 1e4), st.integers(1, 1000))
    bad = st.sampled_from([0.0, -0.0, -1.0, -1e-300, math.nan, math.inf, -math.inf, NAN_PAYLOAD])
    edge = st.sampled_from([1e-300, 5e-324] + unless("overflow_sums", [1e300, 1.7976931348623157e308]))
    # (test_bug_overflow_error: an int beyond the float range raises OverflowError.)
    typ = st.sampled_from(["5", None, [5.0], complex(1, 1)] + unless("overflow", [10**400]))
    return with_loose(weighted(good, bad, typ, edge), True)


LOOSE_ROLL = st.integers(0, 29)


def with_loose(strategy, value):
    """`strategy`, or once in 30 draws (LOOSE, value)."""

    @st.composite
    def draw(draw):
        return (LOOSE, value) if draw(LOOSE_ROLL) == 29 else draw(strategy)

    return draw()


EULER_SEQUENCES = dynbody.euler_sequences()


def euler_pair(sequence, angles, form):
    return (sequence, angles) if form == 0 else [sequence, np.array(angles)]


def euler_with(x):
    return ("roll_pitch_yaw", [0.0, x, 0.0])


def euler_pairs():
    good = st.builds(
        euler_pair,
        st.sampled_from(EULER_SEQUENCES),
        st.lists(st.floats(-7.0, 7.0), min_size=3, max_size=3),
        st.integers(0, 1),
    )
    bad = st.one_of(
        st.sampled_from([("nope", [0.0, 0.0, 0.0]), ("", [0.0, 0.0, 0.0]), ("yaw_pitch_roll", [0.0, 0.0])]),
        st.builds(euler_with, NON_FINITE),
    )
    typ = st.sampled_from(["yaw_pitch_roll", ("yaw_pitch_roll",), (1, [0.0, 0.0, 0.0]), ("a", "b", "c"), 5])
    return weighted(good, bad, typ, st.just(("yaw_pitch_roll", [1e300, 0.0, 0.0])))


INERTIA_FORMS = st.sampled_from(["inertia"] * 8 + ["principal_moments"] * 4 + ["about_origin"] * 2 + ["none", "two"])
AXES_FORMS = st.sampled_from(["none"] * 3 + ["t_struct_body", "body_euler", "both"])
BOOLEANS = st.booleans()
ONE_IN_TEN = st.integers(0, 9)  # rare choices are its 9: hypothesis draws 0 often


@st.composite
def mass_properties(draw):
    """(tag, keyword arguments of add_body / set_core_properties)."""
    tags = []

    def take(strategy):
        t, v = draw(strategy)
        tags.append(t)
        return v

    kw = {"mass": take(MASS), "center_of_mass": take(VECTOR)}
    form = draw(INERTIA_FORMS)
    if form in ("inertia", "two"):
        kw["inertia"] = take(INERTIA)
    if form in ("principal_moments", "two"):
        kw["principal_moments"] = take(MOMENTS)
        if draw(BOOLEANS):
            kw["principal_axes"] = take(MATRIX)
    if form == "about_origin":
        kw["inertia_about_structure_origin"] = take(INERTIA)
        tags.append(EDGE)  # the parallel-axis shift may break the triangle inequality
    if form in ("none", "two"):
        tags.append(BAD)
    if form == "inertia" and draw(ONE_IN_TEN) == 9:
        kw["principal_axes"] = np.eye(3)  # only with principal_moments
        tags.append(BAD)
    axes = draw(AXES_FORMS)
    if axes in ("t_struct_body", "both"):
        kw["t_struct_body"] = take(MATRIX)
    if axes in ("body_euler", "both"):
        kw["body_euler"] = take(EULER)
    if axes == "both":
        tags.append(BAD)
    return worst(*tags), kw


def simple_properties(mass, center_of_mass, inertia):
    return {"mass": mass, "center_of_mass": center_of_mass, "inertia": inertia}


def good_mass_properties():
    return st.builds(
        simple_properties,
        st.floats(1.0, 100.0),
        st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3),
        st.builds(_inertia, PRINCIPAL_GOOD, QUATERNION_SEEDS),
    )


# --- names -----------------------------------------------------------------------------------

FRESH = ["a", "b", "c", "d", "e"]
# Valid but unusual names.
ODD_NAMES = ["ñame", "名前", "x" * 300, "a.b", "\x00", "x\u200b", "Ω.structure", "a b"]
# Names no object may have: empty, surrounded by white space, not encodable as UTF-8.
# (test_bug_surrogate_names: a str that is not valid UTF-8 raises UnicodeEncodeError.)
INVALID_NAMES = ["", " ", "x ", " x", "\tx", "x\n", "\u00a0x", "x\u3000"] + unless("surrogate", ["\ud800", "a\udfffb"])
WRONG_TYPE_NAMES = [None, 1, b"a", ["a"], 1.5]


def name_tag_for_new(name, existing) -> str:
    """The tag of `name` as the name of a new object among `existing`."""
    if not isinstance(name, str):
        return TYPE
    if name in INVALID_NAMES or name in existing:
        return BAD
    return GOOD


def name_tag_for_lookup(name, existing) -> str:
    if not isinstance(name, str):
        return TYPE
    return GOOD if name in existing else BAD


# A name choice, resolved against the objects that exist when it is drawn (a fixed strategy:
# building strategies per draw is slow).
NAME_CHOICE = st.tuples(
    st.sampled_from(["existing"] * 12 + ["fresh"] * 4 + ["odd", "invalid", "type"]), st.integers(0, 1000)
)
# For the name of a new object: mostly fresh ones.
NEW_NAME_CHOICE = st.tuples(
    st.sampled_from(["fresh"] * 12 + ["existing"] * 4 + ["odd", "invalid", "type"]), st.integers(0, 1000)
)


def resolve_name(choice, existing, fresh=FRESH):
    kind, i = choice
    pools = {
        "existing": sorted(existing),
        "fresh": list(fresh),
        "odd": ODD_NAMES,
        "invalid": INVALID_NAMES,
        "type": WRONG_TYPE_NAMES,
    }
    pool = pools[kind] or list(fresh)
    return pool[i % len(pool)]


# --- invariants helpers ------------------------------------------------------------------------


EYE = np.eye(3)


def assert_unit_state(label, s):
    q = s.quaternion
    assert abs(math.sqrt(float(q @ q)) - 1.0) <= 1e-12, f"{label}: quaternion {q} is not unit"
    m = s.matrix
    assert float(np.abs(m @ m.T - EYE).max()) <= 1e-12, f"{label}: matrix is not orthonormal"
    rq = s.right_quaternion
    assert rq[0] == q[0] and (rq[1:] == -q[1:]).all(), f"{label}: right_quaternion {rq} is not the conjugate of {q}"
    for f in ("position", "velocity", "ang_vel"):
        v = getattr(s, f)
        assert np.isfinite(v).all(), f"{label}: {f} {v} is not finite"


def assert_identity(label, s):
    assert np.array_equal(s.position, np.zeros(3)), f"{label}: position {s.position}"
    assert np.array_equal(s.velocity, np.zeros(3)), f"{label}: velocity {s.velocity}"
    assert np.array_equal(s.ang_vel, np.zeros(3)), f"{label}: ang_vel {s.ang_vel}"
    assert np.array_equal(np.abs(s.quaternion), [1.0, 0.0, 0.0, 0.0]), f"{label}: quaternion {s.quaternion}"
    assert np.array_equal(s.matrix, np.eye(3)), f"{label}: matrix {s.matrix}"


# --- the scenario spelling of specs -------------------------------------------------------------
# The keyword forms of the Python methods (an attitude as matrix= / quaternion= / euler=(seq,
# rad); mass axes as t_struct_body= / body_euler=) moved into the spelling of a scenario file,
# which the dicts of World.apply_actions and World.initialize use. Each form given stays one
# key (two forms stay two: still a broken rule); a malformed value stays malformed.

ATTITUDE_FORMS = ("matrix", "quaternion", "right_quaternion", "euler")


def euler_table(pair):
    """{"euler_sequence", "euler_angles_deg"} of a (sequence, radians) pair."""
    try:
        sequence, angles = pair
        return {"euler_sequence": sequence, "euler_angles_deg": np.degrees(np.asarray(angles, dtype=float))}
    except (TypeError, ValueError):
        return {"euler_sequence": pair}


def attitude_table(kw):
    table = {form: kw[form] for form in ATTITUDE_FORMS[:3] if form in kw}
    if "euler" in kw:
        table.update(euler_table(kw["euler"]))
    return table


def spec_attitude(kw, key="attitude"):
    """`kw` with its attitude keywords moved into the table `key`."""
    out = {k: v for k, v in kw.items() if k not in ATTITUDE_FORMS}
    table = attitude_table(kw)
    if table:
        out[key] = table
    return out


def spec_mass(kw):
    """Mass-property keywords in the spelling of [[bodies]] / set_mass."""
    out = {k: v for k, v in kw.items() if k not in ("t_struct_body", "body_euler", "principal_axes")}
    axes = {}
    if "t_struct_body" in kw:
        axes["matrix"] = kw["t_struct_body"]
    if "body_euler" in kw:
        axes.update(euler_table(kw["body_euler"]))
    if axes:
        out["body_axes"] = axes
    if "principal_axes" in kw:
        out["principal_axes"] = {"matrix": kw["principal_axes"]}
    return out


# The strategies, built once.
VECTOR = vectors()
QUATERNION = quaternions()
MATRIX = matrices()
INERTIA = inertia_tensors()
MOMENTS = moments()
MASS = masses()
EULER = euler_pairs()
MASS_PROPERTIES = mass_properties()
GOOD_MASS_PROPERTIES = good_mass_properties()


def full_state(position, velocity, q, ang_vel):
    return {"position": position, "velocity": velocity, "quaternion": unit_quaternion(q), "ang_vel": ang_vel}


FULL_STATES = st.builds(
    full_state,
    st.lists(st.floats(-100.0, 100.0), min_size=3, max_size=3),
    st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3),
    QUATERNION_SEEDS,
    st.lists(st.floats(-0.1, 0.1), min_size=3, max_size=3),
)


# --- World arguments ---------------------------------------------------------------------------


# Step sizes and run lengths: multiples of 1/8 s (exact in binary and in nanoseconds), so that
# a failed run can be replayed step by step.
def eighths(k):
    return k / 8.0


EIGHTHS = st.integers(1, 16).map(eighths)
STEP_SECONDS = weighted(
    EIGHTHS,
    st.sampled_from([0.0, -0.0, -1.0, 1e-10, math.nan, math.inf, -math.inf, 1e300, 3e10]),
    st.sampled_from(["1", None, [0.5]] + unless("overflow", [10**400])),
    # (a step past the clock's span of epochs: test_bug_step_past_the_clock_span)
    st.sampled_from([5e-10, 1.5e-9, 1e4] + unless("clock_span", [1e10 + 1.0])),
)
RUN_ARGS = weighted(
    st.tuples(st.integers(0, 16).map(eighths), EIGHTHS),
    st.sampled_from(
        [
            (-1.0, 0.5),
            (1.0, 0.0),
            (1.0, -0.5),
            (math.nan, 0.5),
            (1.0, math.nan),
            (1e300, 1.0),
            (1e-10, 1.0),
            (math.inf, 1.0),
        ]
    ),
    st.sampled_from([("1", 0.5), (1.0, None)]),
    st.sampled_from([(-0.0, 0.5), (0.0, 0.25)]),
)
INTEGRATORS = weighted(
    st.sampled_from(
        [
            "euler",
            "symplectic_euler",
            "rk2_heun",
            "rk2_midpoint",
            "rk4",
            "rkf45",
            "rkf78",
            "abm4",
            "velocity_verlet",
            "beeman",
        ]
    ),
    st.sampled_from(["", "RK4 ", "nope", "rk5"]),
    st.sampled_from([None, 4]),
)
EPOCHS = weighted(
    st.sampled_from(
        [
            "2026-12-12T00:00:00 UTC",
            dynbody.Epoch("2026-12-12T00:00:00 UTC"),
            "2000-01-01T12:00:00 TT",
            dynbody.Epoch("2016-12-31T23:59:60 UTC"),
        ]
    ),
    st.sampled_from(["garbage", "", "2026-02-30T00:00:00 UTC", "2026-12-12T25:00:00 UTC", "2026-12-12T00:00:00 XYZ"]),
    st.sampled_from([5, None, b"2026-12-12T00:00:00 UTC"]),
)
LOAD_CATEGORIES = weighted(
    st.sampled_from(["effector", "environmental", "non_transmitted"]),
    st.sampled_from(["", "nope", "Effector"]),
    st.sampled_from([None, 1]),
    st.just(" effector"),  # surrounding white space is ignored
)
STATE_ITEMS = weighted(
    st.sampled_from(
        [
            "position",
            "velocity",
            "attitude",
            "rate",
            "translational",
            "rotational",
            "all",
            ["position", "rate"],
            ("attitude", "velocity"),
            [" All "],
        ]
    ),
    st.sampled_from(["pos", "", [], ["position", "speed"]]),
    st.sampled_from([3, [1], b"position", None]),
)
ITEM_SETS = {
    "position": {"position"},
    "velocity": {"velocity"},
    "attitude": {"attitude"},
    "rate": {"rate"},
    "translational": {"position", "velocity"},
    "rotational": {"attitude", "rate"},
    "all": {"position", "velocity", "attitude", "rate"},
}


def item_set(items) -> set:
    names = [items] if isinstance(items, str) else list(items)
    out = set()
    for n in names:
        out |= ITEM_SETS[n.strip().lower()]
    return out


class UserDerivativeError(Exception):
    """Raised by the user-state derivative "raises" (the step re-raises it)."""


def derivative_zeros(t, position, velocity, quaternion, ang_vel, values):
    return [0.0] * len(values)


def derivative_decay(t, position, velocity, quaternion, ang_vel, values):
    return [-v for v in values]


def derivative_raises(t, position, velocity, quaternion, ang_vel, values):
    raise UserDerivativeError("the user-state derivative failed")


def derivative_too_long(t, position, velocity, quaternion, ang_vel, values):
    return [0.0] * (len(values) + 1)


def derivative_nan(t, position, velocity, quaternion, ang_vel, values):
    return [math.nan] * len(values)


def derivative_text(t, position, velocity, quaternion, ang_vel, values):
    return "abc"


# name -> (function, exceptions a step may raise with it besides DynbodyError)
DERIVATIVES = {
    "zeros": (derivative_zeros, ()),
    "decay": (derivative_decay, ()),
    "raises": (derivative_raises, (UserDerivativeError,)),
    "too_long": (derivative_too_long, ()),
    "nan": (derivative_nan, ()),
    "text": (derivative_text, (TypeError,)),
    "not_callable": (5, (TypeError,)),
}
USER_STATE_INITIAL = weighted(
    st.lists(st.floats(-10.0, 10.0), min_size=1, max_size=3),
    st.sampled_from([[math.nan], [1.0, math.inf]]),
    st.sampled_from(["abc", [1.0, "a"], None, 5]),
    st.sampled_from([[], np.array([1.0, 2.0])]),
)


def uniform_gravity(a):
    return ("uniform", {"acceleration": a})


def point_mass_gravity(mu):
    return ("point_mass", {"mu": mu})


GRAVITY = weighted(
    st.one_of(
        st.just(("none", {})),
        st.builds(uniform_gravity, st.lists(st.floats(-10.0, 10.0), min_size=3, max_size=3)),
        st.builds(point_mass_gravity, st.floats(1.0, 1e6)),
    ),
    st.sampled_from(
        [
            ("none", {"mu": 1.0}),
            ("uniform", {}),
            ("uniform", {"mu": 1.0}),
            ("point_mass", {}),
            ("point_mass", {"acceleration": [0.0, 0.0, 1.0]}),
            ("nope", {}),
            ("uniform", {"acceleration": [math.nan, 0.0, 0.0]}),
            ("point_mass", {"mu": math.nan}),
            ("point_mass", {"mu": math.inf}),
            ("uniform", {"acceleration": [1.0, 2.0]}),
        ]
    ),
    st.sampled_from([(5, {}), ("point_mass", {"mu": "1"}), ("uniform", {"acceleration": "abc"})]),
    st.sampled_from(
        [("point_mass", {"mu": -1.0}), ("point_mass", {"mu": 0.0}), ("uniform", {"acceleration": [1e300, 0.0, 0.0]})]
    ),
)
PLANETS = weighted(
    st.sampled_from(
        [
            [{"name": "Earth", "mu": 3.986004418e14, "rotation": "none"}],
            [
                {"name": "Earth", "mu": 3.986004418e14, "rotation": "rotation_angle_only"},
                {"name": "Sun", "mu": 1.327e20, "position": [1.5e11, 0.0, 0.0]},
            ],
            [{"name": "Mars", "mu": 4.2828e13, "position": [0.0, 2.2e11, 0.0]}],
            [],
        ]
    ),
    st.sampled_from(
        [
            [{"mu": 1.0}],
            [{"name": "Earth", "mu": 1.0, "colour": "blue"}],
            [{"name": "Earth", "mu": 1.0, "rotation": "sideways"}],
            [{"name": "Earth", "mu": 1.0}, {"name": "Earth", "mu": 2.0}],
            [{"name": "Earth", "mu": math.nan}],
            [{"name": "Earth", "mu": 1.0, "position": [math.nan, 0.0, 0.0]}],
            [{"name": "Vulcan"}],  # no GM known without a field
        ]
    ),
    st.sampled_from(["Earth", {"name": "Earth"}, [5], [{"name": 5}], [{"name": "Earth", "mu": "big"}]]),
)
GRAVITY_CONTROL = st.fixed_dictionaries(
    {},
    optional={
        "active": st.sampled_from([True, False]),
        "spherical": st.sampled_from([True, False]),
        "degree": st.sampled_from([0, 2, -1, 10**30]),
        "order": st.sampled_from([0, 1, 3]),
        "gradient": st.sampled_from([True, False]),
    },
)
