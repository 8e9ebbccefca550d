"""Agreement with independent implementations: scikit-image, contourpy, shapely.

Data are smooth random fields (Gaussian-filtered seeded noise), on which no
pixel sits exactly at iso and no saddle is an exact tie, so the libraries'
different conventions for such ties do not matter.

What is compared, and why it is an oracle:

* scikit-image's ``find_contours`` is an independent marching squares.
  Without padding it leaves contours that reach the image border open, so
  only closed contours are compared: every ring of ours that never touches
  the image border must equal one of skimage's closed contours vertex for
  vertex, and the numbers must agree.  ``fully_connected="low"`` keeps the
  saddles' inside corners apart (our ``saddle="separate"``),
  ``fully_connected="high"`` joins them (``saddle="join"``).
  Orientation: skimage's default ``positive_orientation="low"`` makes its
  closed (row, col) contours run clockwise around high values; swapped to
  (x, y) = (col, row) that is counter-clockwise, the same direction as ours.
  The tests check this exactly (same direction, only the starting vertex
  may differ).
* contourpy's filled contours between iso and +inf cover the region where
  the field is above iso, with outer boundaries and holes, closed along the
  image border.  It resolves saddles by the mean of the four corners, our
  ``saddle="mean"``.  The total signed area and the number of boundaries
  (outer plus holes) must agree.
* shapely checks every ring as a simple polygon and measures its area and
  orientation independently.
"""

from __future__ import annotations

import numpy as np
import pytest
from geometry import make_smooth_field, same_cycle, shoelace

from marching_squares import marching_squares

skimage_measure = pytest.importorskip("skimage.measure")
contourpy = pytest.importorskip("contourpy")
shapely = pytest.importorskip("shapely")

#: (shape, seed, sigma): square and non-square, small and medium.
FIELDS = [
    ((24, 24), 0, 1.2),
    ((31, 47), 1, 1.5),
    ((60, 17), 2, 1.0),
    ((9, 80), 3, 1.3),
    ((64, 64), 4, 2.0),
    ((5, 7), 5, 0.7),
    ((40, 33), 6, 0.8),
]
#: Iso values as quantiles of the field: mostly outside, balanced, mostly inside.
QUANTILES = [0.15, 0.5, 0.85]


def field_and_iso(shape, seed, sigma, quantile):
    field = make_smooth_field(shape, seed, sigma)
    return field, float(np.quantile(field, quantile)) + 1e-7


def interior_rings(contours):
    """Our closed rings with no vertex on the image border lines."""
    height, width = contours.shape
    rings = []
    for ring, closed in zip(contours.rings(), contours.closed, strict=True):
        x, y = ring[:, 0], ring[:, 1]
        on_border = (x == 0) | (x == width - 1) | (y == 0) | (y == height - 1)
        if closed and not on_border.any():
            rings.append(ring)
    return rings


def skimage_closed_rings(image, iso, fully_connected):
    """skimage's closed contours as (x, y) rings without the repeated point."""
    rings = []
    for contour in skimage_measure.find_contours(image, iso, fully_connected=fully_connected):
        if len(contour) > 1 and np.array_equal(contour[0], contour[-1]):
            rings.append(contour[:-1, ::-1].copy())
    return rings


@pytest.mark.parametrize("quantile", QUANTILES)
@pytest.mark.parametrize(("shape", "seed", "sigma"), FIELDS)
@pytest.mark.parametrize(("fully_connected", "saddle"), [("low", "separate"), ("high", "join")])
def test_interior_rings_equal_skimage_closed_contours(
    shape, seed, sigma, quantile, fully_connected, saddle
):
    image, iso = field_and_iso(shape, seed, sigma, quantile)
    ours = interior_rings(marching_squares(image, iso, saddle=saddle))
    theirs = skimage_closed_rings(image, iso, fully_connected)
    assert len(ours) == len(theirs)
    unmatched = list(range(len(theirs)))
    for ring in ours:
        match = [k for k in unmatched if same_cycle(ring, theirs[k], atol=1e-9)]
        assert match, f"ring with {len(ring)} vertices starting at {ring[0]} not in skimage"
        unmatched.remove(match[0])
    assert unmatched == []


def test_skimage_orientation_matches_ours():
    """Documented finding: skimage's closed contours, in (x, y), are ours exactly."""
    image = np.zeros((7, 9))
    image[2:5, 2:7] = 1.0  # one blob
    image[3, 4] = 0.0  # ... with a one-pixel hole
    theirs = skimage_closed_rings(image, 0.5, "low")
    ours = marching_squares(image, 0.5, saddle="separate")
    assert len(theirs) == len(ours) == 2
    for ring in ours.rings():
        assert any(same_cycle(ring, other) for other in theirs)
    # The outer boundary is positive, the hole negative, in both.
    assert sorted(np.sign([shoelace(r) for r in theirs])) == [-1.0, 1.0]


