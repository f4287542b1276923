"""Independent numpy implementations of the conventions, written from the textbook formulas
(not from the engine's code), for the tests to compare against.

Conventions (the package docstring of ``dynbody``): T_A_B maps A-components to
B-components (v_B = T_A_B v_A); a left quaternion q = [s, x, y, z] has Hamilton matrix
T_A_B; ang_vel of B relative to A is in B's axes.
"""

from __future__ import annotations

import numpy as np

AXIS_INDEX = {"roll": 0, "pitch": 1, "yaw": 2}


def elementary(axis: int, angle: float) -> np.ndarray:
    """T_n(θ): the transformation of a frame turned by +θ about its axis n
    (a passive rotation; T_z(θ) = [[c, s, 0], [-s, c, 0], [0, 0, 1]])."""
    c, s = np.cos(angle), np.sin(angle)
    if axis == 0:
        return np.array([[1, 0, 0], [0, c, s], [0, -s, c]])
    if axis == 1:
        return np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])
    return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])


def sequence_axes(name: str) -> list[int]:
    """ "yaw_pitch_roll" -> [2, 1, 0]: the axes in the order the rotations are applied."""
    return [AXIS_INDEX[word] for word in name.split("_")]


def euler_matrix(name: str, angles) -> np.ndarray:
    """T = T_k(c) T_j(b) T_i(a) for the sequence (i, j, k) and angles (a, b, c)."""
    i, j, k = sequence_axes(name)
    a, b, c = angles
    return elementary(k, c) @ elementary(j, b) @ elementary(i, a)


