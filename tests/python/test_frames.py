"""FrameTree and relative states against an independent numpy implementation.

Tolerances: the random trees have local positions ~1e3 m, velocities ~10 m/s and rates
~0.1 rad/s per axis, composed through up to 8 levels, so positions reach ~1e4 m and the
ω×r transport terms ~1e3 m/s. Each composition costs a few ulp (2.2e-16 relative) of the
largest magnitude involved: errors stay below ~1e-11 m and ~1e-12 m/s. The checks use
3e-8 m and 3e-10 m/s (1e-11 of the nominal scales 3e3 m, 30 m/s) — far below any wrong sign
or missing ω×r term, which would be off by O(1) of the scale.
"""

import dynbody
import numpy as np
import pytest
from reference_impl import State, compose, hamilton_matrix, inverse, random_unit_quaternion, relative_from_common

N_FRAMES = 9


def build_random_tree(seed):
    """A random tree: frame k's parent is one of frames 0..k-1. Returns the tree and, for each
    frame, its state relative to its parent (reference_impl.State) as set."""
    rng = np.random.default_rng(seed)
    tree = dynbody.FrameTree()
    local = {"f0": State.identity()}
    parents = {"f0": None}
    tree.add_frame("f0")
    for k in range(1, N_FRAMES):
        name = f"f{k}"
        parent = f"f{rng.integers(0, k)}"
        tree.add_frame(name, parent)
        q = random_unit_quaternion(rng)
        s = State(rng.normal(0, 1e3, 3), rng.normal(0, 10, 3), hamilton_matrix(q), rng.normal(0, 0.1, 3))
        tree.set_state(name, position=s.r, velocity=s.v, quaternion=q, ang_vel=s.w)
        local[name] = s
        parents[name] = parent
    return tree, local, parents


def in_root(name, local, parents):
    """State of `name` relative to f0, composed by hand along the path."""
    if parents[name] is None:
        return State.identity()
    return compose(in_root(parents[name], local, parents), local[name])


def assert_state_close(got, want: State, scale_r=3e3, scale_v=30.0):
    np.testing.assert_allclose(got.position, want.r, rtol=0, atol=1e-11 * scale_r)
    np.testing.assert_allclose(got.velocity, want.v, rtol=0, atol=1e-11 * scale_v)
    np.testing.assert_allclose(got.matrix, want.t, rtol=0, atol=1e-13)  # O(1) elements
    np.testing.assert_allclose(got.ang_vel, want.w, rtol=0, atol=1e-13)  # O(0.3) rad/s
    # The quaternion is the matrix's (up to the sign of q, which is the same attitude).
    np.testing.assert_allclose(hamilton_matrix(got.quaternion), got.matrix, atol=1e-14)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_relative_state_matches_independent_implementation(seed):
    tree, local, parents = build_random_tree(seed)
    names = list(local)
    for subject in names:
        for reference in names:
            want = relative_from_common(in_root(subject, local, parents), in_root(reference, local, parents))
            assert_state_close(tree.relative_state(subject, reference), want)


@pytest.mark.parametrize("seed", [3, 4])
def test_state_is_what_was_set_and_relative_state_to_parent_is_the_same(seed):
    tree, local, parents = build_random_tree(seed)
    for name, s in local.items():
        got = tree.state(name)
        np.testing.assert_array_equal(got.position, s.r)
        np.testing.assert_array_equal(got.velocity, s.v)
        np.testing.assert_array_equal(got.ang_vel, s.w)
        if parents[name] is not None:
            assert_state_close(tree.relative_state(name, parents[name]), s)


@pytest.mark.parametrize("seed", [5, 6])
def test_relative_state_is_the_inverse_of_the_reverse_relative_state(seed):
    tree, local, _ = build_random_tree(seed)
    names = list(local)
    rng = np.random.default_rng(seed)
    for _ in range(20):
        a, b = rng.choice(names, size=2, replace=False)
        assert_state_close(tree.relative_state(a, b), inverse(State.of(tree.relative_state(b, a))))


def test_relative_state_of_a_frame_to_itself_is_the_identity():
    tree, local, _ = build_random_tree(8)
    for name in local:
        s = tree.relative_state(name, name)
        np.testing.assert_array_equal(s.position, np.zeros(3))
        np.testing.assert_array_equal(s.velocity, np.zeros(3))
        np.testing.assert_allclose(s.matrix, np.eye(3), atol=1e-15)
        np.testing.assert_array_equal(s.ang_vel, np.zeros(3))


