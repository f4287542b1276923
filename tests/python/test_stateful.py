"""Stateful (hypothesis) tests of FrameTree, MassTree and World: random call
sequences with valid, invalid and wrongly typed arguments.

Every call goes through ``stateful_support.check_call``: a call that raises must raise a
DynbodyError (a TypeError only when an argument was wrongly typed) and leave a bit-identical
snapshot of everything observable (floats compared as bit patterns); a call given an invalid
argument must raise. After every step the invariants hold: links consistent with the model,
states finite and unit, roots at the identity, relative states composed from the links,
composites equal to the sums of their parts, body frames at their centres of mass.

The World machine keeps a twin World that receives only the calls that succeeded: after each
of them the two must stay bit-identical, so a failed call may not leave even an unobservable
trace (a gravity field, a mass point, a multistep history) that shows later. A failed
``run`` must equal the twin stepped one step at a time up to the failing step, and a failed
``propagate_full_state`` the twin after ``propagate_state`` (both documented behaviours).

The ``test_regression_*`` tests at the end hold the minimal reproductions of the engine bugs
these machines found, all fixed; the machines keep drawing the inputs that triggered them
(stateful_support.AVOID can leave a class of inputs out while a new bug is open).
"""

from __future__ import annotations

import math
import os

import dynbody
import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, event, settings
from hypothesis import strategies as st
from hypothesis.stateful import RuleBasedStateMachine, initialize, invariant, rule
from reference_impl import State, compose
from stateful_support import (
    AVOID,
    BAD,
    DERIVATIVES,
    EDGE,
    EPOCHS,
    EULER,
    EYE,
    FULL_STATES,
    GOOD,
    GOOD_MASS_PROPERTIES,
    GRAVITY,
    GRAVITY_CONTROL,
    INTEGRATORS,
    INVALID_NAMES,
    LOAD_CATEGORIES,
    LOOSE,
    MASS_PROPERTIES,
    MATRIX,
    NAME_CHOICE,
    NEW_NAME_CHOICE,
    PLANETS,
    PROPERTY_FIELDS,
    QUATERNION,
    RUN_ARGS,
    STATE_ITEMS,
    STEP_SECONDS,
    TYPE,
    USER_STATE_INITIAL,
    VECTOR,
    CallFailure,
    assert_identity,
    assert_unit_state,
    check_call,
    fbits,
    frame_tree_snapshot,
    freeze,
    item_set,
    mass_tree_snapshot,
    name_tag_for_lookup,
    name_tag_for_new,
    resolve_name,
    snapshot_diff,
    spec_attitude,
    spec_mass,
    world_snapshot,
    worst,
)

# --- settings ----------------------------------------------------------------------------------
# derandomize=True: every run (CI, make test, a developer's machine) tests the same call
# sequences, so a failure reproduces and a pass means the same thing everywhere; the
# hypothesis database is off (no .hypothesis directory, nothing carried between runs).
# For a longer, randomized search: DYNBODY_STATEFUL_SCALE=10 (ten times the examples)
# DYNBODY_STATEFUL_RANDOM=1 (a new random seed each run).
# Shrinking is off by default: a failing machine's steps are printed as generated, since
# shrinking them costs minutes (DYNBODY_STATEFUL_SHRINK=1 turns it on); the test_bug_*
# tests below hold the minimal reproductions of the bugs found so far.
SCALE = float(os.environ.get("DYNBODY_STATEFUL_SCALE", "1"))
RANDOM = bool(os.environ.get("DYNBODY_STATEFUL_RANDOM"))
SHRINK = bool(os.environ.get("DYNBODY_STATEFUL_SHRINK"))


def machine_settings(max_examples, steps):
    return settings(
        max_examples=max(1, round(max_examples * SCALE)),
        stateful_step_count=steps,
        deadline=None,
        derandomize=not RANDOM,
        database=None,
        suppress_health_check=list(HealthCheck),
        print_blob=False,
        report_multiple_bugs=False,
        phases=[Phase.explicit, Phase.reuse, Phase.generate] + ([Phase.shrink] if SHRINK else []),
    )


def nanoseconds(seconds):
    """Seconds rounded to the nanosecond as the engine rounds them (half away from zero)."""
    return int(math.copysign(math.floor(abs(seconds * 1e9) + 0.5), seconds))


def has(model, name):
    """Whether `name` (of any type) names an object of `model`."""
    return isinstance(name, str) and name in model


BOOLEANS = st.booleans()
COUNTS = [st.integers(0, n) for n in range(10)]
INDEX = st.integers(0, 1000)
ATTITUDE_FORMS = st.sampled_from(
    [[], [], ["quaternion"], ["matrix"], ["right_quaternion"], ["quaternion", "matrix"], ["matrix", "right_quaternion"]]
)
FRAME_QUERIES = st.sampled_from(
    ["state", "relative_state", "parent", "children", "is_inertial", "contains", "names", "len", "repr"]
)
MASS_QUERIES = st.sampled_from(
    [
        "core",
        "composite",
        "structure_pose",
        "points",
        "point",
        "parent",
        "children",
        "root",
        "names",
        "len",
        "contains",
        "repr",
    ]
)
BOOLS = st.sampled_from([(GOOD, True), (GOOD, False)] * 8 + [(LOOSE, np.bool_(True)), (TYPE, 1), (TYPE, "yes")])


# --- FrameTree ---------------------------------------------------------------------------------


class FrameTreeMachine(RuleBasedStateMachine):
    """A FrameTree and its model: name -> (parent, inertial)."""

    def __init__(self):
        super().__init__()
        self.tree = dynbody.FrameTree()
        self.model: dict[str, tuple[str | None, bool]] = {}
        self.snap = frame_tree_snapshot(self.tree)

    # helpers

    def call(self, label, fn, tag):
        ok, result, _ = check_call(label, fn, tag, self.snap, lambda: frame_tree_snapshot(self.tree))
        event(f"{label.split('(')[0]}: {'ok' if ok else type(result).__name__}")
        if ok:
            self.snap = frame_tree_snapshot(self.tree)
        return ok, result

    def descendants(self, name):
        out = set()
        stack = [name]
        while stack:
            n = stack.pop()
            for c, (p, _) in self.model.items():
                if p == n:
                    out.add(c)
                    stack.append(c)
        return out

    def root_of(self, name):
        for _ in range(len(self.model) + 1):
            if self.model[name][0] is None:
                return name
            name = self.model[name][0]
        raise AssertionError(f"the links of {name!r} form a cycle")

    def pick(self, data, label, none=False, new=False):
        if none and data.draw(COUNTS[3], label=f"{label} is None") == 3:
            return None
        return resolve_name(data.draw(NEW_NAME_CHOICE if new else NAME_CHOICE, label=label), self.model)

    # rules

    @initialize(data=st.data())
    def some_frames(self, data):
        """A few valid frames to start from: inertial roots with inertial and rotating children."""
        count = data.draw(COUNTS[6], label="initial frames")
        for i in range(count):
            name = f"f{i}"
            parent = [None, *self.model][data.draw(INDEX, label=f"parent of {name}") % (len(self.model) + 1)]
            inertial = (parent is None or self.model[parent][1]) and data.draw(BOOLEANS, label="inertial")
            self.tree.add_frame(name, parent, inertial)
            self.model[name] = (parent, inertial)
            if parent is not None:
                p = data.draw(VECTOR.good, label="position")
                q = data.draw(QUATERNION.good, label="quaternion")
                w = [0.0, 0.0, 0.0] if inertial else [0.01 * i, -0.02, 0.03]
                self.tree.set_state(name, position=p, velocity=[1.0, 2.0, -0.5], quaternion=q, ang_vel=w)
        self.snap = frame_tree_snapshot(self.tree)

    @rule(data=st.data())
    def add_frame(self, data):
        inertial = data.draw(BOOLS, label="inertial")
        name = self.pick(data, "name", new=True)
        parent = self.pick(data, "parent", none=True)
        itag, inertial = inertial
        tags = [name_tag_for_new(name, self.model), itag]
        if parent is not None:
            tags.append(name_tag_for_lookup(parent, self.model))
            if has(self.model, parent) and inertial is True and not self.model[parent][1]:
                tags.append(BAD)
        ok, _ = self.call(
            f"add_frame({name!r}, {parent!r}, {inertial!r})",
            lambda: self.tree.add_frame(name, parent, inertial),
            worst(*tags),
        )
        if ok:
            self.model[name] = (parent, bool(inertial))
            assert_identity(f"new frame {name!r}", self.tree.state(name))

    @rule(data=st.data())
    def remove_frame(self, data):
        name = self.pick(data, "name")
        tag = name_tag_for_lookup(name, self.model)
        if tag == GOOD and self.descendants(name):
            tag = BAD
        ok, _ = self.call(f"remove_frame({name!r})", lambda: self.tree.remove_frame(name), tag)
        if ok:
            del self.model[name]

    @rule(data=st.data())
    def reparent(self, data):
        preserve = data.draw(BOOLS, label="preserve_world_state")
        name = self.pick(data, "name")
        new_parent = self.pick(data, "new_parent", none=True)
        ptag, preserve = preserve
        tags = [name_tag_for_lookup(name, self.model), ptag]
        if new_parent is not None:
            tags.append(name_tag_for_lookup(new_parent, self.model))
        known = has(self.model, name) and (new_parent is None or has(self.model, new_parent))
        if known:
            if new_parent is not None:
                if new_parent == name or new_parent in self.descendants(name):
                    tags.append(BAD)  # a cycle
                if self.model[name][1] and not self.model[new_parent][1]:
                    tags.append(BAD)  # inertial under non-inertial
                if preserve is True and self.root_of(name) != self.root_of(new_parent):
                    tags.append(BAD)  # different trees
            elif preserve is True and self.model[name][0] is not None:
                tags.append(BAD)  # a root has no world state to preserve
        before_local = self.tree.state(name) if known else None
        reference = self.root_of(name) if known else None
        before_world = self.tree.relative_state(name, reference) if known else None
        ok, _ = self.call(
            f"reparent({name!r}, {new_parent!r}, preserve_world_state={preserve!r})",
            lambda: self.tree.reparent(name, new_parent, preserve),
            worst(*tags),
        )
        if not ok:
            return
        self.model[name] = (new_parent, self.model[name][1])
        after = self.tree.state(name)
        if new_parent is None:
            assert_identity(f"{name!r} made a root", after)
        elif preserve is True:
            # the frame stays where it was in the world
            # (when the numbers are moderate, as in states_are_valid_and_compose: when the frame
            # or its new parent is near the float limit, the recomposition through the new
            # parent is all round-off, or overflows)
            now = self.tree.relative_state(name, reference)
            parent_world = self.tree.relative_state(new_parent, reference)
            with np.errstate(over="ignore", invalid="ignore"):
                magnitude = max(
                    float(np.abs(x).max())
                    for x in (
                        before_world.position,
                        before_world.velocity,
                        parent_world.position,
                        parent_world.velocity,
                    )
                )
            if magnitude <= 1e6:
                assert_close_states(f"{name!r} relative to {reference!r} across reparent", before_world, now)
        elif preserve is False:
            for f in ("position", "velocity", "quaternion", "ang_vel"):
                assert np.array_equal(getattr(before_local, f), getattr(after, f)), f"reparent kept the {f}"

    @rule(data=st.data())
    def set_state(self, data):
        name = self.pick(data, "name")
        tags = [name_tag_for_lookup(name, self.model)]
        kwargs = {}
        for key, strategy in [("position", VECTOR), ("velocity", VECTOR), ("ang_vel", VECTOR)]:
            if data.draw(BOOLEANS, label=f"give {key}"):
                t, v = data.draw(strategy, label=key)
                kwargs[key] = v
                tags.append(t)
        forms = data.draw(ATTITUDE_FORMS, label="attitude forms")
        for form in forms:
            t, v = data.draw(MATRIX if form == "matrix" else QUATERNION, label=form)
            kwargs[form] = v
            tags.append(t)
        if len(forms) > 1:
            tags.append(BAD)
        if has(self.model, name) and worst(*tags) in (GOOD, EDGE):
            parent, inertial = self.model[name]
            nonzero = {
                k
                for k in ("position", "velocity", "ang_vel")
                if k in kwargs and np.any(np.asarray(kwargs[k], dtype=float) != 0.0)
            }
            if parent is None and nonzero:
                tags.append(BAD)  # a root's state is the identity
            if inertial and "ang_vel" in nonzero:
                tags.append(BAD)  # an inertial frame does not rotate
        before = self.tree.state(name) if has(self.model, name) else None
        ok, _ = self.call(
            f"set_state({name!r}, **{kwargs!r})", lambda: self.tree.set_state(name, **kwargs), worst(*tags)
        )
        if not ok:
            return
        after = self.tree.state(name)
        for key in ("position", "velocity", "ang_vel"):
            expected = np.asarray(kwargs[key], dtype=np.float64) if key in kwargs else getattr(before, key)
            assert np.array_equal(getattr(after, key), expected), (
                f"set_state {key}: {getattr(after, key)} != {expected}"
            )
            assert [math.copysign(1, x) for x in getattr(after, key)] == [math.copysign(1, x) for x in expected]
        if "quaternion" in kwargs:
            q = np.asarray(kwargs["quaternion"], dtype=float)
            assert np.allclose(after.quaternion, q / np.linalg.norm(q), atol=1e-12, rtol=0)
        elif "right_quaternion" in kwargs:
            q = np.asarray(kwargs["right_quaternion"], dtype=float)
            assert np.allclose(after.right_quaternion, q / np.linalg.norm(q), atol=1e-12, rtol=0)
        elif "matrix" in kwargs:
            assert np.allclose(after.matrix, np.asarray(kwargs["matrix"], dtype=float), atol=1e-9, rtol=0)
        else:
            assert np.array_equal(after.quaternion, before.quaternion)

    @rule(data=st.data())
    def query(self, data):
        what = data.draw(FRAME_QUERIES, label="query")
        a = self.pick(data, "a")
        b = self.pick(data, "b")
        tag = name_tag_for_lookup(a, self.model)
        calls = {
            "state": lambda: self.tree.state(a),
            "relative_state": lambda: self.tree.relative_state(a, b),
            "parent": lambda: self.tree.parent(a),
            "children": lambda: self.tree.children(a),
            "is_inertial": lambda: self.tree.is_inertial(a),
            "contains": lambda: a in self.tree,
            "names": self.tree.names,
            "len": lambda: len(self.tree),
            "repr": lambda: repr(self.tree),
        }
        if what == "relative_state":
            tag = worst(tag, name_tag_for_lookup(b, self.model))
            if tag == GOOD and self.root_of(a) != self.root_of(b):
                tag = BAD  # not connected
        if what in ("contains", "names", "len", "repr"):
            tag = GOOD
        before = self.snap
        ok, result = self.call(f"{what}({a!r}, {b!r})", calls[what], tag)
        assert self.snap == before, f"the query {what} changed the tree:\n" + snapshot_diff(before, self.snap)
        if ok and what == "contains":
            assert result is has(self.model, a)
        if ok and what == "relative_state" and a == b:
            assert_identity(f"relative_state({a!r}, {a!r})", result)

    # invariants

    @invariant()
    def links_match_the_model(self):
        t = self.tree
        listed = t.names()
        assert sorted(listed) == sorted(self.model), f"names {listed} != model {sorted(self.model)}"
        assert len(t) == len(self.model)
        position = {n: i for i, n in enumerate(listed)}
        roots = [n for n in listed if t.parent(n) is None]
        assert roots == sorted(roots), "roots are not in alphabetical order"
        for n, (parent, inertial) in self.model.items():
            assert t.parent(n) == parent, f"parent of {n!r}: {t.parent(n)!r} != {parent!r}"
            assert t.is_inertial(n) == inertial
            assert n in t
            for c in t.children(n):
                assert t.parent(c) == n and position[c] > position[n]
            assert sorted(t.children(n)) == sorted(c for c, (p, _) in self.model.items() if p == n)
            if parent is not None and inertial:
                assert t.is_inertial(parent), f"inertial {n!r} under non-inertial {parent!r}"
        for bad in INVALID_NAMES + ["nope"]:
            assert (bad in t) is (bad in self.model)

    @invariant()
    def states_are_valid_and_compose(self):
        t = self.tree
        for n, (parent, inertial) in self.model.items():
            s = t.state(n)
            assert_unit_state(f"state of {n!r}", s)
            if parent is None:
                assert_identity(f"root {n!r}", s)
            if inertial:
                assert np.array_equal(s.ang_vel, np.zeros(3)), f"inertial {n!r} rotates: {s.ang_vel}"
            # relative to its root: the composition of the links (when the numbers are moderate)
            chain = [n]
            while self.model[chain[-1]][0] is not None:
                chain.append(self.model[chain[-1]][0])
            if len(chain) < 2:
                continue
            expected = State.identity()
            for link in reversed(chain[:-1]):
                expected = compose(expected, State.of(t.state(link)))
            with np.errstate(over="ignore", invalid="ignore"):
                scale = 1.0 + sum(np.abs(v).sum() for v in (expected.r, expected.v, expected.w))
            if not scale <= 1e6:
                continue
            got = t.relative_state(n, chain[-1])
            assert_close_states(f"{n!r} relative to {chain[-1]!r}", expected, State.of(got), tol=1e-10)
            inverse = t.relative_state(chain[-1], n)
            assert_unit_state(f"{chain[-1]!r} relative to {n!r}", inverse)
        now = frame_tree_snapshot(t)
        assert now == self.snap, "an invariant's queries changed the tree:\n" + snapshot_diff(self.snap, now)


