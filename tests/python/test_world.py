"""World: DynBodies, body frames, staged state setting and propagation, the integration-frame
switch and initialization-time attachment, against an independent numpy implementation
(reference_impl: poses composed by hand, rigid offsets written from the formulas
r_F = r_S + T_Sᵀ d, v_F = v_S + T_Sᵀ(ω_S × d), T_F = T_SF T_S, ω_F = T_SF ω_S).

Tolerances. Every expected state here is a handful of 3×3 products and sums (a pose chain of
at most four links, one rigid offset and its inverse). Each double operation is exact to half
an ulp (1.1e-16 relative), so the accumulated round-off is a few 1e-15 of the magnitude
involved. Propagated states are compared relative to the scale of the quantity (the largest
element of the expected vector or matrix) at 1e-12: ~1000 times the expected round-off, and
a wrong sign, a transposed rotation, a missing ω×d term or a wrong CoM offset is an O(1)
relative error in the local-scale cases (positions ~10 m, offsets ~1 m) and ≥ 1e-7 in the
orbital-scale ones. The frame switch is compared in absolute terms (positions ≤ 1e4 m,
whose ulp is 1.8e-12 m, at 1e-9 m; velocities ≤ 10 m/s at 1e-12 m/s; attitude matrix and
angular velocity, O(1) and composed with exact identity rotations when the axes are
aligned, at 1e-15). Exact equality (==) is asserted where the engine computes the same
thing by the same functions (a DynBody's mass against a MassTree built the same way).
"""

import dynbody
import numpy as np
import pytest
from dynbody import IncompleteStateError
from reference_impl import (
    Pose,
    State,
    euler_matrix,
    hamilton_matrix,
    inverse,
    mated_structure_pose,
    random_unit_quaternion,
    relative_from_common,
    rigid_offset,
    rigid_offset_inverse,
)

ALL = ["position", "velocity", "attitude", "rate"]


def rel_err(actual, expected):
    """max |actual − expected| / max |expected| (0/0 counts as 0)."""
    actual, expected = np.asarray(actual, dtype=float), np.asarray(expected, dtype=float)
    scale = np.max(np.abs(expected))
    diff = np.max(np.abs(actual - expected))
    return diff / scale if scale > 0 else diff


def assert_state_close(actual, expected: State, rel, label):
    """A dynbody.FrameState against a reference State, each quantity relative to its scale."""
    for name, a, e in [
        ("position", actual.position, expected.r),
        ("velocity", actual.velocity, expected.v),
        ("matrix", actual.matrix, expected.t),
        ("ang_vel", actual.ang_vel, expected.w),
    ]:
        err = rel_err(a, e)
        assert err <= rel, f"{label} {name}: relative error {err:.3e} > {rel:.0e}\n{a}\n{e}"


def items_everywhere(w, frames):
    return {f: w.initialized_items(f) for f in frames}


# --- basics ------------------------------------------------------------------------------------


