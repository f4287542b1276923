//! The epoch text forms (see [`crate::time::parse_epoch`] for the grammar).

use hifitime::Epoch;

use super::scales::{
    self, days_in_month, epoch_from_reading, is_leap_year, mjd_from_civil, reading_from_day_fraction, Scale,
    ScaleTime, MJD_OF_J2000_DAY, NS_PER_DAY, NS_PER_SECOND,
};
use super::{EopTable, UtcBefore1972};
use crate::error::{Error, Result};

/// 10²⁰: the denominator of the fractions of decimal numbers (days or seconds).
const FRACTION_DENOMINATOR: i128 = 100_000_000_000_000_000_000;
/// Most integer digits of a decimal number (values up to 10²⁰; the span needs 7 for days
/// and 11 for seconds).
const MAX_INTEGER_DIGITS: usize = 20;
/// Largest exponent accepted in a decimal number.
const MAX_EXPONENT: i32 = 40;

/// The example forms, for messages.
const FORMS: &str = "expected e.g. '2024-01-01T00:00:00 UTC', '2024-001T12:00:00.5 TT', \
                     '2024-01-01T00:00:00Z', 'JD 2460310.5 TDB', 'MJD 60310.0 TT' or 'SEC 757382469.184 TDB'";

/// A decimal number `integer + numerator / 10²⁰`, `numerator` in [0, 10²⁰) (so `integer` is
/// the floor of the value).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Decimal {
    integer: i128,
    numerator: i128,
}

impl Decimal {
    /// Parses `[+|-]digits[.digits][(e|E)[+|-]digits]` exactly (digits past the 20th decimal
    /// place are dropped: < 10⁻²⁰ of the unit). `None` when malformed or above 10²⁰.
    fn parse(text: &str) -> Option<Self> {
        let (negative, body) = match text.as_bytes().first()? {
            b'-' => (true, &text[1..]),
            b'+' => (false, &text[1..]),
            _ => (false, text),
        };
        let (mantissa, exponent) = match body.find(['e', 'E']) {
            Some(at) => {
                let exponent: i32 = body[at + 1..].parse().ok()?;
                if exponent.abs() > MAX_EXPONENT {
                    return None;
                }
                (&body[..at], exponent)
            }
            None => (body, 0),
        };
        let (whole, fraction) = mantissa.split_once('.').unwrap_or((mantissa, ""));
        if whole.is_empty() && fraction.is_empty()
            || !whole.bytes().chain(fraction.bytes()).all(|b| b.is_ascii_digit())
        {
            return None;
        }
        let digits: Vec<u8> = whole.bytes().chain(fraction.bytes()).map(|b| b - b'0').collect();
        // Position of the decimal point in `digits` after the exponent.
        let point = whole.len() as i64 + i64::from(exponent);
        let digit = |index: i64| -> i128 {
            usize::try_from(index)
                .ok()
                .and_then(|i| digits.get(i))
                .map_or(0, |&d| i128::from(d))
        };
        let first_significant = digits.iter().position(|&d| d != 0).map_or(i64::MAX, |i| i as i64);
        if point - first_significant > MAX_INTEGER_DIGITS as i64 {
            return None;
        }
        let mut integer = 0_i128;
        for index in first_significant.min(point)..point {
            integer = integer * 10 + digit(index);
        }
        let mut numerator = 0_i128;
        for index in point..point + 20 {
            numerator = numerator * 10 + digit(index);
        }
        if negative && (integer, numerator) != (0, 0) {
            // −(i + n) = (−i − 1) + (1 − n).
            if numerator == 0 {
                integer = -integer;
            } else {
                integer = -integer - 1;
                numerator = FRACTION_DENOMINATOR - numerator;
            }
        }
        Some(Decimal { integer, numerator })
    }
}

/// MJD of 1972-01-01, the first day of UTC with whole leap seconds.
const FIRST_LEAP_SECOND_MJD: i64 = 41_317;
/// JEOD's TAI − UTC before 1972 (s): its table's first entry, 10 s, held for every earlier
/// date (`models/environment/time/data/src/tai_to_utc.cc`).
const JEOD_TAI_MINUS_UTC_BEFORE_1972: f64 = 10.0;

