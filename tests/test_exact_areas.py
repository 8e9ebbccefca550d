"""Signed ring areas have the exact sign, also for slivers lost in rounding.

The shoelace sum is filtered by its rounding-error bound; a ring within it
is measured again in rational arithmetic.  The oracle here is the shoelace
in :class:`fractions.Fraction`.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from marching_squares import _rings as ring_helpers
from marching_squares._rings import lattice_keys, signed_areas, zero_area_rings


def rational_area(ring):
    points = [(Fraction(x), Fraction(y)) for x, y in ring]
    following = points[1:] + points[:1]
    return sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(points, following, strict=True)) / 2


def sign(value):
    return int(value > 0) - int(value < 0)


coordinates = st.floats(0.0, 4096.0, allow_nan=False)


@settings(max_examples=400, deadline=None, derandomize=True)
@given(coordinates, coordinates, coordinates, coordinates, st.floats(0, 1), st.integers(-3, 3))
def test_fuzz_the_sign_of_a_sliver_is_exact(x0, y0, x1, y1, where, ulps):
    # A third vertex on the segment, rounded, then moved a few ulps off it.
    x2 = x0 + where * (x1 - x0)
    y2 = y0 + where * (y1 - y0)
    for _ in range(abs(ulps)):
        y2 = float(np.nextafter(y2, np.inf if ulps > 0 else -np.inf))
    ring = [(x0, y0), (x1, y1), (x2, y2)]
    area = signed_areas(np.array(ring), [0, 3])[0]
    exact = rational_area(ring)
    # The sign of the exact area, rounded (an area below 2**-1075 rounds to 0).
    assert sign(area) == sign(float(exact))
    assert abs(area - float(exact)) <= 1e-12 * 4096.0**2


def test_a_sliver_far_from_the_origin_keeps_its_sign():
    base = 2.0**40
    ring = np.array([[base, base], [base + 3.0, base + 3.0], [base + 1.0, base + 1.0 + 2.0**-12]])
    assert signed_areas(ring, [0, 3])[0] == float(rational_area(ring.tolist())) > 0


def test_rings_on_the_half_integer_lattice_need_no_rational_arithmetic():
    strip = np.array([[0.5, 1.0], [1.0, 1.0], [1.5, 1.0], [1.0, 1.0]])  # zero width
    square = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])
    areas = signed_areas(np.concatenate([strip, square]), [0, 4, 8])
    assert areas.tolist() == [0.0, 4.0]


# zero_area_rings: the cheap test for zero area that bands use on every ring.


def zero_by_oracle(rings):
    return [float(rational_area(ring)) == 0.0 for ring in rings]


def flat(rings):
    vertices = np.array([point for ring in rings for point in ring], dtype=np.float64)
    offsets = np.cumsum([0] + [len(ring) for ring in rings])
    return vertices.reshape(-1, 2), offsets


@st.composite
def near_degenerate_rings(draw):
    """A ring with every vertex on one segment (zero area: strips, spikes with
    interpolated tips), then perhaps one vertex moved a few ulps off it."""
    x0, y0, x1, y1 = (draw(coordinates) for _ in range(4))
    fractions = draw(st.lists(st.floats(0, 1), min_size=2, max_size=6))
    ring = [(x0, y0), (x1, y1)]
    ring += [(x0 + t * (x1 - x0), y0 + t * (y1 - y0)) for t in fractions]
    ring = [ring[i] for i in draw(st.permutations(range(len(ring))))]
    moved, ulps = draw(st.integers(0, len(ring) - 1)), draw(st.integers(-2, 2))
    x, y = ring[moved]
    for _ in range(abs(ulps)):
        y = float(np.nextafter(y, np.inf if ulps > 0 else -np.inf))
    ring[moved] = (x, y)
    return ring


@settings(max_examples=100, deadline=None, derandomize=True)
@given(st.lists(near_degenerate_rings(), min_size=1, max_size=3))
def test_fuzz_zero_area_rings_agrees_with_rational_arithmetic(rings):
    vertices, offsets = flat(rings)
    assert zero_area_rings(vertices, offsets).tolist() == zero_by_oracle(rings)
    # The same as signed_areas says, the definition the exporters use.
    assert (
        zero_area_rings(vertices, offsets).tolist()
        == (signed_areas(vertices, offsets) == 0).tolist()
    )


def test_zero_area_rings_finds_spikes_with_interpolated_tips():
    spike = [(1.75, 2.0), (2.0, 2.0), (2.25, 2.0), (2.0, 2.0)]  # no vertex off the lattice test
    strip = [(0.5, 1.0), (1.0, 1.0), (1.5, 1.0), (1.0, 1.0)]
    sliver = [(0.0, 0.0), (3.0, 3.0), (1.0, 1.0 + 2.0**-40)]
    vertices, offsets = flat([spike, strip, sliver])
    assert zero_area_rings(vertices, offsets).tolist() == [True, True, False]


def test_zero_area_rings_of_empty_rings_and_tiny_rings():
    tiny = 2.0**-530  # products underflow to subnormals; the area is 2**-1061
    ring = [(0.0, 0.0), (tiny, 0.0), (0.0, tiny)]
    vertices, offsets = flat([ring])
    offsets = np.concatenate([[0], offsets])  # an empty ring first
    assert zero_area_rings(vertices, offsets).tolist() == [True, False]


@settings(max_examples=200, deadline=None, derandomize=True)
@given(
    st.lists(st.tuples(st.integers(-3, 3), st.integers(-3, 3)), min_size=3, max_size=8),
    st.integers(520, 540),
)
def test_fuzz_signed_areas_of_rings_whose_products_underflow(steps, exponent):
    # A ring so small that its products underflow (subnormal or zero), and
    # the sign must still be the exact one.
    unit = 2.0**-exponent
    ring = [(dx * unit, dy * unit) for dx, dy in steps]
    vertices, offsets = flat([ring])
    exact = float(rational_area(ring))
    assert sign(signed_areas(vertices, offsets)[0]) == sign(exact)
    assert zero_area_rings(vertices, offsets).tolist() == [exact == 0.0]


@settings(max_examples=100, deadline=None, derandomize=True)
@given(
    st.lists(
        st.one_of(
            near_degenerate_rings(),
            st.lists(
                st.tuples(st.integers(0, 6), st.integers(0, 6)).map(lambda p: (p[0] / 2, p[1] / 2)),
                min_size=1,
                max_size=6,
            ),
        ),
        min_size=1,
        max_size=5,
    ),
    st.sampled_from([1, 2, 3, 1 << 15]),
)
def test_fuzz_zero_areas_and_lattice_keys_in_one_pass(rings, block):
    # The same answers as the two separate functions, across block borders.
    vertices, offsets = flat(rings)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(ring_helpers, "_BLOCK", block)
        zero, indices, keys = ring_helpers.zero_areas_and_lattice_keys(vertices, offsets, 8193)
    assert zero.tolist() == zero_area_rings(vertices, offsets).tolist() == zero_by_oracle(rings)
    want_indices, want_keys = lattice_keys(vertices, 8193)
    assert indices.tolist() == want_indices.tolist()
    assert keys.tolist() == want_keys.tolist()
