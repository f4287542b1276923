"""MassTree: composite mass properties, mated-point attachment, detach and run-time mass
changes, against analytic results and an independent numpy implementation.

Tolerances. A double-precision operation is exact to half an ulp (1.1e-16 relative). The
composites here are sums over at most ten bodies of a few dozen products each (rotations,
parallel-axis terms), so the accumulated round-off is a few 1e-15 of the largest magnitude
involved. Comparisons are therefore relative to the scale of the quantity (the largest
element of a tensor, the length scale of a tree for a position): 1e-13 where the test
evaluates the same formula another way on O(1)–O(100) numbers, 1e-12 where the requirement asks for
it (force/torque pair, random tree). A wrong sign, a missing parallel-axis term or a
transposed rotation changes the result by O(1) of the scale, 1e12 times the tolerance.
Exact equality (==) is asserted where the engine's operations are deterministic functions of
the same inputs (attach then detach; a fuel burn versus the same tree built afresh).
"""

import math

import dynbody
import numpy as np
import pytest
from reference_impl import (
    elementary,
    euler_matrix,
    hamilton_matrix,
    point_mass_inertia,
    random_principal_moments,
    random_rotation,
    random_unit_quaternion,
)

FIELDS = ["mass", "center_of_mass", "t_struct_body", "inertia", "inverse_inertia", "inertia_in_structure_axes"]


def rel_err(actual, expected):
    """max |actual − expected| / max |expected| (0/0 counts as 0)."""
    actual, expected = np.asarray(actual, dtype=float), np.asarray(expected, dtype=float)
    scale = np.max(np.abs(expected))
    diff = np.max(np.abs(actual - expected))
    return diff / scale if scale > 0 else diff


def props_tuple(p):
    """Every field of a MassProperties as plain Python values (for exact comparison)."""
    return tuple(np.asarray(getattr(p, f)).ravel().tolist() if f != "mass" else p.mass for f in FIELDS)


def all_composites(tree):
    return {n: props_tuple(tree.composite(n)) for n in tree.names()}


def sphere(tree, name, mass, radius, center=(0.0, 0.0, 0.0), **axes):
    tree.add_body(name, mass=mass, center_of_mass=center, principal_moments=[0.4 * mass * radius**2] * 3, **axes)


# --- two spheres, explicit pose ---------------------------------------------------------------


def test_two_spheres_attached_by_an_explicit_pose_match_the_parallel_axis_theorem():
    m_a, r_a, m_b, r_b = 10.0, 1.0, 2.0, 0.5
    c_a = np.array([0.2, -0.1, 0.4])  # CoM of A in A's structure
    c_b = np.array([0.1, 0.2, 0.3])  # CoM of B in B's structure
    t_sb_a = euler_matrix("yaw_pitch_roll", [0.3, -0.2, 1.1])  # A's body axes
    position = np.array([3.0, -1.0, 0.5])  # B's structural origin in A's structure
    q = dynbody.left_quaternion_from_axis_angle([1.0, 2.0, -0.5], 0.9)
    t_ab = hamilton_matrix(q)  # T_A_B

    tree = dynbody.MassTree()
    sphere(tree, "A", m_a, r_a, c_a, body_euler=("yaw_pitch_roll", [0.3, -0.2, 1.1]))
    sphere(tree, "B", m_b, r_b, c_b)
    tree.attach("B", "A", position=position, quaternion=q)

    # Analytic: B's CoM in A's structure; total CoM; parallel-axis theorem
    # I = Σ [I_k + m_k (|d_k|² E − d_k d_kᵀ)], d_k = CoM_k − CoM (a sphere's own inertia is
    # the same in any axes); then into A's body axes, I_body = T_sb I_struct T_sbᵀ.
    rb_in_a = position + t_ab.T @ c_b
    mass = m_a + m_b
    com = (m_a * c_a + m_b * rb_in_a) / mass
    i_struct = np.zeros((3, 3))
    for m, r, c in [(m_a, r_a, c_a), (m_b, r_b, rb_in_a)]:
        d = c - com
        i_struct += 0.4 * m * r**2 * np.eye(3) + m * (d @ d * np.eye(3) - np.outer(d, d))
    i_body = t_sb_a @ i_struct @ t_sb_a.T

    comp = tree.composite("A")
    assert comp.mass == pytest.approx(mass, rel=1e-15)
    assert rel_err(comp.center_of_mass, com) < 1e-13
    assert rel_err(comp.inertia, i_body) < 1e-13
    assert rel_err(comp.inertia_in_structure_axes, i_struct) < 1e-13
    assert rel_err(comp.inverse_inertia, np.linalg.inv(i_body)) < 1e-13
    assert rel_err(comp.principal_moments, np.linalg.eigvalsh(i_body)) < 1e-13
    np.testing.assert_array_equal(comp.t_struct_body, tree.core("A").t_struct_body)  # core body axes
    # The child's composite is its core (nothing under it); the pose is as given.
    assert props_tuple(tree.composite("B")) == props_tuple(tree.core("B"))
    pos, mat = tree.structure_pose("B")
    np.testing.assert_array_equal(pos, position)
    assert rel_err(mat, t_ab) < 1e-15


