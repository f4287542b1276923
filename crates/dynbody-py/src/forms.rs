//! The keyword-argument forms shared by several classes, converted and validated in one
//! place so that `FrameTree`, `MassTree` and `World` accept the same forms with the same
//! messages:
//!
//! - [`euler_arg`]: a pair `(sequence_name, angles_rad)` → a transformation matrix;
//! - [`PropertiesArgs`]: the core mass properties (mass, CoM, one inertia form, at most one
//!   body-axes form) of `add_body` / `set_core_properties`;
//! - [`mass_point`]: a mass point (position and at most one orientation form);
//! - [`pose`]: a structure pose (position and at most one of matrix, quaternion);
//! - [`AttitudeArgs`]: an attitude in at most (or exactly) one of quaternion, matrix,
//!   right_quaternion;
//! - [`frame_state`]: a frame state from optional parts over a current state.
//!
//! Every function converts and validates everything before returning; nothing is changed
//! anywhere (the caller applies the result).

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PySequence, PyString};

use dynbody::frame::FrameState;
use dynbody::mass::{MassPoint, MassProperties};
use dynbody::math::{
    finite_vector, validate_transformation_matrix, EulerSequence, InertiaTensor, LeftQuaternion, Matrix3,
    Pose,
};

use crate::convert::{array4, matrix3, vector3};
use crate::errors::{invalid_value, IntoPyResult};

/// `(sequence_name, angles_rad)` → the transformation matrix of the JEOD Euler sequence.
/// Any sequence of two items is accepted (a tuple or a list).
pub fn euler_arg(obj: &Bound<'_, PyAny>, what: &dyn Fn() -> String) -> PyResult<Matrix3> {
    let expected = || {
        format!(
            "{} must be a pair (sequence_name, angles_rad), e.g. (\"yaw_pitch_roll\", [0.0, 0.0, 0.0])",
            what()
        )
    };
    if obj.is_instance_of::<PyString>() || obj.is_instance_of::<PyBytes>() {
        return Err(PyTypeError::new_err(expected()));
    }
    let pair = obj
        .cast::<PySequence>()
        .map_err(|_| PyTypeError::new_err(expected()))?;
    if pair.len()? != 2 {
        return Err(PyTypeError::new_err(expected()));
    }
    let name = pair.get_item(0)?;
    let name = name
        .cast::<PyString>()
        .map_err(|_| PyTypeError::new_err(expected()))?;
    let sequence = name.to_str()?.parse::<EulerSequence>().py()?;
    let angles_what = || format!("{} angles", what());
    let angles = vector3(&pair.get_item(1)?, &angles_what)?;
    sequence
        .try_to_matrix([angles.x, angles.y, angles.z], angles_what)
        .py()
}

/// The keyword arguments that describe a body's core mass properties (shared by
/// `MassTree.add_body`, `MassTree.set_core_properties`, `World.add_body` and
/// `World.set_core_properties`).
pub struct PropertiesArgs<'a, 'py> {
    pub mass: f64,
    pub center_of_mass: &'a Bound<'py, PyAny>,
    pub inertia: Option<&'a Bound<'py, PyAny>>,
    pub principal_moments: Option<&'a Bound<'py, PyAny>>,
    pub principal_axes: Option<&'a Bound<'py, PyAny>>,
    pub inertia_about_structure_origin: Option<&'a Bound<'py, PyAny>>,
    pub t_struct_body: Option<&'a Bound<'py, PyAny>>,
    pub body_euler: Option<&'a Bound<'py, PyAny>>,
    /// Skip the triangle inequality (``allow_nonphysical_inertia``).
    pub allow_nonphysical_inertia: bool,
}