def test_body_frames_names_and_queries():
    w = dynbody.World()
    w.add_frame("root", inertial=True)
    w.add_frame("A", "root", inertial=True)
    w.add_body("hub", integration_frame="root", mass=10.0, center_of_mass=[1, 0, 0], inertia=np.eye(3))
    w.add_body(
        "zeta",
        integration_frame="A",
        mass=1.0,
        center_of_mass=[0, 0, 0],
        inertia=np.eye(3),
        integrated="structure",
        translational_dynamics=False,
        compute_point_derivatives=True,
    )
    w.add_body("arm", integration_frame="root", mass=2.0, center_of_mass=[0, 0, 0], inertia=np.eye(3))
    w.add_mass_point("arm", "tip", position=[1, 0, 0])
    assert w.register_vehicle_point("arm", "tip") == "arm.tip"
    assert w.body_frames("arm") == ["arm.structure", "arm.core_body", "arm.composite_body", "arm.tip"]
    assert w.bodies() == ["arm", "hub", "zeta"]  # roots alphabetically
    w.attach_at_initialization("arm", "hub", position=[0, 2, 0])
    assert w.bodies() == ["hub", "arm", "zeta"]  # a child after its parent
    assert (w.parent_body("arm"), w.parent_body("hub"), w.child_bodies("hub"), w.child_bodies("arm")) == (
        "hub",
        None,
        ["arm"],
        [],
    )
    assert (w.root_body("arm"), w.root_body("hub"), w.root_body("zeta")) == ("hub", "hub", "zeta")
    assert w.integration_frame("zeta") == "A" and w.integration_frame("arm") == "root"
    assert (w.integrated_frame("hub"), w.integrated_frame("zeta")) == ("hub.composite_body", "zeta.structure")
    zeta = w.body_options("zeta")
    assert (zeta.integrated, zeta.translational_dynamics, zeta.rotational_dynamics, zeta.compute_point_derivatives) == (
        "structure",
        False,
        True,
        True,
    )
    assert repr(zeta) == (
        'BodyOptions(integrated="structure", translational_dynamics=False, rotational_dynamics=True, '
        "compute_point_derivatives=True)"
    )
    assert w.body_options("hub").integrated == "composite_body"
    assert w.frame_names()[:3] == ["root", "A", "zeta.structure"]
    assert set(w.frame_names()) == {"root", "A"} | {f for b in w.bodies() for f in w.body_frames(b)}
    assert all(w.frame_parent(f) == "root" for f in w.body_frames("hub") + w.body_frames("arm"))
    assert w.frame_parent("root") is None
    assert repr(w) == "World(12 frames, 3 bodies: 'hub', 'arm', 'zeta')"
    empty = dynbody.World()
    assert repr(empty) == "World(0 frames, 0 bodies: )"
    empty.add_frame("root", inertial=True)
    empty.add_body("solo", integration_frame="root", mass=1.0, center_of_mass=[0, 0, 0], inertia=np.eye(3))
    assert repr(empty) == "World(4 frames, 1 body: 'solo')"
    assert "prerequisites" in dynbody.World.propagate_state.__doc__ and "integration frame" in dynbody.World.__doc__
    assert "<body>.composite_body" in dynbody.World.__doc__ and "exactly one" in dynbody.World.set_attitude.__doc__
    # A new body frame has no initialized item and the identity state.
    assert w.initialized_items("arm.tip") == []
    assert np.array_equal(w.state("arm.tip").matrix, np.eye(3)) and not w.state("arm.tip").position.any()


def test_mass_of_a_body_equals_a_mass_tree_built_the_same_way():
    """Same engine functions on the same inputs: exact equality."""
    hub = dict(
        mass=100.0,
        center_of_mass=[0.1, 0.2, 0.3],
        principal_moments=[40.0, 50.0, 60.0],
        body_euler=("yaw_pitch_roll", [0.1, 0.2, 0.3]),
    )
    arm = dict(mass=10.0, center_of_mass=[1, 0, 0], inertia_about_structure_origin=np.diag([1.0, 20.0, 20.0]))
    w, t = dynbody.World(), dynbody.MassTree()
    w.add_frame("root", inertial=True)
    w.add_body("hub", integration_frame="root", **hub)
    w.add_body("arm", integration_frame="root", **arm)
    t.add_body("hub", **hub)
    t.add_body("arm", **arm)
    for target in (w.add_mass_point, t.add_point):
        target("hub", "port", position=[0, 0, 2], euler=("yaw_pitch_roll", [0.5, 0, 0]))
        target("arm", "base", position=[0, 0, 0], quaternion=dynbody.left_quaternion_from_axis_angle([0, 1, 0], 0.2))
    w.attach_at_initialization("arm", "hub", child_point="base", parent_point="port")
    t.attach_by_points("arm", "base", "hub", "port")
    w.set_core_properties("arm", mass=12.0, center_of_mass=[1.1, 0, 0], inertia=np.diag([1.0, 5.0, 5.0]))
    t.set_core_properties("arm", mass=12.0, center_of_mass=[1.1, 0, 0], inertia=np.diag([1.0, 5.0, 5.0]))
    fields = ["mass", "center_of_mass", "t_struct_body", "inertia", "inverse_inertia", "principal_moments"]
    for name in ["hub", "arm"]:
        for which in ["core", "composite"]:
            a, b = getattr(w, which)(name), getattr(t, which)(name)
            for f in fields:
                assert np.array_equal(getattr(a, f), getattr(b, f)), (name, which, f)
    assert repr(w.composite("hub")) == repr(t.composite("hub"))