def test_skimage_saddle_rules_differ_where_ours_do():
    """A checkerboard pair: skimage low/high and our separate/join disagree alike."""
    image = np.zeros((4, 4))
    image[1, 1] = image[2, 2] = 1.0
    for fully_connected, saddle, count in (("low", "separate", 2), ("high", "join", 1)):
        theirs = skimage_closed_rings(image, 0.5, fully_connected)
        ours = interior_rings(marching_squares(image, 0.5, saddle=saddle))
        assert len(theirs) == len(ours) == count


# ----------------------------------------------------------------------------
# contourpy
# ----------------------------------------------------------------------------


def contourpy_filled(image, iso):
    """Total signed area and boundary count of contourpy's filled(iso, inf)."""
    generator = contourpy.contour_generator(z=image, name="serial", fill_type="OuterOffset")
    points, offsets = generator.filled(iso, np.inf)
    area, count = 0.0, 0
    for pts, offs in zip(points, offsets, strict=True):
        for start, stop in zip(offs[:-1], offs[1:], strict=True):
            area += shoelace(pts[start:stop])  # a repeated closing point adds 0
            count += 1
    return area, count


def border_heavy_field(shape, seed):
    """A smooth field with large blobs crossing every side and corner of the image."""
    rows, cols = np.mgrid[: shape[0], : shape[1]]
    field = make_smooth_field(shape, seed, 1.3)
    field += 2.0 * np.cos(2 * np.pi * cols / shape[1]) * np.cos(2 * np.pi * rows / shape[0])
    return field


CONTOURPY_FIELDS = [make_smooth_field(shape, seed, sigma) for shape, seed, sigma in FIELDS] + [
    border_heavy_field((30, 41), 10),
    border_heavy_field((53, 20), 11),
    border_heavy_field((12, 12), 12),
]


@pytest.mark.parametrize("quantile", [0.03, *QUANTILES, 0.97])
@pytest.mark.parametrize("index", range(len(CONTOURPY_FIELDS)))
def test_area_and_ring_count_equal_contourpy(index, quantile):
    image = CONTOURPY_FIELDS[index]
    iso = float(np.quantile(image, quantile)) + 1e-7
    contours = marching_squares(image, iso, saddle="mean")
    area, count = contourpy_filled(image, iso)
    assert len(contours) == count
    assert contours.signed_areas().sum() == pytest.approx(area, rel=1e-9, abs=1e-12)
    # The same area from the library's own vertices, measured by the test.
    assert sum(shoelace(r) for r in contours.rings()) == pytest.approx(area, rel=1e-9)


def test_quantized_field_with_unattained_iso_equals_contourpy():
    """Integer levels and a half-integer iso: no value is at iso, saddles are frequent."""
    image = np.round(make_smooth_field((40, 50), 7, 1.0) * 2).astype(np.int64)
    for iso in (-1.5, -0.5, 0.5, 1.5):
        contours = marching_squares(image, iso, saddle="mean")
        area, count = contourpy_filled(image.astype(np.float64), iso)
        assert len(contours) == count
        assert contours.signed_areas().sum() == pytest.approx(area, rel=1e-9)


# ----------------------------------------------------------------------------
# shapely
# ----------------------------------------------------------------------------


@pytest.mark.parametrize("saddle", ["separate", "join", "mean", "asymptotic"])
@pytest.mark.parametrize("index", [0, 1, 3, 6, 7, 8])
def test_every_ring_is_a_valid_shapely_polygon(index, saddle):
    image = CONTOURPY_FIELDS[index]
    for quantile in QUANTILES:
        iso = float(np.quantile(image, quantile)) + 1e-7
        contours = marching_squares(image, iso, saddle=saddle)
        assert len(contours) > 0
        for ring, area in zip(contours.rings(), contours.signed_areas(), strict=True):
            polygon = shapely.Polygon(ring)
            assert polygon.is_valid, shapely.is_valid_reason(polygon)
            assert polygon.area == pytest.approx(abs(area), rel=1e-9)
            assert shapely.LinearRing(ring).is_ccw == (area > 0)


def test_shapely_nesting_matches_signs():
    """Holes (negative rings) lie inside an outer (positive) ring, per shapely."""
    image = border_heavy_field((30, 41), 10)
    contours = marching_squares(image, float(np.quantile(image, 0.4)) + 1e-7)
    polygons = [shapely.Polygon(r) for r in contours.rings()]
    areas = contours.signed_areas()
    assert (areas < 0).any() and (areas > 0).any()
    for k in np.flatnonzero(areas < 0):
        point = polygons[k].representative_point()  # inside the hole
        assert any(polygons[j].contains(point) for j in np.flatnonzero(areas > 0))