impl PropertiesArgs<'_, '_> {
    /// Converts and validates everything (the engine checks mass, CoM, axes and inertia) and
    /// returns the core properties of the mass body `body`; nothing is changed anywhere.
    pub fn build(&self, body: &str) -> PyResult<MassProperties> {
        let label = || format!("mass body '{body}'");
        let field = |f: &'static str| move || format!("mass body '{body}' {f}");
        let form = match (
            self.inertia,
            self.principal_moments,
            self.inertia_about_structure_origin,
        ) {
            (Some(i), None, None) => InertiaForm::Tensor(i),
            (None, Some(m), None) => InertiaForm::Principal(m),
            (None, None, Some(o)) => InertiaForm::AboutStructureOrigin(o),
            (i, m, o) => {
                let given: Vec<&str> = [
                    ("inertia", i.is_some()),
                    ("principal_moments", m.is_some()),
                    ("inertia_about_structure_origin", o.is_some()),
                ]
                .into_iter()
                .filter_map(|(name, given)| given.then_some(name))
                .collect();
                let got = if given.is_empty() {
                    "none was given".to_owned()
                } else {
                    format!("got {}", given.join(" and "))
                };
                return Err(invalid_value(
                    format!("inertia of {}", label()),
                    format!("give exactly one of inertia, principal_moments, inertia_about_structure_origin ({got})"),
                ));
            }
        };
        if self.principal_axes.is_some() && self.principal_moments.is_none() {
            return Err(invalid_value(
                field("principal_axes")(),
                "it is only used together with principal_moments",
            ));
        }
        if self.t_struct_body.is_some() && self.body_euler.is_some() {
            return Err(invalid_value(
                format!("body axes of {}", label()),
                "give at most one of t_struct_body, body_euler",
            ));
        }
        let center_of_mass = vector3(self.center_of_mass, &field("center_of_mass"))?;
        let t_struct_body = match (self.t_struct_body, self.body_euler) {
            // Validated as a rotation by the engine ("... T_struct_body").
            (Some(t), _) => matrix3(t, &field("t_struct_body"))?,
            (None, Some(e)) => euler_arg(e, &field("body_euler"))?,
            (None, None) => Matrix3::identity(),
        };
        let inertia = match form {
            InertiaForm::Tensor(i) => InertiaTensor::with_triangle_check(
                matrix3(i, &field("inertia"))?,
                label,
                !self.allow_nonphysical_inertia,
            )
            .py()?,
            InertiaForm::Principal(moments) => {
                let moments = vector3(moments, &field("principal_moments"))?;
                let moments = finite_vector(field("principal_moments"), moments).py()?;
                let axes = match self.principal_axes {
                    Some(a) => {
                        let a = matrix3(a, &field("principal_axes"))?;
                        validate_transformation_matrix(&a, field("principal_axes")).py()?;
                        a
                    }
                    None => Matrix3::identity(),
                };
                if self.allow_nonphysical_inertia {
                    let diagonal = Matrix3::from_diagonal(&moments);
                    InertiaTensor::new_allowing_nonphysical(axes.transpose() * diagonal * axes, label).py()?
                } else {
                    InertiaTensor::from_principal([moments.x, moments.y, moments.z], &axes, label).py()?
                }
            }
            InertiaForm::AboutStructureOrigin(_) if self.allow_nonphysical_inertia => {
                return Err(invalid_value(
                    field("allow_nonphysical_inertia")(),
                    "applies to inertia or principal_moments, not inertia_about_structure_origin",
                ));
            }
            InertiaForm::AboutStructureOrigin(origin) => {
                let i_origin = matrix3(origin, &field("inertia_about_structure_origin"))?;
                return MassProperties::from_inertia_about_structure_origin(
                    self.mass,
                    center_of_mass,
                    t_struct_body,
                    i_origin,
                    label,
                )
                .py();
            }
        };
        MassProperties::new(self.mass, center_of_mass, t_struct_body, inertia, label).py()
    }
}

/// The one inertia form given to `add_body` / `set_core_properties`.
enum InertiaForm<'a, 'py> {
    /// About the CoM in body axes.
    Tensor(&'a Bound<'py, PyAny>),
    /// Principal moments (with `principal_axes`, default identity).
    Principal(&'a Bound<'py, PyAny>),
    /// About the structural origin in structural axes.
    AboutStructureOrigin(&'a Bound<'py, PyAny>),
}

/// The mass point `name` of `body`: `position` (m, structural frame) and the orientation
/// T_struct_point in at most one of `matrix`, `quaternion` (left), `euler` (default
/// identity). Messages name `mass point '<body>.<name>' <field>`.
pub fn mass_point(
    body: &str,
    name: &str,
    position: &Bound<'_, PyAny>,
    matrix: Option<&Bound<'_, PyAny>>,
    quaternion: Option<&Bound<'_, PyAny>>,
    euler: Option<&Bound<'_, PyAny>>,
) -> PyResult<MassPoint> {
    let what = |f: &'static str| move || format!("mass point '{body}.{name}' {f}");
    let given = [matrix.is_some(), quaternion.is_some(), euler.is_some()];
    if given.iter().filter(|g| **g).count() > 1 {
        return Err(invalid_value(
            format!("orientation of mass point '{body}.{name}'"),
            "give at most one of matrix, quaternion, euler",
        ));
    }
    let position = vector3(position, &what("position"))?;
    let position = finite_vector(what("position"), position).py()?;
    if let Some(q) = quaternion {
        let q =
            LeftQuaternion::from_scalar_first(array4(q, &what("quaternion"))?, what("quaternion")).py()?;
        MassPoint::from_quaternion(name, position, &q)
    } else {
        let t = if let Some(m) = matrix {
            let t = matrix3(m, &what("matrix"))?;
            validate_transformation_matrix(&t, what("matrix")).py()?;
            t
        } else if let Some(e) = euler {
            euler_arg(e, &what("euler"))?
        } else {
            Matrix3::identity()
        };
        MassPoint::new(name, position, t)
    }
    .py()
}

