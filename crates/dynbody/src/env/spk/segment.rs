//! SPK segment types 2 and 3 (Chebyshev position, and position and velocity): the segment
//! summary [`SegmentInfo`], the directory at the end of a segment's data checked against the
//! segment's length, the copy of its records as native `f64`, and the evaluation of the
//! record covering an epoch by Clenshaw's recurrence.

use super::chain::{describe_body, Chain, SpkFile};
use super::daf::{decode_f64, DafBytes, DataBlock, Descriptor, WORD_BYTES};
use super::epoch::TdbSeconds;
use crate::data_file::number as shown;
use crate::error::Result;
use crate::math::Vector3;

/// Words in the directory at the end of a type 2 or 3 segment (`INIT`, `INTLEN`, `RSIZE`, `N`).
pub(super) const CHEBYSHEV_DIRECTORY_WORDS: usize = 4;
/// Metres per kilometre: SPK files are in km and km/s.
const METRES_PER_KILOMETRE: f64 = 1000.0;
/// How far (s) a segment's summary span may reach past its records' span `[INIT, INIT +
/// N·INTLEN]` before the file is rejected: 1 ms, far above the rounding of epochs of a few
/// 1e9 s (ulp ≈ 5e-7 s) and far below any real record length.
const COVERAGE_SLACK_SECONDS: f64 = 1e-3;
/// The highest Chebyshev degree accepted in a type 2 or 3 segment. The JPL DE files use at
/// most degree 13 (14 coefficients per component, de421 and de440); 50 leaves room for any
/// other producer while keeping one evaluation's cost small.
pub const MAX_CHEBYSHEV_DEGREE: usize = 50;

/// NAIF id of the J2000 frame (ICRF-aligned in the JPL DE files): the only frame evaluated.
pub const J2000_FRAME: i32 = 1;

/// One segment's summary, as listed in the file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentInfo {
    /// NAIF id of the body whose state the segment gives.
    pub target: i32,
    /// NAIF id of the body the state is relative to.
    pub center: i32,
    /// NAIF id of the frame of the state's axes (1 = J2000, ICRF-aligned in the DE files;
    /// only this frame is evaluated).
    pub frame: i32,
    /// SPK segment type (2 and 3 are evaluated; others are listed but not evaluated).
    pub data_type: i32,
    /// Start of the covered span, TDB seconds past J2000.
    pub start: f64,
    /// End of the covered span, TDB seconds past J2000.
    pub end: f64,
}

/// Where a type 2 or 3 segment's records are in [`SpkFile`]'s coefficient array.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct ChebyshevLayout {
    /// Index of the first record's `MID` in `SpkFile::words`.
    pub(super) offset: usize,
    /// `N`: number of records.
    pub(super) records: usize,
    /// `RSIZE`: words per record.
    pub(super) record_size: usize,
    /// Coefficients per component.
    pub(super) coefficients: usize,
    /// `INIT`: start of the first record, TDB s past J2000.
    pub(super) init: f64,
    /// `INTLEN`: length of each record's interval, s.
    pub(super) interval: f64,
    /// Whether the segment is type 3 (velocity coefficients follow the position ones).
    pub(super) with_velocity: bool,
}

/// The directory of a type 2 or 3 segment, checked against the segment's length.
#[derive(Debug, Clone, Copy)]
pub(super) struct Directory {
    pub(super) records: usize,
    pub(super) record_size: usize,
    pub(super) coefficients: usize,
    pub(super) init: f64,
    pub(super) interval: f64,
    pub(super) with_velocity: bool,
}