# --- JEOD's force/torque pair (spec Test DynBody_3) --------------------------------------------

R1, RHO1, LAM, R2, RHO2 = 5.0, 36.8, 41.0 / 23.0, 1.0, 1000.0
M1 = 4.0 / 3.0 * math.pi * RHO1 * LAM * R1**3
IXX1 = 0.2 * M1 * (1.0 + LAM) * R1**2
IZZ1 = 0.4 * M1 * LAM * R1**2
M2 = 4.0 / 3.0 * math.pi * RHO2 * R2**3
I2 = 0.4 * M2 * R2**2
PORT = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]  # T_struct_point rows
YAW_180 = ("yaw_pitch_roll", [math.pi, 0.0, 0.0])  # 180° in radians


def force_torque_pair():
    tree = dynbody.MassTree()
    tree.add_body("body1", mass=M1, center_of_mass=[0, 0, 5], inertia=np.diag([IXX1, IXX1, IZZ1]), body_euler=YAW_180)
    tree.add_point("body1", "port", position=[0, 0, 10], matrix=PORT)
    tree.add_body("body2", mass=M2, center_of_mass=[0, 0, 1], inertia=np.diag([I2, I2, I2]), body_euler=YAW_180)
    tree.add_point("body2", "port", position=[0, 0, 2], matrix=PORT)
    return tree


def test_force_torque_pair_composite_is_spherical():
    tree = force_torque_pair()
    tree.attach_by_points("body2", "port", "body1", "port")
    mass_c = M1 + M2
    comp = tree.composite("body1")
    assert comp.mass == pytest.approx(mass_c, rel=1e-15)

    # λ was chosen so that the composite is spherical: all three principal moments equal
    # Izz1 + Izz2 (the z axis passes through both CoMs, so no parallel-axis term there).
    moments = comp.principal_moments
    assert (moments[2] - moments[0]) / moments[2] < 1e-12
    assert rel_err(moments, [IZZ1 + I2] * 3) < 1e-12
    assert rel_err(comp.inertia, (IZZ1 + I2) * np.eye(3)) < 1e-12

    # Mated ports: body2's structure sits at [0, 0, 12], turned 180° about body1's y axis.
    pos, mat = tree.structure_pose("body2")
    assert rel_err(pos, [0, 0, 12]) < 1e-14
    assert np.max(np.abs(mat - np.diag([-1.0, 1.0, -1.0]))) < 1e-15

    # Composite CoM on body1's structural z axis at (5 m1 + 11 m2)/(m1 + m2) ...
    zc = (5.0 * M1 + 11.0 * M2) / mass_c
    assert rel_err(comp.center_of_mass, [0, 0, zc]) < 1e-12
    # ... and body2's CoM (its [0, 0, 1] mapped through its pose) at m1/(m1+m2)·(r1+r2) from it.
    rb2 = pos + mat.T @ tree.core("body2").center_of_mass
    assert rel_err(rb2, [0, 0, 11]) < 1e-14
    assert np.linalg.norm(rb2 - comp.center_of_mass) == pytest.approx(M1 / mass_c * (R1 + R2), rel=1e-12)

    # Detach restores body1's composite to its core exactly; re-attaching gives the same bits.
    attached = props_tuple(comp)
    tree.detach("body2")
    assert props_tuple(tree.composite("body1")) == props_tuple(tree.core("body1"))
    tree.attach_by_points("body2", "port", "body1", "port")
    assert props_tuple(tree.composite("body1")) == attached


