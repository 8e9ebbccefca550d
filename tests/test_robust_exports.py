"""Exports never fail: to_shapely, to_geojson and to_svg on near-tie images.

Values a few ulps either side of iso, values exactly at iso and NaN or
masked pixels make rings that touch at pixel centres, strips of zero width
and crossings that round onto a pixel centre.  For every such result of
:func:`marching_squares` and :func:`bands`, under every saddle rule, the
exports succeed, the shapely geometry is valid with no empty member, and its
area is ``signed_areas().sum()``.  The reproducers of the issue come first,
then a seeded hypothesis fuzzer (set ``HYPOTHESIS_PROFILE`` as the other
fuzzers do to explore more).
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from marching_squares import bands, marching_squares
from marching_squares.reference.interpolation import edge_fraction
from marching_squares.saddles import SADDLE_RULES

shapely = pytest.importorskip("shapely")


def assert_exports_are_sound(result):
    """The three exports succeed, and agree with the rings' signed areas."""
    geometry = result.to_shapely()
    context = f"rings={[r.tolist() for r in result.rings()]}"
    assert shapely.is_valid(geometry), shapely.is_valid_reason(geometry) + context
    parts = shapely.get_parts(geometry)
    assert not shapely.is_empty(parts).any(), context
    assert (shapely.get_type_id(parts) == shapely.GeometryType.POLYGON).all(), context
    expected = float(result.signed_areas().sum())
    assert geometry.area == pytest.approx(expected, rel=1e-9, abs=1e-9), context
    collection = result.to_geojson()
    json.dumps(collection)
    for polygon in collection["coordinates"]:
        assert polygon, context
        for ring in polygon:
            assert len(ring) >= 4 and ring[0] == ring[-1], context
    from_geojson = shapely.geometry.shape(collection)
    assert from_geojson.area == pytest.approx(expected, rel=1e-9, abs=1e-9), context
    assert result.to_svg().startswith("<svg")


# -- the reproducers of the issue ------------------------------------------------


def test_rings_touching_at_a_centre_with_edges_1e17_apart():
    image = np.array([[2.0, 0.7 - 0.4], [0.3, 2.0]])
    result = marching_squares(image, 0.3, saddle="separate")
    assert len(result) == 2
    assert_exports_are_sound(result)
    assert result.to_shapely().area == pytest.approx(1.0)


def test_band_slivers_between_levels_1e9_apart():
    result = bands(np.array([[2.0, -1e6, 2.0], [2.0, 2.0, 1.0]]), 1.0, 1.0 + 1e-9)
    assert_exports_are_sound(result)


def test_a_zero_area_shape_next_to_missing_pixels_is_left_out():
    image = np.array([[np.nan] * 3, [0.0, 2.0, 0.0]])
    result = marching_squares(image, 1.0)
    # A strip along the NaN row, of zero area: the clean-up drops it (the polygon
    # contract), and the exports would leave it out anyway.
    assert len(result) == 0
    assert_exports_are_sound(result)
    assert result.to_geojson() == {"type": "MultiPolygon", "coordinates": []}
    assert result.to_shapely().is_empty


def test_a_zero_area_shape_next_to_masked_pixels_is_left_out():
    image = np.ma.masked_array(np.array([[5.0] * 3, [0.0, 2.0, 0.0]]), [[True] * 3, [False] * 3])
    assert_exports_are_sound(marching_squares(image, 1.0))


# -- the fuzzer ----------------------------------------------------------------


def near_tie_palette(iso):
    """iso, a few ulps either side, round values, NaN: the values that make ties."""
    up, down = np.nextafter(iso, np.inf), np.nextafter(iso, -np.inf)
    return [
        iso, iso, up, down, np.nextafter(up, np.inf), np.nextafter(down, -np.inf),
        iso + 1e-9, iso - 1e-9, iso + 1.0, iso - 1.0, iso + 2.0, -1e6, 1e6, np.nan,
    ]  # fmt: skip


@st.composite
def near_tie_images(draw, max_side=6):
    """A small float64 image of near-tie values, maybe masked, and its iso."""
    height, width = draw(st.integers(2, max_side)), draw(st.integers(2, max_side))
    iso = draw(st.sampled_from([0.0, 0.3, 1.0, -2.5, 1e-300, 7.0e15]))
    palette = near_tie_palette(iso)
    values = draw(st.lists(st.sampled_from(palette), min_size=height * width,
                           max_size=height * width))  # fmt: skip
    image = np.array(values, dtype=np.float64).reshape(height, width)
    if draw(st.booleans()):
        mask = draw(st.lists(st.booleans(), min_size=image.size, max_size=image.size))
        if any(mask) and draw(st.booleans()):
            image = np.ma.masked_array(image, np.reshape(mask, image.shape))
    return image, iso


