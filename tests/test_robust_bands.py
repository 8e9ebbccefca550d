"""Filled bands keep the polygon contract of marching squares, also at near-ties.

Every ring of :func:`bands` has at least three distinct vertices, no
consecutive duplicates, its first vertex not repeated at its end, a non-zero
area, and that area's sign matches its depth's parity (outer boundaries
positive at even depth, holes negative at odd depth).  The band's area is
the area above lo minus the area above hi.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_robust_exports import near_tie_images

from marching_squares import bands, marching_squares
from marching_squares.saddles import SADDLE_RULES


def assert_polygon_contract(result):
    """The contract, ring by ring, and the hierarchy's parity."""
    areas = result.signed_areas()
    for k, ring in enumerate(result.rings()):
        context = f"ring {k} = {ring.tolist()}"
        points = [tuple(p) for p in ring.tolist()]
        assert len(set(points)) >= 3, context
        following = points[1:] + points[:1]
        assert all(a != b for a, b in zip(points, following, strict=True)), context
        assert areas[k] != 0, context
    assert ((areas > 0) == (result.depth % 2 == 0)).all(), (areas, result.depth)


def test_the_reproducer_band_has_no_two_vertex_ring():
    image = np.array([[1.0, 2.0, 1.0, 2.0], [2.0, 1.0, 2.0, 1.0]])
    for saddle in SADDLE_RULES:
        band = bands(image, 0.0, 1.0, saddle=saddle)
        assert_polygon_contract(band)
        # Every pixel is at or above 1 and the region above 1 covers the
        # image for every rule (its rings run through the centres at 1):
        # the band has no area, so no ring.
        above = marching_squares(image, 1.0, saddle=saddle).signed_areas().sum()
        assert above == pytest.approx(3.0)
        assert len(band) == 0


def test_a_dithered_image_keeps_the_contract():
    rng = np.random.default_rng(5)
    image = (rng.random((40, 50)) < np.linspace(0, 1, 50)).astype(float) + rng.integers(
        0, 2, (40, 50)
    )
    for saddle in SADDLE_RULES:
        for lo, hi in [(0.0, 1.0), (1.0, 2.0), (0.5, 1.0)]:
            band = bands(image, lo, hi, saddle=saddle)
            assert_polygon_contract(band)
            low = marching_squares(image, lo, saddle=saddle).signed_areas().sum()
            high = marching_squares(image, hi, saddle=saddle).signed_areas().sum()
            assert band.signed_areas().sum() == pytest.approx(low - high, abs=1e-9)


@settings(max_examples=250, deadline=None, derandomize=True)
@given(near_tie_images(), st.sampled_from(SADDLE_RULES), st.booleans(), st.integers(0, 3))
def test_fuzz_band_contract(image_and_iso, saddle, interpolate, ulps):
    image, lo = image_and_iso
    hi = lo + 1.0
    if ulps:
        hi = lo
        for _ in range(ulps):
            hi = float(np.nextafter(hi, np.inf))
    band = bands(image, lo, hi, saddle=saddle, interpolate=interpolate)
    assert_polygon_contract(band)
    options = {"saddle": saddle, "interpolate": interpolate}
    low = marching_squares(image, lo, **options).signed_areas().sum()
    high = marching_squares(image, hi, **options).signed_areas().sum()
    assert band.signed_areas().sum() == pytest.approx(low - high, rel=1e-9, abs=1e-9)


def test_a_tiny_outer_ring_is_an_outer_ring_whatever_its_rounded_area():
    # The reproducer: the diamond round the pixel at 0.1 * 3 (just
    # above 0.3) has an area that rounds to almost nothing.
    image = np.zeros((3, 4))
    image[1, 1] = 0.1 * 3
    image[1, 3] = 1.0
    result = marching_squares(image, 0.3)
    assert result.depth.tolist() == [0, 0]
    assert result.parents.tolist() == [-1, -1]
    assert (result.signed_areas() > 0).all()
    assert len(result.shapes()) == 2


@st.composite
def ties_at_both_levels(draw):
    """Small images of values at lo and hi, an ulp either side, far off, and NaN."""
    height, width = draw(st.integers(2, 6)), draw(st.integers(2, 7))
    lo = draw(st.sampled_from([0.0, -1.0, 0.3, -5e-324]))
    next_up = float(np.nextafter(lo, np.inf))
    hi = draw(st.sampled_from([lo + 1.0, next_up, float(np.nextafter(next_up, np.inf))]))
    palette = [np.nextafter(level, side) for level in (lo, hi) for side in (-np.inf, np.inf)]
    palette += [lo, hi, lo - 1.0, hi + 1.0, 0.5 * (lo + hi), -1e308, 1e308, np.nan]
    values = draw(st.lists(st.sampled_from(palette), min_size=height * width,
                           max_size=height * width))  # fmt: skip
    return np.array(values, dtype=float).reshape(height, width), lo, hi