def test_set_frame_state_and_relative_state_of_non_body_frames():
    w = dynbody.World()
    w.add_frame("root", inertial=True)
    w.add_frame("site", "root")
    q = dynbody.left_quaternion_from_axis_angle([0, 0, 1], 0.5)
    w.set_frame_state("site", position=[1, 2, 3], quaternion=q, ang_vel=[0, 0, 0.1])
    w.set_frame_state("site", velocity=[0.5, 0, 0])  # the other items keep their values
    s = w.state("site")
    assert s.position.tolist() == [1, 2, 3] and s.velocity.tolist() == [0.5, 0, 0] and s.ang_vel.tolist() == [0, 0, 0.1]
    assert rel_err(s.matrix, hamilton_matrix(q)) < 1e-15
    # root relative to site: the numpy inverse of site relative to root.
    assert_state_close(w.relative_state("root", "site"), inverse(State.of(s)), 1e-15, "root in site")
    w.set_frame_state("site", matrix=np.eye(3))
    assert w.state("site").quaternion.tolist() == [1.0, 0.0, 0.0, 0.0]


# --- staged initialization ---------------------------------------------------------------------

C_VEH = np.array([0.4, -0.3, 0.2])  # CoM in the structure
VEH_AXES = ("yaw_pitch_roll", [0.3, -0.2, 0.7])
DOCK = Pose([2.0, 0.5, -1.0], euler_matrix("yaw_pitch_roll", [1.0, 0.2, -0.4]))


@pytest.fixture
def veh():
    """One body 'veh' in the inertial 'root': CoM offset, rotated body axes, a registered
    vehicle point 'dock' with its own orientation. Returns (world, body frames, poses of the
    body frames in the structure)."""
    w = dynbody.World()
    w.add_frame("root", inertial=True)
    w.add_body(
        "veh",
        integration_frame="root",
        mass=50.0,
        center_of_mass=C_VEH,
        principal_moments=[10.0, 12.0, 15.0],
        body_euler=VEH_AXES,
    )
    w.add_mass_point("veh", "dock", position=DOCK.d, matrix=DOCK.t)
    w.register_vehicle_point("veh", "dock")
    body = Pose(C_VEH, euler_matrix(*VEH_AXES))
    poses = {"veh.structure": Pose.identity(), "veh.core_body": body, "veh.composite_body": body, "veh.dock": DOCK}
    return w, w.body_frames("veh"), poses


R = np.array([12.0, -3.5, 7.25])
V = np.array([0.3, 1.2, -0.4])
Q = dynbody.left_quaternion_from_axis_angle([1.0, -2.0, 0.5], 0.8)
W = np.array([0.05, -0.12, 0.3])