/// A pose: `position` (m, parent axes) and the orientation T_parent_this in at most one of
/// `matrix`, `quaternion` (left; default identity). `what` names the pose (e.g. "pose of
/// mass body 'a' in 'b'"); the fields are named `<what> position` etc.
pub fn pose(
    what: &dyn Fn() -> String,
    position: &Bound<'_, PyAny>,
    matrix: Option<&Bound<'_, PyAny>>,
    quaternion: Option<&Bound<'_, PyAny>>,
) -> PyResult<Pose> {
    let field = |f: &'static str| move || format!("{} {f}", what());
    if matrix.is_some() && quaternion.is_some() {
        return Err(invalid_value(what(), "give at most one of matrix, quaternion"));
    }
    let position = vector3(position, &field("position"))?;
    if let Some(q) = quaternion {
        let q =
            LeftQuaternion::from_scalar_first(array4(q, &field("quaternion"))?, field("quaternion")).py()?;
        Pose::from_quaternion(position, &q, what)
    } else {
        let t = match matrix {
            Some(m) => matrix3(m, &field("matrix"))?,
            None => Matrix3::identity(),
        };
        Pose::new(position, t, what)
    }
    .py()
}

/// An attitude T_parent_this given as at most one of `quaternion` (left, [s, x, y, z]),
/// `matrix` (shape (3, 3)) or `right_quaternion` (the conjugate of the left one).
#[derive(Clone, Copy)]
pub struct AttitudeArgs<'a, 'py> {
    pub quaternion: Option<&'a Bound<'py, PyAny>>,
    pub matrix: Option<&'a Bound<'py, PyAny>>,
    pub right_quaternion: Option<&'a Bound<'py, PyAny>>,
}

impl AttitudeArgs<'_, '_> {
    /// The names of the forms given, in the order quaternion, matrix, right_quaternion.
    pub fn given(&self) -> Vec<&'static str> {
        [
            ("quaternion", self.quaternion.is_some()),
            ("matrix", self.matrix.is_some()),
            ("right_quaternion", self.right_quaternion.is_some()),
        ]
        .into_iter()
        .filter_map(|(name, given)| given.then_some(name))
        .collect()
    }

    /// Whether any form was given.
    pub fn is_given(&self) -> bool {
        !self.given().is_empty()
    }

    /// InvalidValueError ("attitude of frame '<frame>'") if more than one form was given.
    pub fn check_at_most_one(&self, frame: &str) -> PyResult<()> {
        if self.given().len() > 1 {
            return Err(invalid_value(
                format!("attitude of frame '{frame}'"),
                "give at most one of quaternion, matrix, right_quaternion",
            ));
        }
        Ok(())
    }

    /// The attitude of `frame` (None when no form was given), after
    /// [`Self::check_at_most_one`]; the fields are named `frame '<frame>' quaternion` etc.
    pub fn parse(&self, frame: &str) -> PyResult<Option<LeftQuaternion>> {
        self.check_at_most_one(frame)?;
        let what = |field: &'static str| move || format!("frame '{frame}' {field}");
        Ok(Some(if let Some(q) = self.quaternion {
            LeftQuaternion::from_scalar_first(array4(q, &what("quaternion"))?, what("quaternion")).py()?
        } else if let Some(q) = self.right_quaternion {
            LeftQuaternion::from_right_scalar_first(
                array4(q, &what("right_quaternion"))?,
                what("right_quaternion"),
            )
            .py()?
        } else if let Some(m) = self.matrix {
            LeftQuaternion::from_matrix(&matrix3(m, &what("matrix"))?, what("matrix")).py()?
        } else {
            return Ok(None);
        }))
    }
}

/// The state of `frame` made of the given parts over `current` (what is not given keeps
/// its current value): position (m), velocity (m/s), attitude, ang_vel (rad/s, the frame's
/// own axes). Everything is converted and validated (shapes, NaN/inf, unit norm,
/// orthonormality) before the state is returned; the fields are named `frame '<frame>' …`.
pub fn frame_state(
    frame: &str,
    current: &FrameState,
    position: Option<&Bound<'_, PyAny>>,
    velocity: Option<&Bound<'_, PyAny>>,
    attitude: AttitudeArgs<'_, '_>,
    ang_vel: Option<&Bound<'_, PyAny>>,
) -> PyResult<FrameState> {
    // The attitude forms first: two of them is a mistake whatever the values.
    attitude.check_at_most_one(frame)?;
    let what = |field: &'static str| move || format!("frame '{frame}' {field}");
    let position = match position {
        Some(p) => vector3(p, &what("position"))?,
        None => current.position,
    };
    let velocity = match velocity {
        Some(v) => vector3(v, &what("velocity"))?,
        None => current.velocity,
    };
    let q = match attitude.parse(frame)? {
        Some(q) => q,
        None => *current.attitude(),
    };
    let ang_vel = match ang_vel {
        Some(w) => vector3(w, &what("ang_vel"))?,
        None => current.ang_vel,
    };
    FrameState::new(position, velocity, q, ang_vel, || format!("frame '{frame}'")).py()
}