def assert_close_states(label, a, b, tol=1e-9):
    a = a if isinstance(a, State) else State.of(a)
    b = b if isinstance(b, State) else State.of(b)
    scale = 1.0 + max(float(np.abs(x).max()) for x in (a.r, a.v, a.w))
    for f in ("r", "v", "t", "w"):
        x, y = getattr(a, f), getattr(b, f)
        assert np.allclose(x, y, rtol=0, atol=tol * scale), f"{label}: {f} {x} != {y}"


FrameTreeMachine.TestCase.settings = machine_settings(max_examples=50, steps=40)
test_frame_tree_machine = FrameTreeMachine.TestCase


# --- MassTree ----------------------------------------------------------------------------------

POINT_FORMS = st.sampled_from(
    [[], [], ["matrix"], ["quaternion"], ["euler"], ["matrix", "euler"], ["quaternion", "matrix"]]
)
POSE_FORMS = st.sampled_from([[], ["matrix"], ["quaternion"], ["matrix", "quaternion"]])


def draw_orientation(data, forms, tags):
    """The orientation keywords of the `forms` drawn (two of them: BAD)."""
    kwargs = {}
    for form in forms:
        t, v = data.draw(
            {"matrix": MATRIX, "quaternion": QUATERNION, "right_quaternion": QUATERNION, "euler": EULER}[form],
            label=form,
        )
        kwargs[form] = v
        tags.append(t)
    if len(forms) > 1:
        tags.append(BAD)
    return kwargs


def moderate(*arrays, limit=1e6):
    with np.errstate(all="ignore"):
        return all(np.all(np.abs(np.asarray(a, dtype=float)) <= limit) for a in arrays)


def assert_finite_properties(label, p):
    assert math.isfinite(p.mass) and p.mass > 0.0, f"{label}: mass {p.mass}"
    for f in PROPERTY_FIELDS[1:]:
        v = getattr(p, f)
        assert np.isfinite(v).all(), f"{label}: {f} is not finite: {v.tolist()}"
    t = p.t_struct_body
    assert float(np.abs(t @ t.T - EYE).max()) <= 1e-9, f"{label}: t_struct_body is not a rotation"
    i = p.inertia
    assert float(np.abs(i - i.T).max()) <= 1e-12 * float(np.abs(i).max()), f"{label}: inertia not symmetric"
    m = p.principal_moments
    assert m[0] <= m[1] <= m[2], f"{label}: principal moments not ascending: {m}"


def expected_composite(m, body):
    """(mass, CoM, inertia about the CoM in structural axes) of `body` and everything below it,
    from the core properties and structure poses (independently of the engine's composite)."""
    items = []  # (mass, CoM in body's structural frame, inertia in body's structural axes)
    stack = [(body, np.zeros(3), np.eye(3))]  # (node, origin in body frame, R: v_body = R v_node)
    while stack:
        node, p, r = stack.pop()
        core = m.core(node)
        items.append((core.mass, p + r @ core.center_of_mass, r @ core.inertia_in_structure_axes @ r.T))
        for c in m.children(node):
            pos, t = m.structure_pose(c)
            stack.append((c, p + r @ pos, r @ t.T))
    total = math.fsum(x[0] for x in items)
    com = sum(x[0] * x[1] for x in items) / total
    inertia = np.zeros((3, 3))
    for mass, x, i in items:
        d = x - com
        inertia += i + mass * (d @ d * np.eye(3) - np.outer(d, d))
    return total, com, inertia, [x[0] for x in items]


