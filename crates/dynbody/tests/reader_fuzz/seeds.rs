//! The valid seed files each reader's mutations start from.

use crate::spk_writer::{chebyshev_segment, excerpt, write_spk, Layout, Order, Segment};

/// 2003-03-03, TDB seconds past J2000.
const INIT: f64 = 1.0e8;
const DAY: f64 = 86_400.0;

fn layout(order: Order, per_record: usize, comment_records: usize) -> Layout {
    Layout {
        order,
        per_record,
        comment_records,
    }
}

/// SPK seeds: type 2 and 3 segments in both byte orders, one and several segments, one and
/// several summary records (full and partly filled), comment records, segments of types and
/// frames that are listed but not evaluated, and — when `DYNBODY_DE421` names the file —
/// excerpts of DE421 (its first records of each segment, in both byte orders).
pub fn spk_seeds() -> Vec<Vec<u8>> {
    let mut seeds = Vec::new();
    for order in [Order::Little, Order::Big] {
        for data_type in [2, 3] {
            seeds.push(write_spk(
                layout(order, 25, 0),
                "one segment",
                &[chebyshev_segment(1000, 0, data_type, INIT, DAY, 4, 5, 1.0)],
            ));
        }
        let tree = [
            chebyshev_segment(3, 0, 2, INIT, 4.0 * DAY, 3, 10, 2.0),
            chebyshev_segment(301, 3, 3, INIT, DAY, 12, 8, 3.0),
            chebyshev_segment(399, 3, 2, INIT, DAY, 12, 13, 4.0),
            chebyshev_segment(10, 0, 3, INIT, 8.0 * DAY, 2, 11, 5.0),
        ];
        seeds.push(write_spk(layout(order, 25, 1), "a tree of bodies", &tree));
        seeds.push(write_spk(layout(order, 2, 0), "two summary records", &tree));
        let days: Vec<Segment> = (0..30)
            .map(|j| (j * 7) % 30)
            .map(|day| {
                chebyshev_segment(
                    1000,
                    0,
                    2 + day % 2,
                    INIT + day as f64 * DAY,
                    DAY,
                    1,
                    3,
                    day as f64,
                )
            })
            .collect();
        seeds.push(write_spk(
            layout(order, 25, 0),
            "thirty segments, two summary records",
            &days,
        ));
        seeds.push(write_spk(
            layout(order, 7, 2),
            "thirty segments, five summary records",
            &days,
        ));
        let mut other_frame = chebyshev_segment(1000, 0, 2, INIT, DAY, 2, 4, 6.0);
        other_frame.frame = 17;
        let other_type = Segment {
            target: 2000,
            center: 0,
            frame: 1,
            data_type: 9,
            start: INIT,
            end: INIT + DAY,
            words: vec![1.0; 12],
        };
        seeds.push(write_spk(
            layout(order, 25, 0),
            "unsupported segments",
            &[other_frame, other_type],
        ));
    }
    if let Some(path) = std::env::var_os("DYNBODY_DE421") {
        match std::fs::read(&path) {
            Ok(de421) => {
                for (records, seed_layout) in
                    [(2, layout(Order::Little, 25, 0)), (1, layout(Order::Big, 4, 1))]
                {
                    match excerpt(&de421, records, seed_layout) {
                        Some(bytes) => seeds.push(bytes),
                        None => panic!("{} is not the DE421 SPK file expected", path.to_string_lossy()),
                    }
                }
            }
            Err(error) => panic!("DYNBODY_DE421 = {}: {error}", path.to_string_lossy()),
        }
    } else {
        println!("DYNBODY_DE421 is not set: the SPK seeds are the synthetic files only");
    }
    seeds
}

/// A committed excerpt of finals2000A.all (astropy-iers-data 0.2026.12.14): its first
/// lines (1973), lines around the 2012-06-30 and 2016-12-31 leap seconds, the end of the
/// observed data and the start of the predictions, and the far-future lines that end the
/// table.
const FINALS_EXCERPT: &[u8] = include_bytes!("../data/fuzz/seeds/finals2000A_excerpt.all");