/// Parses epoch text; returns the instant and the scale it was written in.
pub(crate) fn parse(text: &str, eop: Option<&EopTable>) -> Result<(Epoch, Scale)> {
    parse_with(text, eop, UtcBefore1972::Erfa)
}

/// [`parse`] with the given reading of UTC before 1972.
pub(crate) fn parse_with(text: &str, eop: Option<&EopTable>, utc: UtcBefore1972) -> Result<(Epoch, Scale)> {
    let fail = |reason: String| Error::Time {
        what: format!("epoch '{text}'"),
        reason,
    };
    // The conversions' errors name the reading; restate them with the text.
    let restate = |error: Error| match error {
        Error::Time { reason, .. } => fail(reason),
        other => other,
    };
    let trimmed = text.trim();
    if !trimmed.is_ascii() {
        // (Also what keeps the byte slicing below on character boundaries.)
        return Err(fail(format!(
            "the text has characters that are not ASCII; {FORMS}"
        )));
    }
    let tokens: Vec<&str> = trimmed.split_whitespace().collect();
    let Some(first) = tokens.first() else {
        return Err(fail(format!("the text is empty; {FORMS}")));
    };
    let keyword = first.to_ascii_uppercase();
    let reading = if matches!(keyword.as_str(), "JD" | "MJD" | "SEC") {
        let [_, number, scale] = tokens[..] else {
            return Err(fail(format!(
                "the {keyword} form is '{keyword} <decimal number> <time scale>' (e.g. '{keyword} {} TT')",
                match keyword.as_str() {
                    "JD" => "2451545.0",
                    "MJD" => "51544.5",
                    _ => "0.0",
                }
            )));
        };
        let scale = scale_named(scale).map_err(fail)?;
        let value = Decimal::parse(number).ok_or_else(|| {
            fail(format!(
                "'{number}' is not a decimal number of at most {MAX_INTEGER_DIGITS} integer digits \
                 (digits with an optional sign, decimal point and exponent)"
            ))
        })?;
        numeric_reading(&keyword, value, scale).map_err(restate)?
    } else {
        iso_reading(&tokens).map_err(|reason| match reason {
            Reason::Text(reason) => fail(reason),
            Reason::Error(error) => restate(error),
        })?
    };
    let epoch =
        if utc == UtcBefore1972::Jeod && reading.scale == Scale::Utc && reading.mjd < FIRST_LEAP_SECOND_MJD {
            // JEOD's table: TAI − UTC = 10 s before 1972-01-01 (the reading is TAI − 10 s).
            let tai = ScaleTime {
                scale: Scale::Tai,
                ..reading
            };
            epoch_from_reading(&tai, eop).map_err(restate)?
                + hifitime::Duration::from_seconds(JEOD_TAI_MINUS_UTC_BEFORE_1972)
        } else {
            epoch_from_reading(&reading, eop).map_err(restate)?
        };
    Ok((epoch, reading.scale))
}

/// A scale by name, or the message for an unknown one.
fn scale_named(name: &str) -> std::result::Result<Scale, String> {
    Scale::from_name(name).ok_or_else(|| {
        format!(
            "unknown time scale '{name}' (expected one of {}, in any case)",
            Scale::names()
        )
    })
}

