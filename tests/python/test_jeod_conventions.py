"""``[simulation] conventions = "jeod"`` and the individual JEOD-parity choices (issue 15):
what the switch sets, that an explicit key wins over it, and each choice against an
independent reference (pyerfa for the time scale; the engine's own Earth-orientation model,
itself checked against pyerfa in test_earth_orientation.py; a two-body run for the ephemeris
update).
"""

import textwrap

import dynbody
import erfa
import numpy as np
import pytest

MJD0 = 2400000.5


def scenario(
    tmp_path, simulation="", planets='[[environment.planets]]\nname = "Earth"', gravity='[{ source = "Earth" }]'
):
    path = tmp_path / "s.toml"
    path.write_text(
        textwrap.dedent(
            """\
            [simulation]
            duration = 10.0
            step = 1.0
            {simulation}

            [environment]
            {planets}

            [[bodies]]
            name = "sat"
            integration_frame = "Earth.inertial"
            mass = 100.0
            center_of_mass = [0.0, 0.0, 0.0]
            inertia = [[10.0, 0.0, 0.0], [0.0, 20.0, 0.0], [0.0, 0.0, 30.0]]
            gravity = {gravity}

            [[states]]
            body = "sat"
            frame = "composite_body"
            position = [6778137.0, 0.0, 0.0]
            velocity = [0.0, 7668.6, 0.0]
            attitude = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }}
            ang_vel = [0.0, 0.0, 0.001]
            """
        ).format(simulation=textwrap.dedent(simulation), planets=planets, gravity=gravity)
    )
    return dynbody.load_scenario(path)


def test_the_switch_sets_every_jeod_choice_and_explicit_keys_win(tmp_path):
    default = scenario(tmp_path, 'epoch = "2020-06-01T00:00:00 TT"')
    assert default.event_timing == "exact"
    assert default.world.attitude_integration == "lie_group"
    assert default.world.ephemeris_update == "per_stage"
    jeod = scenario(tmp_path, 'epoch = "2020-06-01T00:00:00 TT"\nconventions = "jeod"')
    assert jeod.event_timing == "step_grid"
    assert jeod.world.attitude_integration == "lie_group"
    assert jeod.world.ephemeris_update == "per_step"
    # The Earth by JEOD's RNP: IAU 1976/1980 with the classical equation of the equinoxes.
    t = jeod.world.relative_state("Earth.pfix", "Earth.inertial").matrix
    expected, _ = dynbody.EarthOrientation("iau76_80", equation_of_equinoxes="iau1982").matrix(2459001.5, 0.0)
    assert np.max(np.abs(t - expected)) <= 1e-15  # the same function, the same date
    t_default = default.world.relative_state("Earth.pfix", "Earth.inertial").matrix
    assert np.max(np.abs(t_default - dynbody.EarthOrientation().matrix(2459001.5, 0.0)[0])) <= 1e-15
    # Each stays settable on its own.
    mixed = scenario(
        tmp_path,
        """\
        epoch = "2020-06-01T00:00:00 TT"
        conventions = "jeod"
        event_timing = "exact"
        ephemeris_update = "per_stage"
        attitude_integration = "components"
        """,
        planets='[[environment.planets]]\nname = "Earth"\nrotation = "iau2006"',
    )
    assert mixed.event_timing == "exact"
    assert mixed.world.ephemeris_update == "per_stage"
    assert mixed.world.attitude_integration == "components"
    t_mixed = mixed.world.relative_state("Earth.pfix", "Earth.inertial").matrix
    assert np.array_equal(t_mixed, t_default)


def test_unknown_choices_are_located_errors(tmp_path):
    for key, value in [
        ("conventions", "trick"),
        ("ephemeris_update", "per_day"),
        ("attitude_integration", "euler_angles"),
        ("utc_before_1972", "usno"),
    ]:
        with pytest.raises(dynbody.ScenarioError, match=f"s.toml:[0-9]+:[0-9]+: .*{value}"):
            scenario(tmp_path, f'{key} = "{value}"')


def tai_minus_utc(epoch_text, sim):
    """TAI − UTC (s) that the scenario used for its UTC epoch text."""
    tai = dynbody.Epoch(epoch_text.replace("UTC", "TAI"))
    return sim.world.epoch.tai_seconds() - tai.tai_seconds()