def test_body_axes_from_euler_are_the_jeod_transformation_matrix():
    tree = force_torque_pair()
    t = tree.core("body1").t_struct_body
    assert np.max(np.abs(t - np.diag([-1.0, -1.0, 1.0]))) < 1e-15
    # inertia_in_structure_axes = Tᵀ I T: a 180° yaw leaves diag(Ixx, Ixx, Izz) unchanged.
    assert rel_err(tree.core("body1").inertia_in_structure_axes, np.diag([IXX1, IXX1, IZZ1])) < 1e-15


def test_mated_points_face_each_other_for_random_point_frames():
    """The child's point frame is the parent's point frame turned 180° about its z axis, and
    the two points coincide, whatever the point orientations."""
    rng = np.random.default_rng(7)
    for k in range(20):
        tree = dynbody.MassTree()
        sphere(tree, "p", 5.0, 1.0)
        sphere(tree, "c", 1.0, 0.5)
        pp, cp = rng.normal(size=3), rng.normal(size=3)
        qp, qc = random_unit_quaternion(rng), random_unit_quaternion(rng)
        tree.add_point("p", "dock", position=pp, quaternion=qp)
        tree.add_point("c", "dock", position=cp, quaternion=qc)
        tree.attach_by_points("c", "dock", "p", "dock")
        r, t_pc = tree.structure_pose("c")  # child structure in parent structure
        # The child point, mapped into the parent's structure, is the parent point.
        assert np.max(np.abs(r + t_pc.T @ cp - pp)) < 1e-14, k
        # T_ps_cp = T_cs_cp · T_ps_cs = T_z(π) · T_ps_pp.
        t_ps_cp = hamilton_matrix(qc) @ t_pc
        assert np.max(np.abs(t_ps_cp - elementary(2, math.pi) @ hamilton_matrix(qp))) < 1e-14, k


# --- random tree against a direct numpy sum ----------------------------------------------------

N_BODIES = 10