/// The reading of `JD x S`, `MJD x S`, `SEC x S`.
fn numeric_reading(keyword: &str, value: Decimal, scale: Scale) -> Result<ScaleTime> {
    let out_of_span = || Error::Time {
        what: String::new(),
        reason: format!(
            "outside the supported span, years {} to {}",
            scales::FIRST_YEAR,
            scales::LAST_YEAR
        ),
    };
    let day_and_fraction = |integer: i128, numerator: i128| -> Result<(i64, i128)> {
        let mjd = i64::try_from(integer).map_err(|_| out_of_span())?;
        let (first, end) = scales::SPAN_MJD;
        if !(first - 2..=end + 2).contains(&mjd) {
            return Err(out_of_span());
        }
        Ok((mjd, numerator))
    };
    let (mjd, numerator) = match keyword {
        "JD" => {
            // MJD = JD − 2400000.5.
            let mut integer = value.integer - 2_400_001;
            let mut numerator = value.numerator + FRACTION_DENOMINATOR / 2;
            if numerator >= FRACTION_DENOMINATOR {
                numerator -= FRACTION_DENOMINATOR;
                integer += 1;
            }
            day_and_fraction(integer, numerator)?
        }
        "MJD" => day_and_fraction(value.integer, value.numerator)?,
        _ => {
            // SEC x S = JD (2451545.0 + x / 86400) S: nanoseconds past 0h of J2000's day.
            let ns_per_unit = FRACTION_DENOMINATOR / NS_PER_SECOND; // 10¹¹ per ns
            let since_day_start =
                value.integer * NS_PER_SECOND + value.numerator / ns_per_unit + (NS_PER_DAY / 2);
            let day = since_day_start.div_euclid(NS_PER_DAY);
            let ns_of_day = since_day_start.rem_euclid(NS_PER_DAY);
            // The fraction of the day over 10²⁰ (exact for whole ns; the sub-ns digits of
            // the seconds add value.numerator % 10¹¹ / 10¹¹ ns = < 1 ns / 86400e9 of a day).
            let numerator = (ns_of_day * FRACTION_DENOMINATOR
                + (value.numerator % ns_per_unit) * FRACTION_DENOMINATOR / ns_per_unit)
                / NS_PER_DAY;
            day_and_fraction(day + i128::from(MJD_OF_J2000_DAY), numerator)?
        }
    };
    reading_from_day_fraction(scale, mjd, numerator)
}

/// Why an ISO text was rejected: a message, or a conversion error.
enum Reason {
    Text(String),
    Error(Error),
}

impl From<String> for Reason {
    fn from(text: String) -> Self {
        Reason::Text(text)
    }
}

/// Parses `n` ASCII digits exactly.
fn digits(text: &str, n: usize, what: &str) -> std::result::Result<u32, String> {
    if text.len() == n && text.bytes().all(|b| b.is_ascii_digit()) {
        text.parse()
            .map_err(|_| format!("{what} '{text}' is not {n} digits"))
    } else {
        Err(format!("{what} '{text}' is not {n} digits"))
    }
}

