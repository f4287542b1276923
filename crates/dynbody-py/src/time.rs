//! `Epoch` and `SimClock`: wrappers of `dynbody::time`.

use pyo3::basic::CompareOp;
use pyo3::prelude::*;

use dynbody::env::EopTable;
use dynbody::time::{
    duration_from_seconds, epoch_from_julian_date, format_epoch, julian_date, parse_epoch_and_scale,
    parse_time_scale, reading, Epoch, Scale, SimClock, TimeScale,
};

use crate::environment::PyEopTable;
use crate::errors::IntoPyResult;

/// An instant of time, exact to the nanosecond (an integer count of TAI nanoseconds), that
/// can be read in UTC, TAI, TT, TDB, TCB, TCG, UT1 (with an EOP table), ET, GPST, GST, BDT
/// and QZSST, consistently with IAU SOFA / ERFA to 1 ns (see the conventions page, *Time*).
///
/// ``Epoch(text, eop=None)`` parses ISO 8601 text — ``"2026-12-12T00:00:00 UTC"``,
/// ``"2024-123T12:00:00.5 tdb"`` (day of the year), ``"...Z"``, ``"...+01:00"``; UTC when no
/// scale is given — or ``"JD x S"``, ``"MJD x S"``, ``"SEC x S"`` (seconds past J2000 of the
/// scale) with the decimal ``x`` parsed exactly. ``23:59:60 UTC`` is accepted on the days that
/// end with a leap second. ``eop`` (an :class:`EopTable`) is needed for UT1 only. Raises
/// TimeError naming the text and the rule (unknown scale, outside 1600–2200, UTC before
/// 1960, a second 60 on a day without a leap second, …).
///
/// Two epochs are equal when they are the same instant, whatever scale they were given in;
/// ``str()`` and ``repr()`` show the epoch in the scale it was written in (``scale``).
#[pyclass(name = "Epoch", module = "dynbody", frozen)]
pub struct PyEpoch {
    pub inner: Epoch,
    /// The scale it is shown in (the one it was written in).
    pub scale: Scale,
}

impl PyEpoch {
    /// An engine epoch, shown in TT when the engine keeps it in TT (the clock), else in TAI.
    pub fn from_engine(epoch: Epoch) -> Self {
        let scale = if epoch.time_scale == TimeScale::TT {
            Scale::Tt
        } else {
            Scale::Tai
        };
        PyEpoch { inner: epoch, scale }
    }

    fn shown(&self) -> String {
        format_epoch(&self.inner, self.scale, None).unwrap_or_else(|_| self.inner.to_string())
    }
}

/// The table of an optional `EopTable` argument.
fn table<'a>(eop: &'a Option<Bound<'_, PyEopTable>>) -> Option<&'a EopTable> {
    eop.as_ref().map(|t| &t.get().inner)
}

#[pymethods]
impl PyEpoch {
    #[new]
    #[pyo3(signature = (text, eop=None))]
    fn new(text: &str, eop: Option<Bound<'_, PyEopTable>>) -> PyResult<Self> {
        let (inner, scale) = parse_epoch_and_scale(text, table(&eop)).py()?;
        Ok(Self { inner, scale })
    }

    /// The epoch at the two-part Julian date ``jd1 + jd2`` of ``scale`` (any split; the most
    /// precise is the JD of 0h and the fraction of the day). For UTC, ERFA's quasi-JD (the
    /// fraction of a day with a leap second is of 86 401 s). ``eop`` for UT1. Rounded to the
    /// nanosecond. Raises UnknownNameError (scale), NonFiniteError, TimeError (outside the
    /// span), EphemerisError (UT1 outside the table).
    #[staticmethod]
    #[pyo3(signature = (jd1, jd2, scale, eop=None))]
    fn from_jd(jd1: f64, jd2: f64, scale: &str, eop: Option<Bound<'_, PyEopTable>>) -> PyResult<Self> {
        let scale = parse_time_scale(scale).py()?;
        let inner = epoch_from_julian_date(jd1, jd2, scale, table(&eop)).py()?;
        Ok(Self { inner, scale })
    }

    /// The scale the epoch was written in (``"UTC"``, ``"TDB"``, …), in which ``str()`` shows it.
    #[getter]
    fn scale(&self) -> &'static str {
        self.scale.name()
    }

    /// ISO 8601 text in ``scale`` with the scale appended, e.g. ``"2026-12-12T00:00:37 TAI"``,
    /// ``"2016-12-31T23:59:60 UTC"`` (nanoseconds shown, nine digits, when not zero; the time
    /// rounded to the nanosecond). ``eop`` (an :class:`EopTable`) for UT1. Raises
    /// UnknownNameError for an unknown scale, TimeError for UTC before 1960 or UT1 without a
    /// table, EphemerisError for UT1 outside the table.
    #[pyo3(signature = (scale="UTC", eop=None))]
    fn iso(&self, scale: &str, eop: Option<Bound<'_, PyEopTable>>) -> PyResult<String> {
        format_epoch(&self.inner, parse_time_scale(scale).py()?, table(&eop)).py()
    }

    /// The two-part Julian date ``(jd1, jd2)`` in ``scale``: ``jd1`` the JD of 0h of the day
    /// (exact), ``jd2`` the fraction of the day in [0, 1) (for UTC, of that day's length:
    /// ERFA's quasi-JD). Pass both to ERFA/SOFA functions. Errors as ``iso``.
    #[pyo3(signature = (scale, eop=None))]
    fn jd(&self, scale: &str, eop: Option<Bound<'_, PyEopTable>>) -> PyResult<(f64, f64)> {
        julian_date(&self.inner, parse_time_scale(scale).py()?, table(&eop)).py()
    }

    /// Ephemeris Time seconds past J2000, NAIF SPICE's model (its ``str2et``): TT plus
    /// 1.657 ms·sin E (the leap-seconds kernel's ``DELTET``), within 38 µs of ERFA's TDB over
    /// 1960–2100; to the nanosecond, then as a float.
    fn et_seconds(&self) -> PyResult<f64> {
        let (whole, fraction) = reading(&self.inner, Scale::Et, None)
            .py()?
            .seconds_since_j2000_split();
        Ok(whole + fraction)
    }

    /// TDB seconds past J2000 (2000-01-01T12:00:00 TDB), ERFA's TDB (``dtdb`` series), to the
    /// nanosecond (so TDB text comes back as written), then as a float (its spacing is 1.2e-7 s
    /// at 1e9 s: use ``jd("TDB")`` for more).
    fn tdb_seconds(&self) -> PyResult<f64> {
        let (whole, fraction) = reading(&self.inner, Scale::Tdb, None)
            .py()?
            .seconds_since_j2000_split();
        Ok(whole + fraction)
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
        format!("Epoch('{}')", self.shown())
    }

    fn __str__(&self) -> String {
        self.shown()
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
    /// NonFiniteError for NaN/inf and TimeError for a step that is not at least 1 ns, exceeds
    /// 2e10 s or would take the clock past 2200; the clock is then unchanged.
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
        PyEpoch::from_engine(self.clock.start())
    }

    /// The current epoch, start + elapsed (exact).
    fn now(&self) -> PyEpoch {
        PyEpoch::from_engine(self.clock.now())
    }

    fn __repr__(&self) -> String {
        format!(
            "SimClock(start={}, elapsed={} ns)",
            PyEpoch::from_engine(self.clock.start()).shown(),
            self.clock.elapsed().total_nanoseconds()
        )
    }
}
