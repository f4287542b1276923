//! Mass properties of a body or of a composite.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::math::{validate_transformation_matrix, InertiaTensor, LeftQuaternion, Matrix3, Vector3};

/// Mass properties (JEOD `MassProperties`): the mass, the centre of mass in the structural
/// frame, the orientation of the body axes, and the inertia about the CoM in body axes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MassProperties {
    mass: f64,
    position: Vector3,
    t_struct_body: Matrix3,
    inertia: InertiaTensor,
    inverse_inertia: Matrix3,
    /// The same inertia in structural axes, `T_sbᵀ · I · T_sb`, kept so that composites
    /// need not rotate every part's tensor into structure axes again.
    inertia_struct: Matrix3,
}

impl MassProperties {
    /// From the mass (kg, finite, > 0), the CoM position (m, structural frame), the
    /// transformation `T_struct_body` (validated as a rotation) and the inertia about the CoM
    /// in body axes (kg·m², already validated as an [`InertiaTensor`]).
    pub fn new(
        mass: f64,
        center_of_mass: Vector3,
        t_struct_body: Matrix3,
        inertia_body: InertiaTensor,
        what: impl Fn() -> String,
    ) -> Result<Self> {
        check_mass(mass, &what)?;
        Error::check_finite(|| format!("{} center of mass", what()), center_of_mass.as_slice())?;
        validate_transformation_matrix(&t_struct_body, || format!("{} T_struct_body", what()))?;
        let t = LeftQuaternion::from_matrix_unchecked(&t_struct_body).matrix();
        let properties = Self::assemble(mass, center_of_mass, t, inertia_body);
        properties.check_finite(|| {
            format!(
                "{} inertia (its inverse or its structural-axis form overflows)",
                what()
            )
        })?;
        Ok(properties)
    }

    /// `NonFinite` naming `what` unless every element (the mass, the CoM, the inertia, its
    /// inverse and its structural-axis form) is finite: a composite of finite parts, or the
    /// inverse of an extreme tensor, can still overflow.
    pub(crate) fn check_finite(&self, what: impl FnOnce() -> String) -> Result<()> {
        let finite = self.mass.is_finite()
            && self.position.iter().all(|v| v.is_finite())
            && self.inertia.matrix().iter().all(|v| v.is_finite())
            && self.inverse_inertia.iter().all(|v| v.is_finite())
            && self.inertia_struct.iter().all(|v| v.is_finite());
        if finite {
            Ok(())
        } else {
            Err(Error::NonFinite { what: what() })
        }
    }

    /// Body axes aligned with the structural axes, inertia as a full tensor (kg·m², tensor
    /// form, see docs/conventions.md) about the CoM.
    pub fn aligned(
        mass: f64,
        center_of_mass: Vector3,
        inertia: Matrix3,
        what: impl Fn() -> String,
    ) -> Result<Self> {
        let inertia = InertiaTensor::new(inertia, &what)?;
        Self::new(mass, center_of_mass, Matrix3::identity(), inertia, what)
    }

    /// From an inertia given about the **structural origin** in **structural axes**
    /// (kg·m²): shifted to the CoM by the parallel-axis theorem and rotated into body axes,
    /// `I_body = T_sb · (I_O − m(|r|²E − r rᵀ)) · T_sbᵀ`.
    pub fn from_inertia_about_structure_origin(
        mass: f64,
        center_of_mass: Vector3,
        t_struct_body: Matrix3,
        inertia_struct_origin: Matrix3,
        what: impl Fn() -> String,
    ) -> Result<Self> {
        check_mass(mass, &what)?;
        Error::check_finite(|| format!("{} center of mass", what()), center_of_mass.as_slice())?;
        validate_transformation_matrix(&t_struct_body, || format!("{} T_struct_body", what()))?;
        let about_origin = InertiaTensor::new(inertia_struct_origin, || {
            format!("{} (about the structural origin)", what())
        })?;
        let about_com = about_origin.shifted_to_center_of_mass(mass, &center_of_mass, || {
            format!("{} (shifted to the center of mass)", what())
        })?;
        Self::new(
            mass,
            center_of_mass,
            t_struct_body,
            about_com.in_axes(&t_struct_body),
            what,
        )
    }

    pub(crate) fn assemble(
        mass: f64,
        position: Vector3,
        t_struct_body: Matrix3,
        inertia: InertiaTensor,
    ) -> Self {
        let inertia_struct = t_struct_body.transpose() * inertia.matrix() * t_struct_body;
        Self::assemble_with_structure_inertia(mass, position, t_struct_body, inertia, inertia_struct)
    }

    /// As [`Self::assemble`] when the structural-axis inertia is already known.
    pub(crate) fn assemble_with_structure_inertia(
        mass: f64,
        position: Vector3,
        t_struct_body: Matrix3,
        inertia: InertiaTensor,
        inertia_struct: Matrix3,
    ) -> Self {
        let inertia_struct = (inertia_struct + inertia_struct.transpose()) * 0.5;
        Self {
            mass,
            position,
            t_struct_body,
            inverse_inertia: inertia.inverse(),
            inertia,
            inertia_struct,
        }
    }

    /// Mass (kg).
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Centre of mass in the structural frame (m).
    pub fn position(&self) -> &Vector3 {
        &self.position
    }

    /// `T_struct_body`: structural-axis components to body-axis components.
    pub fn t_struct_body(&self) -> &Matrix3 {
        &self.t_struct_body
    }

    /// Inertia about the CoM in body axes (kg·m²).
    pub fn inertia(&self) -> &InertiaTensor {
        &self.inertia
    }

    /// Inverse of [`Self::inertia`] (1/(kg·m²)), kept consistent with it.
    pub fn inverse_inertia(&self) -> &Matrix3 {
        &self.inverse_inertia
    }

    /// Inertia about the CoM in structural axes (kg·m²): `T_sbᵀ · I_body · T_sb`.
    pub fn inertia_in_structure_axes(&self) -> &Matrix3 {
        &self.inertia_struct
    }
}

fn check_mass(mass: f64, what: impl Fn() -> String) -> Result<()> {
    Error::check_finite(|| format!("{} mass", what()), &[mass])?;
    if mass <= 0.0 {
        return Err(Error::InvalidValue {
            what: format!("{} mass", what()),
            rule: format!("must be positive (kg), got {mass}"),
        });
    }
    Ok(())
}
