"""[simulation] event_timing: "exact" (a step is shortened to end on an event's time) or
"step_grid" (JEOD's timed actions: an event applies at the first step boundary at or after
its time). Checked against the analytic motion under a constant force switched on by the
event: with a constant acceleration RK4 is exact, so the velocity at the end is
F/m · (end − the time the force came on), to a few roundings of O(1) numbers."""

import dynbody
import numpy as np
import pytest
from dynbody import ScenarioError, UnknownNameError


def scenario(duration, step, event_time, timing=None):
    timing_line = f'event_timing = "{timing}"' if timing else ""
    return f"""
[simulation]
duration = {duration}
step = {step}
{timing_line}

[[frames]]
name = "space"
inertial = true

[[bodies]]
name = "probe"
integration_frame = "space"
mass = 10.0
center_of_mass = [0.0, 0.0, 0.0]
principal_moments = [1.0, 1.0, 1.0]

[[states]]
body = "probe"
frame = "composite_body"
position = [0.0, 0.0, 0.0]
velocity = [0.0, 0.0, 0.0]
attitude = {{ quaternion = [1.0, 0.0, 0.0, 0.0] }}
ang_vel = [0.0, 0.0, 0.0]

[[loads]]
body = "probe"
name = "jet"
category = "effector"
force = [10.0, 0.0, 0.0]
active = false

[[events]]
time = {event_time}
set_load = {{ body = "probe", name = "jet", active = true }}
"""


def end_velocity(sim):
    sim.run()
    return sim.world.state("probe.composite_body").velocity[0]


def test_exact_timing_shortens_a_step_and_step_grid_waits_for_the_next_boundary():
    exact = dynbody.Simulation.from_toml(scenario(2.0, 0.2, 0.5), "exact.toml")
    grid = dynbody.Simulation.from_toml(scenario(2.0, 0.2, 0.5, "step_grid"), "grid.toml")
    assert exact.event_timing == "exact" and grid.event_timing == "step_grid"
    # 1 m/s² from 0.5 s (exact) or from the boundary at 0.6 s (step grid) to 2.0 s.
    assert end_velocity(exact) == pytest.approx(1.5, abs=1e-14)
    assert end_velocity(grid) == pytest.approx(1.4, abs=1e-14)
    assert exact.steps_taken == 11 and grid.steps_taken == 10  # the exact run splits one step


def test_jeods_example_32_777_s_applies_at_32_78_s():
    sim = dynbody.Simulation.from_toml(scenario(33.0, 0.01, 32.777, "step_grid"), "jeod.toml")
    # 22 steps of 0.01 s under 1 m/s²: 0.22 m/s; rounding of the 22 increments: 1e-13.
    assert end_velocity(sim) == pytest.approx(0.22, abs=1e-13)
    assert sim.steps_taken == 3300


def test_an_event_on_the_grid_is_the_same_either_way_and_a_split_run_is_the_same():
    runs = []
    for timing in ("exact", "step_grid"):
        sim = dynbody.Simulation.from_toml(scenario(2.0, 0.2, 0.6, timing), "s.toml")
        runs.append(end_velocity(sim))
    split = dynbody.Simulation.from_toml(scenario(2.0, 0.2, 0.5, "step_grid"), "s.toml")
    for until in (0.3, 0.55, 0.6, 1.3, 2.0):
        split.run_until(until)
    whole = dynbody.Simulation.from_toml(scenario(2.0, 0.2, 0.5, "step_grid"), "s.toml")
    whole.run()
    assert runs[0] == runs[1]
    assert np.array_equal(
        split.world.state("probe.composite_body").velocity, whole.world.state("probe.composite_body").velocity
    )


def test_a_bad_timing_is_refused_with_its_line_and_the_setter_checks_the_name():
    text = scenario(2.0, 0.2, 0.5, "jeod")
    with pytest.raises(ScenarioError, match=r"bad\.toml:5:.*simulation\.event_timing.*exact, step_grid"):
        dynbody.Simulation.from_toml(text, "bad.toml")
    sim = dynbody.Simulation.from_toml(scenario(2.0, 0.2, 0.5), "s.toml")
    sim.event_timing = "step_grid"
    assert end_velocity(sim) == pytest.approx(1.4, abs=1e-14)
    with pytest.raises(UnknownNameError, match="event timing"):
        sim.event_timing = "late"
    assert sim.event_timing == "step_grid"