/// The reading of an ISO 8601 calendar or ordinal date with an optional time, zone and scale.
fn iso_reading(tokens: &[&str]) -> std::result::Result<ScaleTime, Reason> {
    // A last token that starts with a letter is the scale.
    let (tokens, scale_name) = match tokens.split_last() {
        Some((last, rest))
            if !rest.is_empty() && last.chars().next().is_some_and(|c| c.is_ascii_alphabetic()) =>
        {
            (rest, Some(*last))
        }
        _ => (tokens, None),
    };
    let (date, time) = match tokens {
        [date, time] => (*date, Some(*time)),
        [one] => match one.find(['T', 't']) {
            Some(at) => (&one[..at], Some(&one[at + 1..])),
            None => (*one, None),
        },
        _ => return Err(format!("not one date and time; {FORMS}").into()),
    };
    // The date: YYYY-MM-DD or YYYY-DDD (day of the year).
    let parts: Vec<&str> = date.split('-').collect();
    let (year, mjd) = match parts[..] {
        [year, month, day] => {
            let year = digits(year, 4, "the year")? as i32;
            let month = digits(month, 2, "the month")?;
            let day = digits(day, 2, "the day")?;
            if !(1..=12).contains(&month) {
                return Err(format!("month {month} is not 1 to 12").into());
            }
            if !(1..=days_in_month(year, month)).contains(&day) {
                return Err(format!(
                    "day {day} is not in {year:04}-{month:02}, which has {} days",
                    days_in_month(year, month)
                )
                .into());
            }
            (year, mjd_from_civil(year, month, day))
        }
        [year, day_of_year] => {
            let year = digits(year, 4, "the year")? as i32;
            let day_of_year = digits(day_of_year, 3, "the day of the year")?;
            let length = if is_leap_year(year) { 366 } else { 365 };
            if !(1..=length).contains(&day_of_year) {
                return Err(
                    format!("day of the year {day_of_year} is not 1 to {length} in {year:04}").into(),
                );
            }
            (year, mjd_from_civil(year, 1, 1) + i64::from(day_of_year) - 1)
        }
        _ => return Err(format!("the date '{date}' is not YYYY-MM-DD or YYYY-DDD; {FORMS}").into()),
    };
    if !(scales::FIRST_YEAR - 1..=scales::LAST_YEAR + 1).contains(&year) {
        return Err(Reason::Error(Error::Time {
            what: String::new(),
            reason: format!(
                "outside the supported span, years {} to {}",
                scales::FIRST_YEAR,
                scales::LAST_YEAR
            ),
        }));
    }
    // The time: HH:MM[:SS[.fraction]] with an optional Z or ±HH[:MM] zone.
    let mut zone_minutes: Option<i64> = None;
    let (mut minute_of_day, second_ns, second_fraction) = match time {
        None => (0_i64, 0_i128, 0.0),
        Some(time) => {
            let (clock, zone) = if let Some(clock) = time.strip_suffix(['Z', 'z']) {
                (clock, Some(0))
            } else if let Some(at) = time.find(['+', '-']) {
                let sign = if time.as_bytes()[at] == b'-' { -1 } else { 1 };
                let offset = time[at + 1..].replace(':', "");
                let (hours, minutes) = match offset.len() {
                    2 => (digits(&offset, 2, "the zone hours")?, 0),
                    4 => (
                        digits(&offset[..2], 2, "the zone hours")?,
                        digits(&offset[2..], 2, "the zone minutes")?,
                    ),
                    _ => return Err(format!("the zone '{}' is not ±HH:MM", &time[at..]).into()),
                };
                if hours > 23 || minutes > 59 {
                    return Err(format!("the zone '{}' is not ±HH:MM", &time[at..]).into());
                }
                (&time[..at], Some(sign * i64::from(hours * 60 + minutes)))
            } else {
                (time, None)
            };
            zone_minutes = zone;
            let fields: Vec<&str> = clock.split(':').collect();
            let (hour, minute, second) = match fields[..] {
                [hour, minute] => (hour, minute, None),
                [hour, minute, second] => (hour, minute, Some(second)),
                _ => return Err(format!("the time '{clock}' is not HH:MM:SS[.fraction]; {FORMS}").into()),
            };
            let hour = digits(hour, 2, "the hour")?;
            let minute = digits(minute, 2, "the minute")?;
            if hour > 23 || minute > 59 {
                return Err(format!("{hour:02}:{minute:02} is not a time of day (00:00 to 23:59)").into());
            }
            let (ns, fraction) = match second {
                None => (0, 0.0),
                Some(second) => seconds_field(second)?,
            };
            (i64::from(hour * 60 + minute), ns, fraction)
        }
    };
    let scale = match (scale_name, zone_minutes) {
        (None, _) => Scale::Utc,
        (Some(name), zone) => {
            let scale = scale_named(name)?;
            if zone.is_some() && scale != Scale::Utc {
                return Err(
                    format!("a zone (Z or ±HH:MM) is a UTC offset; it cannot go with {scale}").into(),
                );
            }
            scale
        }
    };
    // Local time minus the offset is UTC; the seconds stay (so 00:59:60+01:00 is 23:59:60Z).
    let mut mjd = mjd;
    if let Some(offset) = zone_minutes {
        minute_of_day -= offset;
        mjd += minute_of_day.div_euclid(1_440);
        minute_of_day = minute_of_day.rem_euclid(1_440);
    }
    // The seconds field is below 60, except in the last minute of a UTC day that does not
    // last 86 400 s (a leap second: up to 60.999…; a pre-1972 step: the day's length).
    let minute_ns = 60 * NS_PER_SECOND;
    let limit = if scale == Scale::Utc && minute_of_day == 1_439 {
        minute_ns + scales::utc_day_length(mjd).map_err(Reason::Error)? - NS_PER_DAY
    } else {
        minute_ns
    };
    if second_ns >= limit {
        let (y, m, d) = scales::civil_from_mjd(mjd);
        let whole = second_ns / NS_PER_SECOND;
        return Err(if scale != Scale::Utc {
            format!("second {whole} is not below 60 (only UTC has leap seconds, as 23:59:60)")
        } else if minute_of_day != 1_439 {
            format!("second {whole} is not below 60 (a leap second is only 23:59:60 UTC)")
        } else if limit > minute_ns {
            format!(
                "second {whole} is past the end of {y:04}-{m:02}-{d:02}, whose last minute has {} s",
                seconds_text(limit)
            )
        } else if limit < minute_ns {
            format!(
                "{y:04}-{m:02}-{d:02} UTC ended at 23:59:{} (TAI − UTC stepped at its end), so this \
                 time did not exist",
                seconds_text(limit)
            )
        } else {
            format!(
                "second {whole} (23:59:60) is only valid on a UTC day that ends with a leap second; \
                 {y:04}-{m:02}-{d:02} has none"
            )
        }
        .into());
    }
    Ok(ScaleTime {
        scale,
        mjd,
        nanoseconds: i128::from(minute_of_day) * minute_ns + second_ns,
        fraction: second_fraction,
    })
}