def test_staged_initialization_in_table_3_1_order(veh):
    """Attitude on the core body, then rate on the composite body, then position on a vehicle
    point, then velocity on the structure: after each step exactly the items whose
    prerequisites exist are known, everywhere; before a propagation a new item is only at
    its source."""
    w, frames, poses = veh
    assert items_everywhere(w, frames) == {f: [] for f in frames}
    assert w.propagate_state("veh") == []

    w.set_attitude("veh", "veh.core_body", quaternion=Q)
    assert items_everywhere(w, frames) == {f: (["attitude"] if f == "veh.core_body" else []) for f in frames}
    assert w.propagate_state("veh") == ["attitude"]
    assert items_everywhere(w, frames) == {f: ["attitude"] for f in frames}

    w.set_attitude_rate("veh", "veh.composite_body", W)
    assert w.initialized_items("veh.composite_body") == ["attitude", "rate"] and w.initialized_items("veh.dock") == [
        "attitude"
    ]
    assert w.propagate_state("veh") == ["attitude", "rate"]
    assert items_everywhere(w, frames) == {f: ["attitude", "rate"] for f in frames}

    w.set_position("veh", "veh.dock", R)
    # propagate_full_state propagates what it can, then reports what is missing (the
    # partial propagation is kept: the engine's documented behaviour).
    with pytest.raises(IncompleteStateError) as info:
        w.propagate_full_state("veh")
    assert "'veh'" in str(info.value) and "velocity" in str(info.value) and "veh.composite_body" in str(info.value)
    assert not isinstance(info.value, ValueError)
    assert items_everywhere(w, frames) == {f: ["position", "attitude", "rate"] for f in frames}
    assert w.propagate_state("veh") == ["position", "attitude", "rate"]

    w.set_velocity("veh", "veh.structure", V)
    assert w.propagate_state("veh") == ALL
    w.propagate_full_state("veh")
    assert items_everywhere(w, frames) == {f: ALL for f in frames}

    # Every frame against numpy: the structure's state from the four sources
    # (T_S = T_SCᵀ T_C; ω_S = T_SKᵀ ω_K; r_S = r_dock − T_Sᵀ d_dock; v_S = V), then offsets.
    t_s = poses["veh.core_body"].t.T @ hamilton_matrix(Q)
    w_s = poses["veh.composite_body"].t.T @ W
    s = State(R - t_s.T @ DOCK.d, V, t_s, w_s)
    for f in frames:
        assert_state_close(w.state(f), rigid_offset(s, poses[f]), 1e-12, f)


def test_an_item_set_before_its_prerequisites_stays_at_its_source(veh):
    w, frames, poses = veh
    w.set_position("veh", "veh.dock", R)  # needs the attitude
    assert w.propagate_state("veh") == []
    w.set_velocity("veh", "veh.structure", V)  # needs attitude and rate
    assert w.propagate_state("veh") == []
    expected = {f: [] for f in frames}
    expected.update({"veh.dock": ["position"], "veh.structure": ["velocity"]})
    assert items_everywhere(w, frames) == expected
    assert w.state("veh.dock").position.tolist() == R.tolist()  # untouched at its source

    t_c = euler_matrix("yaw_pitch_roll", [0.1, 0.9, -0.3])
    w.set_attitude("veh", "veh.core_body", matrix=t_c)
    assert w.propagate_state("veh") == ["position", "attitude"]  # the position could follow
    expected = {f: ["position", "attitude"] for f in frames}
    expected["veh.structure"] = ["position", "velocity", "attitude"]  # the velocity still waits
    assert items_everywhere(w, frames) == expected

    w.set_attitude_rate("veh", "veh.dock", W)
    assert w.propagate_state("veh") == ALL
    assert items_everywhere(w, frames) == {f: ALL for f in frames}
    # The early items kept their values: the position is the dock's, the velocity the structure's.
    t_s = poses["veh.core_body"].t.T @ t_c  # T_C = T_SC T_S
    w_s = DOCK.t.T @ W
    s = State(R - t_s.T @ DOCK.d, V, t_s, w_s)
    for f in frames:
        assert_state_close(w.state(f), rigid_offset(s, poses[f]), 1e-12, f)