/// IERS seeds: the excerpt, a part of it with trailing blanks stripped (as some copies
/// have them), and — when `DYNBODY_FINALS2000A` names the real file — windows of 40 lines
/// from it.
pub fn iers_seeds() -> Vec<Vec<u8>> {
    let mut seeds = vec![FINALS_EXCERPT.to_vec()];
    let text = String::from_utf8_lossy(FINALS_EXCERPT);
    let stripped: String = text
        .lines()
        .skip(14)
        .take(16)
        .map(|l| format!("{}\n", l.trim_end()))
        .collect();
    seeds.push(stripped.into_bytes());
    if let Some(path) = std::env::var_os("DYNBODY_FINALS2000A") {
        match std::fs::read_to_string(&path) {
            Ok(real) => {
                let lines: Vec<&str> = real.lines().collect();
                // The table ends at the first line without UT1 − UTC (columns 59-68).
                let rows = lines
                    .iter()
                    .position(|l| l.get(58..68).is_none_or(|f| f.trim().is_empty()))
                    .unwrap_or(lines.len());
                // Seven windows spread over the rows; the last runs 20 lines past their end.
                for k in 0..7 {
                    let start = (rows.saturating_sub(20)) * k / 6;
                    let window: String = lines
                        .iter()
                        .skip(start)
                        .take(40)
                        .map(|l| format!("{l}\n"))
                        .collect();
                    seeds.push(window.into_bytes());
                }
            }
            Err(error) => panic!("DYNBODY_FINALS2000A = {}: {error}", path.to_string_lossy()),
        }
    } else {
        println!("DYNBODY_FINALS2000A is not set: the IERS seeds are the committed excerpt only");
    }
    seeds
}

const EGM2008: &str = include_str!("../../../../data/gravity/earth_egm2008_36x36.txt");
const JGM3: &str = include_str!("../../../../data/gravity/earth_jgm3_36x36.txt");
const GRGM1200A: &str = include_str!("../../../../data/gravity/moon_grgm1200a_36x36.txt");

/// A shipped table cut to degree `degree`: its comment lines and its rows with `n ≤ degree`.
fn truncated(table: &str, degree: usize) -> String {
    table
        .lines()
        .filter(|line| {
            line.trim_start().starts_with('#')
                || line
                    .split_whitespace()
                    .next()
                    .and_then(|n| n.parse::<usize>().ok())
                    .is_some_and(|n| n <= degree)
        })
        .map(|line| format!("{line}\n"))
        .collect()
}

/// The same coefficients as an ICGEM .gfc file (free text, a header, `gfc` rows with
/// Fortran `D` exponents in every other row).
fn icgem(table: &str, degree: usize) -> String {
    let number_after = |key: &str| -> String {
        table
            .lines()
            .find(|line| {
                line.trim_start()
                    .trim_start_matches('#')
                    .trim_start()
                    .starts_with(key)
            })
            .and_then(|line| line.split_once('='))
            .and_then(|(_, rest)| rest.split_whitespace().next())
            .unwrap_or("1")
            .to_string()
    };
    let mut text = format!(
        "converted for the dynbody reader fuzz test\nbegin_of_head\nproduct_type gravity_field\n\
         modelname fuzz\nearth_gravity_constant {}\nradius {}\nmax_degree {degree}\n\
         norm fully_normalized\ntide_system tide_free\nerrors no\nkey L M C S sigma_C sigma_S\nend_of_head\n",
        number_after("mu"),
        number_after("reference radius")
    );
    for (row, line) in truncated(table, degree)
        .lines()
        .filter(|l| !l.starts_with('#'))
        .enumerate()
    {
        let fields: Vec<&str> = line.split_whitespace().collect();
        if let [n, m, c, s, ..] = fields[..] {
            let (c, s) = if row % 2 == 0 {
                (c.replace(['e', 'E'], "D"), s.replace(['e', 'E'], "D"))
            } else {
                (c.to_string(), s.to_string())
            };
            text.push_str(&format!("gfc {n:>3} {m:>3} {c} {s} 0.0 0.0\n"));
        }
    }
    text
}

/// Gravity seeds: the three shipped tables cut to degree 8, and two of them (degree 6) as
/// ICGEM files.
pub fn gravity_seeds() -> Vec<Vec<u8>> {
    vec![
        truncated(EGM2008, 8).into_bytes(),
        truncated(JGM3, 8).into_bytes(),
        truncated(GRGM1200A, 8).into_bytes(),
        icgem(EGM2008, 6).into_bytes(),
        icgem(GRGM1200A, 6).into_bytes(),
    ]
}
