"""The polygon contract (issue 15) on both pad settings, at near ties and next to missing pixels.

Every closed ring of :func:`marching_squares.marching_squares` and
:func:`marching_squares.bands` has at least three distinct vertices, no
vertex equal to the next (its first not repeated at the end) and a non-zero
area, measured here exactly in rational arithmetic, whose sign matches its
depth; every open chain (``pad=False``) has two distinct vertices.  And the
unpadded result is the padded one cut at the border: its edges are edges of
the padded result, and every padded edge away from the border is one of its
edges; in particular a ring that the padded result drops (a strip one pixel
wide between missing pixels has zero area) leaves no pieces.

The reference and the kernel drop zero-area rings, and the kernel cuts
only the padded rings that survive (``dropped=`` of the border cut).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from marching_squares import bands, marching_squares
from marching_squares import reference as ref
from marching_squares._kernel.border import split_at_border
from marching_squares._kernel.cleanup import centre_positions, clean_rings, collapsed_rings
from marching_squares.saddles import SADDLE_RULES

nan = np.nan
#: The reproducer of the issue: no ring with pad=True, two chains with pad=False.
TWO_STRIPS = np.array(
    [[nan, 0, nan, nan, 0, nan, nan], [nan, nan, nan, nan, 0, nan, nan]], dtype=float
)
#: One column of pixels between missing ones: a ring down and back up, zero area.
COLUMN = np.full((3, 5), nan)
COLUMN[:, 2] = 0.0

CONTRACT = settings(max_examples=150, deadline=None)


def twice_exact_area(points) -> Fraction:
    """Twice the signed area of a closed ring, in rational arithmetic."""
    exact = [(Fraction(x), Fraction(y)) for x, y in points]
    following = exact[1:] + exact[:1]
    return sum(
        (x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(exact, following, strict=True)),
        Fraction(0),
    )


def assert_contract(contours, context=""):
    """Every ring obeys the polygon contract (module docstring)."""
    depth = contours.depth if contours.closed.all() else None
    for k, (ring, closed) in enumerate(zip(contours.rings(), contours.closed, strict=True)):
        points = [tuple(point) for point in ring.tolist()]
        following = points[1:] + points[:1] if closed else points[1:]
        assert all(a != b for a, b in zip(points, following, strict=False)), (k, points, context)
        assert len(set(points)) >= (3 if closed else 2), (k, points, context)
        if closed:
            area = twice_exact_area(points)
            assert area != 0, (k, points, context)
            if depth is not None:
                assert (area > 0) == (depth[k] % 2 == 0), (k, points, context)


def directed_edges(contours) -> set:
    """Every edge of every ring as a pair of exact positions."""
    edges = set()
    for ring, closed in zip(contours.rings(), contours.closed, strict=True):
        points = [tuple(point) for point in ring.tolist()]
        edges.update(zip(points, points[1:] + points[:1] if closed else points[1:], strict=False))
    return edges


def assert_cut_at_the_border(padded, unpadded, shape, context=""):
    """The unpadded edges are padded ones, and padded edges off the border are unpadded ones."""
    height, width = shape

    def inside(point):
        return 0 < point[0] < width - 1 and 0 < point[1] < height - 1

    padded_edges, unpadded_edges = directed_edges(padded), directed_edges(unpadded)
    assert unpadded_edges <= padded_edges, (unpadded_edges - padded_edges, context)
    interior = {edge for edge in padded_edges if inside(edge[0]) and inside(edge[1])}
    assert interior <= unpadded_edges, (interior - unpadded_edges, context)


@st.composite
def near_tie_images(draw):
    """Small images of values at iso, an ulp either side, clearly off, and NaN."""
    height, width = draw(st.integers(2, 5)), draw(st.integers(2, 7))
    iso = draw(st.sampled_from([0.0, 0.3, -1.0, 2.5]))
    palette = [
        iso,
        np.nextafter(iso, np.inf),
        np.nextafter(iso, -np.inf),
        iso - 1.0,
        iso + 1.0,
        nan,
        nan,
    ]
    values = draw(st.lists(st.sampled_from(palette), min_size=height * width,
                           max_size=height * width))  # fmt: skip
    return np.array(values, dtype=float).reshape(height, width), iso


RULE = st.sampled_from(SADDLE_RULES)


# -- regressions ----------------------------------------------------------------


@pytest.mark.parametrize("pad", [True, False])
def test_a_one_pixel_column_between_missing_pixels_leaves_nothing(pad):
    assert len(marching_squares(COLUMN, -1.0, pad=pad)) == 0


@pytest.mark.parametrize("pad", [True, False])
def test_the_pieces_of_a_dropped_ring_are_dropped(pad):
    contours = marching_squares(TWO_STRIPS, -1.0, saddle="separate", interpolate=False, pad=pad)
    assert len(contours) == 0


@pytest.mark.parametrize("pad", [True, False])
def test_the_reference_drops_zero_area_rings_and_their_pieces(pad):
    for image, options in ((COLUMN, {}), (TWO_STRIPS, {"saddle": "separate"})):
        assert len(ref.marching_squares(image, -1.0, pad=pad, interpolate=False, **options)) == 0


def test_bands_drop_the_zero_area_strip():
    assert len(bands(COLUMN, -1.0, 1.0)) == 0
    assert len(bands(TWO_STRIPS, -1.0, 1.0, saddle="separate", interpolate=False)) == 0


# -- the pieces the kernel's clean-up and border cut are made of ----------------


def test_collapsed_rings_are_the_ones_the_clean_up_drops():
    # Ring 0: the column's zero-area ring; ring 1: a unit square; ring 2: two points.
    column = [[2.0, 0.0], [2.0, 1.0], [2.0, 2.0], [2.0, 1.0]]
    square = [[0.5, 0.0], [1.0, 0.5], [0.5, 1.0], [0.0, 0.5]]
    pair = [[3.0, 1.0], [4.0, 1.0], [3.0, 1.0]]
    vertices = np.array(column + square + pair)
    offsets = np.array([0, 4, 8, 11])
    candidates = np.flatnonzero(np.all(vertices == np.rint(vertices), axis=1))
    assert collapsed_rings(vertices, candidates, offsets, 5, 3).tolist() == [True, False, True]
    closed = np.ones(3, dtype=bool)
    _, kept_offsets, _ = clean_rings(vertices, candidates, offsets, closed, 5, 3)
    assert kept_offsets.tolist() == [0, 4]


def test_a_dropped_ring_leaves_no_chain():
    offsets = np.array([0, 4, 8])
    on_border = np.array([True, False, False, False, False, True, False, False])
    index, chain_offsets, closed = split_at_border(offsets, on_border, np.array([False, True]))
    assert index.tolist() == [1, 2, 3] and chain_offsets.tolist() == [0, 3]
    assert closed.tolist() == [False]
    everything = split_at_border(offsets, on_border)
    assert everything[0].tolist() == [1, 2, 3, 6, 7, 4]


# -- the contract, fuzzed -------------------------------------------------------


@CONTRACT
@given(near_tie_images(), RULE, st.booleans())
def test_the_kernel_keeps_the_contract_on_both_pad_settings(data, saddle, interpolate):
    image, iso = data
    padded = marching_squares(image, iso, saddle=saddle, interpolate=interpolate)
    unpadded = marching_squares(image, iso, saddle=saddle, interpolate=interpolate, pad=False)
    context = f"iso={iso!r}, saddle={saddle}, interpolate={interpolate}, image=\n{image!r}"
    assert_contract(padded, context)
    assert_contract(unpadded, context)
    assert_cut_at_the_border(padded, unpadded, image.shape, context)


@CONTRACT
@given(near_tie_images(), RULE, st.booleans())
def test_the_reference_keeps_the_contract_on_both_pad_settings(data, saddle, interpolate):
    image, iso = data
    padded = ref.marching_squares(image, iso, saddle=saddle, interpolate=interpolate)
    unpadded = ref.marching_squares(image, iso, saddle=saddle, interpolate=interpolate, pad=False)
    context = f"iso={iso!r}, saddle={saddle}, interpolate={interpolate}, image=\n{image!r}"
    assert_contract(padded, context)
    assert_contract(unpadded, context)
    assert_cut_at_the_border(padded, unpadded, image.shape, context)


@settings(CONTRACT, max_examples=80)
@given(near_tie_images(), RULE, st.booleans())
def test_bands_keep_the_contract(data, saddle, interpolate):
    image, iso = data
    band = bands(image, iso - 1.0, iso, saddle=saddle, interpolate=interpolate)
    assert_contract(band, f"iso={iso!r}, saddle={saddle}, image=\n{image!r}")


def test_a_band_ring_beside_a_spike_has_its_own_depth():
    # Found by test_bands_keep_the_contract (exploring): ring 0 ends in a spike
    # along column 0 next to a missing pixel, between the pixel at lo and one
    # just above hi whose vertex at hi rounds onto its centre.  The spike is
    # in the band; read as a gap, ring 2 beside it got depth 1.
    image = np.array(
        [[0.0, 0.0, nan, 0.0, 0.0], [5e-324, nan, 0.0, 5e-324, 0.0], [-1.0, 0.0, 0.0, 5e-324, 0.0]]
    )
    assert_contract(bands(image, -1.0, 0.0, saddle="separate"))


def test_the_kernel_drops_what_the_padded_clean_up_drops_before_it_cuts():
    # The rule the kernel's call applies, spelled out: the raw padded rings that
    # collapse are dropped before the cut, so no open chain of them remains.
    vertices = np.array([[4.0, 0.0], [4.0, 1.0], [4.0, 1.0], [4.0, 0.0]])
    offsets = np.array([0, 4])
    on_padding = np.array([True, False, True, False])
    candidates = centre_positions(vertices, np.ones(4, dtype=bool))
    dropped = collapsed_rings(vertices, candidates, offsets, 7, 2)
    assert dropped.tolist() == [True]
    assert split_at_border(offsets, on_padding, dropped)[0].size == 0
    assert split_at_border(offsets, on_padding)[0].size == 2