def test_set_state_forms_and_set_state_source(veh):
    w, frames, poses = veh
    t = hamilton_matrix(Q)
    # Three attitude forms, one attitude.
    for kwargs in [{"quaternion": Q}, {"matrix": t}, {"right_quaternion": [Q[0], -Q[1], -Q[2], -Q[3]]}]:
        w.set_state("veh", "veh.dock", ("attitude",), **kwargs)
        assert rel_err(w.state("veh.dock").matrix, t) < 1e-15, kwargs
    w.set_state("veh", "veh.dock", {"rate", "position"}, ang_vel=W, position=R)
    w.set_state("veh", "veh.dock", "translational", position=R, velocity=V)
    assert w.initialized_items("veh.dock") == ALL
    w.propagate_full_state("veh")
    s = rigid_offset_inverse(State(R, V, t, W), DOCK)
    for f in frames:
        assert_state_close(w.state(f), rigid_offset(s, poses[f]), 1e-12, f)
    before = {f: State.of(w.state(f)) for f in frames}

    # set_state_source: a new position on the dock would move the body, unless the structure
    # (whose position is right) is made the source again.
    w.set_position("veh", "veh.dock", R + 100.0)
    w.set_state_source("veh", "veh.structure", "position")
    assert w.propagate_state("veh") == ALL
    assert rel_err(w.state("veh.dock").position, before["veh.dock"].r) < 1e-15
    w.set_position("veh", "veh.dock", R + 100.0)
    w.propagate_state("veh")
    assert rel_err(w.state("veh.dock").position, R + 100.0) < 1e-15
    assert rel_err(w.state("veh.structure").position, before["veh.structure"].r + 100.0) < 1e-14


def test_vehicle_point_registered_after_initialization_receives_the_state(veh):
    w, frames, poses = veh
    w.set_state("veh", "veh.structure", "all", position=R, velocity=V, quaternion=Q, ang_vel=W)
    w.propagate_full_state("veh")
    antenna = Pose([0.0, -1.5, 0.8], euler_matrix("roll_pitch_yaw", [0.2, 0.4, 0.6]))
    w.add_mass_point("veh", "antenna", position=antenna.d, euler=("roll_pitch_yaw", [0.2, 0.4, 0.6]))
    assert w.register_vehicle_point("veh", "antenna") == "veh.antenna"
    assert w.initialized_items("veh.antenna") == ALL
    s = State(R, V, hamilton_matrix(Q), W)
    assert_state_close(w.state("veh.antenna"), rigid_offset(s, antenna), 1e-12, "veh.antenna")


def test_core_properties_change_keeps_the_structure_and_moves_the_composite(veh):
    w, frames, poses = veh
    w.set_state("veh", "veh.core_body", "all", position=R, velocity=V, quaternion=Q, ang_vel=W)
    w.propagate_full_state("veh")
    structure = State.of(w.state("veh.structure"))
    new_com = np.array([0.1, 0.1, -0.6])
    w.set_core_properties(
        "veh", mass=40.0, center_of_mass=new_com, principal_moments=[9.0, 11.0, 14.0], body_euler=VEH_AXES
    )
    assert_state_close(w.state("veh.structure"), structure, 1e-15, "veh.structure")
    moved = Pose(new_com, euler_matrix(*VEH_AXES))
    for f in ["veh.core_body", "veh.composite_body"]:
        assert_state_close(w.state(f), rigid_offset(structure, moved), 1e-12, f)
    assert_state_close(w.state("veh.dock"), rigid_offset(structure, DOCK), 1e-12, "veh.dock")


# --- propagation through an attached tree ------------------------------------------------------

HUB = dict(
    mass=500.0,
    center_of_mass=[0.3, -0.2, 0.5],
    principal_moments=[300.0, 400.0, 500.0],
    body_euler=("yaw_pitch_roll", [0.2, -0.1, 0.4]),
)
ARM = dict(
    mass=40.0,
    center_of_mass=[1.5, 0.1, -0.05],
    principal_moments=[2.0, 30.0, 31.0],
    body_euler=("roll_pitch_yaw", [0.3, 0.0, -0.2]),
)
PORT = Pose([0.2, 0.0, 2.0], euler_matrix("yaw_pitch_roll", [0.5, 0.1, -0.3]))
BASE_Q = dynbody.left_quaternion_from_axis_angle([0.3, 1.0, 0.2], 0.6)
BASE = Pose([0.0, 0.1, -0.2], hamilton_matrix(BASE_Q))
TIP = Pose([3.0, 0.2, 0.1], euler_matrix("pitch_yaw_roll", [0.7, -0.5, 0.25]))