class MassTreeMachine(RuleBasedStateMachine):
    """A MassTree and its model: name -> {"parent": name or None, "points": [point names]}."""

    def __init__(self):
        super().__init__()
        self.tree = dynbody.MassTree()
        self.model: dict[str, dict] = {}
        self.snap = mass_tree_snapshot(self.tree)

    def call(self, label, fn, tag):
        ok, result, _ = check_call(label, fn, tag, self.snap, lambda: mass_tree_snapshot(self.tree))
        event(f"{label.split('(')[0]}: {'ok' if ok else type(result).__name__}")
        if ok:
            self.snap = mass_tree_snapshot(self.tree)
        return ok, result

    def pick(self, data, label, pool=None, new=False):
        choice = data.draw(NEW_NAME_CHOICE if new else NAME_CHOICE, label=label)
        return resolve_name(choice, self.model if pool is None else pool)

    def descendants(self, name):
        out, stack = set(), [name]
        while stack:
            n = stack.pop()
            for c, info in self.model.items():
                if info["parent"] == n:
                    out.add(c)
                    stack.append(c)
        return out

    def points_of(self, body):
        return self.model[body]["points"] if has(self.model, body) else []

    @initialize(data=st.data())
    def some_bodies(self, data):
        for i in range(data.draw(COUNTS[5], label="initial bodies")):
            name = f"m{i}"
            self.tree.add_body(name, **data.draw(GOOD_MASS_PROPERTIES, label=f"{name} properties"))
            self.model[name] = {"parent": None, "points": []}
            for j in range(data.draw(COUNTS[2], label="points")):
                self.tree.add_point(name, f"p{j}", position=data.draw(VECTOR.good, label="position"))
                self.model[name]["points"].append(f"p{j}")
        self.snap = mass_tree_snapshot(self.tree)

    @rule(data=st.data())
    def add_body(self, data):
        props = data.draw(MASS_PROPERTIES, label="properties")
        name = self.pick(data, "name", new=True)
        tag, kwargs = props
        ok, _ = self.call(
            f"add_body({name!r}, **{kwargs!r})",
            lambda: self.tree.add_body(name, **kwargs),
            worst(tag, name_tag_for_new(name, self.model)),
        )
        if ok:
            self.model[name] = {"parent": None, "points": []}
            self.check_core(name, kwargs)

    @rule(data=st.data())
    def set_core_properties(self, data):
        props = data.draw(MASS_PROPERTIES, label="properties")
        name = self.pick(data, "name")
        tag, kwargs = props
        ok, _ = self.call(
            f"set_core_properties({name!r}, **{kwargs!r})",
            lambda: self.tree.set_core_properties(name, **kwargs),
            worst(tag, name_tag_for_lookup(name, self.model)),
        )
        if ok:
            self.check_core(name, kwargs)

    def check_core(self, name, kwargs):
        core = self.tree.core(name)
        assert fbits(core.mass) == fbits(float(kwargs["mass"])), f"core mass {core.mass} != {kwargs['mass']}"
        com = np.asarray(kwargs["center_of_mass"], dtype=np.float64)
        assert core.center_of_mass.tobytes() == com.tobytes(), f"core CoM {core.center_of_mass} != {com}"
        if "inertia" in kwargs and moderate(kwargs["inertia"], limit=1e100):
            given = np.asarray(kwargs["inertia"], dtype=float)
            assert np.allclose(core.inertia, given, rtol=1e-12, atol=1e-12 * np.abs(given).max()), "core inertia"
        if "t_struct_body" in kwargs:
            assert np.allclose(core.t_struct_body, np.asarray(kwargs["t_struct_body"], dtype=float), atol=1e-9)

    @rule(data=st.data())
    def remove_body(self, data):
        name = self.pick(data, "name")
        tag = name_tag_for_lookup(name, self.model)
        if tag == GOOD and (self.model[name]["parent"] is not None or self.descendants(name)):
            tag = BAD
        ok, _ = self.call(f"remove_body({name!r})", lambda: self.tree.remove_body(name), tag)
        if ok:
            del self.model[name]

    @rule(data=st.data())
    def add_point(self, data):
        position = data.draw(VECTOR, label="position")
        forms = data.draw(POINT_FORMS, label="orientation forms")
        body = self.pick(data, "body")
        point = self.pick(data, "point", pool=self.points_of(body), new=True)
        tags = [name_tag_for_lookup(body, self.model), name_tag_for_new(point, self.points_of(body)), position[0]]
        kwargs = {"position": position[1], **draw_orientation(data, forms, tags)}
        ok, _ = self.call(
            f"add_point({body!r}, {point!r}, **{kwargs!r})",
            lambda: self.tree.add_point(body, point, **kwargs),
            worst(*tags),
        )
        if ok:
            self.model[body]["points"].append(point)
            pos, mat = self.tree.point(body, point)
            assert pos.tobytes() == np.asarray(position[1], dtype=np.float64).tobytes()
            assert_rotation(f"point {body}.{point}", mat)

    def attach_tags(self, child, parent):
        tags = [name_tag_for_lookup(child, self.model), name_tag_for_lookup(parent, self.model)]
        if worst(*tags) == GOOD:
            if self.model[child]["parent"] is not None:
                tags.append(BAD)  # already attached
            if parent == child or parent in self.descendants(child):
                tags.append(BAD)  # a cycle
        return tags

    @rule(data=st.data())
    def attach(self, data):
        position = data.draw(VECTOR, label="position")
        forms = data.draw(POSE_FORMS, label="orientation forms")
        child = self.pick(data, "child")
        parent = self.pick(data, "parent")
        tags = self.attach_tags(child, parent) + [position[0]]
        kwargs = {"position": position[1], **draw_orientation(data, forms, tags)}
        ok, _ = self.call(
            f"attach({child!r}, {parent!r}, **{kwargs!r})",
            lambda: self.tree.attach(child, parent, **kwargs),
            worst(*tags),
        )
        if ok:
            self.model[child]["parent"] = parent
            pos, mat = self.tree.structure_pose(child)
            assert pos.tobytes() == np.asarray(position[1], dtype=np.float64).tobytes()
            assert_rotation(f"structure pose of {child}", mat)

    @rule(data=st.data())
    def attach_by_points(self, data):
        child = self.pick(data, "child")
        parent = self.pick(data, "parent")
        cp = self.pick(data, "child_point", pool=self.points_of(child))
        pp = self.pick(data, "parent_point", pool=self.points_of(parent))
        tags = self.attach_tags(child, parent) + [
            name_tag_for_lookup(cp, self.points_of(child)),
            name_tag_for_lookup(pp, self.points_of(parent)),
        ]
        ok, _ = self.call(
            f"attach_by_points({child!r}, {cp!r}, {parent!r}, {pp!r})",
            lambda: self.tree.attach_by_points(child, cp, parent, pp),
            worst(*tags),
        )
        if ok:
            self.model[child]["parent"] = parent
            # the two points coincide
            cpos, cmat = self.tree.point(child, cp)
            ppos, pmat = self.tree.point(parent, pp)
            pos, t = self.tree.structure_pose(child)
            if moderate(cpos, ppos, pos):
                assert np.allclose(pos + t.T @ cpos, ppos, atol=1e-9 * (1 + np.abs(ppos).max() + np.abs(cpos).max()))

    @rule(data=st.data())
    def detach(self, data):
        child = self.pick(data, "child")
        tag = name_tag_for_lookup(child, self.model)
        if tag == GOOD and self.model[child]["parent"] is None:
            tag = BAD
        before = self.tree.composite(child) if tag == GOOD else None
        ok, _ = self.call(f"detach({child!r})", lambda: self.tree.detach(child), tag)
        if ok:
            self.model[child]["parent"] = None
            assert freeze(self.tree.composite(child)) == freeze(before), "detach changed the child's composite"

    @rule(data=st.data())
    def query(self, data):
        what = data.draw(MASS_QUERIES, label="query")
        a = self.pick(data, "a")
        p = self.pick(data, "point", pool=self.points_of(a))
        calls = {
            "core": lambda: self.tree.core(a),
            "composite": lambda: self.tree.composite(a),
            "structure_pose": lambda: self.tree.structure_pose(a),
            "points": lambda: self.tree.points(a),
            "point": lambda: self.tree.point(a, p),
            "parent": lambda: self.tree.parent(a),
            "children": lambda: self.tree.children(a),
            "root": lambda: self.tree.root(a),
            "names": self.tree.names,
            "len": lambda: len(self.tree),
            "contains": lambda: a in self.tree,
            "repr": lambda: repr(self.tree),
        }
        tag = GOOD if what in ("names", "len", "contains", "repr") else name_tag_for_lookup(a, self.model)
        if what == "point":
            tag = worst(tag, name_tag_for_lookup(p, self.points_of(a)))
        before = self.snap
        ok, result = self.call(f"{what}({a!r}, {p!r})", calls[what], tag)
        assert self.snap == before, f"the query {what} changed the tree:\n" + snapshot_diff(before, self.snap)
        if ok and what == "contains":
            assert result is has(self.model, a)

    @invariant()
    def links_match_the_model(self):
        t = self.tree
        listed = t.names()
        assert sorted(listed) == sorted(self.model), f"names {listed} != model {sorted(self.model)}"
        assert len(t) == len(self.model)
        roots = [n for n in listed if t.parent(n) is None]
        assert roots == sorted(roots)
        order = {n: i for i, n in enumerate(listed)}
        for n, info in self.model.items():
            assert t.parent(n) == info["parent"]
            assert t.points(n) == info["points"], f"points of {n!r}: {t.points(n)} != {info['points']}"
            assert sorted(t.children(n)) == sorted(c for c, i in self.model.items() if i["parent"] == n)
            for c in t.children(n):
                assert order[c] > order[n]
            root = n
            while self.model[root]["parent"] is not None:
                root = self.model[root]["parent"]
            assert t.root(n) == root
            if info["parent"] is None:
                pos, mat = t.structure_pose(n)
                assert np.array_equal(pos, np.zeros(3)) and np.array_equal(mat, np.eye(3)), f"root {n!r} pose"

    @invariant()
    def composites_are_the_sums_of_their_parts(self):
        t = self.tree
        for n in self.model:
            core, comp = t.core(n), t.composite(n)
            assert_finite_properties(f"core of {n!r}", core)
            assert_finite_properties(f"composite of {n!r}", comp)
            for p in t.points(n):
                pos, mat = t.point(n, p)
                assert np.all(np.isfinite(pos)), f"point {n}.{p} position {pos}"
                assert_rotation(f"point {n}.{p}", mat)
            pos, mat = t.structure_pose(n)
            assert np.all(np.isfinite(pos)), f"structure pose of {n!r}: {pos}"
            assert_rotation(f"structure pose of {n!r}", mat)
            assert np.array_equal(comp.t_struct_body, core.t_struct_body), f"composite axes of {n!r}"
            with np.errstate(all="ignore"):
                mass, com, inertia, parts = expected_composite(t, n)
            assert math.isclose(comp.mass, mass, rel_tol=1e-12), (
                f"composite mass of {n!r}: {comp.mass} != {mass} = sum{parts}"
            )
            if not t.children(n):
                assert freeze(comp) == freeze(core) or moderate_close(comp, core), (
                    f"composite of the leaf {n!r} != core"
                )
            if moderate(com, inertia, limit=1e8) and min(parts) > 1e-6 * mass and mass > 1e-100:
                scale = 1.0 + np.abs(com).max()
                assert np.allclose(comp.center_of_mass, com, rtol=0, atol=1e-9 * scale), (
                    f"composite CoM of {n!r}: {comp.center_of_mass} != {com}"
                )
                iscale = np.abs(inertia).max()
                assert np.allclose(comp.inertia_in_structure_axes, inertia, rtol=0, atol=1e-9 * iscale), (
                    f"composite inertia of {n!r}:\n{comp.inertia_in_structure_axes}\n!= {inertia}"
                )
        now = mass_tree_snapshot(t)
        assert now == self.snap, "an invariant's queries changed the tree:\n" + snapshot_diff(self.snap, now)


def moderate_close(a, b):
    return all(np.allclose(getattr(a, f), getattr(b, f), rtol=1e-12, atol=0) for f in PROPERTY_FIELDS)


def assert_rotation(label, m):
    assert np.all(np.isfinite(m)), f"{label}: {m}"
    assert np.allclose(m @ m.T, np.eye(3), atol=1e-9) and np.linalg.det(m) > 0, f"{label}: not a rotation {m}"


MassTreeMachine.TestCase.settings = machine_settings(max_examples=60, steps=40)
test_mass_tree_machine = MassTreeMachine.TestCase


# --- World -------------------------------------------------------------------------------------