def hamilton_matrix(q) -> np.ndarray:
    """The standard Hamilton rotation matrix of the unit quaternion q = [s, x, y, z]."""
    s, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - s * z), 2 * (x * z + s * y)],
            [2 * (x * y + s * z), 1 - 2 * (x * x + z * z), 2 * (y * z - s * x)],
            [2 * (x * z - s * y), 2 * (y * z + s * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def hamilton_product(p, q) -> np.ndarray:
    """p ⊗ q, scalar first."""
    p0, pv = p[0], np.asarray(p[1:], dtype=float)
    q0, qv = q[0], np.asarray(q[1:], dtype=float)
    return np.concatenate([[p0 * q0 - pv @ qv], p0 * qv + q0 * pv + np.cross(pv, qv)])


def random_unit_quaternion(rng: np.random.Generator) -> np.ndarray:
    q = rng.normal(size=4)
    return q / np.linalg.norm(q)


class State:
    """(position, velocity, T, ang_vel) of a frame B relative to a frame A (see module doc)."""

    def __init__(self, r, v, t, w):
        self.r = np.asarray(r, dtype=float)
        self.v = np.asarray(v, dtype=float)
        self.t = np.asarray(t, dtype=float)
        self.w = np.asarray(w, dtype=float)

    @classmethod
    def identity(cls) -> State:
        return cls(np.zeros(3), np.zeros(3), np.eye(3), np.zeros(3))

    @classmethod
    def of(cls, frame_state) -> State:
        """From a dynbody.FrameState."""
        return cls(frame_state.position, frame_state.velocity, frame_state.matrix, frame_state.ang_vel)


def compose(b_in_a: State, c_in_b: State) -> State:
    """C relative to A:
    r_AC = r_AB + T_ABᵀ r_BC, v_AC = v_AB + T_ABᵀ (v_BC + ω_AB × r_BC),
    T_AC = T_BC T_AB, ω_AC = T_BC ω_AB + ω_BC."""
    t_ab = b_in_a.t
    return State(
        b_in_a.r + t_ab.T @ c_in_b.r,
        b_in_a.v + t_ab.T @ (c_in_b.v + np.cross(b_in_a.w, c_in_b.r)),
        c_in_b.t @ t_ab,
        c_in_b.t @ b_in_a.w + c_in_b.w,
    )


def relative_from_common(subject: State, reference: State) -> State:
    """Subject S relative to reference R, both given relative to one common frame O, by
    differencing in O (a different formulation from composing an inverse):
    r_RS = T_OR (r_OS − r_OR); v_RS = T_OR (v_OS − v_OR) − ω_OR × r_RS (ω_OR in R axes);
    T_RS = T_OS T_ORᵀ; ω_RS = ω_OS − T_RS ω_OR (S axes)."""
    t_or = reference.t
    r = t_or @ (subject.r - reference.r)
    v = t_or @ (subject.v - reference.v) - np.cross(reference.w, r)
    t = subject.t @ t_or.T
    w = subject.w - t @ reference.w
    return State(r, v, t, w)


def inverse(b_in_a: State) -> State:
    """A relative to B: r_BA = −T r_AB; v_BA = −T v_AB − ω_AB × r_BA; T_BA = Tᵀ;
    ω_BA = −Tᵀ ω_AB."""
    t = b_in_a.t
    r = -t @ b_in_a.r
    return State(r, -t @ b_in_a.v - np.cross(b_in_a.w, r), t.T, -t.T @ b_in_a.w)


# --- mass properties (written from the textbook definitions, not from the engine) ---------


def point_mass_inertia(mass: float, d) -> np.ndarray:
    """Tensor-form inertia of a point mass at d about the origin: m(|d|²E − d dᵀ)
    (diagonal m(y²+z²)…, off-diagonal −m·x·y…: the negated products of inertia)."""
    d = np.asarray(d, dtype=float)
    return mass * (d @ d * np.eye(3) - np.outer(d, d))


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    """A random transformation matrix (the Hamilton matrix of a random unit quaternion)."""
    return hamilton_matrix(random_unit_quaternion(rng))


def random_principal_moments(rng: np.random.Generator, scale: float = 1.0) -> np.ndarray:
    """Principal moments [a+b, b+c, a+c] with a, b, c > 0: every such triple satisfies the
    triangle inequality (and every valid triple is of this form)."""
    a, b, c = rng.uniform(0.05, 1.0, 3) * scale
    return np.array([a + b, b + c, a + c])


# --- rigid bodies: poses and rigid offsets (for the World tests) ------------------------------


class Pose:
    """A fixed placement of a frame F in a frame S: the position d of F's origin in S's axes
    and T_S_F (v_F = T_S_F v_S)."""

    def __init__(self, d, t):
        self.d = np.asarray(d, dtype=float)
        self.t = np.asarray(t, dtype=float)

    @classmethod
    def identity(cls) -> Pose:
        return cls(np.zeros(3), np.eye(3))

    def then(self, c_in_b: Pose) -> Pose:
        """`self` = B in A; returns C in A: d_AC = d_AB + T_ABᵀ d_BC, T_AC = T_BC T_AB."""
        return Pose(self.d + self.t.T @ c_in_b.d, c_in_b.t @ self.t)

    def inverse(self) -> Pose:
        """A in B: d_BA = −T_AB d_AB, T_BA = T_ABᵀ."""
        return Pose(-self.t @ self.d, self.t.T)


def mated_structure_pose(parent_point: Pose, child_point: Pose) -> Pose:
    """The child's structure in the parent's structure when the child's point is placed on
    the parent's point with the child point frame equal to the parent point frame turned
    180° about the point z axis: T_Pp_Pc = T_z(π) = diag(−1, −1, 1), so
    T_parent_Pc = T_z(π) T_parent_Pp = T_child_Pc T_parent_child, i.e.
    T_parent_child = T_child_Pcᵀ T_z(π) T_parent_Pp; and the point's origin coincides:
    d_Pp = d_child + T_parent_childᵀ d_Pc."""
    t_pc_in_parent = np.diag([-1.0, -1.0, 1.0]) @ parent_point.t
    t_parent_child = child_point.t.T @ t_pc_in_parent
    return Pose(parent_point.d - t_parent_child.T @ child_point.d, t_parent_child)


def rigid_offset(s: State, f_in_s: Pose) -> State:
    """State of a frame F fixed in S at `f_in_s` = (d, T_SF), given S's state (all relative
    to one reference frame): r_F = r_S + T_Sᵀ d, v_F = v_S + T_Sᵀ (ω_S × d),
    T_F = T_SF T_S, ω_F = T_SF ω_S."""
    d, t_sf = f_in_s.d, f_in_s.t
    return State(s.r + s.t.T @ d, s.v + s.t.T @ np.cross(s.w, d), t_sf @ s.t, t_sf @ s.w)


def rigid_offset_inverse(f: State, f_in_s: Pose) -> State:
    """The inverse of `rigid_offset`: S's state from F's, solving the four equations for S:
    T_S = T_SFᵀ T_F, ω_S = T_SFᵀ ω_F, r_S = r_F − T_Sᵀ d, v_S = v_F − T_Sᵀ (ω_S × d)."""
    d, t_sf = f_in_s.d, f_in_s.t
    t_s = t_sf.T @ f.t
    w_s = t_sf.T @ f.w
    return State(f.r - t_s.T @ d, f.v - t_s.T @ np.cross(w_s, d), t_s, w_s)