def build_random_mass_tree(seed):
    """Ten bodies with random core properties (given in every accepted form) attached into a
    random tree by random poses (matrix, quaternion, identity or mated points). Returns the
    tree and the model: per body (mass, CoM, T_struct_body, inertia about the CoM in
    structural axes) and per attached body (parent, position, T_parent_this)."""
    rng = np.random.default_rng(seed)
    tree = dynbody.MassTree()
    cores, links = {}, {}
    for k in range(N_BODIES):
        name = f"b{k}"
        mass = rng.uniform(1.0, 100.0)
        com = rng.normal(0.0, 2.0, 3)
        t_sb = random_rotation(rng)
        t_bp = random_rotation(rng)  # body → principal
        moments = random_principal_moments(rng, scale=mass)
        i_body = t_bp.T @ np.diag(moments) @ t_bp
        form = k % 4
        if form == 0:
            tree.add_body(name, mass=mass, center_of_mass=com, inertia=i_body, t_struct_body=t_sb)
        elif form == 1:
            tree.add_body(
                name, mass=mass, center_of_mass=com, principal_moments=moments, principal_axes=t_bp, t_struct_body=t_sb
            )
        elif form == 2:
            angles = rng.uniform(-math.pi, math.pi, 3)
            t_sb = euler_matrix("pitch_roll_yaw", angles)
            tree.add_body(name, mass=mass, center_of_mass=com, inertia=i_body, body_euler=("pitch_roll_yaw", angles))
        else:
            i_origin = t_sb.T @ i_body @ t_sb + point_mass_inertia(mass, com)
            tree.add_body(
                name, mass=mass, center_of_mass=com, inertia_about_structure_origin=i_origin, t_struct_body=t_sb
            )
        cores[name] = (mass, com, t_sb, t_sb.T @ i_body @ t_sb)
        if k == 0:
            continue
        parent = f"b{rng.integers(0, k)}"
        position = rng.normal(0.0, 3.0, 3)
        how = k % 4
        if how == 0:
            t = random_rotation(rng)
            tree.attach(name, parent, position=position, matrix=t)
        elif how == 1:
            q = random_unit_quaternion(rng)
            t = hamilton_matrix(q)
            tree.attach(name, parent, position=position, quaternion=q)
        elif how == 2:
            t = np.eye(3)
            tree.attach(name, parent, position=position)
        else:
            # Mated points: the expected pose from the rule "child point frame = parent point
            # frame turned 180° about z, the points coincident".
            pp, cp = rng.normal(size=3), rng.normal(size=3)
            t_pp, t_cp = random_rotation(rng), random_rotation(rng)
            tree.add_point(parent, f"to_{name}", position=pp, matrix=t_pp)
            tree.add_point(name, "dock", position=cp, matrix=t_cp)
            tree.attach_by_points(name, "dock", parent, f"to_{name}")
            t = t_cp.T @ elementary(2, math.pi) @ t_pp
            position = pp - t.T @ cp
        links[name] = (parent, position, t)
    return tree, cores, links


def direct_composite(node, cores, links):
    """The composite of `node` as one direct sum over every body of its subtree, each placed
    in `node`'s structure by composing the poses along its path (x_parent = p + Tᵀ x_child,
    T_node_k = T_parent_k T_node_parent). Returns (mass, CoM, inertia about the CoM in the
    node's structural axes)."""
    children = {}
    for name, (parent, _, _) in links.items():
        children.setdefault(parent, []).append(name)
    placed = []  # (mass, CoM in node structure, inertia about own CoM in node structural axes)
    stack = [(node, np.zeros(3), np.eye(3))]  # (body, its origin in node, T_node_body-structure)
    while stack:
        name, r, t = stack.pop()
        mass, com, _, i_struct = cores[name]
        placed.append((mass, r + t.T @ com, t.T @ i_struct @ t))
        for c in children.get(name, []):
            _, p, t_kc = links[c]
            stack.append((c, r + t.T @ p, t_kc @ t))
    total = sum(m for m, _, _ in placed)
    com = sum(m * c for m, c, _ in placed) / total
    inertia = sum(i + point_mass_inertia(m, c - com) for m, c, i in placed)
    return total, com, inertia, max(np.linalg.norm(c) for _, c, _ in placed)


def assert_matches_direct_sum(tree, cores, links, tol=1e-12):
    for name in tree.names():
        mass, com, i_struct, length = direct_composite(name, cores, links)
        comp = tree.composite(name)
        t_sb = cores[name][2]
        i_body = t_sb @ i_struct @ t_sb.T
        assert comp.mass == pytest.approx(mass, rel=tol), name
        # CoM relative to the length scale of the subtree (it can be near the origin).
        assert np.max(np.abs(comp.center_of_mass - com)) <= tol * max(length, 1.0), name
        assert rel_err(comp.inertia_in_structure_axes, i_struct) < tol, name
        assert rel_err(comp.inertia, i_body) < tol, name
        assert rel_err(comp.inverse_inertia, np.linalg.inv(i_body)) < tol, name
        assert rel_err(comp.principal_moments, np.linalg.eigvalsh(i_body)) < tol, name
        assert rel_err(comp.t_struct_body, t_sb) < 1e-15, name


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_random_tree_composites_match_a_direct_sum_over_all_bodies(seed):
    tree, cores, links = build_random_mass_tree(seed)
    assert len(tree) == N_BODIES and tree.names()[0] == "b0"
    assert all(tree.root(n) == "b0" for n in tree.names())
    for name, (parent, position, t) in links.items():
        assert tree.parent(name) == parent
        pos, mat = tree.structure_pose(name)
        assert np.max(np.abs(pos - position)) < 1e-14 * max(np.linalg.norm(position), 1.0), name
        assert np.max(np.abs(mat - t)) < 1e-15, name
    assert_matches_direct_sum(tree, cores, links)

    # Detach a subtree: both trees still match the direct sum, and the detached body is a root
    # at the identity pose.
    moved = next(n for n in tree.names() if n != "b0" and tree.children(n))
    old_parent = tree.parent(moved)
    tree.detach(moved)
    del links[moved]
    assert tree.parent(moved) is None and tree.root(moved) == moved and moved not in tree.children(old_parent)
    pos, mat = tree.structure_pose(moved)
    np.testing.assert_array_equal(pos, np.zeros(3))
    np.testing.assert_array_equal(mat, np.eye(3))
    assert_matches_direct_sum(tree, cores, links)


