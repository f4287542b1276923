//! The fuzz loop: cases, checks, statistics and saved failures.

use std::collections::BTreeMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::time::{Duration, Instant};

use dynbody::error::Error;

use crate::counting_allocator::{
    live_bytes_on_this_thread, peak_bytes_on_this_thread, reset_peak_bytes, set_byte_cap,
};
use crate::rng::Rng;
use crate::{HARD_CAP_BYTES, MIN_CASES};

/// After this much time (`DYNBODY_FUZZ_SECONDS` overrides) a reader stops once it has run
/// [`MIN_CASES`]: on a slow or busy machine the test takes longer rather than run fewer
/// than the minimum, and says so.
const TIME_BUDGET: Duration = Duration::from_secs(20);
/// Failures collected before a reader's test stops and reports (`DYNBODY_FUZZ_MAX_FAILURES`
/// overrides).
const MAX_FAILURES: usize = 5;

/// What `parse` reports: `Ok(Ok(()))` the file was accepted and its queries behaved;
/// `Ok(Err(error))` the reader refused it with `error`; `Err(text)` a query on the accepted
/// object misbehaved.
pub type Parsed = Result<dynbody::Result<()>, String>;

pub struct Reader<'a> {
    /// The reader, for messages and the failure directory.
    pub name: &'static str,
    /// The name the reader is given for the file; its errors must name it.
    pub file_name: &'static str,
    /// Valid inputs; each must be accepted unmutated.
    pub seeds: &'a [Vec<u8>],
    /// The largest peak allocation (bytes) allowed for an input of the given length.
    pub bound: fn(usize) -> usize,
    /// Cases to run when time allows (`DYNBODY_FUZZ_CASES` overrides), at least
    /// [`MIN_CASES`].
    pub cases: usize,
    pub mutate: &'a dyn Fn(&mut Rng, &[u8]) -> Vec<u8>,
    /// Reads the input (bytes, name, case number).
    pub parse: &'a dyn Fn(&[u8], &str, usize) -> Parsed,
}

fn env_number(name: &str) -> Option<usize> {
    std::env::var(name).ok().and_then(|v| v.parse().ok())
}

/// The input of case `case`: unmutated seeds first, then mutations of a seed chosen by the
/// case's own generator.
fn input(reader: &Reader<'_>, case: usize) -> Vec<u8> {
    if let Some(seed) = reader.seeds.get(case) {
        return seed.clone();
    }
    let tag = reader
        .name
        .bytes()
        .fold(0u64, |h, b| h.wrapping_mul(131).wrapping_add(b as u64));
    let mut rng = Rng::new(tag ^ (case as u64).wrapping_mul(0x2545_f491_4f6c_dd1d));
    let seed = rng.pick(reader.seeds);
    (reader.mutate)(&mut rng, seed)
}

/// A reason without its numbers (each run of digits becomes `#`), parenthesized asides and
/// quoted text (the file's, not the rule's), cut to 72 characters: the rule broken.
fn rule_of(reason: &str) -> String {
    let mut rule = String::new();
    let (mut in_number, mut depth, mut quoted) = (false, 0usize, false);
    for c in reason.chars() {
        match c {
            '(' => depth += 1,
            ')' => depth = depth.saturating_sub(1),
            '\'' => {
                quoted = !quoted;
                if quoted && depth == 0 {
                    rule.push_str("'…'");
                }
            }
            _ if depth > 0 || quoted => {}
            _ if c.is_ascii_digit() => {
                if !in_number {
                    rule.push('#');
                }
            }
            _ => rule.push(c),
        }
        in_number = c.is_ascii_digit();
    }
    rule.chars().take(72).collect()
}

struct Outcome {
    failure: Option<String>,
    rule: Option<String>,
    peak: usize,
}

fn run_case(reader: &Reader<'_>, case: usize, bytes: &[u8]) -> Outcome {
    let before = live_bytes_on_this_thread();
    reset_peak_bytes();
    set_byte_cap(Some((before.max(0) as usize).saturating_add(HARD_CAP_BYTES)));
    let result = catch_unwind(AssertUnwindSafe(|| (reader.parse)(bytes, reader.file_name, case)));
    set_byte_cap(None);
    let peak = (peak_bytes_on_this_thread() - before).max(0) as usize;
    let bound = (reader.bound)(bytes.len());
    let mut failure = None;
    let mut rule = None;
    match result {
        Err(panic) => {
            let text = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            failure = Some(format!("panicked: {text}"));
        }
        Ok(Err(query)) => failure = Some(format!("accepted, but a query misbehaved: {query}")),
        Ok(Ok(Ok(()))) => {}
        Ok(Ok(Err(Error::DataFile { path, reason }))) => {
            let message = Error::DataFile {
                path: path.clone(),
                reason: reason.clone(),
            }
            .to_string();
            if path != reader.file_name || !message.contains(reader.file_name) {
                failure = Some(format!("the error does not name the file: {message}"));
            } else if reason.trim().is_empty() {
                failure = Some("the error gives no reason".to_string());
            } else {
                rule = Some(rule_of(&reason));
            }
        }
        Ok(Ok(Err(other))) => failure = Some(format!("not an Error::DataFile: {other:?}")),
    }
    if failure.is_none() && peak > bound {
        failure = Some(format!(
            "allocated up to {peak} bytes for a {}-byte input, above the bound {bound}",
            bytes.len()
        ));
    }
    Outcome { failure, rule, peak }
}

