"""Property tests: the polygon contract on small random images.

Images are tiny (up to 7x7) and drawn from several families so that the
awkward cases come up often: small integers with iso on a value (vertices on
pixel centres, touching rings), floats, NaN sprinkled in, infinities, bool
and uint8 near its limits.  Every saddle rule, ``pad`` and ``interpolate``
are drawn too.

Each property is checked against geometry computed in the test
(``tests/geometry.py``): winding numbers, segment crossings, the area of the
inside region cell by cell, the documented crossing positions.

Touching is allowed, crossing is not: when pixels are exactly at iso, two
rings (or two parts of one ring) may share a vertex on that pixel's centre,
or run along the same grid edge; only a transversal crossing of two edge
interiors is an error.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from geometry import (
    crossing_fraction,
    distance_to_segments,
    inside_area,
    is_inside,
    proper_crossings,
    ring_segments,
    slow_cases,
    winding_numbers,
)
from hypothesis import given, settings
from hypothesis import strategies as st

from marching_squares import marching_squares

PROPERTY = settings(max_examples=200, deadline=None)
RULES = st.sampled_from(["separate", "join", "mean", "asymptotic"])

SMALL_INT_ISOS = [-1, 0, 0.5, 1, 1.5, 2, 2.5, 3, 4]
SPECIAL_VALUES = [-math.inf, math.inf, math.nan, -1.0, 0.0, 0.5, 1.0, 2.0]


@st.composite
def images(draw, max_side=7):
    """(image, iso) from one of several families of small images."""
    height = draw(st.integers(1, max_side))
    width = draw(st.integers(1, max_side))
    size = height * width
    kind = draw(st.sampled_from(["int", "float", "nan", "inf", "bool", "uint8", "int-dtype"]))
    if kind == "int":
        values = draw(st.lists(st.integers(0, 3), min_size=size, max_size=size))
        image = np.array(values, dtype=np.int64)
        iso = draw(st.sampled_from(SMALL_INT_ISOS))
    elif kind == "int-dtype":
        dtype = draw(st.sampled_from(["int8", "int16", "int32", "uint16", "uint32", "uint64"]))
        values = draw(st.lists(st.integers(0, 3), min_size=size, max_size=size))
        image = np.array(values, dtype=dtype)
        iso = draw(st.sampled_from(SMALL_INT_ISOS))
    elif kind == "float":
        values = draw(st.lists(st.floats(-10, 10, allow_nan=False), min_size=size, max_size=size))
        image = np.array(values, dtype=np.float64)
        iso = draw(st.one_of(st.floats(-10, 10), st.sampled_from(values)))
    elif kind == "nan":
        element = st.one_of(st.floats(-3, 3, allow_nan=False), st.just(math.nan))
        image = np.array(draw(st.lists(element, min_size=size, max_size=size)), dtype=float)
        iso = draw(st.sampled_from([-1.0, 0.0, 0.5, 1.0]))
    elif kind == "inf":
        values = draw(st.lists(st.sampled_from(SPECIAL_VALUES), min_size=size, max_size=size))
        image = np.array(values, dtype=np.float64)
        iso = draw(st.sampled_from([-1.0, 0.0, 0.5, 1.0, 2.0]))
    elif kind == "bool":
        values = draw(st.lists(st.booleans(), min_size=size, max_size=size))
        image = np.array(values, dtype=bool)
        iso = draw(st.sampled_from([0, 0.5, -0.5, 0.999, 1]))
    else:  # uint8 near both ends
        element = st.one_of(st.integers(0, 3), st.integers(252, 255))
        image = np.array(draw(st.lists(element, min_size=size, max_size=size)), dtype=np.uint8)
        iso = draw(st.sampled_from([0, 0.5, 2, 127.5, 253, 254.5, 255]))
    return image.reshape(height, width), iso


def run(image, iso, saddle, pad, interpolate):
    return marching_squares(image, iso, saddle=saddle, pad=pad, interpolate=interpolate)


# ----------------------------------------------------------------------------
# structure of the rings
# ----------------------------------------------------------------------------


@PROPERTY
@given(images(), RULES, st.booleans(), st.booleans())
def test_ring_structure(data, saddle, pad, interpolate):
    image, iso = data
    before = image.copy()
    contours = run(image, iso, saddle, pad, interpolate)
    np.testing.assert_array_equal(image, before)  # never modified

    height, width = image.shape
    n = len(contours.vertices)
    assert contours.vertices.dtype == np.float64 and contours.vertices.shape == (n, 2)
    assert contours.offsets.dtype == np.int64 and contours.offsets[0] == 0
    assert contours.offsets[-1] == n and np.all(np.diff(contours.offsets) >= 1)
    assert contours.closed.dtype == bool and contours.closed.shape == (len(contours),)
    assert contours.vertex_pixels.dtype == np.int64 and contours.vertex_pixels.shape == (n, 2)
    assert contours.cases.dtype == np.uint8
    np.testing.assert_array_equal(contours.cases, slow_cases(image, iso))
    if pad:
        assert contours.closed.all()

    for k, ring in enumerate(contours.rings()):
        closed = bool(contours.closed[k])
        np.testing.assert_array_equal(ring, contours.vertices[contours.polygons[k]])
        steps = np.diff(np.vstack([ring, ring[:1]]) if closed else ring, axis=0)
        assert np.all(np.any(steps != 0, axis=1)), f"zero-length edge in ring {k}"
        distinct = len(np.unique(ring, axis=0))
        if closed:
            assert distinct >= 3, f"closed ring {k} with {distinct} distinct vertices"
        else:
            assert distinct >= 2, f"open chain {k} with {distinct} distinct vertices"
        # The first vertex is not repeated at the end.
        assert len(ring) < 2 or not np.array_equal(ring[0], ring[-1])


@PROPERTY
@given(images(), RULES, st.booleans(), st.booleans())
def test_every_vertex_lies_on_its_grid_edge(data, saddle, pad, interpolate):
    image, iso = data
    contours = run(image, iso, saddle, pad, interpolate)
    height, width = image.shape
    values = image.astype(np.float64).reshape(-1)
    vertices = contours.vertices
    assert np.all(np.isfinite(vertices))
    assert np.all((vertices[:, 0] >= 0) & (vertices[:, 0] <= width - 1))
    assert np.all((vertices[:, 1] >= 0) & (vertices[:, 1] <= height - 1))
    for (x, y), (p, q) in zip(vertices, contours.vertex_pixels, strict=True):
        assert 0 <= p <= q < height * width
        (r0, c0), (r1, c1) = divmod(int(p), width), divmod(int(q), width)
        if p == q:  # a border closure: on the centre of an inside border pixel
            assert (x, y) == (c0, r0)
            assert is_inside(values[p], iso)
            assert r0 in (0, height - 1) or c0 in (0, width - 1)
            continue
        assert (r1 - r0, c1 - c0) in ((0, 1), (1, 0)), "pixels are not 4-neighbours"
        inside_p, inside_q = is_inside(values[p], iso), is_inside(values[q], iso)
        assert inside_p != inside_q, "a vertex between two pixels on the same side"
        # On the segment between the two pixel centres ...
        assert min(c0, c1) <= x <= max(c0, c1) and min(r0, r1) <= y <= max(r0, r1)
        assert (x == c0) if c0 == c1 else (y == r0)
        # ... at the documented position, measured from the outside end.
        (ro, co), (ri, ci), vo, vi = (
            ((r1, c1), (r0, c0), values[q], values[p])
            if inside_p
            else ((r0, c0), (r1, c1), values[p], values[q])
        )
        t = crossing_fraction(vo, vi, iso, interpolate)
        assert x == pytest.approx(co + t * (ci - co), abs=1e-12)
        assert y == pytest.approx(ro + t * (ri - ro), abs=1e-12)


@PROPERTY
@given(images(), RULES, st.booleans(), st.booleans())
def test_no_two_edges_cross(data, saddle, pad, interpolate):
    image, iso = data
    contours = run(image, iso, saddle, pad, interpolate)
    segments = ring_segments(contours.rings(), contours.closed)
    assert proper_crossings(segments) == []


# ----------------------------------------------------------------------------
# orientation and area
# ----------------------------------------------------------------------------


def checkable_pixels(image, iso, interpolate):
    """Pixel centres that no ring can pass through.

    A vertex lands on a pixel centre when the crossing fraction on one of
    its grid edges is 0 or 1: the pixel is at iso, on the border (padding),
    next to NaN or an infinity, or the interpolated position rounds to the
    centre (a tiny value next to a large one).  All of those are left out,
    the last one by computing every incident crossing as documented.
    """
    values = image.astype(np.float64)
    height, width = values.shape
    rows, cols = [], []
    for r in range(1, height - 1):
        for c in range(1, width - 1):
            value = values[r, c]
            if not np.isfinite(value) or value == iso:
                continue
            neighbours = [(r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)]
            if not all(np.isfinite(values[n]) for n in neighbours):
                continue
            on_centre = False
            for n in neighbours:
                if is_inside(values[n], iso) == is_inside(value, iso):
                    continue
                (ro, co), (ri, ci) = (n, (r, c)) if is_inside(value, iso) else ((r, c), n)
                t = crossing_fraction(values[ro, co], values[ri, ci], iso, interpolate)
                point = (co + t * (ci - co), ro + t * (ri - ro))
                on_centre |= point == (c, r)
            if not on_centre:
                rows.append(r)
                cols.append(c)
    return np.array(rows, dtype=int), np.array(cols, dtype=int)


@PROPERTY
@given(images(), RULES, st.booleans())
def test_winding_number_is_one_inside_and_zero_outside(data, saddle, interpolate):
    image, iso = data
    contours = run(image, iso, saddle, True, interpolate)
    rows, cols = checkable_pixels(image, iso, interpolate)
    points = np.column_stack([cols, rows]).astype(np.float64)
    segments = ring_segments(contours.rings())
    assert np.all(distance_to_segments(points, segments) > 0)
    winding = winding_numbers(contours.rings(), points)
    expected = (image.astype(np.float64)[rows, cols] > iso).astype(int)
    np.testing.assert_array_equal(winding, expected)


@PROPERTY
@given(images(), RULES, st.booleans())
def test_total_signed_area_equals_cell_by_cell_area(data, saddle, interpolate):
    image, iso = data
    contours = run(image, iso, saddle, True, interpolate)
    expected = inside_area(image.astype(np.float64), iso, saddle, interpolate)
    if expected is None:  # a saddle decided by infinities or a rounding tie
        return
    scale = max(1.0, image.size)
    assert contours.signed_areas().sum() == pytest.approx(expected, abs=1e-9 * scale)


# ----------------------------------------------------------------------------
# pad=False against pad=True
# ----------------------------------------------------------------------------


@PROPERTY
@given(images(), RULES, st.booleans())
def test_unpadded_result_is_the_padded_one_cut_at_the_border(data, saddle, interpolate):
    image, iso = data
    padded = run(image, iso, saddle, True, interpolate)
    unpadded = run(image, iso, saddle, False, interpolate)
    height, width = image.shape

    def directed_edges(contours):
        edges = []
        for ring, closed in zip(contours.rings(), contours.closed, strict=True):
            points = [tuple(p) for p in np.round(ring, 12).tolist()]
            pairs = zip(points, points[1:] + points[:1] if closed else points[1:], strict=False)
            edges.extend(pairs)
        return edges

    # Cutting at the border keeps edges, never makes new ones; a ring the
    # padded result drops (zero area, fewer than three vertices) leaves no
    # pieces.  (Where a value at iso pinches a ring, the pieces may be
    # closed differently.)
    padded_edges = set(directed_edges(padded))
    for a, b in directed_edges(unpadded):
        assert (a, b) in padded_edges, (a, b)
    for ring, closed in zip(unpadded.rings(), unpadded.closed, strict=True):
        if not closed:
            # Open chains start and end on the image border.
            for x, y in (ring[0], ring[-1]):
                assert x in (0, width - 1) or y in (0, height - 1)
    # Without padding no vertex closes a ring through a pixel centre, except
    # next to a missing pixel (NaN).
    if not np.isnan(image.astype(np.float64)).any():
        pixels = unpadded.vertex_pixels
        assert np.all(pixels[:, 0] != pixels[:, 1])


# ----------------------------------------------------------------------------
# regressions: minimal examples found by the properties above
# ----------------------------------------------------------------------------


def assert_contract(contours):
    for ring, closed in zip(contours.rings(), contours.closed, strict=True):
        steps = np.diff(np.vstack([ring, ring[:1]]) if closed else ring, axis=0)
        assert np.all(np.any(steps != 0, axis=1)), ring.tolist()
        assert len(np.unique(ring, axis=0)) >= (3 if closed else 2), ring.tolist()


def test_regression_every_ring_collapses():
    """All rings collapse to segments next to NaN: an empty result, not a crash."""
    contours = marching_squares(np.array([[1.0, 1.0], [np.nan, np.nan]]), 0.0)
    assert len(contours) == 0 and contours.polygons == []


def test_regression_chain_out_and_back_between_missing_pixels():
    """A chain that ends where it started is a (collapsed) ring, not a spike."""
    image = np.array([[np.nan, 1.0, np.nan], [0.0, 0.0, 0.0]])
    for interpolate in (True, False):
        assert_contract(marching_squares(image, 0.5, pad=False, interpolate=interpolate))


def test_regression_closed_chain_does_not_repeat_its_first_vertex():
    """pad=False: a chain through an at-iso border pixel, closed, kept its end vertex."""
    image = np.array([[0.0, 0.0, -1.0, 0.0, 0.0], [0.0, -2.0, 0.0, 0.0, 0.0], [0.0] * 5])
    contours = marching_squares(image, -1.0, pad=False, saddle="separate")
    assert_contract(contours)
    # The ring round the -2 pixel, through the centre of the at-iso pixel (2, 0).
    assert len(contours) == 1 and contours.closed.tolist() == [True]
    assert len(contours[0]) == 5