@settings(max_examples=250, deadline=None, derandomize=True)
@given(near_tie_images(), st.sampled_from(SADDLE_RULES), st.booleans())
def test_fuzz_marching_squares_exports(image_and_iso, saddle, interpolate):
    image, iso = image_and_iso
    assert_exports_are_sound(marching_squares(image, iso, saddle=saddle, interpolate=interpolate))


@settings(max_examples=200, deadline=None, derandomize=True)
@given(
    near_tie_images(),
    st.sampled_from(SADDLE_RULES),
    st.booleans(),
    st.sampled_from([1, 2, 1e-9, 1.0, 3.0]),
)
def test_fuzz_band_exports(image_and_iso, saddle, interpolate, gap):
    image, lo = image_and_iso
    hi = lo + gap
    if isinstance(gap, int) or hi == lo:  # levels a few ulps apart
        hi = lo
        for _ in range(int(max(gap, 1))):
            hi = float(np.nextafter(hi, np.inf))
    assert_exports_are_sound(bands(image, lo, hi, saddle=saddle, interpolate=interpolate))


def test_a_band_whose_levels_cross_at_the_same_rounded_points_is_alike_on_row_0():
    # Both levels (0 and the next float) cross the grid edges next to the
    # -1e-9 pixels at the same rounded points, between no pixel centres, so
    # the region above hi shares edges with the band's outer boundary.  On
    # row 0 the level at 5e-324 also crosses the edge below the pixel at 0
    # at y = 5e-324: that fraction is subnormal and is taken as 0, as any
    # other row's sum rounds it, so the band is the same one ring on every
    # row (it was an outer ring and a hole 5e-324 from it on row 0 only).
    image = np.zeros((6, 6))
    image[1, 0], image[1, 1], image[1, 2], image[2, 1] = -1e-9, 1.0, 5e-324, -1e-9
    band = bands(image, 0.0, 5e-324, saddle="separate")
    lower = bands(np.roll(image, 1, axis=0), 0.0, 5e-324, saddle="separate")
    assert band.depth.tolist() == lower.depth.tolist() == [0]
    assert [(ring + [0.0, 1.0]).tolist() for ring in band.rings()] == [
        ring.tolist() for ring in lower.rings()
    ]
    assert_exports_are_sound(band)


def test_a_subnormal_crossing_fraction_puts_the_vertex_on_the_pixel():
    # The issue-15 fuzz (bands at both levels): a vertex at (2, 5e-324)
    # made a notch whose orientation underflows, and GEOS called the
    # polygon self-intersecting.  The fraction 5e-324 is now 0, as the sum
    # with any coordinate but 0 makes it; the reference agrees.
    image = np.array([[0.0, 5e-324, -5e-324, 1.0], [0.0, 0.0, 1.0, 0.0]])
    band = bands(image, 0.0, 1.0)
    assert [2.0, 5e-324] not in band.vertices.tolist()
    assert band.to_shapely().is_valid
    assert_exports_are_sound(band)
    assert edge_fraction([0.0], [1.0], 5e-324).tolist() == [0.0]
    assert edge_fraction([0.0], [1.0], 2.3e-308).tolist() == [2.3e-308]


def test_a_band_of_levels_one_ulp_apart_round_a_saddle_of_ties():
    image = np.full((6, 3), 0.3)
    image[2, 1], image[3, 2] = 0.30000000000000004, 0.30000000000000004
    image[3, 0], image[3, 1], image[4, 1] = 2.3, 0.29999999899999996, 1.3
    assert_exports_are_sound(bands(image, 0.3, float(np.nextafter(0.3, 1.0)), saddle="join"))


def test_two_edges_whose_slopes_round_alike_are_ordered_by_their_exact_slopes():
    # At (1, 0) the band's two rings leave downwards with slopes -1 and
    # -1 + 5e-315, equal in float64: the hierarchy compares them exactly.
    image = np.zeros((6, 3))
    image[0, 0], image[1, 0], image[1, 1] = 1.0, -5e-324, 1e-9
    band = bands(image, 0.0, 1e-9, saddle="separate")
    assert band.depth.tolist() == [0, 0]
    assert_exports_are_sound(band)
