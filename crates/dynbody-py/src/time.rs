//! `Epoch` and `SimClock`: wrappers of `dynbody::time` (hifitime).

use pyo3::basic::CompareOp;
use pyo3::prelude::*;

use dynbody::time::{duration_from_seconds, parse_epoch, parse_time_scale, Epoch, SimClock};

use crate::errors::IntoPyResult;

/// An instant of time (exact to the nanosecond, with the UTC leap-second table built in).
///
/// ``Epoch(text)`` parses ISO 8601 / Gregorian text with an optional time-scale suffix —
/// ``"2026-12-12T00:00:00 UTC"``, ``"2000-01-01T12:00:00 TDB"``, ``"...Z"``; UTC when
/// absent — or hifitime's ``"JD …"``, ``"MJD …"``, ``"SEC …"`` forms with a scale. Raises
/// TimeError if the text cannot be parsed.
///
/// Time scales accepted by ``iso``: UTC, TAI, TT, TDB, ET, GPST, GST, BDT, QZSST.
/// Two epochs are equal when they are the same instant, whatever scale they were given in.
#[pyclass(name = "Epoch", module = "dynbody", frozen)]
pub struct PyEpoch {
    pub inner: Epoch,
}

#[pymethods]
impl PyEpoch {
    #[new]
    fn new(text: &str) -> PyResult<Self> {
        Ok(Self {
            inner: parse_epoch(text).py()?,
        })
    }

    /// Gregorian ISO 8601 text in ``scale`` with the scale appended, e.g.
    /// ``"2026-12-12T00:00:37 TAI"`` (nanoseconds shown when non-zero). Raises
    /// UnknownNameError for an unknown scale.
    #[pyo3(signature = (scale="UTC"))]
    fn iso(&self, scale: &str) -> PyResult<String> {
        Ok(self.inner.to_gregorian_str(parse_time_scale(scale).py()?))
    }

    /// Ephemeris Time seconds past J2000 (2000-01-01 12:00:00 TDB), as NAIF SPICE's ``str2et``:
    /// the argument of ephemeris queries.
    fn et_seconds(&self) -> f64 {
        self.inner.to_et_seconds()
    }

    /// TDB seconds past J2000 (2000-01-01 12:00:00 TDB).
    fn tdb_seconds(&self) -> f64 {
        self.inner.to_tdb_seconds()
    }

    /// TAI seconds past hifitime's reference epoch J1900 (1900-01-01 00:00:00 TAI).
    fn tai_seconds(&self) -> f64 {
        self.inner.to_tai_seconds()
    }

    /// TT seconds past the same reference epoch as ``tai_seconds`` (TT = TAI + 32.184 s, so
    /// ``tt_seconds() - tai_seconds()`` is 32.184).
    fn tt_seconds(&self) -> f64 {
        self.inner.to_tt_seconds()
    }

    fn __repr__(&self) -> String {
        format!("Epoch('{}')", self.inner.to_gregorian_str(self.inner.time_scale))
    }

    fn __str__(&self) -> String {
        self.inner.to_gregorian_str(self.inner.time_scale)
    }

    fn __richcmp__(&self, other: &Bound<'_, PyAny>, op: CompareOp) -> PyResult<Py<PyAny>> {
        let py = other.py();
        let Ok(other) = other.cast::<PyEpoch>() else {
            return Ok(py.NotImplemented());
        };
        let (a, b) = (self.inner, other.get().inner);
        Ok(op
            .matches(a.cmp(&b))
            .into_pyobject(py)?
            .to_owned()
            .into_any()
            .unbind())
    }

    fn __hash__(&self) -> u64 {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        // hifitime hashes the TAI duration, consistently with its equality.
        self.inner.hash(&mut h);
        h.finish()
    }
}

/// The simulation clock: a start epoch plus an exact elapsed time.
///
/// Steps are rounded once to the nanosecond and added as integers, so 10 000 steps of 0.1 s
/// are exactly 1000 s (a float sum of the same steps is not).
#[pyclass(name = "SimClock", module = "dynbody")]
pub struct PySimClock {
    clock: SimClock,
}

#[pymethods]
impl PySimClock {
    #[new]
    fn new(start: &Bound<'_, PyEpoch>) -> Self {
        Self {
            clock: SimClock::new(start.get().inner),
        }
    }

    /// Advances the clock by ``step_seconds`` (s), rounded to the nearest nanosecond. Raises
    /// NonFiniteError for NaN/inf and TimeError for a step that is not at least 1 ns or
    /// exceeds 1e10 s; the clock is then unchanged.
    fn advance(
        &mut self,
        #[pyo3(from_py_with = crate::convert::float_arg::step_seconds)] step_seconds: f64,
    ) -> PyResult<()> {
        let step = duration_from_seconds(step_seconds, "argument 'step_seconds'").py()?;
        self.clock.advance(step).py()
    }

    /// Time since the start (s), rounded once from the exact value.
    #[getter]
    fn elapsed_seconds(&self) -> f64 {
        self.clock.elapsed_seconds()
    }

    /// Time since the start, exact (integer nanoseconds).
    #[getter]
    fn elapsed_nanoseconds(&self) -> i128 {
        self.clock.elapsed().total_nanoseconds()
    }

    /// The start epoch.
    #[getter]
    fn start(&self) -> PyEpoch {
        PyEpoch {
            inner: self.clock.start(),
        }
    }

    /// The current epoch, start + elapsed (exact).
    fn now(&self) -> PyEpoch {
        PyEpoch {
            inner: self.clock.now(),
        }
    }

    fn __repr__(&self) -> String {
        format!(
            "SimClock(start={}, elapsed={} ns)",
            self.clock.start().to_gregorian_str(self.clock.start().time_scale),
            self.clock.elapsed().total_nanoseconds()
        )
    }
}