/// ns as seconds text without trailing zeros (`60.05`, `59.95`).
fn seconds_text(ns: i128) -> String {
    let text = format!("{}.{:09}", ns / NS_PER_SECOND, ns % NS_PER_SECOND);
    text.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The seconds field `SS[.fraction]` (also `,` as the decimal sign): whole nanoseconds and
/// the sub-nanosecond part from the digits past the ninth (up to the 20th).
fn seconds_field(text: &str) -> std::result::Result<(i128, f64), String> {
    let (whole, fraction) = match text.split_once(['.', ',']) {
        Some((whole, fraction)) => (whole, fraction),
        None => (text, ""),
    };
    let seconds = digits(whole, 2, "the second")?;
    if !fraction.bytes().all(|b| b.is_ascii_digit()) {
        return Err(format!("the fraction of a second '{fraction}' is not digits"));
    }
    let digit = |i: usize| fraction.as_bytes().get(i).map_or(0, |b| i128::from(b - b'0'));
    let nanos = (0..9).fold(0_i128, |n, i| n * 10 + digit(i));
    let below = (9..20).fold(0_i128, |n, i| n * 10 + digit(i)) as f64 * 1e-11;
    Ok((i128::from(seconds) * NS_PER_SECOND + nanos, below))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimals_are_exact() {
        let d = |text| Decimal::parse(text);
        let of = |integer, numerator| Some(Decimal { integer, numerator });
        assert_eq!(d("2451545.0"), of(2_451_545, 0));
        assert_eq!(d("0.5"), of(0, FRACTION_DENOMINATOR / 2));
        assert_eq!(d("-0.25"), of(-1, FRACTION_DENOMINATOR / 4 * 3));
        assert_eq!(d("-3"), of(-3, 0));
        assert_eq!(d("+12.5e1"), of(125, 0));
        assert_eq!(d("1.5e-3"), of(0, 150_000_000_000_000_000));
        assert_eq!(d(".5"), of(0, FRACTION_DENOMINATOR / 2));
        assert_eq!(d("7."), of(7, 0));
        // 0.1 is not a binary fraction: kept exactly in decimal.
        assert_eq!(d("0.1"), of(0, FRACTION_DENOMINATOR / 10));
        for bad in [
            "", ".", "1.2.3", "1e", "e5", "0x10", "1_000", "--1", "1e99", "1e25", "nan", "inf",
        ] {
            assert_eq!(d(bad), None, "{bad}");
        }
    }
}