impl DafBytes<'_> {
    /// Checks the directory of a type 2/3 segment at words `begin..=finish`: `INIT`
    /// finite, `INTLEN` finite and positive, `RSIZE` and `N` integers with `RSIZE × N + 4`
    /// the segment's length, a Chebyshev degree of at most [`MAX_CHEBYSHEV_DEGREE`], and
    /// the summary's span inside the records' span.
    pub(super) fn directory(
        &self,
        label: &str,
        begin: usize,
        finish: usize,
        start: f64,
        end: f64,
        with_velocity: bool,
    ) -> Result<Directory> {
        // begin <= finish, both within the file (a file size fits usize with room).
        let length = finish - begin + 1;
        if length < CHEBYSHEV_DIRECTORY_WORDS + 1 {
            return Err(self.corrupt(format!(
                "{label}: {length} words cannot hold a record and the 4-word directory"
            )));
        }
        let directory = format!("{label} directory");
        let init = self.word(finish - 3, &directory)?;
        let interval = self.word(finish - 2, &directory)?;
        let record_size = self.word(finish - 1, &directory)?;
        let records = self.word(finish, &directory)?;
        if !init.is_finite() || !interval.is_finite() || interval <= 0.0 {
            return Err(self.corrupt(format!(
                "{label}: INIT = {} and INTLEN = {} must be finite with INTLEN > 0",
                shown(init),
                shown(interval)
            )));
        }
        let components = if with_velocity { 6 } else { 3 };
        let record_size = self.integral(
            record_size,
            2.0 + components as f64,
            length as f64,
            &format!("{label} RSIZE"),
        )?;
        let records = self.integral(records, 1.0, length as f64, &format!("{label} N"))?;
        if (record_size - 2) % components != 0 {
            return Err(self.corrupt(format!(
                "{label}: RSIZE = {record_size} minus MID and RADIUS is not a multiple of the \
                 {components} components"
            )));
        }
        let coefficients = (record_size - 2) / components;
        if coefficients > MAX_CHEBYSHEV_DEGREE + 1 {
            return Err(self.corrupt(format!(
                "{label}: RSIZE = {record_size} gives {coefficients} Chebyshev coefficients per \
                 component (degree {}), above the accepted degree {MAX_CHEBYSHEV_DEGREE}",
                coefficients - 1
            )));
        }
        // RSIZE and N are each at most the segment length (a file size), so the product is
        // checked rather than assumed to fit.
        let described = records
            .checked_mul(record_size)
            .and_then(|words| words.checked_add(CHEBYSHEV_DIRECTORY_WORDS));
        if described != Some(length) {
            return Err(self.corrupt(format!(
                "{label}: RSIZE × N + 4 = {record_size} × {records} + 4 = {} words, but the \
                 segment has {length} words",
                described.map_or_else(|| "too many".to_string(), |words| words.to_string())
            )));
        }
        let records_end = init + records as f64 * interval;
        if !records_end.is_finite() {
            return Err(self.corrupt(format!(
                "{label}: the records' span INIT + N × INTLEN = {} + {records} × {} is not finite",
                shown(init),
                shown(interval)
            )));
        }
        if start < init - COVERAGE_SLACK_SECONDS || end > records_end + COVERAGE_SLACK_SECONDS {
            return Err(self.corrupt(format!(
                "{label}: the span [{}, {}] reaches outside the records' span [{}, {}]",
                shown(start),
                shown(end),
                shown(init),
                shown(records_end)
            )));
        }
        Ok(Directory {
            records,
            record_size,
            coefficients,
            init,
            interval,
            with_velocity,
        })
    }

    /// Appends the records of a type 2/3 block (words `block.begin ..= block.finish − 4`)
    /// to `words`, checking that every word is finite and every `RADIUS` positive; `words`
    /// has the capacity already.
    pub(super) fn copy_records(
        &self,
        descriptor: &Descriptor,
        directory: &Directory,
        block: &DataBlock,
        words: &mut Vec<f64>,
    ) -> Result<()> {
        let data_bytes = (block.begin - 1)
            .checked_mul(WORD_BYTES)
            .zip((block.finish - CHEBYSHEV_DIRECTORY_WORDS).checked_mul(WORD_BYTES))
            .and_then(|(first, last)| self.bytes.get(first..last))
            .ok_or_else(|| {
                self.corrupt(format!(
                    "truncated: {} lies beyond the end of the file",
                    descriptor.label()
                ))
            })?;
        let record_size = directory.record_size;
        for (index, chunk) in data_bytes.chunks_exact(WORD_BYTES).enumerate() {
            let mut raw = [0_u8; WORD_BYTES];
            raw.copy_from_slice(chunk);
            let value = decode_f64(raw, self.order);
            if !value.is_finite() {
                return Err(self.corrupt(format!(
                    "{}: word {} (record {}, word {} of the record) is {value}, not a finite number",
                    descriptor.label(),
                    block.begin + index,
                    index / record_size + 1,
                    index % record_size + 1
                )));
            }
            // Word 2 of each record is RADIUS, which divides τ.
            if index % record_size == 1 && value <= 0.0 {
                return Err(self.corrupt(format!(
                    "{}: record {} has RADIUS = {}, which is not positive",
                    descriptor.label(),
                    index / record_size + 1,
                    shown(value)
                )));
            }
            words.push(value);
        }
        Ok(())
    }
}