fn save(reader: &Reader<'_>, case: usize, bytes: &[u8]) -> PathBuf {
    let directory = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("reader_fuzz")
        .join(reader.name);
    let path = directory.join(format!("case-{case}.bin"));
    if let Err(error) = std::fs::create_dir_all(&directory).and_then(|()| std::fs::write(&path, bytes)) {
        eprintln!("could not save {}: {error}", path.display());
    }
    path
}

/// Runs the reader's cases and panics with a report if any fails or too few ran.
pub fn fuzz(reader: Reader<'_>) {
    let target = env_number("DYNBODY_FUZZ_CASES")
        .unwrap_or(reader.cases)
        .max(MIN_CASES);
    let budget = env_number("DYNBODY_FUZZ_SECONDS").map_or(TIME_BUDGET, |s| Duration::from_secs(s as u64));
    let only = env_number("DYNBODY_FUZZ_CASE");
    let trace = std::env::var_os("DYNBODY_FUZZ_TRACE").is_some();
    let max_failures = env_number("DYNBODY_FUZZ_MAX_FAILURES").unwrap_or(MAX_FAILURES);
    let started = Instant::now();
    let (mut accepted, mut rejected, mut cases) = (0usize, 0usize, 0usize);
    let (mut worst_fraction, mut largest_peak) = (0.0f64, 0usize);
    let mut rules: BTreeMap<String, usize> = BTreeMap::new();
    let mut failures: Vec<String> = Vec::new();
    let cases_to_run: Box<dyn Iterator<Item = usize>> = match only {
        Some(case) => Box::new(std::iter::once(case)),
        None => Box::new(0..target),
    };
    for case in cases_to_run {
        if only.is_none() && cases >= MIN_CASES && started.elapsed() > budget {
            break;
        }
        let bytes = input(&reader, case);
        if trace {
            eprintln!("{} case {case} ({} bytes)", reader.name, bytes.len());
        }
        let outcome = run_case(&reader, case, &bytes);
        cases += 1;
        worst_fraction = worst_fraction.max(outcome.peak as f64 / (reader.bound)(bytes.len()) as f64);
        largest_peak = largest_peak.max(outcome.peak);
        let is_seed = case < reader.seeds.len();
        match (&outcome.failure, &outcome.rule) {
            (Some(failure), _) => {
                let path = save(&reader, case, &bytes);
                failures.push(format!(
                    "case {case} ({} bytes, saved as {}; rerun with DYNBODY_FUZZ_CASE={case}): {failure}",
                    bytes.len(),
                    path.display()
                ));
                if failures.len() >= max_failures {
                    break;
                }
            }
            (None, Some(rule)) => {
                if is_seed {
                    failures.push(format!("seed {case} is refused: {rule}"));
                }
                rejected += 1;
                *rules.entry(rule.clone()).or_default() += 1;
            }
            (None, None) => accepted += 1,
        }
    }
    let elapsed = started.elapsed();
    let mut common: Vec<(&String, &usize)> = rules.iter().collect();
    common.sort_by(|a, b| b.1.cmp(a.1));
    println!(
        "{}: {cases} cases in {:.1} s ({accepted} accepted, {rejected} refused, {} distinct rules; \
         peak allocation at most {:.0}% of the bound, {largest_peak} bytes at most)",
        reader.name,
        elapsed.as_secs_f64(),
        rules.len(),
        100.0 * worst_fraction
    );
    for (rule, count) in common.iter().take(15) {
        println!("  {count:>6}  {rule}");
    }
    if elapsed > budget && only.is_none() {
        println!(
            "{}: the machine is slow: the {MIN_CASES} required cases took {:.1} s (budget {} s)",
            reader.name,
            elapsed.as_secs_f64(),
            budget.as_secs()
        );
    }
    assert!(
        failures.is_empty(),
        "{} reader: {} failure(s):\n{}",
        reader.name,
        failures.len(),
        failures.join("\n")
    );
    if only.is_none() {
        assert!(
            cases >= MIN_CASES,
            "{} reader: only {cases} cases ran",
            reader.name
        );
        // The mutations must both damage files and leave some readable: a mutator whose
        // every output is refused by the first check (or accepted untouched) tests nothing.
        assert!(
            rejected * 10 >= cases && accepted * 50 >= cases,
            "{} reader: {accepted} accepted and {rejected} refused of {cases}: the mutator is off",
            reader.name
        );
        assert!(
            rules.len() >= 10,
            "{} reader: only {} distinct rules were hit",
            reader.name,
            rules.len()
        );
    }
}