BODY_FRAME_SUFFIXES = ("structure", "core_body", "composite_body")
INTEGRATED = st.sampled_from(
    [(GOOD, "composite_body")] * 3 + [(GOOD, "structure"), (BAD, "body"), (BAD, ""), (TYPE, None)]
)
GEOMETRIES = st.sampled_from(
    ["pose"] * 4 + ["points"] * 3 + ["none", "child_point only", "orientation only", "pose and points"]
)
KINEMATIC_FORMS = st.sampled_from(["default", "pose", "here", "here with pose", "body frame"])
DERIVATIVE_NAMES = st.sampled_from(
    ["zeros"] * 3 + ["decay"] * 2 + ["raises", "too_long", "nan", "text", "not_callable"]
)
WORLD_QUERIES = st.sampled_from(
    [
        "state",
        "relative_state",
        "frame_parent",
        "initialized_items",
        "frame_derivatives",
        "body_frames",
        "integration_frame",
        "integrated_frame",
        "body_options",
        "parent_body",
        "child_bodies",
        "root_body",
        "core",
        "composite",
        "loads",
        "collected_loads",
        "user_states",
        "gravity_controls",
        "gravity_at_center_of_mass",
        "planet_mu",
        "planet_frames",
    ]
)
LOAD_KINDS = st.sampled_from(["force", "torque", "wrench"])
SHORT_BODY_FRAMES = st.sampled_from(["composite_body", "structure", "core_body"])
POSE_FORM = st.sampled_from(["matrix", "quaternion"])
ATTITUDE_FORM = st.sampled_from(["matrix", "quaternion", "euler"])
SETTERS = st.sampled_from(["set_position", "set_velocity", "set_attitude_rate", "set_attitude"])
LOAD_CHANGES = st.sampled_from(["force", "torque", "wrench", "active"])
# ("unknown key" and "no values" last: hypothesis draws the first elements more often)
INITIAL_VALUES = st.sampled_from(["full", "translational", "rotational", "unknown key", "no values"])
INTERVALS = st.sampled_from(
    [(GOOD, 0.0), (GOOD, 60.0), (GOOD, 1.5), (BAD, -1.0), (BAD, math.nan), (BAD, math.inf), (TYPE, "1")]
    + [(TYPE, 10**400)] * ("overflow" not in AVOID)
)


