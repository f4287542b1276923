#!/usr/bin/env python3
"""Reference numbers for the tests of crates/dynbody/src/env/earth_orientation/ and moon_orientation.rs.

Run with the project's virtual environment (pyerfa, numpy):

    .venv/bin/python tools/make_orientation_fixture.py [path/to/finals2000A.all]

It prints Rust constants to paste into the test modules:

* Earth: ERFA (the C library behind pyerfa, independent of the Rust `sofars` port) values of
  the Earth rotation angle, GMST (IAU 2006 and IAU 1982) and the full GCRS -> ITRS matrix
  at seven epochs 1980-2030, with and without the IERS celestial-pole offsets dX, dY.
  The Earth-orientation parameters of each case are read from finals2000A.all (Bulletin A
  columns) for that UTC day; the epoch past the file's data uses invented, realistic values.
* The finals2000A.all rows the Rust reader is checked against, parsed here by fixed columns.
* Moon: the IAU WGCCRE 2009 rotation elements evaluated here separately (angles of the
  libration arguments written as SPICE text-PCK century rates, not the per-day rates of the
  Rust code), as alpha0, delta0, W and the ICRF -> Moon matrix.
"""

import math
import os
import sys
import warnings

import erfa
import numpy as np

warnings.filterwarnings("ignore", message=".*dubious year.*")

ARCSEC = math.pi / (180.0 * 3600.0)
MAS = ARCSEC / 1000.0
DEFAULT_FINALS = os.path.join(
    os.path.dirname(__file__),
    "..",
    ".venv",
    "lib",
    "python3.11",
    "site-packages",
    "astropy_iers_data",
    "data",
    "finals2000A.all",
)


def columns(line, first, last):
    """Fixed-format field, 1-based inclusive columns, stripped ('' when blank)."""
    return line[first - 1 : last].strip()


def read_finals(path):
    rows = {}
    with open(path) as handle:
        for line in handle:
            if not line.strip():
                continue
            x, y, dut = columns(line, 19, 27), columns(line, 38, 46), columns(line, 59, 68)
            if not (x and y and dut):
                break
            lod, dx, dy = columns(line, 80, 86), columns(line, 98, 106), columns(line, 117, 125)
            mjd = float(columns(line, 8, 15))
            rows[mjd] = dict(
                x=float(x),
                y=float(y),
                dut=float(dut),
                lod=float(lod) if lod else None,
                dx=float(dx) if dx else None,
                dy=float(dy) if dy else None,
            )
    return rows


def tai_minus_utc(mjd):
    year, month, day, fraction = erfa.jd2cal(2400000.5, mjd)
    return erfa.dat(year, month, day, fraction)


def number(value):
    """Shortest round-trip decimal form of a float (Rust parses it to the same f64)."""
    return repr(float(value))


def rust_matrix(matrix):
    rows = ", ".join("[" + ", ".join(repr(float(v)) for v in row) + "]" for row in matrix)
    return "[" + rows + "]"


