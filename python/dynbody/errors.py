"""The exceptions raised by dynbody (defined in the Rust core, re-exported here).

::

    DynbodyError                          base of everything the engine raises
    ├── NonFiniteError         ValueError  NaN or infinity in an input
    ├── InvalidQuaternionError ValueError  attitude quaternion not of unit norm (1e-9)
    ├── InvalidMatrixError     ValueError  matrix not orthonormal (1e-9), or a reflection
    ├── InvalidInertiaError    ValueError  inertia not symmetric / positive definite / triangle
    ├── InvalidValueError      ValueError  value out of range, invalid name, wrong array shape
    ├── UnknownNameError       LookupError no frame / mass body / mass point / body / Euler
    │                                      sequence / time scale / integrator of that name
    │                                      (the valid integrators listed)
    ├── DuplicateNameError     ValueError  a frame / body / point of that name exists already
    ├── TopologyError                      cycle, second parent, removing or detaching what
    │                                      cannot be, frames not connected, inertial-frame
    │                                      rule, a DynBody's mass under a pure mass body, a
    │                                      frame that is not a body frame of the body's tree,
    │                                      removing a body a Simulation still refers to
    ├── IncompleteStateError               an operation needs state items (position,
    │                                      velocity, attitude, rate) not yet initialized
    ├── TimeError              ValueError  unparsable epoch, invalid clock step
    ├── DataFileError          OSError     a data file (SPK ephemeris, EOP table) missing,
    │                                      unreadable or corrupt (the broken rule named)
    ├── EphemerisError         ValueError  an ephemeris / Earth-orientation query that cannot
    │                                      be answered: unknown body, bodies not connected,
    │                                      epoch outside the data's span
    ├── ActionError                        body actions (staged initializations) that never
    │                                      become ready: waiting for each other in a cycle,
    │                                      or for a state that no action sets
    ├── ScenarioError          ValueError  a scenario file that cannot be read, is malformed
    │                                      (unknown key, wrong type, missing field) or names
    │                                      something that does not exist; attributes
    │                                      ``file``, ``line``, ``column`` (None if unknown)
    └── SurfaceImpactError                 a body's centre of mass went below a planet's
                                           reference surface during a run

Each message is the engine's text and names the offending frame or argument. A
``ScenarioError`` reads ``file:line:column: message`` for a malformed file (or one that is
not UTF-8: the first invalid byte) and ``file:line:column: <entry>: message`` for an entry
that cannot be built (``bodies[1] 'payload': ...``, at the entry's line). An error raised
when a scenario's event or trigger fires is of the class of the underlying error, its
message prefixed with the entry, its line and the time
(``file.toml:57: events[4] at t = 120 s: ...``). An argument that cannot be converted to a
float (array) at all raises the built-in ``TypeError``; a number too large for a 64-bit
float (``10**400``) raises ``InvalidValueError`` naming the argument. A ``str`` with a lone
surrogate (``"\ud800"``) cannot be encoded as UTF-8 and raises Python's own
``UnicodeEncodeError`` (a ``ValueError``) with a note naming the argument. A failed call
changes nothing: an operation that overflows half-way (a result too large for a float from
finite inputs raises ``NonFiniteError``) is undone.
"""

from ._core import (
    ActionError,
    DataFileError,
    DuplicateNameError,
    DynbodyError,
    EphemerisError,
    IncompleteStateError,
    InvalidInertiaError,
    InvalidMatrixError,
    InvalidQuaternionError,
    InvalidValueError,
    NonFiniteError,
    ScenarioError,
    SurfaceImpactError,
    TimeError,
    TopologyError,
    UnknownNameError,
)

__all__ = [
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
    "DataFileError",
    "EphemerisError",
    "ActionError",
    "ScenarioError",
    "SurfaceImpactError",
]
