//! Body actions (`dynbody::actions`): the dicts of `World.apply_actions` and
//! `World.initialize`, read into the scenario's serde types (`BodyActionSpec`,
//! `InitializerSpec`: the spellings of `[[initializers]]`, `[[attachments]]` and the
//! `set_mass` event) by [`crate::spec`] and converted by `dynbody::scenario::call`.
//!
//! Every dict is checked completely before anything is applied; the engine then applies
//! the actions on a copy of the World that replaces it only on success.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};

use dynbody::actions::{BodyAction, StateInit};
use dynbody::scenario::call;
use dynbody::scenario::{BodyActionSpec, InitializerSpec};

use crate::errors::IntoPyResult;
use crate::spec::from_py;

/// A state initialization from its dict (an `[[initializers]]` entry; `what` names it).
pub(crate) fn state_init(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<StateInit> {
    let spec: InitializerSpec = from_py(obj, what)?;
    call::state_init(&spec, what).py()
}

/// The action list of `World.apply_actions`: a list (or tuple) of action dicts.
pub(crate) fn body_actions(actions: &Bound<'_, PyAny>) -> PyResult<Vec<BodyAction>> {
    if actions.is_instance_of::<PyDict>() || actions.is_instance_of::<PyString>() {
        return Err(PyTypeError::new_err(
            "argument 'actions' must be a list of action dicts, not a single dict or str",
        ));
    }
    let list = actions
        .try_iter()
        .and_then(|items| items.collect::<PyResult<Vec<_>>>());
    let items = list.map_err(|_| {
        PyTypeError::new_err(format!(
            "argument 'actions' must be a list of action dicts, not {}",
            actions
                .get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ))
    })?;
    let list = PyList::new(actions.py(), items)?;
    let specs: Vec<BodyActionSpec> = from_py(list.as_any(), "actions")?;
    call::body_actions(&specs, "actions").py()
}