def test_utc_before_1972(tmp_path):
    """Issue 15, item 6: by default a UTC epoch before 1972 follows the official UTC
    (pyerfa's ``dat``: the 1968 drift formula gives 7.03 s on 1968-12-21); JEOD's table
    holds 10 s for every earlier date. From 1972 the two agree (leap seconds). The offsets
    are exact multiples of 100 ns in ERFA's table; 1e-6 s allows for the ns rounding of the
    epoch and the f64 subtraction of ~2e9 s values (ulp 2.4e-7 s)."""
    text = "1968-12-21T12:51:00 UTC"
    official = erfa.dat(1968, 12, 21, (12 * 60 + 51) / 1440.0)
    default = scenario(tmp_path, f'epoch = "{text}"')
    assert abs(tai_minus_utc(text, default) - official) <= 1e-6
    jeod = scenario(tmp_path, f'epoch = "{text}"\nconventions = "jeod"')
    assert abs(tai_minus_utc(text, jeod) - 10.0) <= 1e-6
    explicit = scenario(tmp_path, f'epoch = "{text}"\nconventions = "jeod"\nutc_before_1972 = "erfa"')
    assert abs(tai_minus_utc(text, explicit) - official) <= 1e-6
    late = "1999-01-01T00:00:00 UTC"
    assert tai_minus_utc(late, scenario(tmp_path, f'epoch = "{late}"\nconventions = "jeod"')) == pytest.approx(
        erfa.dat(1999, 1, 1, 0.0), abs=1e-6
    )


def test_ephemeris_update_per_step_holds_the_planets_over_a_step(tmp_path):
    """Issue 15, item 3: with the Sun and the Moon perturbing a LEO satellite (DE421), the
    planets held at the step's start change the result, but only by the change of the
    perturbation within a step. Over 10 min the third bodies move the satellite by 0.24 m
    (measured against a run without them); holding them for a 60 s step changes their
    direction by at most the Moon's angular rate × 60 s ≈ 1.6e-4 rad, so the two runs may
    differ by at most ~0.24 m × 1.6e-4 ≈ 4e-5 m (limit 1e-4 m) and must differ at all."""
    planets = """\
        ephemeris = "de421.bsp"
        [[environment.planets]]
        name = "Earth"
        [[environment.planets]]
        name = "Moon"
        [[environment.planets]]
        name = "Sun"
        """
    ends = {}
    for update in ("per_stage", "per_step"):
        sim = scenario(
            tmp_path,
            f'epoch = "2020-06-01T00:00:00 TT"\nephemeris_update = "{update}"',
            planets=textwrap.dedent(planets),
            gravity='[{ source = "Earth" }, { source = "Moon" }, { source = "Sun" }]',
        )
        sim.world.run(600.0, 60.0)
        ends[update] = sim.world.relative_state("sat.composite_body", "Earth.inertial").position
    gap = float(np.linalg.norm(ends["per_stage"] - ends["per_step"]))
    assert 0.0 < gap < 1e-4, gap


def test_jeod_conventions_leave_out_the_pole_offsets(tmp_path):
    """JEOD's RNP takes polar motion and UT1 from its tables, no celestial-pole offsets: with
    ``conventions = "jeod"`` and an EOP table the Earth is ``EarthOrientation("iau76_80",
    eop, pole_offsets=False, equation_of_equinoxes="iau1982")``; ``pole_offsets = true``
    brings them back. Same function, same date: 1e-15."""
    eop = dynbody.EopTable("finals2000A.all")
    planets = '[[environment.planets]]\nname = "Earth"\neop = "finals2000A.all"\n{extra}'
    for extra, offsets in [("", False), ("pole_offsets = true", True)]:
        sim = scenario(
            tmp_path,
            'epoch = "2020-06-01T00:00:00 TT"\nconventions = "jeod"',
            planets=planets.format(extra=extra),
        )
        t = sim.world.relative_state("Earth.pfix", "Earth.inertial").matrix
        expected, _ = dynbody.EarthOrientation(
            "iau76_80", eop, pole_offsets=offsets, equation_of_equinoxes="iau1982"
        ).matrix(2459001.5, 0.0)
        assert np.max(np.abs(t - expected)) <= 1e-15, extra