class WorldMachine(RuleBasedStateMachine):
    """A World driven by random calls, and its twin, which receives only the calls that
    succeeded: a failed call must leave no trace, even an unobservable one (a twin that never
    saw it must stay bit-identical, step after step)."""

    def __init__(self):
        super().__init__()
        self.w = dynbody.World()
        self.twin = dynbody.World()
        # what the World does not report: non-body frames' inertial flags, mass points,
        # vehicle points, loads, user-state derivatives, pure mass bodies
        self.inertial: dict[str, bool] = {}
        self.bodies: dict[str, dict] = {}
        self.mass_bodies: dict[str, dict] = {}
        self.environment = False
        # bodies whose trees may hold items set but not propagated yet
        self.pending: set[str] = set()
        self.snap = world_snapshot(self.w)

    # the call checker

    def mut(self, label, fn, tag, allowed=()):
        """A mutating call `fn(world)`: on the World, then (if it succeeded) on the twin."""
        ok, result, _ = check_call(label, lambda: fn(self.w), tag, self.snap, lambda: world_snapshot(self.w), allowed)
        event(f"{label.split('(')[0]}: {'ok' if ok else type(result).__name__}")
        if ok:
            try:
                twin_result = fn(self.twin)
            except Exception as e:
                raise CallFailure(
                    f"{label} succeeded on the World but raised {type(e).__name__}({e}) on its twin"
                ) from e
            assert freeze(twin_result) == freeze(result), f"{label}: the twin returned {twin_result!r}, not {result!r}"
            self.snap = world_snapshot(self.w)
            self.compare_twin(label)
        return ok, result

    def compare_twin(self, label):
        twin = world_snapshot(self.twin)
        if twin != self.snap:
            raise CallFailure(
                f"after {label}, the World and its twin differ (a failed call left a trace):\n"
                + snapshot_diff(twin, self.snap)
            )

    def ask(self, label, fn, tag):
        """A query `fn(world)`: it changes nothing, raises as a mutating call would, and the twin
        answers the same."""
        before = self.snap
        ok, result, _ = check_call(label, lambda: fn(self.w), tag, before, lambda: world_snapshot(self.w))
        event(f"{label.split('(')[0]}: {'ok' if ok else type(result).__name__}")
        after = world_snapshot(self.w)
        assert after == before, f"the query {label} changed the World:\n" + snapshot_diff(before, after)
        if ok:
            assert freeze(fn(self.twin)) == freeze(result), f"{label}: the twin answers differently"
        return ok, result

    # names

    def frame_names(self):
        return self.w.frame_names()

    def body_frames_of(self, body):
        return [f"{body}.{s}" for s in BODY_FRAME_SUFFIXES] + [f"{body}.{p}" for p in self.bodies[body]["vpoints"]]

    def all_body_frames(self):
        return {f for b in self.bodies for f in self.body_frames_of(b)}

    def pick(self, data, label, pool, new=False):
        return resolve_name(data.draw(NEW_NAME_CHOICE if new else NAME_CHOICE, label=label), pool)

    def pick_body(self, data, label="body"):
        return self.pick(data, label, self.bodies)

    def pick_frame(self, data, label="frame", likely=None):
        """A frame name; three times in four from `likely` (when it is not empty)."""
        if likely and data.draw(COUNTS[3], label=f"{label} from the likely ones") > 0:
            return self.pick(data, label, likely)
        return self.pick(data, label, self.frame_names())

    def inertial_frames(self):
        frames = set(self.frame_names())
        return [f for f, inertial in self.inertial.items() if inertial and f in frames]

    def tree_frames(self, body):
        return [f for b in self.tree_of(body) for f in self.body_frames_of(b)] if has(self.bodies, body) else []

    def points_of(self, name):
        if has(self.bodies, name):
            return self.bodies[name]["points"]
        if has(self.mass_bodies, name):
            return self.mass_bodies[name]["points"]
        return []

    def draw_values(self, data, specs, tags):
        """Keyword arguments: for each (key, strategy, probability-of-giving) the value or none."""
        kwargs = {}
        for key, strategy, give in specs:
            if give is True or (give and data.draw(BOOLEANS, label=f"give {key}")):
                t, v = data.draw(strategy, label=key)
                kwargs[key] = v
                tags.append(t)
        return kwargs

    def draw_geometry(self, data, child, parent, tags):
        kind = data.draw(GEOMETRIES, label="geometry")
        kwargs = {}
        if kind in ("pose", "pose and points"):
            t, kwargs["position"] = data.draw(VECTOR, label="position")
            tags.append(t)
            kwargs.update(draw_orientation(data, data.draw(POSE_FORMS, label="orientation forms"), tags))
        if kind in ("points", "child_point only", "pose and points"):
            cp = self.pick(data, "child_point", self.points_of(child))
            tags.append(name_tag_for_lookup(cp, self.points_of(child)))
            kwargs["child_point"] = cp
        if kind in ("points", "pose and points"):
            pp = self.pick(data, "parent_point", self.points_of(parent))
            tags.append(name_tag_for_lookup(pp, self.points_of(parent)))
            kwargs["parent_point"] = pp
        if kind == "orientation only":
            kwargs.update(draw_orientation(data, [data.draw(POSE_FORM, label="form")], tags))
        if kind in ("none", "child_point only", "orientation only", "pose and points"):
            tags.append(BAD)
        return kwargs

    def tree_of(self, body):
        root = self.w.root_body(body)
        out, stack = [], [root]
        while stack:
            b = stack.pop()
            out.append(b)
            stack.extend(self.w.child_bodies(b))
        return out

    # set-up

    @initialize(data=st.data())
    def a_world(self, data):
        """Frames I (inertial root), A (inertial, offset), R (rotating); 0-3 bodies with mass
        points, some with full states."""
        for w in (self.w, self.twin):
            w.add_frame("I", inertial=True)
            w.add_frame("A", "I", inertial=True)
            w.set_frame_state("A", position=[100.0, 0.0, 0.0], velocity=[0.0, 1.0, 0.0])
            w.add_frame("R", "I")
            w.set_frame_state("R", ang_vel=[0.0, 0.0, 0.1])
        self.inertial = {"I": True, "A": True, "R": False}
        for i in range(1 + data.draw(COUNTS[3], label="initial bodies")):
            name = f"b{i}"
            props = data.draw(GOOD_MASS_PROPERTIES, label=f"{name} properties")
            frame = ["I", "A"][data.draw(COUNTS[1], label="integration frame")]
            full = data.draw(COUNTS[2], label="full state") > 0
            state = data.draw(FULL_STATES, label="state")
            for w in (self.w, self.twin):
                w.add_body(name, integration_frame=frame, **props)
                for j in range(2):
                    w.add_mass_point(name, f"p{j}", position=[0.5 * j, 0.0, 1.0 - j])
                w.register_vehicle_point(name, "p0")
                if full:
                    w.set_state(name, f"{name}.structure", "all", **state)
                    w.propagate_state(name)
            self.bodies[name] = {"points": ["p0", "p1"], "vpoints": ["p0"], "loads": {}, "derivative": None}
        self.snap = world_snapshot(self.w)
        self.compare_twin("the set-up")

    # frames

    @rule(data=st.data())
    def add_frame(self, data):
        frames = self.frame_names()
        itag, inertial = data.draw(BOOLS, label="inertial")
        name = self.pick(data, "name", frames, new=True)
        parent = None if data.draw(COUNTS[3], label="root") == 3 else self.pick_frame(data, "parent")
        tags = [name_tag_for_new(name, frames), itag]
        if parent is not None:
            tags.append(name_tag_for_lookup(parent, frames))
            if (
                inertial is True
                and has(frames, parent)
                and (parent in self.all_body_frames() or self.inertial.get(parent) is False)
            ):
                tags.append(BAD)
        ok, _ = self.mut(
            f"add_frame({name!r}, {parent!r}, {inertial!r})",
            lambda w: w.add_frame(name, parent, inertial),
            worst(*tags),
        )
        if ok:
            self.inertial[name] = bool(inertial)

    @rule(data=st.data())
    def set_frame_state(self, data):
        frames = self.frame_names()
        name = self.pick_frame(data, "name")
        tags = [name_tag_for_lookup(name, frames)]
        kwargs = self.draw_values(
            data, [("position", VECTOR, 1), ("velocity", VECTOR, 1), ("ang_vel", VECTOR, 1)], tags
        )
        kwargs.update(draw_orientation(data, data.draw(ATTITUDE_FORMS, label="attitude forms"), tags))
        if has(frames, name) and name in self.all_body_frames():
            tags.append(BAD)
        if has(self.inertial, name) and worst(*tags) in (GOOD, EDGE):
            nonzero = {
                k
                for k in ("position", "velocity", "ang_vel")
                if k in kwargs and np.any(np.asarray(kwargs[k], dtype=float) != 0.0)
            }
            if self.w.frame_parent(name) is None and nonzero:
                tags.append(BAD)
            if self.inertial[name] and "ang_vel" in nonzero:
                tags.append(BAD)
        self.mut(f"set_frame_state({name!r}, **{kwargs!r})", lambda w: w.set_frame_state(name, **kwargs), worst(*tags))

    # bodies and mass points

    @rule(data=st.data())
    def add_body(self, data):
        frames = self.frame_names()
        tag, props = data.draw(MASS_PROPERTIES, label="properties")
        name = self.pick(data, "name", self.bodies, new=True)
        frame = self.pick_frame(data, "integration_frame", self.inertial_frames())
        itag, integrated = data.draw(INTEGRATED, label="integrated")
        flags = {
            k: data.draw(BOOLS, label=k)
            for k in ("translational_dynamics", "rotational_dynamics", "compute_point_derivatives")
        }
        tags = [
            tag,
            itag,
            name_tag_for_new(name, set(self.bodies) | set(self.mass_bodies)),
            name_tag_for_lookup(frame, frames),
        ]
        tags += [t for t, _ in flags.values()]
        if isinstance(name, str) and any(f"{name}.{s}" in frames for s in BODY_FRAME_SUFFIXES):
            tags.append(BAD)
        if has(frames, frame) and (frame in self.all_body_frames() or self.inertial.get(frame) is False):
            tags.append(BAD)  # not inertial
        options = {k: v for k, (_, v) in flags.items()}
        ok, _ = self.mut(
            f"add_body({name!r}, integration_frame={frame!r}, integrated={integrated!r}, **{options!r}, **{props!r})",
            lambda w: w.add_body(name, integration_frame=frame, integrated=integrated, **options, **props),
            worst(*tags),
        )
        if ok:
            self.bodies[name] = {"points": [], "vpoints": [], "loads": {}, "derivative": None}
            assert self.w.body_frames(name) == self.body_frames_of(name)
            assert all(self.w.initialized_items(f) == [] for f in self.body_frames_of(name))

    @rule(data=st.data())
    def add_mass_point(self, data):
        body = self.pick_body(data)
        point = self.pick(data, "point", self.points_of(body), new=True)
        t, position = data.draw(VECTOR, label="position")
        tags = [name_tag_for_lookup(body, self.bodies), name_tag_for_new(point, self.points_of(body)), t]
        kwargs = draw_orientation(data, data.draw(POINT_FORMS, label="orientation forms"), tags)
        ok, _ = self.mut(
            f"add_mass_point({body!r}, {point!r}, position={position!r}, **{kwargs!r})",
            lambda w: w.add_mass_point(body, point, position=position, **kwargs),
            worst(*tags),
        )
        if ok:
            self.bodies[body]["points"].append(point)

    @rule(data=st.data())
    def register_vehicle_point(self, data):
        body = self.pick_body(data)
        point = self.pick(data, "point", self.points_of(body))
        tags = [name_tag_for_lookup(body, self.bodies), name_tag_for_lookup(point, self.points_of(body))]
        if worst(*tags) == GOOD and (point in self.bodies[body]["vpoints"] or f"{body}.{point}" in self.frame_names()):
            tags.append(BAD)
        ok, frame = self.mut(
            f"register_vehicle_point({body!r}, {point!r})",
            lambda w: w.register_vehicle_point(body, point),
            worst(*tags),
        )
        if ok:
            assert frame == f"{body}.{point}"
            self.bodies[body]["vpoints"].append(point)

    @rule(data=st.data())
    def set_core_properties(self, data):
        tag, props = data.draw(MASS_PROPERTIES, label="properties")
        body = self.pick_body(data)
        self.mut(
            f"set_core_properties({body!r}, **{props!r})",
            lambda w: w.set_core_properties(body, **props),
            worst(tag, name_tag_for_lookup(body, self.bodies)),
        )

    @rule(data=st.data())
    def remove_body(self, data):
        body = self.pick_body(data)
        tag = name_tag_for_lookup(body, self.bodies)
        ok, _ = self.mut(f"remove_body({body!r})", lambda w: w.remove_body(body), tag)
        if ok:
            del self.bodies[body]
            for info in self.mass_bodies.values():
                if info["parent"] == body:
                    info["parent"] = None

    # attachment

    def attach_tags(self, child, parent):
        tags = [name_tag_for_lookup(child, self.bodies), name_tag_for_lookup(parent, self.bodies)]
        if worst(*tags) == GOOD and self.w.root_body(child) == self.w.root_body(parent):
            tags.append(BAD)  # same tree (or itself)
        return tags

    @rule(data=st.data())
    def attach_at_initialization(self, data):
        child, parent = self.pick_body(data, "child"), self.pick_body(data, "parent")
        tags = self.attach_tags(child, parent)
        if worst(*tags) == GOOD and self.w.parent_body(child) is not None:
            tags.append(BAD)  # already attached
        kwargs = self.draw_geometry(data, child, parent, tags)
        self.mut(
            f"attach_at_initialization({child!r}, {parent!r}, **{kwargs!r})",
            lambda w: w.attach_at_initialization(child, parent, **kwargs),
            worst(*tags),
        )

    @rule(data=st.data())
    def attach(self, data):
        child, parent = self.pick_body(data, "child"), self.pick_body(data, "parent")
        tags = self.attach_tags(child, parent)
        kwargs = self.draw_geometry(data, child, parent, tags)
        self.attach_checked(child, parent, kwargs, worst(*tags))

    def attach_checked(self, child, parent, kwargs, tag):
        """attach(); when it succeeds, the linear momentum of the two trees is conserved."""
        before = None
        if tag in (GOOD, EDGE):
            roots = {self.w.root_body(child), self.w.root_body(parent)}
            if len({self.w.integration_frame(r) for r in roots}) == 1:
                before = sum(
                    (self.w.composite(r).mass * self.w.state(f"{r}.composite_body").velocity for r in roots),
                    np.zeros(3),
                )
        ok, _ = self.mut(
            f"attach({child!r}, {parent!r}, **{kwargs!r})", lambda w: w.attach(child, parent, **kwargs), tag
        )
        if (
            ok
            and before is not None
            and set(self.w.initialized_items(f"{parent}.composite_body"))
            == {"position", "velocity", "attitude", "rate"}
        ):
            root = self.w.root_body(parent)
            after = self.w.composite(root).mass * self.w.state(f"{root}.composite_body").velocity
            if moderate(before, after, limit=1e12):
                assert np.allclose(after, before, rtol=1e-9, atol=1e-9 * (1 + np.abs(before).max())), (
                    f"attach: linear momentum {before} -> {after}"
                )

    @rule(data=st.data())
    def dock(self, data):
        """A valid attachment of two root trees: in flight when both have full states (momentum
        conserved), at initialization when neither has any state."""
        roots = [b for b in self.bodies if self.w.parent_body(b) is None]
        if len(roots) < 2:
            return
        child = roots[data.draw(INDEX, label="child") % len(roots)]
        parent = [r for r in roots if r != child][data.draw(INDEX, label="parent") % (len(roots) - 1)]
        position = data.draw(VECTOR.good, label="position")
        q = data.draw(QUATERNION.good, label="quaternion")
        if all(len(self.w.initialized_items(self.w.integrated_frame(r))) == 4 for r in (child, parent)):
            self.attach_checked(child, parent, {"position": position, "quaternion": q}, GOOD)
        elif not any(self.w.initialized_items(f) for r in (child, parent) for f in self.tree_frames(r)):
            label = f"attach_at_initialization({child!r}, {parent!r}, position={position!r}, quaternion={q!r})"
            self.mut(label, lambda w: w.attach_at_initialization(child, parent, position=position, quaternion=q), GOOD)

    @rule(data=st.data())
    def detach(self, data):
        child = self.pick_body(data, "child")
        parent = None if data.draw(BOOLEANS, label="no parent") else self.pick_body(data, "parent")
        tags = [name_tag_for_lookup(child, self.bodies)]
        if parent is not None:
            tags.append(name_tag_for_lookup(parent, self.bodies))
        if worst(*tags) == GOOD and self.w.parent_body(child) is None:
            tags.append(BAD)  # a root
        self.detach_checked(child, parent, worst(*tags))

    def detach_checked(self, child, parent, tag):
        """detach(); when it succeeds, no core body frame's state has changed."""
        cores = {b: self.w.state(f"{b}.core_body") for b in self.tree_of(child)} if tag == GOOD else {}
        ok, _ = self.mut(f"detach({child!r}, {parent!r})", lambda w: w.detach(child, parent), tag)
        if ok:
            for b, s in cores.items():
                now = self.w.state(f"{b}.core_body")
                if moderate(s.position, s.velocity, limit=1e9):
                    assert_close_states(f"core body of {b!r} across detach", s, now, tol=1e-9)

    @rule(data=st.data())
    def undock(self, data):
        """A valid detachment of an attached body."""
        attached = [b for b in self.bodies if self.w.parent_body(b) is not None]
        if attached:
            self.detach_checked(attached[data.draw(INDEX, label="child") % len(attached)], None, GOOD)

    @rule(data=st.data())
    def initialize_good(self, data):
        """A valid initialization of a whole state relative to a frame outside the body's tree."""
        if not self.bodies:
            return
        body = sorted(self.bodies)[data.draw(INDEX, label="body") % len(self.bodies)]
        outside = [f for f in [*self.inertial_frames(), "R"] if f in self.frame_names()]
        reference = outside[data.draw(INDEX, label="reference") % len(outside)]
        frame = data.draw(SHORT_BODY_FRAMES, label="frame")
        spec = spec_attitude(
            {"body": body, "frame": frame, "reference": reference, **data.draw(FULL_STATES, label="state")}
        )
        self.mut(f"initialize({spec!r})", lambda w: w.initialize(spec), GOOD)

    @rule(data=st.data())
    def attach_to_frame(self, data):
        frames = self.frame_names()
        body = self.pick_body(data)
        frame = self.pick_frame(data)
        form = data.draw(KINEMATIC_FORMS, label="form")
        tags = [name_tag_for_lookup(body, self.bodies), name_tag_for_lookup(frame, frames)]
        kwargs = {}
        if form == "body frame":
            kwargs["body_frame"] = self.pick_frame(data, "body_frame", self.tree_frames(body))
            tags.append(name_tag_for_lookup(kwargs["body_frame"], frames))
        if form in ("pose", "here with pose", "body frame"):
            t, kwargs["position"] = data.draw(VECTOR, label="position")
            tags.append(t)
            kwargs.update(draw_orientation(data, data.draw(POSE_FORMS, label="orientation forms"), tags))
        if form in ("here", "here with pose"):
            kwargs["here"] = True
        if form == "here with pose":
            tags.append(BAD)
        self.mut(
            f"attach_to_frame({body!r}, {frame!r}, **{kwargs!r})",
            lambda w: w.attach_to_frame(body, frame, **kwargs),
            worst(*tags),
        )

    @rule(data=st.data())
    def detach_from_frame(self, data):
        body = self.pick_body(data)
        self.mut(
            f"detach_from_frame({body!r})", lambda w: w.detach_from_frame(body), name_tag_for_lookup(body, self.bodies)
        )

    # pure mass bodies

    @rule(data=st.data())
    def add_mass_body(self, data):
        tag, props = data.draw(MASS_PROPERTIES, label="properties")
        name = self.pick(data, "name", self.mass_bodies, new=True)
        ok, _ = self.mut(
            f"add_mass_body({name!r}, **{props!r})",
            lambda w: w.add_mass_body(name, **props),
            worst(tag, name_tag_for_new(name, set(self.bodies) | set(self.mass_bodies))),
        )
        if ok:
            self.mass_bodies[name] = {"points": [], "parent": None, "mass": float(props["mass"])}

    @rule(data=st.data())
    def add_mass_body_point(self, data):
        name = self.pick(data, "mass_body", self.mass_bodies)
        point = self.pick(data, "point", self.points_of(name), new=True)
        t, position = data.draw(VECTOR, label="position")
        tags = [
            name_tag_for_lookup(name, set(self.mass_bodies) | set(self.bodies)),
            name_tag_for_new(point, self.points_of(name)),
            t,
        ]
        if has(self.bodies, name):
            tags.append(BAD)  # a DynBody's mass
        kwargs = draw_orientation(data, data.draw(POINT_FORMS, label="orientation forms"), tags)
        ok, _ = self.mut(
            f"add_mass_body_point({name!r}, {point!r}, position={position!r}, **{kwargs!r})",
            lambda w: w.add_mass_body_point(name, point, position=position, **kwargs),
            worst(*tags),
        )
        if ok:
            self.mass_bodies[name]["points"].append(point)

    def mass_ancestors(self, name):
        out = []
        while has(self.mass_bodies, name) and self.mass_bodies[name]["parent"] is not None:
            name = self.mass_bodies[name]["parent"]
            out.append(name)
        return out

    @rule(data=st.data())
    def attach_mass_body(self, data):
        everything = set(self.mass_bodies) | set(self.bodies)
        name = self.pick(data, "mass_body", self.mass_bodies)
        parent = self.pick(data, "parent", everything)
        tags = [name_tag_for_lookup(name, everything), name_tag_for_lookup(parent, everything)]
        if has(self.bodies, name):
            tags.append(BAD)  # a DynBody's mass
        elif worst(*tags) == GOOD:
            if self.mass_bodies[name]["parent"] is not None:
                tags.append(BAD)  # attached already
            if parent == name or name in self.mass_ancestors(parent):
                tags.append(BAD)  # a cycle
        kwargs = self.draw_geometry(data, name, parent, tags)
        ok, _ = self.mut(
            f"attach_mass_body({name!r}, {parent!r}, **{kwargs!r})",
            lambda w: w.attach_mass_body(name, parent, **kwargs),
            worst(*tags),
        )
        if ok:
            self.mass_bodies[name]["parent"] = parent

    @rule(data=st.data())
    def detach_mass_body(self, data):
        everything = set(self.mass_bodies) | set(self.bodies)
        name = self.pick(data, "mass_body", self.mass_bodies)
        tags = [name_tag_for_lookup(name, everything)]
        if has(self.bodies, name) or (has(self.mass_bodies, name) and self.mass_bodies[name]["parent"] is None):
            tags.append(BAD)
        ok, _ = self.mut(f"detach_mass_body({name!r})", lambda w: w.detach_mass_body(name), worst(*tags))
        if ok:
            self.mass_bodies[name]["parent"] = None

    @rule(data=st.data())
    def remove_mass_body(self, data):
        everything = set(self.mass_bodies) | set(self.bodies)
        name = self.pick(data, "mass_body", self.mass_bodies)
        tags = [name_tag_for_lookup(name, everything)]
        if has(self.bodies, name):
            tags.append(BAD)
        elif has(self.mass_bodies, name) and (
            self.mass_bodies[name]["parent"] is not None or any(i["parent"] == name for i in self.mass_bodies.values())
        ):
            tags.append(BAD)  # attached to something
        ok, _ = self.mut(f"remove_mass_body({name!r})", lambda w: w.remove_mass_body(name), worst(*tags))
        if ok:
            del self.mass_bodies[name]

    # states

    def setter_target(self, data):
        frames = self.frame_names()
        body = self.pick_body(data)
        frame = self.pick_frame(data, likely=self.tree_frames(body))
        tags = [name_tag_for_lookup(body, self.bodies), name_tag_for_lookup(frame, frames)]
        if worst(*tags) == GOOD and frame not in self.tree_frames(body):
            tags.append(BAD)  # not a body frame of the body's tree
        return body, frame, tags

    @rule(data=st.data())
    def set_item(self, data):
        body, frame, tags = self.setter_target(data)
        which = data.draw(SETTERS, label="setter")
        if which == "set_attitude":
            forms = data.draw(ATTITUDE_FORMS, label="attitude forms")
            kwargs = draw_orientation(data, forms, tags)
            if not forms:
                tags.append(BAD)  # exactly one form
            call = lambda w: w.set_attitude(body, frame, **kwargs)  # noqa: E731
            label = f"set_attitude({body!r}, {frame!r}, **{kwargs!r})"
        else:
            t, value = data.draw(VECTOR, label="value")
            tags.append(t)
            call = lambda w: getattr(w, which)(body, frame, value)  # noqa: E731
            label = f"{which}({body!r}, {frame!r}, {value!r})"
        self.touched(body, self.mut(label, call, worst(*tags))[0])

    @rule(data=st.data())
    def set_state(self, data):
        body, frame, tags = self.setter_target(data)
        t, items = data.draw(STATE_ITEMS, label="items")
        tags.append(t)
        named = item_set(items) if t == GOOD else set()
        mismatch = data.draw(COUNTS[9], label="mismatch") == 9
        kwargs = {}
        for item, key, strategy in [
            ("position", "position", VECTOR),
            ("velocity", "velocity", VECTOR),
            ("rate", "ang_vel", VECTOR),
        ]:
            if (item in named) != (mismatch and data.draw(BOOLEANS, label=f"flip {item}")):
                vt, kwargs[key] = data.draw(strategy, label=key)
                tags.append(vt)
                if item not in named:
                    tags.append(BAD)
            elif item in named:
                tags.append(BAD)
        if "attitude" in named:
            forms = data.draw(ATTITUDE_FORMS, label="attitude forms")
            kwargs.update(draw_orientation(data, forms, tags))
            if not forms:
                tags.append(BAD)
        ok, _ = self.mut(
            f"set_state({body!r}, {frame!r}, {items!r}, **{kwargs!r})",
            lambda w: w.set_state(body, frame, items, **kwargs),
            worst(*tags),
        )
        self.touched(body, ok)

    @rule(data=st.data())
    def set_state_source(self, data):
        body, frame, tags = self.setter_target(data)
        t, items = data.draw(STATE_ITEMS, label="items")
        ok, _ = self.mut(
            f"set_state_source({body!r}, {frame!r}, {items!r})",
            lambda w: w.set_state_source(body, frame, items),
            worst(t, *tags),
        )
        self.touched(body, ok)

    @rule(data=st.data())
    def give_full_state(self, data):
        """A valid full state on one body frame, propagated: bodies that can fly."""
        if not self.bodies:
            return
        body = self.pick_body(data)
        if not has(self.bodies, body):
            return
        frames = self.body_frames_of(body)
        frame = frames[data.draw(INDEX, label="frame") % len(frames)]
        state = data.draw(FULL_STATES, label="state")
        ok, _ = self.mut(
            f"set_state({body!r}, {frame!r}, 'all', **{state!r})",
            lambda w: w.set_state(body, frame, "all", **state),
            GOOD,
        )
        self.touched(body, ok)
        if self.mut(f"propagate_state({body!r})", lambda w: w.propagate_state(body), GOOD)[0]:
            self.propagated(body, f"propagate_state({body!r})")

    @rule(data=st.data())
    def propagate(self, data):
        body = self.pick_body(data)
        tag = name_tag_for_lookup(body, self.bodies)
        if data.draw(BOOLEANS, label="full"):
            ok, _ = self.mut(f"propagate_state({body!r})", lambda w: w.propagate_state(body), tag)
            if ok:
                self.propagated(body, f"propagate_state({body!r})")
            return
        # propagate_full_state keeps its partial propagation when it raises (documented):
        # the World must then equal its twin after propagate_state.
        label = f"propagate_full_state({body!r})"
        try:
            self.w.propagate_full_state(body)
        except Exception as e:
            event(f"propagate_full_state: {type(e).__name__}")
            surrogate = isinstance(e, UnicodeEncodeError) and e.reason == "surrogates not allowed"
            if not (
                isinstance(e, dynbody.DynbodyError) or (tag in (TYPE, LOOSE) and type(e) is TypeError) or surrogate
            ):
                raise CallFailure(f"{label} raised {type(e).__name__}: {e}") from e
            if tag == GOOD and isinstance(e, dynbody.IncompleteStateError):
                self.twin.propagate_state(body)
            self.snap = world_snapshot(self.w)
            self.compare_twin(f"{label}, which raised {type(e).__name__}({e})")
            return
        event("propagate_full_state: ok")
        assert tag == GOOD, f"{label} accepted an invalid argument"
        self.twin.propagate_full_state(body)
        self.snap = world_snapshot(self.w)
        self.compare_twin(label)
        self.propagated(body, label)

    @rule(data=st.data())
    def switch_integration_frame(self, data):
        body = self.pick_body(data)
        frame = self.pick_frame(data, likely=self.inertial_frames())
        tags = [name_tag_for_lookup(body, self.bodies), name_tag_for_lookup(frame, self.frame_names())]
        if has(self.bodies, body) and has(self.all_body_frames(), frame):
            tags.append(BAD)
        ok, _ = self.mut(
            f"switch_integration_frame({body!r}, {frame!r})",
            lambda w: w.switch_integration_frame(body, frame),
            worst(*tags),
        )
        if ok:
            for b in self.tree_of(body):
                assert self.w.integration_frame(b) == frame

    # time

    def step_allowed(self):
        allowed = set()
        for info in self.bodies.values():
            if info["derivative"]:
                allowed.update(DERIVATIVES[info["derivative"]][1])
        return tuple(allowed)

    @rule(data=st.data())
    def step(self, data):
        tag, seconds = data.draw(STEP_SECONDS, label="seconds")
        before = self.w.time_nanoseconds
        ok, _ = self.mut(f"step({seconds!r})", lambda w: w.step(seconds), tag, self.step_allowed())
        if ok:
            assert self.w.time_nanoseconds == before + nanoseconds(seconds)
            self.check_body_geometry(f"step({seconds!r})")

    @rule(data=st.data())
    def run(self, data):
        tag, (duration, step) = data.draw(RUN_ARGS, label="duration, step")
        label = f"run({duration!r}, {step!r})"
        start = self.w.time_nanoseconds
        try:
            taken = self.w.run(duration, step)
        except Exception as e:
            event(f"run: {type(e).__name__}")
            self.failed_run(label, e, tag, start, duration, step)
            return
        event("run: ok")
        assert tag not in (BAD, TYPE), f"{label} accepted an invalid argument"
        assert self.twin.run(duration, step) == taken
        assert self.w.time_nanoseconds == start + nanoseconds(duration)
        assert taken == (math.ceil(duration / step) if duration > 0 else 0), f"{label} took {taken} steps"
        self.snap = world_snapshot(self.w)
        self.compare_twin(label)
        if taken:
            self.check_body_geometry(label)

    def failed_run(self, label, e, tag, start, duration, step):
        allowed = self.step_allowed()
        if not (isinstance(e, (dynbody.DynbodyError, *allowed)) or (tag in (TYPE, LOOSE) and type(e) is TypeError)):
            raise CallFailure(
                f"{label} raised {type(e).__module__}.{type(e).__qualname__}, not a DynbodyError: {e}"
            ) from e
        # the World keeps the last completed step: replay the steps on the twin until one fails
        if self.w.time_nanoseconds != start:
            assert tag in (GOOD, EDGE), f"{label} with an invalid argument advanced the clock"
            end = start + nanoseconds(duration)
            h = nanoseconds(step)
            while self.twin.time_nanoseconds < end:
                try:
                    self.twin.step(min(h, end - self.twin.time_nanoseconds) / 1e9)
                except Exception as twin_error:
                    assert type(twin_error) is type(e), f"{label}: the run raised {e!r}, its replay {twin_error!r}"
                    break
            else:
                raise CallFailure(f"{label} raised {e!r} but its replay step by step did not")
        after = world_snapshot(self.w)
        if self.w.time_nanoseconds == start and after != self.snap:
            raise CallFailure(
                f"{label} raised {type(e).__name__}({e}) at its first step but changed the World:\n"
                + snapshot_diff(self.snap, after)
            )
        self.snap = after
        self.compare_twin(f"{label}, which raised {type(e).__name__}({e})")

    @rule(data=st.data())
    def set_integrator(self, data):
        tag, name = data.draw(INTEGRATORS, label="name")
        if tag == GOOD and data.draw(COUNTS[3], label="reset") == 3:
            self.mut("reset_integrators()", lambda w: w.reset_integrators(), GOOD)
            return
        ok, _ = self.mut(f"set_integrator({name!r})", lambda w: w.set_integrator(name), tag)
        if ok:
            assert self.w.integrator == name

    @rule(data=st.data())
    def set_epoch(self, data):
        tag, epoch = data.draw(EPOCHS, label="epoch")
        ok, _ = self.mut(f"set_epoch({epoch!r})", lambda w: w.set_epoch(epoch), tag)
        if ok:
            assert self.w.time_nanoseconds == 0 and self.w.epoch == (
                epoch if isinstance(epoch, dynbody.Epoch) else dynbody.Epoch(epoch)
            )

    @rule(data=st.data())
    def set_gravity(self, data):
        tag, (kind, kwargs) = data.draw(GRAVITY, label="gravity")
        self.mut(f"set_gravity({kind!r}, **{kwargs!r})", lambda w: w.set_gravity(kind, **kwargs), tag)

    @rule(data=st.data())
    def set_user_states(self, data):
        body = self.pick_body(data)
        t, initial = data.draw(USER_STATE_INITIAL, label="initial")
        kind = data.draw(DERIVATIVE_NAMES, label="derivative")
        function = DERIVATIVES[kind][0]
        ok, _ = self.mut(
            f"set_user_states({body!r}, {initial!r}, {kind})",
            lambda w: w.set_user_states(body, initial, function),
            worst(t, name_tag_for_lookup(body, self.bodies)),
        )
        if ok:
            self.bodies[body]["derivative"] = kind
            assert self.w.user_states(body) == [float(x) for x in initial]

    # loads

    @rule(data=st.data())
    def add_load(self, data):
        body = self.pick_body(data)
        loads = self.bodies[body]["loads"] if has(self.bodies, body) else {}
        name = self.pick(data, "name", loads, new=True)
        kind = data.draw(LOAD_KINDS, label="kind")
        ct, category = data.draw(LOAD_CATEGORIES, label="category")
        tags = [name_tag_for_lookup(body, self.bodies), name_tag_for_new(name, loads), ct]
        if kind == "wrench":
            kwargs = self.draw_values(
                data, [("force", VECTOR, True), ("point", VECTOR, True), ("torque", VECTOR, 1)], tags
            )
            call = lambda w: w.add_wrench(body, name, category=category, **kwargs)  # noqa: E731
            label = f"add_wrench({body!r}, {name!r}, category={category!r}, **{kwargs!r})"
        else:
            t, value = data.draw(VECTOR, label="value")
            tags.append(t)
            call = lambda w: getattr(w, f"add_{kind}")(body, name, value, category)  # noqa: E731
            label = f"add_{kind}({body!r}, {name!r}, {value!r}, {category!r})"
        ok, _ = self.mut(label, call, worst(*tags))
        if ok:
            loads[name] = kind

    @rule(data=st.data())
    def set_load(self, data):
        with_loads = [b for b, info in self.bodies.items() if info["loads"]]
        body = self.pick(data, "body", with_loads or self.bodies)
        loads = self.bodies[body]["loads"] if has(self.bodies, body) else {}
        name = self.pick(data, "name", loads)
        kind = data.draw(LOAD_CHANGES, label="kind")
        tags = [name_tag_for_lookup(body, self.bodies), name_tag_for_lookup(name, loads)]
        if kind == "active":
            t, active = data.draw(BOOLS, label="active")
            tags.append(t)
            self.mut(
                f"set_load_active({body!r}, {name!r}, {active!r})",
                lambda w: w.set_load_active(body, name, active),
                worst(*tags),
            )
            return
        if has(loads, name) and loads[name] != kind:
            tags.append(BAD)  # not a load of that kind
        if kind == "wrench":
            kwargs = self.draw_values(data, [("force", VECTOR, 1), ("point", VECTOR, 1), ("torque", VECTOR, 1)], tags)
            self.mut(
                f"set_wrench({body!r}, {name!r}, **{kwargs!r})",
                lambda w: w.set_wrench(body, name, **kwargs),
                worst(*tags),
            )
        else:
            t, value = data.draw(VECTOR, label="value")
            tags.append(t)
            self.mut(
                f"set_{kind}({body!r}, {name!r}, {value!r})",
                lambda w: getattr(w, f"set_{kind}")(body, name, value),
                worst(*tags),
            )

    # environment

    @rule(data=st.data())
    def set_environment(self, data):
        tag, planets = data.draw(PLANETS, label="planets")
        if self.environment:
            tag = worst(tag, BAD)  # one environment per World
        ok, _ = self.mut(f"set_environment({planets!r})", lambda w: w.set_environment(planets), tag)
        if ok:
            self.environment = True
            for f in self.frame_names():
                if f not in self.inertial and f not in self.all_body_frames():
                    self.inertial[f] = f.endswith(".inertial")

    @rule(data=st.data())
    def set_gravity_control(self, data):
        body = self.pick_body(data)
        source = self.pick(data, "source", self.w.planet_names())
        options = data.draw(GRAVITY_CONTROL, label="options")
        tags = [name_tag_for_lookup(body, self.bodies), name_tag_for_lookup(source, self.w.planet_names())]
        if data.draw(BOOLEANS, label="one or all"):
            self.mut(
                f"set_gravity_control({body!r}, {source!r}, **{options!r})",
                lambda w: w.set_gravity_control(body, source, **options),
                worst(*tags),
            )
        else:
            controls = [dict(options, source=source)]
            gradient_torque = data.draw(BOOLEANS, label="gradient_torque")
            self.mut(
                f"set_gravity_controls({body!r}, {controls!r}, {gradient_torque})",
                lambda w: w.set_gravity_controls(body, controls, gradient_torque),
                worst(*tags),
            )

    @rule(data=st.data())
    def set_gravity_gradient_torque(self, data):
        body = self.pick_body(data)
        t, on = data.draw(BOOLS, label="on")
        self.mut(
            f"set_gravity_gradient_torque({body!r}, {on!r})",
            lambda w: w.set_gravity_gradient_torque(body, on),
            worst(t, name_tag_for_lookup(body, self.bodies)),
        )

    # body actions

    @rule(data=st.data())
    def initialize_state(self, data):
        body = self.pick_body(data)
        frame = self.pick(data, "frame", [*self.frame_names(), "composite_body", "structure", "core_body"])
        reference = self.pick_frame(data, "reference")
        tags = [name_tag_for_lookup(body, self.bodies), name_tag_for_lookup(reference, self.frame_names())]
        tags.append(TYPE if not isinstance(frame, str) else GOOD)
        spec = {"body": body, "frame": frame, "reference": reference}
        kind = data.draw(INITIAL_VALUES, label="values")
        if kind in ("translational", "full"):
            spec.update(self.draw_values(data, [("position", VECTOR, True), ("velocity", VECTOR, True)], tags))
        if kind in ("rotational", "full"):
            spec.update(draw_orientation(data, [data.draw(ATTITUDE_FORM, label="form")], tags))
            spec.update(self.draw_values(data, [("ang_vel", VECTOR, True)], tags))
        if kind == "unknown key":
            spec["colour"] = "red"
            tags.append(BAD)
        if kind == "no values":
            tags.append(BAD)
        spec = spec_attitude(spec)
        if data.draw(BOOLEANS, label="as an action"):
            actions = [{"name": "init", "initialize": spec}]
            self.mut(f"apply_actions({actions!r})", lambda w: w.apply_actions(actions), worst(*tags))
        else:
            self.mut(f"initialize({spec!r})", lambda w: w.initialize(spec), worst(*tags))

    @rule(data=st.data())
    def apply_actions(self, data):
        """Mass and attach actions (the state actions are initialize_state's), one or two, with
        a duplicate name or an unknown key sometimes."""
        tags, actions = [], []
        for i in range(1 + data.draw(COUNTS[1], label="two actions")):
            if data.draw(BOOLEANS, label="mass or attach"):
                t, props = data.draw(MASS_PROPERTIES, label="properties")
                body = self.pick_body(data)
                tags += [t, name_tag_for_lookup(body, self.bodies)]
                actions.append({"name": f"m{i}", "set_mass": {"body": body, **spec_mass(props)}})
            else:
                child, parent = self.pick_body(data, "child"), self.pick_body(data, "parent")
                tags += self.attach_tags(child, parent)
                if worst(*tags) == GOOD and self.w.parent_body(child) is not None:
                    tags.append(BAD)
                geometry = self.draw_geometry(data, child, parent, tags)
                attach = {"child": child, "parent": parent, **spec_attitude(geometry, key="orientation")}
                actions.append({"name": f"a{i}", "attach": attach})
        fault = 9 - data.draw(COUNTS[9], label="fault")
        if fault == 0:
            actions.append(dict(actions[0]))  # a duplicate name
            tags.append(BAD)
        elif fault == 1:
            actions[0]["colour"] = "red"
            tags.append(BAD)
        self.mut(f"apply_actions({actions!r})", lambda w: w.apply_actions(actions), worst(*tags))

    @rule(data=st.data())
    def set_orientation_update_interval(self, data):
        tag, seconds = data.draw(INTERVALS, label="seconds")
        if not self.environment:
            tag = worst(tag, BAD)  # no environment
        self.mut(
            f"set_orientation_update_interval({seconds!r})", lambda w: w.set_orientation_update_interval(seconds), tag
        )

    # queries

    @rule(data=st.data())
    def query(self, data):
        what = data.draw(WORLD_QUERIES, label="query")
        frames = self.frame_names()
        a = self.pick(
            data,
            "a",
            frames
            if what in ("state", "relative_state", "frame_parent", "initialized_items", "frame_derivatives")
            else self.bodies,
        )
        b = self.pick_frame(data, "b")
        if what in ("planet_mu", "planet_frames"):
            a = self.pick(data, "planet", self.w.planet_names())
        pool = (
            frames
            if what in ("state", "relative_state", "frame_parent", "initialized_items", "frame_derivatives")
            else self.bodies
        )
        if what in ("planet_mu", "planet_frames"):
            pool = self.w.planet_names()
        tag = name_tag_for_lookup(a, pool)
        if what == "relative_state":
            tag = worst(tag, name_tag_for_lookup(b, frames))
        if what == "initialized_items" and tag == GOOD and a not in self.all_body_frames():
            tag = BAD
        call = (lambda w: w.relative_state(a, b)) if what == "relative_state" else (lambda w: getattr(w, what)(a))
        ok, result = self.ask(f"{what}({a!r}{', ' + repr(b) if what == 'relative_state' else ''})", call, tag)
        if ok and what == "relative_state" and a == b:
            assert_identity(f"relative_state({a!r}, {a!r})", result)

    # invariants

    @invariant()
    def world_is_consistent(self):
        w = self.w
        frames = w.frame_names()
        assert len(set(frames)) == len(frames)
        for f in frames:
            parent = w.frame_parent(f)
            assert parent is None or parent in frames, f"parent {parent!r} of {f!r} is not a frame"
            assert_unit_state(f"state of {f!r}", w.state(f))
            if parent is None:
                assert_identity(f"root frame {f!r}", w.state(f))
        bodies = w.bodies()
        assert sorted(bodies) == sorted(self.bodies), f"bodies {bodies} != model {sorted(self.bodies)}"
        for b, info in self.bodies.items():
            assert w.body_frames(b) == self.body_frames_of(b)
            root = w.root_body(b)
            for f in self.body_frames_of(b):
                assert w.frame_parent(f) == w.integration_frame(root), (
                    f"{f!r} is not under its tree's integration frame"
                )
            assert w.integration_frame(b) == w.integration_frame(root)
            for c in w.child_bodies(b):
                assert w.parent_body(c) == b
            assert [(x.name, x.kind) for x in w.loads(b)] == list(info["loads"].items())
            assert w.integrated_frame(b) in self.body_frames_of(b)
            states = w.user_states(b)
            assert (states is None) == (info["derivative"] is None)
            if states is not None:
                assert all(math.isfinite(x) for x in states), f"user states of {b!r} are not finite: {states}"
            collected = w.collected_loads(b)
            for total, part in (("total_force", "force"), ("total_torque", "torque")):
                parts = sum(
                    getattr(collected.category(c), part) for c in ("effector", "environmental", "non_transmitted")
                )
                if moderate(parts, limit=1e100):
                    assert np.allclose(
                        getattr(collected, total), parts, rtol=1e-12, atol=1e-12 * (1 + np.abs(parts).max())
                    )
            # composite mass: the body, its child bodies and the pure mass bodies on it
            core, comp = w.core(b), w.composite(b)
            assert_finite_properties(f"core of {b!r}", core)
            assert_finite_properties(f"composite of {b!r}", comp)
            parts = (
                [core.mass]
                + [w.composite(c).mass for c in w.child_bodies(b)]
                + [self.payload_mass(m) for m, i in self.mass_bodies.items() if i["parent"] == b]
            )
            assert math.isclose(comp.mass, math.fsum(parts), rel_tol=1e-12), (
                f"composite mass of {b!r}: {comp.mass} != sum {parts}"
            )
        assert w.time_nanoseconds >= 0
        assert math.isclose(w.time, w.time_nanoseconds / 1e9, rel_tol=1e-15, abs_tol=1e-18), (
            f"time {w.time} s is not {w.time_nanoseconds} ns"
        )

    def touched(self, body, ok):
        """After a setter: `body`'s tree may hold an item not propagated yet."""
        if ok:
            self.pending.update(self.tree_of(body))

    def propagated(self, body, label):
        tree = self.tree_of(body)
        self.pending.difference_update(tree)
        self.check_body_geometry(label, tree)

    def check_body_geometry(self, label, bodies=None):
        """Right after a propagation or a step, every fully initialized body (of `bodies`, without
        items set since its tree was last propagated) has its core_body and composite_body
        frames at its CoMs, in its body axes, rigidly on its structure."""
        w = self.w
        for b in self.bodies if bodies is None else bodies:
            if b in self.pending:
                continue
            frames = [f"{b}.{s}" for s in BODY_FRAME_SUFFIXES]
            if any(len(w.initialized_items(f)) != 4 for f in frames):
                continue
            core, comp = w.core(b), w.composite(b)
            structure = w.state(frames[0])
            if not moderate(structure.position, structure.velocity, structure.ang_vel, limit=1e4):
                continue
            for f, com in ((frames[1], core.center_of_mass), (frames[2], comp.center_of_mass)):
                if not moderate(com, limit=1e4):
                    continue
                rel = w.relative_state(f, frames[0])
                rate = 1.0 + float(np.abs(structure.ang_vel).max())
                scale = rate * (1.0 + float(np.abs(com).max()) + float(np.abs(structure.position).max()))
                scale += float(np.abs(structure.velocity).max())
                assert np.allclose(rel.position, com, rtol=0, atol=1e-9 * scale), (
                    f"after {label}: {f} is at {rel.position} on {frames[0]}, not at the CoM {com}"
                )
                assert np.allclose(rel.matrix, core.t_struct_body, rtol=0, atol=1e-9), (
                    f"after {label}: {f} axes are not the body axes"
                )
                assert np.allclose(rel.velocity, 0.0, rtol=0, atol=1e-9 * scale) and np.allclose(
                    rel.ang_vel, 0.0, rtol=0, atol=1e-12 * rate
                ), f"after {label}: {f} moves on {frames[0]}: {rel}"

    def payload_mass(self, name):
        return self.mass_bodies[name]["mass"] + sum(
            self.payload_mass(m) for m, i in self.mass_bodies.items() if i["parent"] == name
        )

    # the rules that build a World that flies, drawn more often
    add_body_again = add_body
    give_full_state_again = give_full_state
    step_again = step
    run_again = run
    attach_again = attach
    dock_again = dock
    add_load_again = add_load