def earth_cases(rows):
    # (UTC MJD of the EOP row, TT fraction of that day); the TT epoch is row MJD + fraction.
    epochs = [
        (44313.0, 0.25),
        (48854.0, 0.5097222222222222),
        (51544.0, 0.5),
        (54647.0, 0.75),
        (57754.0, 0.0208333333333333),
        (60440.0, 0.125),
        (62650.0, 0.0),
    ]
    print("/// ERFA references (tools/make_orientation_fixture.py, pyerfa %s)." % erfa.__version__)
    print("const ERFA_CASES: [ErfaCase; %d] = [" % len(epochs))
    for mjd, fraction in epochs:
        if mjd in rows:
            row = rows[mjd]
            x, y, dut = row["x"] * ARCSEC, row["y"] * ARCSEC, row["dut"]
            dx, dy = row["dx"] * MAS, row["dy"] * MAS
            lod = row["lod"] * 1e-3
        else:  # past the file: invented but realistic values
            x, y, dut = 0.12 * ARCSEC, 0.35 * ARCSEC, -0.25
            dx, dy, lod = 0.2 * MAS, -0.1 * MAS, 0.8e-3
        tt1, tt2 = 2400000.5 + mjd, fraction
        ut1_minus_tt = dut - (tai_minus_utc(mjd) + 32.184)
        ut1a, ut1b = tt1, tt2 + ut1_minus_tt / 86400.0
        c2t = erfa.c2t06a(tt1, tt2, ut1a, ut1b, x, y)
        # IERS Conventions 2010 §5.5.4 / SOFA cookbook: X, Y of the model plus dX, dY.
        cip_x, cip_y, cio_s = erfa.xys06a(tt1, tt2)
        c2i = erfa.c2ixys(cip_x + dx, cip_y + dy, cio_s)
        pom = erfa.pom00(x, y, erfa.sp00(tt1, tt2))
        c2t_offsets = erfa.c2tcio(c2i, erfa.era00(ut1a, ut1b), pom)
        print("    ErfaCase {")
        print("        tt_jd1: %s, tt_jd2: %s, ut1_minus_tt: %s," % (number(tt1), number(tt2), number(ut1_minus_tt)))
        print(
            "        x_pole: %s, y_pole: %s, dx: %s, dy: %s, length_of_day_excess: %s,"
            % (number(x), number(y), number(dx), number(dy), number(lod))
        )
        print("        era: %s," % number(erfa.era00(ut1a, ut1b)))
        print("        gmst: %s," % number(erfa.gmst06(ut1a, ut1b, tt1, tt2)))
        print("        c2t: %s," % rust_matrix(c2t))
        print("        c2t_offsets: %s," % rust_matrix(c2t_offsets))
        print("    },")
    print("];")

    # Through the table: TT at 0h UTC of 2024-05-10 (MJD 60440), where the interpolated EOP
    # are the row's values exactly.
    mjd = 60440.0
    row = rows[mjd]
    tt1, tt2 = 2400000.5 + mjd, (tai_minus_utc(mjd) + 32.184) / 86400.0
    ut1_minus_tt = row["dut"] - (tai_minus_utc(mjd) + 32.184)
    ut1a, ut1b = tt1, tt2 + ut1_minus_tt / 86400.0
    cip_x, cip_y, cio_s = erfa.xys06a(tt1, tt2)
    c2i = erfa.c2ixys(cip_x + row["dx"] * MAS, cip_y + row["dy"] * MAS, cio_s)
    pom = erfa.pom00(row["x"] * ARCSEC, row["y"] * ARCSEC, erfa.sp00(tt1, tt2))
    print("/// ERFA GCRS -> ITRS with the EOP of finals2000A.all for MJD %s, at 0h UTC of that" % number(mjd))
    print("/// day: TT = %s + %s." % (number(tt1), number(tt2)))
    print("const ERFA_TABLE_TT: (f64, f64) = (%s, %s);" % (number(tt1), number(tt2)))
    print("const ERFA_TABLE_C2T: [[f64; 3]; 3] = %s;" % rust_matrix(erfa.c2tcio(c2i, erfa.era00(ut1a, ut1b), pom)))

    # Vallado, Example 3-5: 1992-08-20 12:14 UT1 (GMST of IAU 1982: 152.578787886 deg).
    ut1a, ut1b = 2448854.5, 12.0 / 24.0 + 14.0 / 1440.0
    tt_minus_ut1 = 32.184 + tai_minus_utc(48854.0) - rows[48854.0]["dut"] if 48854.0 in rows else 59.0
    tta, ttb = ut1a, ut1b + tt_minus_ut1 / 86400.0
    print(
        "/// Vallado Example 3-5 epoch: UT1 %s + %s, TT %s + %s."
        % (number(ut1a), number(ut1b), number(tta), number(ttb))
    )
    print("const VALLADO_TT_JD2: f64 = %s;" % number(ttb))
    print("/// ERFA gmst06 and gmst82 there (deg).")
    print("const VALLADO_GMST06_ERFA_DEG: f64 = %s;" % number(math.degrees(erfa.gmst06(ut1a, ut1b, tta, ttb))))
    print("const VALLADO_GMST82_ERFA_DEG: f64 = %s;" % number(math.degrees(erfa.gmst82(ut1a, ut1b))))


