//! The planet dicts of `World.set_environment` and the gravity controls as dicts.

use super::*;

/// The keys of a planet dict of `World.set_environment`.
const PLANET_KEYS: &str =
    "name, mu, gravity_field, rotation, eop, polar_motion, pole_offsets, equation_of_equinoxes, position";
/// The `(key, value)` pairs of `obj`, a dict with str keys (each one of `allowed`, a
/// comma-separated list); `what` names the dict in errors. None values count as absent.
fn dict_entries<'py>(
    obj: &Bound<'py, PyAny>,
    what: &str,
    allowed: &str,
) -> PyResult<Vec<(String, Bound<'py, PyAny>)>> {
    let dict = obj.cast::<PyDict>().map_err(|_| {
        PyTypeError::new_err(format!(
            "{what} must be a dict (keys {allowed}), not {}",
            obj.get_type().name().map(|n| n.to_string()).unwrap_or_default()
        ))
    })?;
    let mut out = Vec::with_capacity(dict.len());
    for (key, value) in dict.iter() {
        let key: String = key.extract().map_err(|_| {
            PyTypeError::new_err(format!("{what}: the keys must be strings (expected {allowed})"))
        })?;
        if !allowed.split(", ").any(|k| k == key) {
            return Err(invalid_value(
                what.to_string(),
                format!("unknown key '{key}' (expected {allowed})"),
            ));
        }
        if !value.is_none() {
            out.push((key, value));
        }
    }
    Ok(out)
}

fn type_error(what: &str, key: &str, expected: &str, got: &Bound<'_, PyAny>) -> PyErr {
    PyTypeError::new_err(format!(
        "{what} '{key}' must be {expected}, not {}",
        got.get_type().name().map(|n| n.to_string()).unwrap_or_default()
    ))
}

fn str_value(what: &str, key: &str, value: &Bound<'_, PyAny>) -> PyResult<String> {
    match value.cast::<PyString>() {
        Ok(s) => Ok(s.to_str()?.to_owned()),
        Err(_) => Err(type_error(what, key, "a str", value)),
    }
}

fn bool_value(what: &str, key: &str, value: &Bound<'_, PyAny>) -> PyResult<bool> {
    match value.cast::<PyBool>() {
        Ok(b) => Ok(b.is_true()),
        Err(_) => Err(type_error(what, key, "a bool", value)),
    }
}

fn float_value(what: &str, key: &str, value: &Bound<'_, PyAny>) -> PyResult<f64> {
    if value.is_instance_of::<PyString>() || value.is_instance_of::<PyBool>() {
        return Err(type_error(what, key, "a number", value));
    }
    crate::convert::float_or(value, &format!("{what} '{key}'"), || {
        type_error(what, key, "a number", value)
    })
}

/// The rotation names of a planet dict.
const ROTATIONS: &str = "\"iau2006\", \"iau76_80\", \"rotation_angle_only\", \"iau_moon\" or \"none\"";

