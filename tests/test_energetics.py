"""Behaviour of the Bhargava 2004 energetics, checked against hand-computed values."""

import math

import numpy as np
import pytest

from reflexctl.energetics import (
    EnergeticsParams,
    length_factor,
    metabolic_power,
    muscle_mass,
    muscle_power,
    muscle_power_terms,
)


def _params(**kw):
    defaults = dict(mass=np.array([2.0]), body_mass=100.0, slow_twitch=np.array([0.5]))
    defaults.update(kw)
    return EnergeticsParams(**defaults)


def _state(n=1, m=1, u=0.5, a=0.5, l=1.0, v=0.0, f=0.0, fa=0.0):
    full = lambda x: np.full((n, m), float(x))  # noqa: E731
    return full(u), full(a), full(l), full(v), full(f), full(fa)


def test_isometric_constant_activation_hand_computed():
    terms = muscle_power_terms(_params(), *_state(u=0.5, a=0.5, l=1.0, v=0.0, f=800.0, fa=700.0))
    m, r, s = 2.0, 0.5, math.pi * 0.5 / 2
    a_heat = m * (40 * r * math.sin(s) + 133 * (1 - r) * (1 - math.cos(s)))
    g = 1.0  # l = 1 -> 3 - 2 l = 1
    m_heat = m * g * (74 * r * math.sin(s) + 111 * (1 - r) * (1 - math.cos(s)))
    assert terms.activation.shape == (1, 1)
    assert terms.activation[0, 0] == pytest.approx(a_heat)
    assert terms.maintenance[0, 0] == pytest.approx(m_heat)
    assert terms.shortening[0, 0] == 0.0
    assert terms.work[0, 0] == 0.0
    assert muscle_power(_params(), *_state(f=800.0, fa=700.0))[0, 0] == pytest.approx(
        a_heat + m_heat
    )


def test_maintenance_source_activation_vs_excitation():
    state = _state(u=1.0, a=0.0, l=0.75)
    scone = muscle_power_terms(_params(), *state)
    opensim = muscle_power_terms(_params(maintenance_from="excitation"), *state)
    assert scone.maintenance[0, 0] == 0.0  # a = 0
    # u = 1: sin = 1, 1 - cos = 1; g(0.75) = 0.75
    assert opensim.maintenance[0, 0] == pytest.approx(2.0 * 0.75 * (74 * 0.5 + 111 * 0.5))


def test_shortening_heat_and_work():
    terms = muscle_power_terms(_params(), *_state(v=-0.2, f=1000.0, fa=600.0))
    assert terms.shortening[0, 0] == pytest.approx(0.25 * 1000.0 * 0.2)
    assert terms.work[0, 0] == pytest.approx(600.0 * 0.2)
    # MuJoCo-style negative (pulling) forces give the same magnitudes
    neg = muscle_power_terms(_params(), *_state(v=-0.2, f=-1000.0, fa=-600.0))
    np.testing.assert_allclose(neg.shortening, terms.shortening)
    np.testing.assert_allclose(neg.work, terms.work)


def test_lengthening_gives_no_shortening_heat_or_work():
    terms = muscle_power_terms(_params(), *_state(v=0.3, f=1000.0, fa=600.0))
    assert terms.shortening[0, 0] == 0.0
    assert terms.work[0, 0] == 0.0


def test_length_factor_breakpoints():
    l = np.array([0.0, 0.49, 0.5, 0.75, 0.999, 1.0, 1.25, 1.49, 1.5, 2.0])
    expected = [0.5, 0.5, 0.5, 0.75, 0.999, 1.0, 0.5, 0.02, 0.0, 0.0]
    np.testing.assert_allclose(length_factor(l), expected, atol=1e-12)


def test_muscle_mass_round_trip():
    mass, l0 = np.array([1.5, 4.0]), np.array([0.1, 0.25])
    sigma, rho = 0.3e6, 1060.0
    f0 = mass * sigma / (rho * l0)
    np.testing.assert_allclose(muscle_mass(f0, l0), mass)
    params = EnergeticsParams.from_muscles(f0, l0, body_mass=500.0)
    np.testing.assert_allclose(params.mass, mass)
    np.testing.assert_allclose(params.slow_twitch, [0.5, 0.5])


