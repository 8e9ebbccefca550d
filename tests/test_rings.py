"""The ring helpers of marching_squares._rings, against plain-loop oracles.

Each helper is compared, on random ring layouts drawn by hypothesis, with a
per-ring Python loop written here or with the shoelace formula of
``tests/geometry.py``; none of the oracles uses the library.
"""

from __future__ import annotations

import numpy as np
import pytest
from geometry import shoelace
from hypothesis import given
from hypothesis import strategies as st

from marching_squares._rings import (
    at_inside_pixel,
    lattice_keys,
    ranges,
    require_closed,
    reversed_order,
    ring_of_vertex,
    rings_kept,
    signed_areas,
    successors,
)

ring_lengths = st.lists(st.integers(min_value=1, max_value=7), min_size=0, max_size=8)


def offsets_of(lengths):
    return np.concatenate([[0], np.cumsum(lengths, dtype=np.int64)]).astype(np.int64)


def ring_ranges(lengths):
    """(start, stop) of every ring, by a running sum."""
    start = 0
    for length in lengths:
        yield start, start + length
        start += length


@given(ring_lengths)
def test_successors_wrap_within_each_ring(lengths):
    expected = []
    for start, stop in ring_ranges(lengths):
        expected += [*range(start + 1, stop), start]
    assert successors(offsets_of(lengths)).tolist() == expected


@given(ring_lengths)
def test_ring_of_vertex_names_the_ring(lengths):
    expected = [
        k for k, (start, stop) in enumerate(ring_ranges(lengths)) for _ in range(start, stop)
    ]
    assert ring_of_vertex(offsets_of(lengths)).tolist() == expected


@given(st.lists(st.integers(min_value=0, max_value=7), min_size=0, max_size=8), st.data())
def test_rings_kept_marks_the_vertices_and_offsets_of_kept_rings(lengths, data):
    """Empty rings included: their mark must not leak onto the next ring."""
    marks = data.draw(st.lists(st.booleans(), min_size=len(lengths), max_size=len(lengths)))
    expected = [mark for length, mark in zip(lengths, marks, strict=True) for _ in range(length)]
    kept_lengths = [length for length, mark in zip(lengths, marks, strict=True) if mark]
    on_kept, kept_offsets = rings_kept(offsets_of(lengths), np.array(marks, dtype=bool))
    assert on_kept.dtype == bool
    assert on_kept.tolist() == expected
    assert kept_offsets.dtype == np.int64
    assert kept_offsets.tolist() == offsets_of(kept_lengths).tolist()


@given(ring_lengths)
def test_reversed_order_reverses_every_ring(lengths):
    expected = []
    for start, stop in ring_ranges(lengths):
        expected += list(range(stop - 1, start - 1, -1))
    assert reversed_order(offsets_of(lengths)).tolist() == expected


@given(ring_lengths, st.integers(min_value=0, max_value=2**32 - 1))
def test_signed_areas_match_the_shoelace_formula(lengths, seed):
    offsets = offsets_of(lengths)
    vertices = np.random.default_rng(seed).uniform(-5, 5, (int(offsets[-1]), 2))
    expected = [shoelace(vertices[start:stop]) for start, stop in ring_ranges(lengths)]
    np.testing.assert_allclose(signed_areas(vertices, offsets), expected, atol=1e-12)
    # Reversing every ring flips every sign.
    flipped = signed_areas(vertices[reversed_order(offsets)], offsets)
    np.testing.assert_allclose(flipped, -np.asarray(expected), atol=1e-12)


@given(
    st.integers(min_value=1, max_value=6),
    st.integers(min_value=1, max_value=6),
    st.integers(min_value=0, max_value=2**32 - 1),
)
def test_lattice_keys_are_equal_exactly_for_equal_points(height, width, seed):
    rng = np.random.default_rng(seed)
    halves = rng.integers(0, [2 * width - 1, 2 * height - 1], (20, 2)) / 2.0
    off_lattice = halves + rng.uniform(0.01, 0.49, halves.shape) * (rng.random((20, 1)) < 0.3)
    vertices = np.clip(off_lattice, 0, [width - 1, height - 1])
    indices, keys = lattice_keys(vertices, width)
    on = [i for i, (x, y) in enumerate(vertices) if (2 * x).is_integer() and (2 * y).is_integer()]
    assert indices.tolist() == on
    for a in range(len(on)):
        for b in range(len(on)):
            same_point = bool(np.all(vertices[on[a]] == vertices[on[b]]))
            assert (keys[a] == keys[b]) == same_point


def test_at_inside_pixel_only_at_centres():
    inside = np.array([[True, False, True], [False, True, False]])
    x = np.array([0.0, 1.0, 2.0, 1.0, 0.5, 1.0])
    y = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.5])
    assert at_inside_pixel(x, y, inside).tolist() == [True, False, True, True, False, False]


def test_require_closed_names_the_caller_and_the_count():
    require_closed(np.ones(3, bool), "to_svg")
    require_closed(np.zeros(0, bool), "to_svg")
    with pytest.raises(ValueError, match=r"to_svg needs closed rings, but 2 of the 3 .*pad=True"):
        require_closed([True, False, False], "to_svg")


@given(st.lists(st.tuples(st.integers(0, 50), st.integers(0, 6)), max_size=8))
def test_ranges_list_every_range_in_turn(spans):
    starts, lengths = [s for s, _ in spans], [n for _, n in spans]
    expected = [k for start, n in spans for k in range(start, start + n)]
    assert ranges(starts, lengths).tolist() == expected
