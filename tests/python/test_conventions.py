"""Attitude conventions: left quaternions, transformation matrices, Euler sequences,
quaternion kinematics and inertia tensors, against independent numpy implementations.

Tolerances: one elementary operation on O(1) numbers is exact to ~1.1e-16 (half an ulp);
a 3x3 product chain of a few steps accumulates a few ulp, so 1e-15 (about 5 ulp) is used for
"the same formula evaluated differently", and looser bounds are explained where they appear.
"""

import math

import dynbody
import numpy as np
import pytest
from reference_impl import (
    elementary,
    euler_matrix,
    hamilton_matrix,
    hamilton_product,
    random_unit_quaternion,
    sequence_axes,
)

ULP_TOL = 1e-15


def test_plus_90_deg_about_z_has_negative_vector_part_and_maps_x_to_minus_y():
    q = dynbody.left_quaternion_from_axis_angle([0.0, 0.0, 1.0], math.pi / 2)
    c = math.cos(math.pi / 4)
    np.testing.assert_allclose(q, [c, 0.0, 0.0, -c], atol=ULP_TOL)
    t = dynbody.matrix_from_left_quaternion(q)
    # v_this = T v_parent: the parent's x axis is this frame's -y axis ...
    np.testing.assert_allclose(t @ [1.0, 0.0, 0.0], [0.0, -1.0, 0.0], atol=ULP_TOL)
    # ... and the rows of T are this frame's axes in parent components: its x is parent y.
    np.testing.assert_allclose(t[0], [0.0, 1.0, 0.0], atol=ULP_TOL)
    # The same through a frame tree.
    tree = dynbody.FrameTree()
    tree.add_frame("parent")
    tree.add_frame("child", "parent")
    tree.set_state("child", quaternion=q)
    np.testing.assert_allclose(tree.state("child").matrix @ [1, 0, 0], [0, -1, 0], atol=ULP_TOL)


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_axis_angle_matches_the_elementary_transformation(axis):
    u = np.zeros(3)
    u[axis] = 1.0
    q = dynbody.left_quaternion_from_axis_angle(u, 0.8)
    np.testing.assert_allclose(dynbody.matrix_from_left_quaternion(q), elementary(axis, 0.8), atol=ULP_TOL)
    np.testing.assert_allclose(q, [math.cos(0.4), *(-math.sin(0.4) * u)], atol=ULP_TOL)


def test_left_quaternion_matrix_is_the_hamilton_matrix_both_ways():
    rng = np.random.default_rng(1)
    for _ in range(50):
        q = random_unit_quaternion(rng)
        t = dynbody.matrix_from_left_quaternion(q)
        np.testing.assert_allclose(t, hamilton_matrix(q), atol=ULP_TOL)
        back = dynbody.left_quaternion_from_matrix(t)
        # q and -q are the same attitude: compare up to sign. Extraction from a matrix with
        # ulp-level errors costs a few more ulp: 4e-15.
        sign = np.sign(back @ q)
        np.testing.assert_allclose(sign * back, q, atol=4e-15)


def test_right_quaternion_is_the_conjugate():
    q = dynbody.left_quaternion_from_axis_angle([1.0, 2.0, 3.0], 0.7)
    conj = q * [1, -1, -1, -1]
    tree = dynbody.FrameTree()
    tree.add_frame("a")
    tree.add_frame("b", "a")
    tree.set_state("b", quaternion=q)
    s = tree.state("b")
    np.testing.assert_array_equal(s.right_quaternion, s.quaternion * [1, -1, -1, -1])
    np.testing.assert_allclose(s.right_quaternion, conj, atol=ULP_TOL)
    # The right quaternion's Hamilton matrix is T transposed.
    np.testing.assert_allclose(hamilton_matrix(s.right_quaternion), s.matrix.T, atol=ULP_TOL)
    # Setting by right quaternion gives the same attitude.
    tree.set_state("b", right_quaternion=conj)
    np.testing.assert_allclose(tree.state("b").quaternion, q, atol=ULP_TOL)


def test_state_matrix_and_quaternion_agree_whichever_is_set():
    tree = dynbody.FrameTree()
    tree.add_frame("a")
    tree.add_frame("b", "a")
    t = euler_matrix("yaw_pitch_roll", [0.3, -0.2, 1.1])
    tree.set_state("b", matrix=t)
    s = tree.state("b")
    np.testing.assert_allclose(s.matrix, t, atol=ULP_TOL)
    np.testing.assert_allclose(hamilton_matrix(s.quaternion), t, atol=ULP_TOL)


def test_there_are_twelve_sequences_with_jeod_names():
    names = dynbody.euler_sequences()
    assert len(names) == 12 == len(set(names))
    for name in names:
        axes = sequence_axes(name)
        assert axes[0] != axes[1] and axes[1] != axes[2]
    assert sequence_axes("yaw_pitch_roll") == [2, 1, 0]
    assert "yaw_pitch_roll" in names and "roll_pitch_roll" in names