WorldMachine.TestCase.settings = machine_settings(max_examples=60, steps=60)
test_world_machine = WorldMachine.TestCase


# --- regression tests of the bugs the machines found ----------------------------------------
# Each holds the minimal reproduction of one bug the machines found (all fixed): what it was
# is kept in its docstring.

_MASS = {"mass": 1.0, "center_of_mass": [0.0, 0.0, 0.0], "inertia": np.eye(3)}
_FULL = {
    "position": [0.0, 0.0, 0.0],
    "velocity": [0.0, 0.0, 0.0],
    "quaternion": [1.0, 0.0, 0.0, 0.0],
    "ang_vel": [0.0, 0.0, 0.0],
}


def test_regression_surrogate_names():
    """Was: a lone surrogate in a name raised UnicodeEncodeError, not a DynbodyError. Kept as
    the documented behaviour (dynbody.errors): such a str cannot be encoded as UTF-8, so
    Python's own UnicodeEncodeError (a ValueError) is raised by the argument conversion
    before the engine runs, with a note naming the argument; nothing changes."""
    t = dynbody.FrameTree()
    t.add_frame("root")
    before = frame_tree_snapshot(t)
    for call in (lambda: t.add_frame("\ud800"), lambda: t.state("\ud800")):
        with pytest.raises(UnicodeEncodeError, match="surrogates not allowed") as raised:
            call()
        assert "while processing 'name'" in getattr(raised.value, "__notes__", [""])[0]
    assert frame_tree_snapshot(t) == before
    m = dynbody.MassTree()
    with pytest.raises(UnicodeEncodeError):
        m.add_body("\ud800", **_MASS)
    assert m.names() == []
    w = dynbody.World()
    with pytest.raises(UnicodeEncodeError):
        w.add_frame("a\udfffb")
    assert w.frame_names() == []