@settings(max_examples=200, deadline=None)
@given(ties_at_both_levels(), st.sampled_from(SADDLE_RULES), st.booleans())
def test_fuzz_bands_at_both_levels_and_the_extremes(data, saddle, interpolate):
    # Vertices of both levels round onto pixel centres and onto each other
    # here; the re-linking must still pair every edge and keep the contract.
    # (Ring counts are not compared under flips: a sliver of the band
    # thinner than the float spacing at its coordinates survives near 0 and
    # collapses near W - 1.)
    image, lo, hi = data
    band = bands(image, lo, hi, saddle=saddle, interpolate=interpolate)
    assert_polygon_contract(band)
    assert band.to_shapely().is_valid
    flipped = bands(image[::-1, ::-1], lo, hi, saddle=saddle, interpolate=interpolate)
    assert flipped.signed_areas().sum() == pytest.approx(band.signed_areas().sum(), abs=1e-12)


def test_a_band_pinched_at_a_pixel_above_hi_is_two_rings_in_every_orientation():
    # Found by fuzzing: the pixel at 1 + 2**-52 on the top row is above hi;
    # the band passes it on both sides.  Mirrored, both vertices at hi round
    # onto its centre, where the band's two parts then touch: the passes
    # there used to stay linked as they were, one ring through it twice.
    image = np.array([[0.0, 1.0000000000000002, -1.0, 0.0], [0.0, 0.0, 2.0, 0.0]])
    for view in (image, image[::-1], image[:, ::-1], image.T):
        band = bands(view, 0.0, 1.0, saddle="join")
        assert_polygon_contract(band)
        assert sorted(band.signed_areas().tolist()) == pytest.approx([0.5, 0.75])


def test_a_spike_inside_the_band_at_a_crowded_point_is_relinked():
    # Found by fuzzing: at (3, 2) every crossing of both levels rounds onto
    # the centre (1e308 beside -1), and the level at lo runs a spike up to
    # the pixel at 5e-324 there.  Its two edges' tie said "a strip in the
    # band", but it lies inside a wedge of the band: two edges in chose the
    # same edge out ("ambiguous re-linking").
    image = np.array(
        [[0.0] * 6, [0.0, 0.0, 0.0, 5e-324, 0.0, 0.0], [0.0, 0.0, 1e308, -1.0, 1e308, 0.0]]
    )
    for view in (image, image[::-1], image[:, ::-1], image.T):
        band = bands(view, 0.0, 1.0, saddle="mean")
        assert_polygon_contract(band)
        # The diamond round the pixel at 5e-324, whose corners are the
        # pixels at 0 and -1; the slivers at the pixels at 1e308 are ~1e-308 wide.
        assert band.signed_areas().sum() == pytest.approx(2.0, abs=1e-300)


#: A column of two pixels at 1 + 2**-52 between missing pixels: a strip of
#: zero width both above lo = 0 and above hi = 1 (also used by
#: tests/test_dask_input.py).
STRIP_ABOVE_HI = np.array(
    [
        [0.0] * 5,
        [0.0] * 5,
        [0.0, np.nan, 1.0000000000000002, np.nan, 0.0],
        [0.0, np.nan, 1.0000000000000002, np.nan, 0.0],
        [0.0, 0.0, 5e-324, 0.0, 5e-324],
    ]
)


def test_a_strip_above_hi_between_missing_pixels_is_cut_out_of_the_band():
    # Found by fuzzing.  The level at hi dropped the strip as a ring of zero
    # area, so nothing cut the same strip of the level at lo out of the
    # band: the band's ring kept it as an antenna, and the hierarchy put the
    # ring beside it inside.
    image = STRIP_ABOVE_HI
    band = bands(image, 0.0, 1.0, interpolate=False)
    assert_polygon_contract(band)
    assert band.depth.tolist() == [0, 0]
    strip = {(2.0, 1.5), (2.0, 2.0)}  # the antenna's points, above hi
    assert not strip & {tuple(point) for point in band.vertices.tolist()}
    low = marching_squares(image, 0.0, interpolate=False).signed_areas().sum()
    high = marching_squares(image, 1.0, interpolate=False).signed_areas().sum()
    assert band.signed_areas().sum() == pytest.approx(low - high)


def test_a_band_level_keeps_its_rings_of_zero_area():
    # What the band above needs: the kernel's clean-up drops a strip of zero
    # width unless asked to keep it.
    from marching_squares import SaddleRule
    from marching_squares._kernel import contour_levels

    image = np.array([[0.0, 0.0, 0.0], [np.nan, 2.0, np.nan], [np.nan, 2.0, np.nan], [0.0] * 3])
    dropped, kept = (
        next(contour_levels(image, np.isnan(image), [1.0], SaddleRule.MEAN, True, True, keep_flat))
        for keep_flat in (False, True)
    )
    assert len(dropped) == 0
    assert len(kept) == 1 and kept.signed_areas().tolist() == [0.0]