def build_hub_and_arm(integrated):
    """'hub' (root; registered point 'port') ← 'arm' mated by points base ↔ port, with a
    registered vehicle point 'tip' on the arm; both with CoM offsets and rotated body axes.
    Returns the world and the pose of every body frame in the hub's structure, composed by
    hand."""
    w = dynbody.World()
    w.add_frame("root", inertial=True)
    w.add_body("hub", integration_frame="root", integrated=integrated, **HUB)
    w.add_body("arm", integration_frame="root", **ARM)
    w.add_mass_point("hub", "port", position=PORT.d, euler=("yaw_pitch_roll", [0.5, 0.1, -0.3]))
    w.add_mass_point("arm", "base", position=BASE.d, quaternion=BASE_Q)
    w.add_mass_point("arm", "tip", position=TIP.d, matrix=TIP.t)
    w.register_vehicle_point("hub", "port")
    w.register_vehicle_point("arm", "tip")
    w.attach_at_initialization("arm", "hub", child_point="base", parent_point="port")

    arm_in_hub = mated_structure_pose(PORT, BASE)
    hub_body_axes = euler_matrix(*HUB["body_euler"])
    arm_body = Pose(ARM["center_of_mass"], euler_matrix(*ARM["body_euler"]))
    arm_com_in_hub = arm_in_hub.then(arm_body).d
    com = (HUB["mass"] * np.asarray(HUB["center_of_mass"]) + ARM["mass"] * arm_com_in_hub) / (HUB["mass"] + ARM["mass"])
    poses = {
        "hub.structure": Pose.identity(),
        "hub.core_body": Pose(HUB["center_of_mass"], hub_body_axes),
        "hub.composite_body": Pose(com, hub_body_axes),
        "hub.port": PORT,
        "arm.structure": arm_in_hub,
        "arm.core_body": arm_in_hub.then(arm_body),
        "arm.composite_body": arm_in_hub.then(arm_body),
        "arm.tip": arm_in_hub.then(TIP),
    }
    return w, poses


SCALES = {
    # docking-scale: positions ~10 m, offsets ~1 m: every term matters at 1e-12
    "local": (R, V, W),
    # low Earth orbit: |r| = 7e6 m, |v| = 7.5e3 m/s
    "orbital": (np.array([6.0e6, -3.0e6, 1.5e6]), np.array([2.0e3, 6.5e3, -3.0e3]), W),
}


@pytest.mark.parametrize("scale", SCALES)
@pytest.mark.parametrize("integrated", ["composite_body", "structure"])
@pytest.mark.parametrize("source, body", [("arm.tip", "arm"), ("hub.composite_body", "hub")])
def test_propagation_through_mated_bodies_matches_numpy(source, body, integrated, scale):
    """A full state set on one body frame (the child's vehicle point: the reverse path to the
    integrated frame, then forward; or the root's composite body: forward only) gives every
    body frame of both bodies the state of a rigid offset from the root structure."""
    w, poses = build_hub_and_arm(integrated)
    assert sorted(w.body_frames("hub") + w.body_frames("arm")) == sorted(poses)
    # The composite CoM the engine uses is the hand-composed one.
    assert rel_err(w.composite("hub").center_of_mass, poses["hub.composite_body"].d) < 1e-13
    # Uninitialized body frames sit at the identity state.
    assert all(w.state(f).position.tolist() == [0, 0, 0] for f in poses)

    r, v, omega = SCALES[scale]
    q = random_unit_quaternion(np.random.default_rng(7))
    given = State(r, v, hamilton_matrix(q), omega)
    w.set_state(body, source, "all", position=r, velocity=v, quaternion=q, ang_vel=omega)
    assert w.initialized_items(source) == ALL
    w.propagate_full_state(body)
    assert w.integrated_frame("hub") == f"hub.{integrated}"

    s = rigid_offset_inverse(given, poses[source])  # the hub structure relative to root
    for f, pose in poses.items():
        assert w.initialized_items(f) == ALL
        assert w.frame_parent(f) == "root"
        assert_state_close(w.state(f), rigid_offset(s, pose), 1e-12, f)
    # relative_state between two body frames is their fixed pose (the mated structure pose,
    # a point pose), with no relative motion. It is computed through root, as a difference
    # of states of magnitude |r| and, for the velocity, of transport terms ω×r of magnitude
    # |ω||r| (2e6 m/s in orbit: ulp 2.3e-10 m/s), each exact to ~1e-16 of that; hence
    # absolute tolerances of 1e-14 |r| and 1e-14 (|v| + |ω||r|).
    velocity_scale = np.linalg.norm(v) + np.linalg.norm(omega) * np.linalg.norm(r)
    for subject, reference in [("arm.structure", "hub.structure"), ("arm.tip", "hub.port")]:
        rel = w.relative_state(subject, reference)
        expected = poses[reference].inverse().then(poses[subject])
        assert np.max(np.abs(rel.position - expected.d)) <= 1e-14 * np.linalg.norm(r), subject
        assert np.max(np.abs(rel.matrix - expected.t)) <= 1e-14, subject
        assert np.max(np.abs(rel.velocity)) <= 1e-14 * velocity_scale, subject
        assert np.max(np.abs(rel.ang_vel)) <= 1e-15, subject