def test_regression_overflow_error():
    """Was: a float argument given as an int beyond the float range raises OverflowError,
    not a DynbodyError or TypeError (PyO3's f64 extraction of mass, seconds, mu; arrays map
    it to TypeError)"""
    m = dynbody.MassTree()
    with pytest.raises((dynbody.DynbodyError, TypeError)):
        m.add_body("a", **dict(_MASS, mass=10**400))
    w = dynbody.World()
    with pytest.raises((dynbody.DynbodyError, TypeError)):
        w.step(10**400)
    with pytest.raises((dynbody.DynbodyError, TypeError)):
        w.set_gravity("point_mass", mu=10**400)


def test_regression_composite_overflow():
    """Was: an attachment whose composite overflows (finite, huge CoM or pose) is accepted
    and the composite inertia becomes NaN (mass/composite.rs combine() does not check;
    mass/attach.rs link())"""
    m = dynbody.MassTree()
    m.add_body("a", **_MASS)
    m.add_body("b", **_MASS)
    with pytest.raises(dynbody.NonFiniteError):
        m.attach("b", "a", position=[1e300, 0.0, 0.0])
    assert np.all(np.isfinite(m.composite("a").inertia))
    assert m.parent("b") is None


def test_regression_mated_pose_overflow():
    """Was: attach_by_points of points whose mated pose overflows stores an infinite
    structure pose (mass/point.rs mated_pose() is not validated; mass/attach.rs
    attach_by_points())"""
    m = dynbody.MassTree()
    m.add_body("a", **_MASS)
    m.add_body("b", **_MASS)
    m.add_point("a", "p", position=[1.7e308, 0.0, 0.0])
    m.add_point("b", "q", position=[1.7e308, 0.0, 0.0])
    with pytest.raises(dynbody.NonFiniteError):
        m.attach_by_points("b", "q", "a", "p")
    assert m.parent("b") is None