def eop_rows(rows):
    print("/// finals2000A.all rows as read by this script: (MJD, x_p arcsec, y_p arcsec,")
    print("/// UT1-UTC s, LOD ms or NaN, dX mas or NaN, dY mas or NaN).")
    picks = [44313.0, 57753.0, 57754.0, 60440.0, 61345.0]
    blank_dx = [m for m in sorted(rows) if rows[m]["dx"] is None]
    if blank_dx:
        picks.append(blank_dx[0])

    def optional(value):
        return "f64::NAN" if value is None else number(value)

    print("const FINALS_ROWS: [(f64, f64, f64, f64, f64, f64, f64); %d] = [" % len(picks))
    for m in picks:
        r = rows[m]
        print(
            "    (%s, %s, %s, %s, %s, %s, %s),"
            % (
                number(m),
                number(r["x"]),
                number(r["y"]),
                number(r["dut"]),
                optional(r["lod"]),
                optional(r["dx"]),
                optional(r["dy"]),
            )
        )
    print("];")
    mjds = sorted(rows)
    print("/// First and last MJD with polar motion and UT1-UTC.")
    print("const FINALS_SPAN: (f64, f64) = (%s, %s);" % (number(mjds[0]), number(mjds[-1])))
    # Across the 2016-12-31 leap second: UT1-TAI is smooth, UT1-UTC jumps by +1 s at 0h.
    a, b = rows[57753.0]["dut"] - tai_minus_utc(57753.0), rows[57754.0]["dut"] - tai_minus_utc(57754.0)
    print("/// UT1-UTC at MJD 57753.5 (2016-12-31 12:00 UTC) from UT1-TAI interpolated linearly.")
    print("const FINALS_LEAP_MIDDAY_UT1_MINUS_UTC: f64 = %s;" % number(0.5 * (a + b) + tai_minus_utc(57753.0)))


# --- Moon ------------------------------------------------------------------------------------
# Archinal et al. 2011 (WGCCRE 2009), Table 2, as the SPICE text PCK writes it: each libration
# argument as (degrees at J2000, degrees per Julian century).
MOON_ARGUMENTS = [
    (125.045, -1935.5364525),
    (250.089, -3871.072905),
    (260.008, 475263.3328725),
    (176.625, 487269.629985),
    (357.529, 35999.0509575),
    (311.589, 964468.49931),
    (134.963, 477198.869325),
    (276.617, 12006.300765),
    (34.226, 63863.5132425),
    (15.134, -5806.6093575),
    (119.743, 131.84064),
    (239.961, 6003.1503825),
    (25.053, 473327.79642),
]
MOON_RA = [-3.8787, -0.1204, 0.0700, -0.0172, 0.0, 0.0072, 0.0, 0.0, 0.0, -0.0052, 0.0, 0.0, 0.0043]
MOON_DEC = [1.5419, 0.0239, -0.0278, 0.0068, 0.0, -0.0029, 0.0009, 0.0, 0.0, 0.0008, 0.0, 0.0, -0.0009]
MOON_W = [3.5610, 0.1208, -0.0642, 0.0158, 0.0252, -0.0066, -0.0047, -0.0046, 0.0028, 0.0052, 0.0040, 0.0019, -0.0044]


def moon_angles(days):
    centuries = days / 36525.0
    args = [math.radians(a + b * centuries) for a, b in MOON_ARGUMENTS]
    ra = 269.9949 + 0.0031 * centuries + sum(c * math.sin(e) for c, e in zip(MOON_RA, args))
    dec = 66.5392 + 0.0130 * centuries + sum(c * math.cos(e) for c, e in zip(MOON_DEC, args))
    w = 38.3213 + 13.17635815 * days - 1.4e-12 * days * days + sum(c * math.sin(e) for c, e in zip(MOON_W, args))
    return math.radians(ra), math.radians(dec), math.radians(w % 360.0)


def frame_rotation(axis, angle):
    c, s = math.cos(angle), math.sin(angle)
    if axis == 1:
        return np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


def moon_cases():
    days_list = [-7305.0, 0.0, 3652.75, 9131.5, 14610.0]
    print("/// (TDB days past J2000, alpha0, delta0, W (rad, W in [0, 2pi)), ICRF -> Moon matrix),")
    print("/// from tools/make_orientation_fixture.py.")
    print("type MoonReference = (f64, f64, f64, f64, [[f64; 3]; 3]);")
    print("const PYTHON_MOON: [MoonReference; %d] = [" % len(days_list))
    for days in days_list:
        ra, dec, w = moon_angles(days)
        matrix = frame_rotation(3, w) @ frame_rotation(1, math.pi / 2 - dec) @ frame_rotation(3, math.pi / 2 + ra)
        print("    (%s, %s, %s, %s, %s)," % (number(days), number(ra), number(dec), number(w), rust_matrix(matrix)))
    print("];")


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else DEFAULT_FINALS
    rows = read_finals(path)
    print("// ---- earth_orientation/rotation/tests.rs ----")
    earth_cases(rows)
    eop_rows(rows)
    print("// ---- moon_orientation.rs ----")
    moon_cases()


if __name__ == "__main__":
    main()