/// One planet dict of `World.set_environment` (`index` in the list), checked: unknown keys,
/// types, the rotation name, `eop` only with an Earth rotation, `position` only without an
/// ephemeris. Data files are loaded here.
fn planet_spec(obj: &Bound<'_, PyAny>, index: usize, has_ephemeris: bool) -> PyResult<PlanetSpec> {
    let mut what = format!("planets[{index}]");
    let entries = dict_entries(obj, &what, PLANET_KEYS)?;
    let Some((_, name)) = entries.iter().find(|(k, _)| k == "name") else {
        return Err(invalid_value(what, "needs a 'name' (e.g. \"Earth\")"));
    };
    let name = str_value(&what, "name", name)?;
    what = format!("planets[{index}] '{name}'");
    let mut planet = PlanetSpec::new(&name);
    let mut rotation: Option<String> = None;
    let mut eop: Option<EopTable> = None;
    let mut eop_use = dynbody::env::EopUse::default();
    let mut equinoxes = dynbody::env::EquationOfEquinoxes::default();
    for (key, value) in &entries {
        match key.as_str() {
            "mu" => planet.mu = Some(float_value(&what, key, value)?),
            "gravity_field" => planet.field = Some(field_arg(value, &format!("{what} 'gravity_field'"))?),
            "rotation" => rotation = Some(str_value(&what, key, value)?),
            "eop" => eop = Some(eop_arg(value, &format!("{what} 'eop'"))?),
            "polar_motion" => eop_use.polar_motion = bool_value(&what, key, value)?,
            "pole_offsets" => eop_use.pole_offsets = bool_value(&what, key, value)?,
            "equation_of_equinoxes" => {
                equinoxes =
                    dynbody::env::EquationOfEquinoxes::from_name(&str_value(&what, key, value)?).py()?
            }
            "position" => {
                if has_ephemeris {
                    return Err(invalid_value(
                        format!("{what} 'position'"),
                        "is for planets without an ephemeris; the ephemeris gives it",
                    ));
                }
                planet.fixed_position = vector3(value, &|| format!("{what} 'position'"))?;
            }
            _ => {}
        }
    }
    let earth = |model: EarthRotationModel, eop: Option<EopTable>| {
        Some(PlanetRotation::Earth(
            EarthOrientation::with_eop_use(model, eop, eop_use).with_equation_of_equinoxes(equinoxes),
        ))
    };
    let has_eop = eop.is_some();
    planet.rotation = match rotation.as_deref() {
        None if has_eop => earth(EarthRotationModel::Iau2006, eop),
        None => None,
        Some(model @ ("iau2006" | "iau76_80" | "rotation_angle_only")) => {
            earth(earth_model_arg(model, &what)?, eop)
        }
        Some("iau_moon") => Some(PlanetRotation::MoonIau),
        Some("none") => Some(PlanetRotation::None),
        Some(other) => {
            return Err(invalid_value(
                format!("{what} 'rotation'"),
                format!("'{other}' is not a rotation (expected {ROTATIONS})"),
            ))
        }
    };
    if has_eop && !matches!(planet.rotation, Some(PlanetRotation::Earth(_))) {
        return Err(invalid_value(
            format!("{what} 'eop'"),
            "applies only to an Earth rotation model (rotation \"iau2006\", \"iau76_80\" or \"rotation_angle_only\")",
        ));
    }
    Ok(planet)
}

/// `World.set_environment`'s arguments as the engine's spec.
pub(crate) fn environment_spec(
    planets: &Bound<'_, PyAny>,
    ephemeris: Option<&Bound<'_, PyAny>>,
) -> PyResult<EnvironmentSpec> {
    let ephemeris = match ephemeris {
        None => EphemerisSource::Fixed,
        Some(e) => match e.cast::<PyEphemeris>() {
            Ok(e) => EphemerisSource::Spk(SharedSpk(e.get().inner.clone())),
            Err(_) => {
                let path: PathBuf = e.extract().map_err(|_| {
                    PyTypeError::new_err(format!(
                        "argument 'ephemeris' must be an Ephemeris or the path of an SPK file, not {}",
                        e.get_type().name().map(|n| n.to_string()).unwrap_or_default()
                    ))
                })?;
                EphemerisSource::Spk(SharedSpk(Arc::new(SpkFile::load(&data_file(&path)).py()?)))
            }
        },
    };
    let has_ephemeris = matches!(ephemeris, EphemerisSource::Spk(_));
    if planets.is_instance_of::<PyString>() || planets.is_instance_of::<PyDict>() {
        return Err(PyTypeError::new_err(
            "argument 'planets' must be a list of planet dicts, not a single str or dict",
        ));
    }
    let iter = planets.try_iter().map_err(|_| {
        PyTypeError::new_err(format!(
            "argument 'planets' must be a list of planet dicts, not {}",
            planets
                .get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ))
    })?;
    let mut specs = Vec::new();
    for (index, planet) in iter.enumerate() {
        specs.push(planet_spec(&planet?, index, has_ephemeris)?);
    }
    Ok(EnvironmentSpec {
        ephemeris,
        planets: specs,
    })
}