@pytest.mark.parametrize("scale", [1e-120, 1e300])
def test_regression_inertia_inverse(scale):
    """Was: a positive-definite inertia whose determinant under- or overflows (1e-120 or
    1e300 kg m2) is accepted with inverse_inertia all zeros (torques do nothing) or NaN
    (math/inertia.rs InertiaTensor::inverse: cofactors over the determinant, and its
    'unreachable' zero fallback)"""
    m = dynbody.MassTree()
    try:
        m.add_body("a", **dict(_MASS, inertia=np.eye(3) * scale))
    except dynbody.InvalidInertiaError:
        pytest.fail("a diagonal positive inertia is valid at any scale a float holds")
    core = m.core("a")
    assert np.allclose(core.inverse_inertia @ core.inertia, np.eye(3))


def test_regression_reparent_overflow():
    """Was: reparent(preserve_world_state=True) stores an infinite state when the relative
    state overflows (frame/tree.rs reparent() assigns relative_state()'s result without
    set_state's check)"""
    t = dynbody.FrameTree()
    t.add_frame("root")
    t.add_frame("a", "root")
    t.add_frame("b", "root")
    t.set_state("a", position=[1.7e308, 0.0, 0.0])
    t.set_state("b", position=[-1.7e308, 0.0, 0.0])
    with pytest.raises(dynbody.NonFiniteError):
        t.reparent("b", "a")
    assert t.parent("b") == "root" and np.all(np.isfinite(t.state("b").position))


def test_regression_switch_integration_frame_overflow():
    """Was: switch_integration_frame stores infinite body-frame states when the new relative
    state overflows (body/frame_switch.rs writes relative_state()'s result through state_mut
    unchecked)"""
    w = dynbody.World()
    w.add_frame("I", inertial=True)
    w.add_frame("F", "I", inertial=True)
    w.set_frame_state("F", position=[1.7e308, 0.0, 0.0])
    w.add_body("b", integration_frame="I", **_MASS)
    w.set_state("b", "b.structure", "all", **dict(_FULL, position=[-1.7e308, 0.0, 0.0]))
    w.propagate_full_state("b")
    with pytest.raises(dynbody.NonFiniteError):
        w.switch_integration_frame("b", "F")
    assert w.integration_frame("b") == "I" and np.all(np.isfinite(w.state("b.structure").position))


def test_regression_vehicle_point_overflow():
    """Was: register_vehicle_point on a body with a state gives the new frame an infinite
    state when it overflows (body/create.rs: propagate_items_from_integrated() does not
    check)"""
    w = dynbody.World()
    w.add_frame("I", inertial=True)
    w.add_body("b", integration_frame="I", **_MASS)
    w.add_mass_point("b", "p", position=[1.7e308, 0.0, 0.0])
    w.set_state("b", "b.structure", "all", **dict(_FULL, position=[1.7e308, 0.0, 0.0]))
    w.propagate_full_state("b")
    with pytest.raises(dynbody.NonFiniteError):
        w.register_vehicle_point("b", "p")
    assert w.body_frames("b") == ["b.structure", "b.core_body", "b.composite_body"]


def test_regression_step_past_the_clock_span():
    """Was: a step that would take the clock past the supported span of epochs raises
    TimeError after the new states are committed: the bodies move, the clock does not
    (sim/step.rs World::step commits, then calls clock.advance()?)"""
    w = dynbody.World()
    w.add_frame("I", inertial=True)
    w.add_body("b", integration_frame="I", **_MASS)
    w.set_state("b", "b.structure", "all", **dict(_FULL, velocity=[1.0, 0.0, 0.0]))
    w.propagate_full_state("b")
    with pytest.raises(dynbody.TimeError):
        w.step(1e10 + 1.0)  # from the default epoch 2000-01-01, past 2200
    assert w.time == 0.0
    assert w.state("b.structure").position.tolist() == [0.0, 0.0, 0.0]


def test_regression_attach_in_flight_overflow():
    """Was: an attachment in flight whose conserved state overflows raises NonFiniteError
    after the trees are linked: the child stays attached (body/attach.rs World::attach calls
    link_bodies() before FrameState::new(...)? for the conserved state)"""
    w = dynbody.World()
    w.add_frame("I", inertial=True)
    for body, velocity in (("p", [1.0, 0.0, 0.0]), ("c", [0.0, 1.0, 0.0])):
        w.add_body(body, integration_frame="I", **_MASS)
        w.set_state(body, f"{body}.structure", "all", **dict(_FULL, velocity=velocity))
        w.propagate_full_state(body)
    with pytest.raises(dynbody.NonFiniteError):
        w.attach("c", "p", position=[0.0, 1e300, 0.0])
    assert w.parent_body("c") is None and w.child_bodies("p") == []
