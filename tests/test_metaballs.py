"""Tests for marching_squares.metaballs: walls, force, field, frames, validation.

The oracles here are written independently of the module: a triangle wave
for free motion between mirrors, explicit double loops for the force and the
field, finite differences of the potential energy for the force, and
conservation laws (momentum, energy).
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from marching_squares.metaballs import DEFAULT_ISO, MIN_DISTANCE, Metaballs, metaball_field

FAST = settings(max_examples=40, deadline=None)


def in_box(balls: Metaballs) -> bool:
    x, y = balls.positions.T
    return bool(np.all((x >= 0) & (x <= balls.width) & (y >= 0) & (y <= balls.height)))


def slow_acceleration(positions, strength, scale):
    """The blog force with distances in units of ``scale``, one pair at a time."""
    n = len(positions)
    result = np.zeros((n, 2))
    for i in range(n):
        for j in range(n):
            if i == j:
                continue
            ux = (positions[i][0] - positions[j][0]) / scale
            uy = (positions[i][1] - positions[j][1]) / scale
            d = math.hypot(ux, uy)
            result[i, 0] += strength * scale * (ux * d**3 - ux * d**2)
            result[i, 1] += strength * scale * (uy * d**3 - uy * d**2)
    return result


def slow_field(positions, shape, radius):
    """U[row, col] = sum radius^2 / distance^2, one pixel and particle at a time."""
    height, width = shape
    result = np.zeros(shape)
    for row in range(height):
        for col in range(width):
            total = 0.0
            for px, py in positions:
                total += radius**2 / ((col - px) ** 2 + (row - py) ** 2)
            result[row, col] = total
    return result


def triangle_wave(u, side):
    """Position of a free point bouncing between mirrors at 0 and ``side``."""
    return side / math.pi * math.acos(math.cos(math.pi * u / side))


# --------------------------------------------------------------------- creation


def test_random_shapes_dtypes_and_margin():
    balls = Metaballs.random(8, width=127.0, height=95.0, speed=3.0, seed=0)
    assert balls.n == 8
    for array in (balls.positions, balls.velocities):
        assert array.shape == (8, 2)
        assert array.dtype == np.float64
    x, y = balls.positions.T
    assert np.all((x >= 0.1 * 127) & (x <= 0.9 * 127))
    assert np.all((y >= 0.1 * 95) & (y <= 0.9 * 95))
    np.testing.assert_allclose(np.hypot(*balls.velocities.T), 3.0)
    assert balls.time == 0.0


def test_random_default_n_is_eight_and_accepts_a_generator():
    assert Metaballs.random().n == 8
    a = Metaballs.random(4, seed=np.random.default_rng(5))
    b = Metaballs.random(4, seed=5)
    np.testing.assert_array_equal(a.positions, b.positions)


def test_constructor_copies_its_inputs():
    positions = np.array([[1.0, 1.0], [2.0, 2.0]])
    velocities = np.zeros((2, 2))
    balls = Metaballs(positions, velocities, 4.0, 4.0)
    positions[0, 0] = 3.5
    assert balls.positions[0, 0] == 1.0
    assert not np.shares_memory(balls.velocities, velocities)


def test_copy_is_independent():
    original = Metaballs.random(5, seed=2)
    before = original.positions.copy()
    clone = original.copy()
    assert not np.shares_memory(clone.positions, original.positions)
    assert not np.shares_memory(clone.velocities, original.velocities)
    for _ in range(20):
        clone.step(0.1)
    np.testing.assert_array_equal(original.positions, before)
    assert original.time == 0.0
    assert clone.time == pytest.approx(2.0)
    for name in ("width", "height", "radius", "strength", "length_scale", "max_speed"):
        assert getattr(clone, name) == getattr(original, name)


# ------------------------------------------------------------------------ walls


@pytest.mark.parametrize("dt", [0.01, 0.05, 0.7, 5.0, 123.0])
@pytest.mark.parametrize("speed_factor", [0.2, 10.0, 1000.0])
def test_walls_keep_every_particle_in_the_box(dt, speed_factor):
    balls = Metaballs.random(
        8, width=40.0, height=25.0, speed=speed_factor * 25.0, seed=11, max_speed=1e6
    )
    for _ in range(300):
        balls.step(dt)
        assert in_box(balls)
        assert np.all(np.isfinite(balls.velocities))


@given(
    seed=st.integers(0, 2**32 - 1),
    dt=st.floats(1e-3, 50.0),
    width=st.floats(0.5, 500.0),
    height=st.floats(0.5, 500.0),
)
@FAST
def test_walls_hold_for_random_systems(seed, dt, width, height):
    balls = Metaballs.random(6, width=width, height=height, speed=40 * width, seed=seed)
    for _ in range(30):
        balls.step(dt)
        assert in_box(balls)


@given(
    x0=st.floats(0.0, 1.0),
    y0=st.floats(0.0, 1.0),
    vx=st.floats(-50.0, 50.0),
    vy=st.floats(-50.0, 50.0),
    dt=st.floats(0.01, 3.0),
    steps=st.integers(1, 20),
)
@FAST
def test_free_particle_bounces_like_a_triangle_wave(x0, y0, vx, vy, dt, steps):
    width, height = 7.0, 3.0
    ball = Metaballs(
        [[x0 * width, y0 * height]], [[vx, vy]], width, height, max_speed=1e3
    )  # a single particle feels no force
    for _ in range(steps):
        ball.step(dt)
    t = steps * dt
    expected = [
        triangle_wave(x0 * width + vx * t, width),
        triangle_wave(y0 * height + vy * t, height),
    ]
    np.testing.assert_allclose(ball.positions[0], expected, atol=1e-6)
    # The speed is never changed by bounces, only the signs of its components.
    np.testing.assert_allclose(np.abs(ball.velocities[0]), [abs(vx), abs(vy)])


@pytest.mark.parametrize(
    ("start", "velocity", "end", "bounced"),
    [
        ([1.0, 5.0], [-4.0, 0.0], [1.0, 5.0], [4.0, 0.0]),  # left wall
        ([9.0, 5.0], [4.0, 0.0], [9.0, 5.0], [-4.0, 0.0]),  # right wall
        ([5.0, 1.0], [0.0, -4.0], [5.0, 1.0], [0.0, 4.0]),  # y = 0 (top row)
        ([5.0, 5.5], [1.0, 4.0], [5.5, 4.5], [1.0, -4.0]),  # y = height
        ([9.5, 0.5], [2.0, -2.0], [9.5, 0.5], [-2.0, 2.0]),  # corner
        ([1.0, 5.0], [-44.0, 0.0], [1.0, 5.0], [44.0, 0.0]),  # two widths, odd bounces
        ([1.0, 5.0], [-24.0, 0.0], [9.0, 5.0], [-24.0, 0.0]),  # two bounces
    ],
)
def test_single_bounces(start, velocity, end, bounced):
    ball = Metaballs([start], [velocity], width=10.0, height=6.0, max_speed=100.0)
    ball.step(0.5)
    np.testing.assert_allclose(ball.positions[0], end, atol=1e-12)
    np.testing.assert_array_equal(ball.velocities[0], bounced)


def test_particle_on_the_wall_stays_in_the_box():
    ball = Metaballs([[0.0, 6.0]], [[-1e-300, 1.0]], width=10.0, height=6.0)
    ball.step(1e-3)
    assert in_box(ball)


def test_speed_cap():
    balls = Metaballs.random(8, width=30.0, height=30.0, speed=500.0, seed=4, max_speed=20.0)
    balls.step(1.0)
    assert np.all(np.hypot(*balls.velocities.T) <= 20.0 * (1 + 1e-12))


# ------------------------------------------------------------------------ force


@given(
    positions=st.lists(
        st.tuples(st.floats(0.0, 50.0), st.floats(0.0, 30.0)), min_size=1, max_size=7
    ),
    strength=st.floats(0.01, 10.0),
    scale=st.floats(1.0, 100.0),
)
@FAST
def test_accelerations_match_the_pairwise_formula(positions, strength, scale):
    balls = Metaballs(
        positions,
        np.zeros((len(positions), 2)),
        50.0,
        30.0,
        strength=strength,
        length_scale=scale,
    )
    expected = slow_acceleration(positions, strength, scale)
    got = balls.accelerations()
    assert got.shape == (len(positions), 2)
    assert got.dtype == np.float64
    d_max = math.hypot(50.0, 30.0) / scale
    bound = strength * scale * (d_max**4 + d_max**3) * len(positions)
    np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-12 * bound)


@given(seed=st.integers(0, 10_000), n=st.integers(2, 12))
@FAST
def test_force_is_antisymmetric(seed, n):
    balls = Metaballs.random(n, seed=seed)
    acc = balls.accelerations()
    scale = np.abs(acc).sum() + 1.0
    np.testing.assert_allclose(acc.sum(axis=0), 0.0, atol=1e-12 * scale)


@pytest.mark.parametrize("distance", [0.3, 0.9, 1.1, 1.9])
def test_two_particles_attract_when_close_and_repel_when_far(distance):
    scale = 10.0
    balls = Metaballs(
        [[5.0, 20.0], [5.0 + 0.6 * distance * scale, 20.0 + 0.8 * distance * scale]],
        [[0.0, 0.0], [0.0, 0.0]],
        width=40.0,
        height=40.0,
        strength=2.0,
        length_scale=scale,
    )
    a0, a1 = balls.accelerations()
    np.testing.assert_allclose(a0, -a1)
    separation = balls.positions[1] - balls.positions[0]
    # Parallel to the line joining them ...
    assert abs(a0[0] * separation[1] - a0[1] * separation[0]) < 1e-12 * np.abs(a0).sum()
    # ... pointing at the other particle when close, away when far.
    toward = float(a0 @ separation)
    assert toward > 0 if distance < 1 else toward < 0
    # Magnitude s L d^3 |d - 1|.
    np.testing.assert_allclose(np.hypot(*a0), 2.0 * scale * distance**3 * abs(distance - 1))


def test_force_is_minus_the_gradient_of_the_potential():
    balls = Metaballs.random(5, seed=8)
    balls.velocities[:] = 0.0
    h = 1e-5
    gradient = np.zeros_like(balls.positions)
    for i in range(balls.n):
        for k in range(2):
            plus, minus = balls.copy(), balls.copy()
            plus.positions[i, k] += h
            minus.positions[i, k] -= h
            gradient[i, k] = (plus.energy() - minus.energy()) / (2 * h)
    np.testing.assert_allclose(balls.accelerations(), -gradient, rtol=1e-6, atol=1e-6)


def test_momentum_is_conserved_away_from_the_walls():
    rng = np.random.default_rng(3)
    positions = rng.uniform([450, 450], [550, 550], size=(6, 2))
    velocities = rng.normal(0.0, 2.0, size=(6, 2))
    balls = Metaballs(positions, velocities, 1000.0, 1000.0, strength=0.05, length_scale=200.0)
    momentum = balls.velocities.sum(axis=0)
    moved = False
    for _ in range(200):
        balls.step(0.05)
        # no wall was hit
        assert np.all((balls.positions > 100) & (balls.positions < 900))
        moved |= not np.allclose(balls.velocities, velocities)
    assert moved, "the forces should have changed the velocities"
    np.testing.assert_allclose(balls.velocities.sum(axis=0), momentum, atol=1e-9)


def test_energy_stays_nearly_constant_with_the_defaults():
    balls = Metaballs.random(8, seed=0)
    start = balls.energy()
    for _ in range(1000):
        balls.step(0.01)
    assert balls.energy() == pytest.approx(start, rel=0.02)


def test_zero_strength_means_straight_lines():
    balls = Metaballs.random(4, seed=1, strength=0.0, speed=0.1)
    expected = balls.positions + 0.5 * balls.velocities
    for _ in range(5):
        balls.step(0.1)
    np.testing.assert_allclose(balls.positions, expected)


# ------------------------------------------------------------------ determinism


def test_same_seed_same_trajectory_and_different_seeds_differ():
    a, b, c = (Metaballs.random(8, seed=s) for s in (42, 42, 43))
    assert not np.array_equal(a.positions, c.positions)
    for _ in range(100):
        for balls in (a, b, c):
            balls.step(0.05)
        np.testing.assert_array_equal(a.positions, b.positions)
        np.testing.assert_array_equal(a.velocities, b.velocities)
    assert not np.allclose(a.positions, c.positions)


def test_frames_are_deterministic_and_leave_the_system_alone():
    balls = Metaballs.random(5, width=31.0, height=23.0, seed=9)
    before = balls.positions.copy()
    first = list(balls.frames(6, dt=0.1))
    second = list(balls.frames(6, dt=0.1))
    np.testing.assert_array_equal(balls.positions, before)
    assert balls.time == 0.0
    assert len(first) == 6
    manual = balls.copy()
    for k, ((p1, f1), (p2, f2)) in enumerate(zip(first, second, strict=True)):
        np.testing.assert_array_equal(p1, p2)
        np.testing.assert_array_equal(f1, f2)
        if k:
            manual.step(0.1)
        np.testing.assert_array_equal(p1, manual.positions)
        np.testing.assert_array_equal(f1, manual.field())
        assert f1.shape == (24, 32)
    np.testing.assert_array_equal(first[0][0], before)
    # Yielded arrays are fresh copies, so keeping them around is safe.
    assert not np.shares_memory(first[0][0], first[1][0])


def test_frames_with_an_explicit_shape_and_zero_frames():
    balls = Metaballs.random(3, seed=1)
    assert list(balls.frames(0)) == []
    shapes = {f.shape for _, f in balls.frames(3, 0.05, (10, 12))}
    assert shapes == {(10, 12)}


# ------------------------------------------------------------------------ field


@given(
    positions=st.lists(
        st.tuples(st.floats(-3.0, 9.0), st.floats(-3.0, 7.0)), min_size=0, max_size=5
    ),
    radius=st.floats(0.1, 5.0),
)
@FAST
def test_field_matches_a_direct_sum(positions, radius):
    shape = (5, 7)
    height, width = shape
    # Keep particles off the pixel centres, where the clamp takes over.
    for px, py in positions:
        assume(math.hypot(px - round(px), py - round(py)) > 1e-5)
    got = metaball_field(np.array(positions, dtype=float).reshape(-1, 2), shape, radius=radius)
    assert got.shape == shape
    assert got.dtype == np.float64
    np.testing.assert_allclose(got, slow_field(positions, shape, radius), rtol=1e-12)


def test_field_is_positive_finite_and_peaks_near_particles():
    positions = np.array([[10.3, 7.8], [40.6, 30.2], [55.1, 5.4]])
    field = metaball_field(positions, (40, 64), radius=3.0)
    assert field.shape == (40, 64)
    assert field.dtype == np.float64
    assert np.all(np.isfinite(field)) and np.all(field > 0)
    for x, y in positions:
        row, col = round(y), round(x)
        window = field[row - 5 : row + 6, col - 5 : col + 6]
        assert window.max() == field[row, col]  # local maximum at the nearest pixel
        assert field[row, col] > DEFAULT_ISO
    assert field.max() == max(field[round(y), round(x)] for x, y in positions)
    # far from all particles the field is below the iso value
    assert field[39, 0] < DEFAULT_ISO


def test_lone_particle_crosses_iso_at_the_radius():
    field = metaball_field([[8.0, 6.0]], (13, 17), radius=4.0)
    for row, col in [(6, 12), (6, 4), (2, 8), (10, 8)]:
        assert field[row, col] == pytest.approx(DEFAULT_ISO, rel=1e-15)
    assert field[6, 11] > DEFAULT_ISO > field[6, 13]


def test_particle_on_a_pixel_centre_gives_a_large_finite_value():
    field = metaball_field([[3.0, 2.0], [0.5, 0.5]], (5, 6), radius=2.0)
    assert np.all(np.isfinite(field))
    expected = 4.0 / MIN_DISTANCE**2 + 4.0 / (2.5**2 + 1.5**2)
    assert field[2, 3] == pytest.approx(expected)
    small = metaball_field([[3.0, 2.0]], (5, 6), radius=2.0, min_distance=0.5)
    assert small[2, 3] == pytest.approx(16.0)
    assert small[2, 4] == pytest.approx(4.0)


def test_field_of_no_particles_is_zero():
    field = metaball_field(np.empty((0, 2)), (3, 4))
    np.testing.assert_array_equal(field, np.zeros((3, 4)))


def test_field_with_many_chunks_equals_per_particle_sum():
    rng = np.random.default_rng(0)
    shape = (700, 900)  # forces several chunks of particles
    positions = rng.uniform([0, 0], [900, 700], size=(13, 2))
    ys, xs = np.mgrid[0 : shape[0], 0 : shape[1]].astype(float)
    expected = np.zeros(shape)
    for px, py in positions:
        expected += 2.5**2 / ((xs - px) ** 2 + (ys - py) ** 2)
    np.testing.assert_allclose(metaball_field(positions, shape, 2.5), expected, rtol=1e-12)


def test_method_field_uses_radius_and_default_shape():
    balls = Metaballs.random(4, width=20.5, height=10.0, seed=3, radius=2.0)
    field = balls.field()
    assert field.shape == (11, 21)
    np.testing.assert_array_equal(field, metaball_field(balls.positions, (11, 21), 2.0))
    assert balls.field((4, 5)).shape == (4, 5)


def test_default_radius_scales_with_the_box():
    small = Metaballs.random(2, width=50.0, height=20.0)
    large = Metaballs.random(2, width=500.0, height=200.0)
    assert large.radius == pytest.approx(10 * small.radius)
    assert large.length_scale == pytest.approx(10 * small.length_scale)


# ------------------------------------------------------------------- validation


def message(value) -> str:
    return re.escape(repr(value))


@pytest.mark.parametrize("n", [0, -3])
def test_random_rejects_too_few_particles(n):
    with pytest.raises(ValueError, match=f"n must be at least 1, got {n}"):
        Metaballs.random(n)


@pytest.mark.parametrize("n", [2.5, "8", True, None])
def test_random_rejects_non_integer_n(n):
    with pytest.raises(TypeError, match="n must be an integer"):
        Metaballs.random(n)


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
@pytest.mark.parametrize("name", ["width", "height"])
def test_random_rejects_bad_box_sizes(name, bad):
    with pytest.raises(ValueError, match=f"{name} must be finite and positive, got {message(bad)}"):
        Metaballs.random(3, **{name: bad})


def test_random_rejects_bad_speed_and_options():
    with pytest.raises(ValueError, match="speed must be finite and non-negative, got -1.0"):
        Metaballs.random(3, speed=-1.0)
    with pytest.raises(TypeError, match="width must be a real number"):
        Metaballs.random(3, width="wide")
    with pytest.raises(ValueError, match="radius must be finite and positive, got 0"):
        Metaballs.random(3, radius=0)
    with pytest.raises(ValueError, match="strength must be finite and non-negative"):
        Metaballs.random(3, strength=-0.5)
    with pytest.raises(ValueError, match="max_speed must be finite and positive"):
        Metaballs.random(3, max_speed=float("inf"))


@pytest.mark.parametrize("dt", [float("nan"), float("inf"), -float("inf"), -0.1])
def test_step_rejects_bad_dt(dt):
    balls = Metaballs.random(3)
    before = balls.positions.copy()
    with pytest.raises(ValueError, match=f"dt must be finite and non-negative, got {message(dt)}"):
        balls.step(dt)
    np.testing.assert_array_equal(balls.positions, before)
    with pytest.raises(ValueError, match="dt must be finite"):
        balls.frames(3, dt=dt)


def test_step_rejects_non_numeric_dt():
    with pytest.raises(TypeError, match="dt must be a real number, got 'x'"):
        Metaballs.random(3).step("x")


def test_step_with_an_overflowing_dt_raises_and_keeps_the_state():
    balls = Metaballs.random(3, seed=1)
    before = balls.positions.copy(), balls.velocities.copy()
    with pytest.raises(ValueError, match="too large"):
        balls.step(1e308)
    np.testing.assert_array_equal(balls.positions, before[0])
    np.testing.assert_array_equal(balls.velocities, before[1])
    assert balls.time == 0.0


def test_step_zero_changes_nothing():
    balls = Metaballs.random(4, seed=6)
    before = balls.positions.copy()
    balls.step(0.0)
    np.testing.assert_array_equal(balls.positions, before)


@pytest.mark.parametrize("shape", [(0, 5), (5, 0), (-1, 3)])
def test_field_rejects_empty_shapes(shape):
    with pytest.raises(ValueError, match=f"got {re.escape(str(shape))}"):
        metaball_field([[0.0, 0.0]], shape)
    with pytest.raises(ValueError, match="shape must have H >= 1"):
        Metaballs.random(2).field(shape)


@pytest.mark.parametrize("shape", [(5,), (2, 3, 4), (2.5, 3), "ab", (True, 3), 7, None])
def test_field_rejects_malformed_shapes(shape):
    with pytest.raises(TypeError, match="shape must be a pair of integers"):
        metaball_field([[0.0, 0.0]], shape)


def test_frames_checks_its_arguments_before_the_first_frame():
    balls = Metaballs.random(2)
    with pytest.raises(ValueError, match="n_frames must be non-negative, got -1"):
        balls.frames(-1)
    with pytest.raises(TypeError, match="n_frames must be an integer, got 2.0"):
        balls.frames(2.0)
    with pytest.raises(TypeError, match="shape must be a pair of integers"):
        balls.frames(2, 0.1, (3,))


@pytest.mark.parametrize(
    ("positions", "velocities", "error", "pattern"),
    [
        (
            [1.0, 2.0],
            [0.0, 0.0],
            ValueError,
            r"positions must have shape \(N, 2\), got shape \(2,\)",
        ),
        (np.ones((2, 3)), np.zeros((2, 3)), ValueError, r"shape \(N, 2\), got shape \(2, 3\)"),
        (np.empty((0, 2)), np.empty((0, 2)), ValueError, "at least one particle"),
        ([[1.0, np.nan]], [[0.0, 0.0]], ValueError, "positions must be finite"),
        ([[1.0, 1.0]], [[np.inf, 0.0]], ValueError, "velocities must be finite"),
        ([[1.0, 1.0]], [[0.0, 0.0], [0.0, 0.0]], ValueError, r"velocities must have the shape"),
        (
            [[5.0, 1.0]],
            [[0.0, 0.0]],
            ValueError,
            r"box \[0, 4.0\] x \[0, 3.0\], got \[\[5.0, 1.0\]\]",
        ),
        ([[1.0, -0.5]], [[0.0, 0.0]], ValueError, r"got \[\[1.0, -0.5\]\]"),
        ([["a", "b"]], [[0.0, 0.0]], TypeError, "positions must be an array of numbers"),
    ],
)
def test_constructor_validation(positions, velocities, error, pattern):
    with pytest.raises(error, match=pattern):
        Metaballs(positions, velocities, 4.0, 3.0)


def test_field_rejects_bad_radius_and_positions():
    with pytest.raises(ValueError, match="radius must be finite and positive, got -2.0"):
        metaball_field([[0.0, 0.0]], (3, 3), radius=-2.0)
    with pytest.raises(ValueError, match="min_distance must be finite and positive, got 0.0"):
        metaball_field([[0.0, 0.0]], (3, 3), min_distance=0.0)
    with pytest.raises(ValueError, match=r"positions must have shape \(N, 2\)"):
        metaball_field([[0.0, 0.0, 0.0]], (3, 3))
    with pytest.raises(ValueError, match="positions must be finite"):
        metaball_field([[np.nan, 0.0]], (3, 3))