def test_attach_then_detach_restores_every_composite_exactly():
    tree, _, _ = build_random_mass_tree(4)
    sphere(tree, "payload", 7.5, 0.8, (0.1, 0.2, 0.3), body_euler=("roll_yaw_pitch", [0.4, 0.5, 0.6]))
    # Attach under a body in the middle of the tree, so that the whole ancestor chain changes.
    middle = next(n for n in tree.names() if tree.parent(n) is not None and tree.children(n))
    before = all_composites(tree)
    tree.attach("payload", middle, position=[1.0, -2.0, 0.5], matrix=euler_matrix("yaw_pitch_roll", [1, 2, 3]))
    changed = all_composites(tree)
    chain = [middle]
    while tree.parent(chain[-1]) is not None:
        chain.append(tree.parent(chain[-1]))
    assert {n for n in before if changed[n] != before[n]} == set(chain)
    tree.detach("payload")
    assert all_composites(tree) == before


# --- run-time mass changes ---------------------------------------------------------------------


def test_fuel_burn_updates_the_composites_up_to_the_root():
    tree = dynbody.MassTree()
    sphere(tree, "station", 1000.0, 3.0)
    sphere(tree, "module", 200.0, 1.0, (0.0, 0.0, 0.5))
    sphere(tree, "tank", 50.0, 0.5)
    tree.attach("module", "station", position=[0.0, 0.0, 4.0])
    tree.attach("tank", "module", position=[2.0, 0.0, 0.0])
    core_before = tree.core("station")
    before = tree.composite("station")
    assert before.mass == 1250.0

    tree.set_core_properties(
        "tank", mass=10.0, center_of_mass=[0.0, 0.0, 0.0], principal_moments=[0.4 * 10.0 * 0.25] * 3
    )
    after = tree.composite("station")
    assert tree.core("tank").mass == 10.0 and tree.composite("module").mass == 210.0
    assert after.mass == 1210.0
    # In the station's structure the module's CoM is at [0, 0, 4.5] and the tank's at
    # [2, 0, 4]: the composite CoM is the mass-weighted mean, and the 40 kg burnt moved the
    # moment by −40·[2, 0, 4] (moment balance against the old composite).
    expected_com = (200.0 * np.array([0.0, 0.0, 4.5]) + 10.0 * np.array([2.0, 0.0, 4.0])) / 1210.0
    assert rel_err(after.center_of_mass, expected_com) < 1e-13
    moment_change = after.mass * after.center_of_mass - before.mass * before.center_of_mass
    assert rel_err(moment_change, -40.0 * np.array([2.0, 0.0, 4.0])) < 1e-13
    assert props_tuple(tree.core("station")) == props_tuple(core_before)

    # The burned tree equals the same tree built with the new tank from the start, exactly.
    fresh = dynbody.MassTree()
    sphere(fresh, "station", 1000.0, 3.0)
    sphere(fresh, "module", 200.0, 1.0, (0.0, 0.0, 0.5))
    fresh.add_body("tank", mass=10.0, center_of_mass=[0.0, 0.0, 0.0], principal_moments=[0.4 * 10.0 * 0.25] * 3)
    fresh.attach("module", "station", position=[0.0, 0.0, 4.0])
    fresh.attach("tank", "module", position=[2.0, 0.0, 0.0])
    assert all_composites(fresh) == all_composites(tree)


