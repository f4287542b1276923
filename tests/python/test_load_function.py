"""Python callables as load models (``World.add_load_function``): evaluated at every
integrator stage, so a state-dependent load keeps the integrator's order.

Oracles: a linear spring ``F = −k r`` on a free body (no gravity) is a harmonic oscillator,
``r(t) = r₀ cos ωt + (v₀/ω) sin ωt`` with ``ω = √(k/m)``; a damping torque ``τ = −c ω`` about a
principal axis gives ``ω(t) = ω₀ exp(−c t / I)``. RK4's error at h = 0.01 s over 10 s is
2.4e-8 m for the spring (its phase error (ωh)⁴ ωt/120) and falls 16-fold when h halves (it
would fall 2-fold if the load were held over the step); for the damper (c/I h = 1e-3) it is
below 1e-14 rad/s.
"""

import math

import dynbody
import numpy as np
import pytest

MASS = 2.0
K = 8.0  # N/m: ω = 2 rad/s
INERTIA = 5.0


def make_world():
    w = dynbody.World()
    w.add_frame("inertial", inertial=True)
    w.add_body(
        "b", integration_frame="inertial", mass=MASS, center_of_mass=[0, 0, 0], principal_moments=[INERTIA, 6.0, 7.0]
    )
    w.set_state(
        "b",
        "b.structure",
        "all",
        position=[1.0, 0.0, 0.0],
        velocity=[0.0, 0.5, 0.0],
        quaternion=[1, 0, 0, 0],
        ang_vel=[0.3, 0, 0],
    )
    w.propagate_full_state("b")
    return w


def spring(t, position, velocity, matrix, ang_vel):
    # The force in the structural frame: the inertial −k r turned by the attitude.
    r = np.asarray(position)
    return np.asarray(matrix) @ (-K * r), (0.0, 0.0, 0.0)


def oscillator_error(step):
    w = make_world()
    w.add_load_function("b", "spring", spring)
    w.run(10.0, step)
    s = w.relative_state("b.composite_body", "inertial")
    omega = math.sqrt(K / MASS)
    t = 10.0
    expected = np.array([math.cos(omega * t), 0.5 / omega * math.sin(omega * t), 0.0])
    return float(np.linalg.norm(s.position - expected))


def test_a_spring_keeps_the_fourth_order():
    e1, e2 = oscillator_error(0.02), oscillator_error(0.01)
    assert e2 < 5e-8  # RK4's phase error (ωh)⁴ ωt / 120 = 2.7e-8 at ωh = 0.02, ωt = 20
    assert 12.0 < e1 / e2 < 20.0, (e1, e2)


def test_a_damping_torque_decays_the_rate_exponentially():
    w = make_world()
    c = 0.5
    w.add_load_function("b", "damper", lambda t, r, v, m, omega: ((0.0, 0.0, 0.0), tuple(-c * x for x in omega)))
    w.run(10.0, 0.01)
    s = w.relative_state("b.composite_body", "inertial")
    assert abs(s.ang_vel[0] - 0.3 * math.exp(-c * 10.0 / INERTIA)) < 1e-11
    # A torque alone is a wrench at the structural origin: no force.
    assert np.linalg.norm(s.position - [1.0, 5.0, 0.0]) < 1e-12


def test_an_exception_stops_the_step_with_the_state_unchanged():
    w = make_world()
    calls = []

    def failing(t, *state):
        calls.append(t)
        if t > 0.5:
            raise ValueError("sensor failed")
        return (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)

    w.add_load_function("b", "flaky", failing)
    w.run(0.5, 0.1)
    before = w.relative_state("b.composite_body", "inertial")
    with pytest.raises(ValueError, match="sensor failed"):
        w.step(0.1)
    after = w.relative_state("b.composite_body", "inertial")
    assert np.array_equal(before.position, after.position) and np.array_equal(before.velocity, after.velocity)
    assert w.time == pytest.approx(0.5, abs=1e-12)


def test_a_bad_result_is_an_invalid_value():
    w = make_world()
    w.add_load_function("b", "bad", lambda *args: (1.0, 2.0))
    with pytest.raises(dynbody.InvalidValueError, match="must be \\(force, torque\\)"):
        w.step(0.1)
    w.set_load_model_active("b", "bad", False)
    w.step(0.1)
    w2 = make_world()
    w2.add_load_function("b", "nan", lambda *args: ((math.nan, 0.0, 0.0), (0.0, 0.0, 0.0)))
    with pytest.raises(dynbody.NonFiniteError):
        w2.step(0.1)