def test_setters_accept_any_frame_of_the_tree_and_the_child_name():
    w, poses = build_hub_and_arm("composite_body")
    # A frame of the child set through the parent's name, and the reverse.
    w.set_attitude("hub", "arm.tip", quaternion=Q)
    w.set_attitude_rate("arm", "hub.port", W)
    w.set_position("arm", "hub.structure", R)
    w.set_velocity("hub", "arm.core_body", V)
    assert w.propagate_state("arm") == ALL
    assert all(w.initialized_items(f) == ALL for f in poses)


def test_attach_at_initialization_by_explicit_pose():
    w = dynbody.World()
    w.add_frame("root", inertial=True)
    w.add_frame("other", "root", inertial=True)
    w.add_body("hub", integration_frame="root", **HUB)
    w.add_body("pod", integration_frame="other", mass=5.0, center_of_mass=[0, 0, 0.5], inertia=np.eye(3))
    q = dynbody.left_quaternion_from_axis_angle([0, 0, 1], 0.4)
    w.attach_at_initialization("pod", "hub", position=[0, 3, 0], quaternion=q)
    # The child's frames moved to the parent's integration frame.
    assert w.integration_frame("pod") == "root" and all(w.frame_parent(f) == "root" for f in w.body_frames("pod"))
    w.set_state("hub", "hub.structure", "all", position=R, velocity=V, quaternion=Q, ang_vel=W)
    w.propagate_full_state("pod")
    s = State(R, V, hamilton_matrix(Q), W)
    pod = Pose([0, 3, 0], hamilton_matrix(q))
    assert_state_close(w.state("pod.structure"), rigid_offset(s, pod), 1e-12, "pod.structure")
    assert_state_close(
        w.state("pod.core_body"), rigid_offset(s, pod.then(Pose([0, 0, 0.5], np.eye(3)))), 1e-12, "pod.core_body"
    )
    m = HUB["mass"] + 5.0
    com = (HUB["mass"] * np.asarray(HUB["center_of_mass"]) + 5.0 * pod.then(Pose([0, 0, 0.5], np.eye(3))).d) / m
    assert w.composite("hub").mass == m and rel_err(w.composite("hub").center_of_mass, com) < 1e-13
    # A matrix works as well as a quaternion.
    w2 = dynbody.World()
    w2.add_frame("root", inertial=True)
    w2.add_body("hub", integration_frame="root", **HUB)
    w2.add_body("pod", integration_frame="root", mass=5.0, center_of_mass=[0, 0, 0.5], inertia=np.eye(3))
    w2.attach_at_initialization("pod", "hub", position=[0, 3, 0], matrix=hamilton_matrix(q))
    assert rel_err(w2.composite("hub").center_of_mass, com) < 1e-13


# --- the integration-frame switch ----------------------------------------------------------------