def test_point_fixed_in_a_rotating_frame_moves_with_omega_cross_r():
    # P turns about z at w relative to I; C sits at x = R in P, at rest in P.
    w, radius = 7.2921159e-5, 6.378137e6
    tree = dynbody.FrameTree()
    tree.add_frame("I", inertial=True)
    tree.add_frame("P", "I")
    tree.set_state("P", ang_vel=[0, 0, w])
    tree.add_frame("C", "P")
    tree.set_state("C", position=[radius, 0, 0])
    s = tree.relative_state("C", "I")
    # v = ω × r = [0, ωR, 0] (465.1 m/s); exact arithmetic on these inputs: 1e-12 m/s.
    np.testing.assert_allclose(s.velocity, [0, w * radius, 0], atol=1e-12)
    # Seen from the rotating frame, an inertially fixed point moves the other way.
    tree.add_frame("D", "I")
    tree.set_state("D", position=[radius, 0, 0])
    np.testing.assert_allclose(tree.relative_state("D", "P").velocity, [0, -w * radius, 0], atol=1e-12)
    np.testing.assert_allclose(tree.relative_state("D", "P").ang_vel, [0, 0, -w], atol=1e-20)


def test_reparent_preserving_world_state_keeps_every_relative_state():
    tree, local, parents = build_random_tree(11)
    moved = next(n for n in local if parents[n] not in (None, "f0") and not tree.children(n))
    before = {n: tree.relative_state(moved, n) for n in local}
    tree.reparent(moved, "f0")
    assert tree.parent(moved) == "f0"
    assert moved in tree.children("f0")
    for n, s in before.items():
        assert_state_close(tree.relative_state(moved, n), State.of(s))


def test_reparent_keeping_relative_state_keeps_the_numbers():
    tree, local, parents = build_random_tree(12)
    moved = next(n for n in local if parents[n] not in (None, "f0"))
    before = tree.state(moved)
    tree.reparent(moved, "f0", preserve_world_state=False)
    after = tree.state(moved)
    np.testing.assert_array_equal(after.position, before.position)
    np.testing.assert_array_equal(after.quaternion, before.quaternion)
    # and the frame moved: its state relative to f0 is now exactly the local one
    np.testing.assert_array_equal(tree.relative_state(moved, "f0").position, before.position)


def test_reparent_to_no_parent_makes_a_root():
    tree = dynbody.FrameTree()
    tree.add_frame("a")
    tree.add_frame("b", "a")
    tree.set_state("b", position=[1, 2, 3])
    tree.reparent("b", None, preserve_world_state=False)
    assert tree.parent("b") is None
    np.testing.assert_array_equal(tree.state("b").position, np.zeros(3))


def test_set_state_changes_only_what_is_given():
    tree = dynbody.FrameTree()
    tree.add_frame("a")
    tree.add_frame("b", "a")
    q = dynbody.left_quaternion_from_axis_angle([1, 1, 0], 0.3)
    tree.set_state("b", position=[1, 2, 3], velocity=[4, 5, 6], quaternion=q, ang_vel=[0.1, 0.2, 0.3])
    tree.set_state("b", velocity=[-1, -1, -1])
    s = tree.state("b")
    np.testing.assert_array_equal(s.position, [1, 2, 3])
    np.testing.assert_array_equal(s.velocity, [-1, -1, -1])
    np.testing.assert_allclose(s.quaternion, q, atol=1e-16)
    np.testing.assert_array_equal(s.ang_vel, [0.1, 0.2, 0.3])


def test_inputs_accept_tuples_arrays_and_integer_dtypes_and_outputs_are_copies():
    tree = dynbody.FrameTree()
    tree.add_frame("a")
    tree.add_frame("b", "a")
    tree.set_state("b", position=(1, 2, 3), velocity=np.array([1, 2, 3], dtype=np.int32))
    perm = np.eye(3)[:, [1, 2, 0]]  # a cyclic permutation: a proper rotation
    tree.set_state("b", matrix=np.asfortranarray(perm))  # column-major memory is read by index
    s = tree.state("b")
    assert s.position.dtype == np.float64 and s.position.shape == (3,)
    assert s.quaternion.shape == (4,) and s.matrix.shape == (3, 3)
    np.testing.assert_allclose(s.matrix, perm, atol=1e-15)
    s.position[0] = 99.0  # a copy: the tree is unchanged
    np.testing.assert_array_equal(tree.state("b").position, [1, 2, 3])


def test_tree_queries():
    tree = dynbody.FrameTree()
    tree.add_frame("root", inertial=True)
    tree.add_frame("z", "root")
    tree.add_frame("a", "root", inertial=True)
    tree.add_frame("z.child", "z")
    tree.add_frame("other_root")
    assert len(tree) == 5
    # depth first, roots alphabetically, children in the order attached
    assert tree.names() == ["other_root", "root", "z", "z.child", "a"]
    assert tree.parent("root") is None and tree.parent("z.child") == "z"
    assert tree.children("root") == ["z", "a"]
    assert tree.is_inertial("a") and not tree.is_inertial("z")
    assert "z.child" in tree and "nope" not in tree and 3 not in tree
    assert "5 frames" in repr(tree) and "'root'" in repr(tree)
    tree.remove_frame("z.child")
    assert tree.children("z") == [] and len(tree) == 4
    assert repr(tree.state("z")).startswith("FrameState(position=")