def test_fuel_burn_in_a_random_tree_matches_the_direct_sum():
    tree, cores, links = build_random_mass_tree(5)
    leaf = next(n for n in tree.names() if not tree.children(n))
    mass, com, t_sb, i_struct = cores[leaf]
    new_mass = 0.3 * mass
    new_i_struct = 0.3 * i_struct
    tree.set_core_properties(
        leaf, mass=new_mass, center_of_mass=com + 0.1, inertia=t_sb @ new_i_struct @ t_sb.T, t_struct_body=t_sb
    )
    cores[leaf] = (new_mass, com + 0.1, t_sb, new_i_struct)
    assert_matches_direct_sum(tree, cores, links)


# --- the input forms ---------------------------------------------------------------------------


def test_the_inertia_and_axes_forms_agree():
    rng = np.random.default_rng(11)
    mass, com = 12.0, np.array([0.5, -1.5, 2.0])
    angles = [0.7, -0.3, 2.1]
    t_sb = euler_matrix("yaw_roll_yaw", angles)
    t_bp = random_rotation(rng)
    moments = random_principal_moments(rng, scale=10.0)
    i_body = t_bp.T @ np.diag(moments) @ t_bp
    i_origin = t_sb.T @ i_body @ t_sb + point_mass_inertia(mass, com)
    tree = dynbody.MassTree()
    tree.add_body("full", mass=mass, center_of_mass=com, inertia=i_body, t_struct_body=t_sb)
    tree.add_body(
        "principal",
        mass=mass,
        center_of_mass=com,
        principal_moments=moments,
        principal_axes=t_bp,
        body_euler=("yaw_roll_yaw", angles),
    )
    tree.add_body("origin", mass=mass, center_of_mass=com, inertia_about_structure_origin=i_origin, t_struct_body=t_sb)
    for name in ["full", "principal", "origin"]:
        p = tree.core(name)
        assert p.mass == mass
        np.testing.assert_array_equal(p.center_of_mass, com)
        assert rel_err(p.t_struct_body, t_sb) < 1e-15, name
        assert rel_err(p.inertia, i_body) < 1e-13, name
        assert rel_err(p.principal_moments, np.sort(moments)) < 1e-13, name
        assert rel_err(p.inertia @ p.inverse_inertia, np.eye(3)) < 1e-13, name
        # inertia_in_structure_axes is Tᵀ I T about the same point (the CoM).
        assert rel_err(p.inertia_in_structure_axes, t_sb.T @ i_body @ t_sb) < 1e-13, name
    # Defaults: body axes = structural axes, principal axes = body axes.
    tree.add_body("plain", mass=2.0, center_of_mass=[0, 0, 0], principal_moments=[1.0, 2.0, 2.5])
    np.testing.assert_array_equal(tree.core("plain").t_struct_body, np.eye(3))
    np.testing.assert_array_equal(tree.core("plain").inertia, np.diag([1.0, 2.0, 2.5]))


def test_inertia_about_the_structure_origin_uses_the_parallel_axis_theorem():
    # A point-like body (tiny own inertia) at [3, 0, 0]: about the origin Iyy = Izz ≈ m·9.
    tree = dynbody.MassTree()
    own = np.diag([1.0, 1.0, 1.0])
    tree.add_body(
        "x", mass=2.0, center_of_mass=[3.0, 0.0, 0.0], inertia_about_structure_origin=own + np.diag([0.0, 18.0, 18.0])
    )
    np.testing.assert_allclose(tree.core("x").inertia, own, rtol=0, atol=1e-14 * 19)