@pytest.mark.parametrize("rotated", [False, True])
def test_integration_frame_switch_keeps_the_world_states(rotated):
    """root (inertial) → A (inertial, at rest, offset) and → B (inertial, moving uniformly,
    offset; optionally with a fixed rotation). A body tree with CoM offsets and a vehicle
    point with a full state in A moves to B: every body frame's state relative to root is
    unchanged, and its state relative to B is the numpy difference of the two."""
    w = dynbody.World()
    w.add_frame("root", inertial=True)
    w.add_frame("A", "root", inertial=True)
    w.add_frame("B", "root", inertial=True)
    w.set_frame_state("A", position=[1000.0, -2000.0, 500.0])
    q_b = dynbody.left_quaternion_from_axis_angle([1, 1, 0], 0.9) if rotated else [1.0, 0.0, 0.0, 0.0]
    w.set_frame_state("B", position=[-4000.0, 1500.0, 3000.0], velocity=[7.0, -3.0, 2.0], quaternion=q_b)
    w.add_body(
        "veh",
        integration_frame="A",
        mass=50.0,
        center_of_mass=C_VEH,
        principal_moments=[10.0, 12.0, 15.0],
        body_euler=VEH_AXES,
    )
    w.add_mass_point("veh", "dock", position=DOCK.d, matrix=DOCK.t)
    w.register_vehicle_point("veh", "dock")
    w.add_body("pod", integration_frame="A", mass=5.0, center_of_mass=[0.0, 0.0, 0.5], inertia=np.eye(3))
    w.attach_at_initialization("pod", "veh", position=[0.0, 3.0, 0.0])
    w.set_state(
        "veh", "veh.dock", "all", position=[20.0, -5.0, 3.0], velocity=[0.5, 0.2, -0.1], quaternion=Q, ang_vel=W
    )
    w.propagate_full_state("veh")
    frames = w.body_frames("veh") + w.body_frames("pod")
    before = {f: w.relative_state(f, "root") for f in frames}

    w.switch_integration_frame("pod", "B")  # any body of the tree moves the whole tree

    assert w.integration_frame("veh") == "B" and w.integration_frame("pod") == "B"
    b_in_root = State.of(w.relative_state("B", "root"))
    for f in frames:
        assert w.frame_parent(f) == "B", f
        assert w.initialized_items(f) == ALL, f
        a, b = w.relative_state(f, "root"), before[f]
        assert np.max(np.abs(a.position - b.position)) <= 1e-9, f
        assert np.max(np.abs(a.velocity - b.velocity)) <= 1e-12, f
        att_tol = 1e-13 if rotated else 1e-15  # a rotated B adds two non-trivial rotations
        assert np.max(np.abs(a.matrix - b.matrix)) <= att_tol, f
        assert np.max(np.abs(a.ang_vel - b.ang_vel)) <= att_tol, f
        # The local state (relative to B) is the state relative to root differenced with B's.
        local = relative_from_common(State.of(b), b_in_root)
        s = w.state(f)
        assert np.max(np.abs(s.position - local.r)) <= 1e-9 and np.max(np.abs(s.velocity - local.v)) <= 1e-12, f
        assert np.max(np.abs(s.matrix - local.t)) <= 1e-13 and np.max(np.abs(s.ang_vel - local.w)) <= 1e-15, f
    # Propagating again changes nothing measurable: B is now the source's reference.
    w.propagate_full_state("veh")
    for f in frames:
        assert np.max(np.abs(w.relative_state(f, "root").position - before[f].position)) <= 1e-9


def test_switch_without_state_only_moves_the_frames():
    w = dynbody.World()
    w.add_frame("root", inertial=True)
    w.add_frame("B", "root", inertial=True)
    w.set_frame_state("B", position=[5.0, 0.0, 0.0])
    w.add_body("veh", integration_frame="root", mass=1.0, center_of_mass=[0, 0, 0], inertia=np.eye(3))
    w.switch_integration_frame("veh", "B")
    assert w.integration_frame("veh") == "B"
    assert all(w.frame_parent(f) == "B" and w.initialized_items(f) == [] for f in w.body_frames("veh"))
    w.switch_integration_frame("veh", "B")  # to the same frame: nothing to do
    assert w.integration_frame("veh") == "B"