def test_basal_only_when_all_zero():
    params = _params(mass=np.array([2.0, 3.0]), slow_twitch=None)
    p = metabolic_power(params, *_state(n=4, m=2, u=0, a=0, l=1.0, v=0, f=0, fa=0))
    assert p.shape == (4,)
    np.testing.assert_allclose(p, 1.51 * 100.0)


def test_floor_applied_per_muscle():
    params = _params(
        mass=np.array([2.0, 3.0]), slow_twitch=None, min_muscle_rate=1.0, basal_rate=1.2
    )
    state = list(_state(n=1, m=2, u=0, a=0, v=0, f=0, fa=0))
    state[0] = np.array([[0.0, 1.0]])  # second muscle excited: above its 3 W floor
    state[1] = np.array([[0.0, 1.0]])
    per = muscle_power(params, *state)
    above = muscle_power_terms(params, *state).total()[0, 1]
    assert above > 3.0
    np.testing.assert_allclose(per, [[2.0, above]])
    assert metabolic_power(params, *state)[0] == pytest.approx(120.0 + 2.0 + above)


def test_inputs_clipped_and_vectorised_over_n():
    params = _params(mass=np.array([2.0, 3.0]), slow_twitch=np.array([0.2, 0.8]))
    u = np.array([[1.5, -0.2], [1.0, 0.0]])
    z = np.zeros((2, 2))
    p = muscle_power(params, u, u, np.ones((2, 2)), z, z, z)
    np.testing.assert_allclose(p[0], p[1])


def test_bad_inputs_raise():
    with pytest.raises(ValueError, match="slow_twitch"):
        EnergeticsParams(mass=np.ones(3), body_mass=1.0, slow_twitch=np.ones(2))
    with pytest.raises(ValueError, match="slow_twitch"):
        EnergeticsParams(mass=np.ones(2), body_mass=1.0, slow_twitch=[0.5, 1.2])
    with pytest.raises(ValueError, match="mass"):
        EnergeticsParams(mass=np.ones((2, 2)), body_mass=1.0)
    with pytest.raises(ValueError, match="mass"):
        EnergeticsParams(mass=[1.0, -1.0], body_mass=1.0)
    with pytest.raises(ValueError, match="body_mass"):
        EnergeticsParams(mass=np.ones(2), body_mass=0.0)
    with pytest.raises(ValueError, match="maintenance_from"):
        EnergeticsParams(mass=np.ones(2), body_mass=1.0, maintenance_from="heat")
    with pytest.raises(ValueError, match="min_muscle_rate"):
        EnergeticsParams(mass=np.ones(2), body_mass=1.0, min_muscle_rate=-1.0)
    with pytest.raises(ValueError, match="f0"):
        muscle_mass(np.ones(2), np.ones(3))
    params = _params(mass=np.ones(2), slow_twitch=None)
    good = np.zeros((3, 2))
    with pytest.raises(ValueError, match="activation"):
        muscle_power(params, good, np.zeros((3, 5)), good, good, good, good)


def test_params_are_frozen():
    params = _params()
    with pytest.raises(AttributeError):
        params.body_mass = 1.0
    with pytest.raises(ValueError):
        params.mass[0] = 5.0  # read-only array


def test_batch_hot_loop_form_matches_reference():
    from reflexctl.energetics import BatchMetabolicPower

    rng = np.random.default_rng(3)
    n, m = 7, 5
    for source in ("activation", "excitation"):
        p = EnergeticsParams(mass=rng.uniform(0.5, 9, m), body_mass=545.0, slow_twitch=rng.uniform(0, 1, m),
                             maintenance_from=source, min_muscle_rate=0.5)
        args = (rng.uniform(-0.2, 1.2, (n, m)), rng.uniform(0, 1, (n, m)), rng.uniform(0.3, 1.7, (n, m)),
                rng.normal(0, 0.5, (n, m)), -rng.uniform(0, 5000, (n, m)), rng.uniform(0, 4000, (n, m)))
        np.testing.assert_allclose(BatchMetabolicPower(p)(*args), metabolic_power(p, *args), rtol=1e-12)