def test_mass_points_in_every_orientation_form():
    tree = dynbody.MassTree()
    sphere(tree, "b", 1.0, 1.0)
    q = dynbody.left_quaternion_from_axis_angle([0, 1, 1], 0.4)
    tree.add_point("b", "m", position=[1, 2, 3], matrix=PORT)
    tree.add_point("b", "q", position=(0, 0, 1), quaternion=q)
    tree.add_point("b", "e", position=np.array([0.5, 0, 0]), euler=["roll_pitch_yaw", (0.1, 0.2, 0.3)])
    tree.add_point("b", "i", position=[0, 0, 0])
    assert tree.points("b") == ["m", "q", "e", "i"]
    pos, mat = tree.point("b", "m")
    np.testing.assert_array_equal(pos, [1.0, 2.0, 3.0])
    np.testing.assert_allclose(mat, PORT, atol=1e-15)
    _, mat = tree.point("b", "q")
    np.testing.assert_allclose(mat, hamilton_matrix(q), atol=1e-15)
    _, mat = tree.point("b", "e")
    np.testing.assert_allclose(mat, euler_matrix("roll_pitch_yaw", [0.1, 0.2, 0.3]), atol=1e-15)
    pos, mat = tree.point("b", "i")
    np.testing.assert_array_equal(mat, np.eye(3))
    # Point names are per body: another body may reuse them.
    sphere(tree, "c", 1.0, 1.0)
    tree.add_point("c", "m", position=[0, 0, 0])
    assert tree.points("c") == ["m"]


# --- queries -----------------------------------------------------------------------------------


def test_names_links_and_container_protocol():
    tree = dynbody.MassTree()
    assert len(tree) == 0 and tree.names() == [] and repr(tree) == "MassTree(0 bodies: )"
    for name in ["zeta", "alpha", "a.child2", "a.child1", "a.grandchild"]:
        sphere(tree, name, 1.0, 1.0)
    tree.attach("a.child2", "alpha", position=[1, 0, 0])
    tree.attach("a.child1", "alpha", position=[-1, 0, 0])
    tree.attach("a.grandchild", "a.child1", position=[0, 1, 0])
    # Depth first, roots alphabetical, children in attach order.
    assert tree.names() == ["alpha", "a.child2", "a.child1", "a.grandchild", "zeta"]
    assert tree.parent("alpha") is None and tree.parent("a.grandchild") == "a.child1"
    assert tree.children("alpha") == ["a.child2", "a.child1"] and tree.children("zeta") == []
    assert tree.root("a.grandchild") == "alpha" and tree.root("zeta") == "zeta"
    assert len(tree) == 5 and "zeta" in tree and "nope" not in tree and 3 not in tree
    assert repr(tree).startswith("MassTree(5 bodies: 'alpha', 'a.child2'")
    tree.remove_body("zeta")
    assert "zeta" not in tree and len(tree) == 4
    tree.detach("a.grandchild")
    tree.remove_body("a.grandchild")
    assert tree.children("a.child1") == []
    assert tree.composite("alpha").mass == 3.0


def test_mass_properties_is_read_only_and_returns_copies():
    tree = dynbody.MassTree()
    sphere(tree, "b", 4.0, 1.0, (1.0, 2.0, 3.0))
    p = tree.core("b")
    with pytest.raises(AttributeError):
        p.mass = 5.0
    com = p.center_of_mass
    com[0] = 99.0
    inertia = p.inertia
    inertia[0, 0] = 99.0
    assert p.center_of_mass[0] == 1.0 and p.inertia[0, 0] == pytest.approx(1.6, rel=1e-15)
    assert tree.core("b").center_of_mass[0] == 1.0
    assert p.center_of_mass.dtype == np.float64 and p.inertia.shape == (3, 3)
    text = repr(p)
    assert text.startswith("MassProperties(mass=4.0 kg, center_of_mass=[1.0, 2.0, 3.0] m")
    assert "principal_moments=" in text
    assert isinstance(p, dynbody.MassProperties)
