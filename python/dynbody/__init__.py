"""dynbody: spacecraft rigid-body dynamics — NASA JEOD's Dynamic Body Model rebuilt as a
Rust engine with this Python API.

Conventions (the same as JEOD's; see ``docs/conventions.md``):

- SI units throughout: m, m/s, rad, rad/s, kg, kg·m², s.
- A frame's state is relative to its parent: the position and velocity of its origin
  relative to the parent's origin, in the parent's axes; the attitude; and the angular
  velocity of the frame relative to the parent, in the frame's *own* axes.
- Attitude is JEOD's *left transformation quaternion* ``[s, x, y, z]`` (scalar first),
  parent→this, whose Hamilton rotation matrix is the transformation matrix
  ``T_parent_this`` (``v_this = T @ v_parent``; its rows are this frame's axes in parent
  components). A frame rotated by +θ about the unit axis ``u`` has
  ``Q = [cos θ/2, −sin θ/2·u]``; the *right* quaternion is the conjugate of ``Q``.
- Euler angles are JEOD *transformation* sequences named like ``"yaw_pitch_roll"``
  (roll = x, pitch = y, yaw = z): z, then y, then x, ``T = T_x(roll) T_y(pitch) T_z(yaw)``.
- Mass (:class:`MassTree`, :class:`MassProperties`): the centre of mass is given in the
  body's *structural* frame; the inertia is about the centre of mass in *body* axes, in
  tensor form (off-diagonal elements are the *negated* products of inertia); ``T_struct_body``
  maps structural to body components. Mass points have a position in the structural frame
  and an orientation ``T_struct_point``. Euler angles passed as ``(sequence_name, angles)``
  are in radians.
- Dynamic bodies (:class:`World`): each body has body frames ``<body>.structure``,
  ``<body>.core_body``, ``<body>.composite_body`` and ``<body>.<point>`` (vehicle points),
  all children of the body's inertial *integration frame*, with states relative to it.
  States are set staged on any body frame of a body tree (which becomes the source of
  those items) and carried everywhere by ``propagate_state`` — attitude first; rate and
  position need the attitude; velocity needs attitude and rate.
- Time: :class:`Epoch` is exact to the nanosecond in any of UTC, TAI, TT, TDB, ET, GPST…;
  :class:`SimClock` accumulates steps as integers (no drift).
- Running: :meth:`World.step` / :meth:`World.run` integrate every root body with the
  loads (forces, torques, wrenches in the body's structural frame, in the categories
  effector / environmental / non_transmitted) and the gravity field of the world;
  :func:`load_scenario` builds a :class:`Simulation` from a TOML scenario
  (``docs/scenarios.md``) whose ``run()`` records a :class:`Recording`. The command line
  ``dynbody run SCENARIO.toml`` and ``dynbody verify`` (:mod:`dynbody.verify`) use them.

Errors: everything the engine rejects raises a subclass of :class:`DynbodyError` whose
message names the offending frame, body, point or argument; a call that raises changes nothing.
"""

from importlib.metadata import PackageNotFoundError, version as _version

from . import _core
from ._core import (
    Epoch,
    FrameState,
    FrameTree,
    MassProperties,
    MassTree,
    Recording,
    SimClock,
    Simulation,
    World,
    euler_from_matrix,
    euler_sequences,
    inertia_in_axes,
    inertia_principal_moments,
    inertia_shifted_from_center_of_mass,
    left_quaternion_derivative,
    left_quaternion_from_axis_angle,
    left_quaternion_from_matrix,
    load_scenario,
    matrix_from_euler,
    matrix_from_left_quaternion,
)
from .errors import (
    DuplicateNameError,
    DynbodyError,
    IncompleteStateError,
    InvalidInertiaError,
    InvalidMatrixError,
    InvalidQuaternionError,
    InvalidValueError,
    NonFiniteError,
    ScenarioError,
    TimeError,
    TopologyError,
    UnknownNameError,
)

try:
    __version__ = _version("dynbody")
except PackageNotFoundError:  # running from a source tree without an installed package
    __version__ = _core.__version__

#: Largest accepted |‖q‖ − 1| of an attitude quaternion.
UNIT_NORM_TOLERANCE: float = _core.UNIT_NORM_TOLERANCE
#: Largest accepted element of |T Tᵀ − I| of a transformation matrix.
ORTHONORMAL_TOLERANCE: float = _core.ORTHONORMAL_TOLERANCE

__all__ = [
    # frames
    "FrameTree",
    "FrameState",
    # mass bodies
    "MassTree",
    "MassProperties",
    # dynamic bodies
    "World",
    # scenario runs
    "Simulation",
    "Recording",
    "load_scenario",
    # attitude and inertia
    "left_quaternion_from_matrix",
    "matrix_from_left_quaternion",
    "left_quaternion_from_axis_angle",
    "left_quaternion_derivative",
    "euler_from_matrix",
    "matrix_from_euler",
    "euler_sequences",
    "inertia_principal_moments",
    "inertia_in_axes",
    "inertia_shifted_from_center_of_mass",
    "UNIT_NORM_TOLERANCE",
    "ORTHONORMAL_TOLERANCE",
    # time
    "Epoch",
    "SimClock",
    # errors
    "DynbodyError",
    "NonFiniteError",
    "InvalidQuaternionError",
    "InvalidMatrixError",
    "InvalidInertiaError",
    "InvalidValueError",
    "UnknownNameError",
    "DuplicateNameError",
    "TopologyError",
    "IncompleteStateError",
    "TimeError",
    "ScenarioError",
    "__version__",
]