def test_yaw_pitch_roll_is_z_then_y_then_x():
    yaw, pitch, roll = 0.3, -0.2, 1.1
    expected = elementary(0, roll) @ elementary(1, pitch) @ elementary(2, yaw)
    np.testing.assert_allclose(dynbody.matrix_from_euler("yaw_pitch_roll", [yaw, pitch, roll]), expected, atol=ULP_TOL)
    # A pure 90 deg yaw maps parent x onto this frame's -y.
    t = dynbody.matrix_from_euler("yaw_pitch_roll", [math.pi / 2, 0, 0])
    np.testing.assert_allclose(t @ [1, 0, 0], [0, -1, 0], atol=ULP_TOL)


@pytest.mark.parametrize("name", dynbody.euler_sequences())
def test_euler_round_trip_against_independent_implementation(name):
    rng = np.random.default_rng(dynbody.euler_sequences().index(name))
    symmetric = sequence_axes(name)[0] == sequence_axes(name)[2]
    for _ in range(200):
        a, c = rng.uniform(-math.pi, math.pi, size=2)
        # Middle angle inside its range and at least 0.05 rad from gimbal lock, where the
        # first and third angles are unique.
        b = rng.uniform(0.05, math.pi - 0.05) if symmetric else rng.uniform(-math.pi / 2 + 0.05, math.pi / 2 - 0.05)
        angles = np.array([a, b, c])
        t = euler_matrix(name, angles)
        np.testing.assert_allclose(dynbody.matrix_from_euler(name, angles), t, atol=ULP_TOL)
        back = dynbody.euler_from_matrix(name, t)
        # Angle errors are ~ulp / sin(distance to lock) <= 1.1e-16 / sin(0.05) ~ 2e-15,
        # times a few operations: 1e-13 bounds them with margin.
        np.testing.assert_allclose(back, angles, atol=1e-13)


@pytest.mark.parametrize("name", dynbody.euler_sequences())
def test_euler_at_gimbal_lock_still_reproduces_the_matrix(name):
    symmetric = sequence_axes(name)[0] == sequence_axes(name)[2]
    for b in [0.0, math.pi] if symmetric else [math.pi / 2, -math.pi / 2]:
        t = euler_matrix(name, [0.4, b, -1.2])
        back = dynbody.euler_from_matrix(name, t)
        # Only a + c or a - c is defined here; the angles must still rebuild T. The matrix
        # elements are O(1), a handful of operations each: 1e-14.
        np.testing.assert_allclose(euler_matrix(name, back), t, atol=1e-14)


def test_quaternion_derivative_is_minus_half_omega_times_q_and_matches_finite_difference():
    rng = np.random.default_rng(7)
    q = random_unit_quaternion(rng)
    w = np.array([0.2, -0.5, 0.8])
    dq = dynbody.left_quaternion_derivative(q, w)
    np.testing.assert_allclose(dq, hamilton_product([0.0, *(-0.5 * w)], q), atol=ULP_TOL)
    # Finite difference along a constant-rate rotation: T(t) = E(ŵ, |w| t) T0, whose
    # quaternion is Q(t) = Q_E(t) ⊗ Q0. Centred difference truncation error
    # h²/6·(|w|/2)³ ≈ 2.4e-11 for h = 1e-4 s, round-off ~1e-16/h = 1e-12: tolerance 1e-10.
    rate = np.linalg.norm(w)

    def at(time):
        return hamilton_product(dynbody.left_quaternion_from_axis_angle(w, rate * time), q)

    h = 1e-4
    np.testing.assert_allclose((at(h) - at(-h)) / (2 * h), dq, atol=1e-10)


def test_inertia_functions_against_numpy():
    rng = np.random.default_rng(3)
    t = dynbody.matrix_from_euler("roll_pitch_yaw", [0.1, 0.2, 0.3])
    moments = np.array([10.0, 20.0, 25.0])
    inertia = t.T @ np.diag(moments) @ t
    # Eigenvalues of a rotated diagonal: errors ~ulp x largest moment: 1e-13 absolute.
    np.testing.assert_allclose(dynbody.inertia_principal_moments(inertia), moments, atol=1e-13)
    rotation = dynbody.matrix_from_euler("yaw_roll_yaw", rng.uniform(0.2, 1.0, 3))
    np.testing.assert_allclose(dynbody.inertia_in_axes(inertia, rotation), rotation @ inertia @ rotation.T, atol=1e-13)
    mass, d = 3.0, np.array([0.5, -1.0, 2.0])
    expected = inertia + mass * (d @ d * np.eye(3) - np.outer(d, d))
    np.testing.assert_allclose(dynbody.inertia_shifted_from_center_of_mass(inertia, mass, d), expected, atol=1e-13)


def test_tolerances_are_exported():
    assert dynbody.UNIT_NORM_TOLERANCE == 1e-9
    assert dynbody.ORTHONORMAL_TOLERANCE == 1e-9
    # A quaternion within the tolerance is accepted and normalized exactly.
    t = dynbody.matrix_from_left_quaternion([1.0 + 5e-10, 0.0, 0.0, 0.0])
    np.testing.assert_allclose(t, np.eye(3), atol=ULP_TOL)