impl SpkFile {
    /// Position (m) and velocity (m/s) from segment `index` at `t` (inside its span).
    pub(super) fn evaluate(&self, chain: &Chain, index: usize, t: TdbSeconds) -> Result<(Vector3, Vector3)> {
        let info = self
            .segments
            .get(index)
            .ok_or_else(|| self.foreign_chain(chain))?;
        let unsupported = |reason: String| {
            self.epoch_error(
                chain,
                t,
                format!(
                    "segment {} ({} relative to {}) {reason}",
                    index + 1,
                    describe_body(info.target),
                    describe_body(info.center)
                ),
            )
        };
        let layout = match self.layouts.get(index) {
            Some(Some(layout)) => layout,
            Some(None) => {
                return Err(unsupported(format!(
                    "is of SPK type {}; only types 2 and 3 are supported",
                    info.data_type
                )))
            }
            None => return Err(self.foreign_chain(chain)),
        };
        if info.frame != J2000_FRAME {
            return Err(unsupported(format!(
                "is in frame {}; only frame {J2000_FRAME} (J2000) is supported",
                info.frame
            )));
        }
        // Record selection, clamped so that the segment's end falls in the last record.
        let last = (layout.records - 1) as f64;
        let record = (t.seconds_after(layout.init) / layout.interval)
            .floor()
            .clamp(0.0, last) as usize;
        let begin = layout.offset + record * layout.record_size;
        let words = self
            .words
            .get(begin..begin + layout.record_size)
            .ok_or_else(|| self.foreign_chain(chain))?;
        let (middle, radius, coefficients) = match words {
            [middle, radius, coefficients @ ..] => (*middle, *radius, coefficients),
            _ => return Err(self.foreign_chain(chain)),
        };
        // (whole − MID) first: exact-ish for nearby epochs, then the fraction.
        let tau = t.seconds_after(middle) / radius;
        let n = layout.coefficients;
        let (position_sets, velocity_sets) = coefficients
            .split_at_checked(3 * n)
            .ok_or_else(|| self.foreign_chain(chain))?;
        let (position, velocity) = if layout.with_velocity {
            let position = chebyshev_axes(position_sets, n, tau);
            let velocity = chebyshev_axes(velocity_sets, n, tau);
            (position * METRES_PER_KILOMETRE, velocity * METRES_PER_KILOMETRE)
        } else {
            let (position, derivative) = chebyshev_axes_with_derivative(position_sets, n, tau);
            (
                position * METRES_PER_KILOMETRE,
                derivative * (METRES_PER_KILOMETRE / radius),
            )
        };
        Ok((position, velocity))
    }
}

/// The three Chebyshev series `Σ c_k T_k(τ)` with coefficients `sets[0..n]`, `sets[n..2n]`,
/// `sets[2n..3n]` (x, y, z), by Clenshaw's recurrence `b_k = c_k + 2τ b_{k+1} − b_{k+2}`
/// (from `k = n − 1` down to 1), `f = c_0 + τ b_1 − b_2`. The three independent
/// recurrences run in one loop so that they overlap. Zero when `sets` is short or `n = 0`.
fn chebyshev_axes(sets: &[f64], n: usize, tau: f64) -> Vector3 {
    let (Some(x), Some(y), Some(z)) = (sets.get(..n), sets.get(n..2 * n), sets.get(2 * n..3 * n)) else {
        return Vector3::zeros();
    };
    let (Some((&x0, x)), Some((&y0, y)), Some((&z0, z))) =
        (x.split_first(), y.split_first(), z.split_first())
    else {
        return Vector3::zeros();
    };
    let two_tau = 2.0 * tau;
    let (mut b1, mut b2) = ([0.0; 3], [0.0; 3]);
    for ((&cx, &cy), &cz) in x.iter().rev().zip(y.iter().rev()).zip(z.iter().rev()) {
        let b0 = [
            cx + two_tau * b1[0] - b2[0],
            cy + two_tau * b1[1] - b2[1],
            cz + two_tau * b1[2] - b2[2],
        ];
        b2 = b1;
        b1 = b0;
    }
    Vector3::new(
        x0 + tau * b1[0] - b2[0],
        y0 + tau * b1[1] - b2[1],
        z0 + tau * b1[2] - b2[2],
    )
}

/// [`chebyshev_axes`] and the derivatives `Σ c_k T_k'(τ)` with respect to τ, from the
/// derivative of Clenshaw's recurrence: `d_k = 2 b_{k+1} + 2τ d_{k+1} − d_{k+2}`,
/// `f' = b_1 + τ d_1 − d_2`.
fn chebyshev_axes_with_derivative(sets: &[f64], n: usize, tau: f64) -> (Vector3, Vector3) {
    let (Some(x), Some(y), Some(z)) = (sets.get(..n), sets.get(n..2 * n), sets.get(2 * n..3 * n)) else {
        return (Vector3::zeros(), Vector3::zeros());
    };
    let (Some((&x0, x)), Some((&y0, y)), Some((&z0, z))) =
        (x.split_first(), y.split_first(), z.split_first())
    else {
        return (Vector3::zeros(), Vector3::zeros());
    };
    let two_tau = 2.0 * tau;
    let (mut b1, mut b2, mut d1, mut d2) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    for ((&cx, &cy), &cz) in x.iter().rev().zip(y.iter().rev()).zip(z.iter().rev()) {
        let c = [cx, cy, cz];
        let mut b0 = [0.0; 3];
        let mut d0 = [0.0; 3];
        for axis in 0..3 {
            b0[axis] = c[axis] + two_tau * b1[axis] - b2[axis];
            d0[axis] = 2.0 * b1[axis] + two_tau * d1[axis] - d2[axis];
        }
        b2 = b1;
        b1 = b0;
        d2 = d1;
        d1 = d0;
    }
    let first = [x0, y0, z0];
    (
        Vector3::from_fn(|axis, _| first[axis] + tau * b1[axis] - b2[axis]),
        Vector3::from_fn(|axis, _| b1[axis] + tau * d1[axis] - d2[axis]),
    )
}

#[cfg(test)]
mod tests;
