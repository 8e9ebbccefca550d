"""Tests of marching_squares.accuracy: the sampled circle and its error measures.

The oracles are independent of the code under test: pixel values computed
one by one with :mod:`math`, regular polygons whose distances and areas are
known in closed form, shapely's polygon area, and a least-squares fit by
:func:`numpy.linalg.lstsq`.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from marching_squares import marching_squares
from marching_squares.accuracy import (
    CENTRE_OFFSET,
    ERROR_KEYS,
    RADIUS_FRACTION,
    circle_errors,
    convergence,
    convergence_order,
    sampled_circle,
)


def regular_polygon(k, centre, radius, *, phase=0.3, clockwise=False):
    """A regular k-gon with its corners on the circle, as one closed ring."""
    angles = phase + 2 * np.pi * np.arange(k) / k
    if clockwise:
        angles = angles[::-1]
    vertices = np.column_stack(
        [centre[0] + radius * np.cos(angles), centre[1] + radius * np.sin(angles)]
    )
    return SimpleNamespace(vertices=vertices, offsets=np.array([0, k]), closed=np.array([True]))


# -- sampled_circle ----------------------------------------------------------------


@pytest.mark.parametrize("n", [3, 7, 16])
def test_sampled_circle_values_pixel_by_pixel(n):
    fraction, offset = 0.3, (0.05, -0.1)
    circle = sampled_circle(n, fraction, offset)
    cx, cy = (0.5 + offset[0]) * (n - 1), (0.5 + offset[1]) * (n - 1)
    radius = fraction * (n - 1)
    assert circle.centre == pytest.approx((cx, cy))
    assert circle.radius == pytest.approx(radius)
    assert circle.iso == 0.0
    assert circle.image.shape == (n, n) and circle.image.dtype == np.float64
    for r in range(n):
        for c in range(n):  # pixel (r, c) sits at (x, y) = (c, r)
            assert circle.image[r, c] == pytest.approx(radius - math.hypot(c - cx, r - cy))


def test_quadratic_field_has_the_same_circle_and_unit_gradient_on_it():
    distance = sampled_circle(41)
    quadratic = sampled_circle(41, field="quadratic")
    assert quadratic.centre == distance.centre and quadratic.radius == distance.radius
    # Same sign everywhere: the same inside, the same level set.
    assert np.array_equal(np.sign(quadratic.image), np.sign(distance.image))
    # (r^2 - d^2) / (2r) = (r - d)(r + d) / (2r): equal to the distance to first order.
    near = np.abs(distance.image) < 0.5
    assert np.allclose(quadratic.image[near], distance.image[near], atol=0.5**2 / distance.radius)


def test_sampled_circle_default_geometry():
    circle = sampled_circle(101)
    assert circle.radius == pytest.approx(RADIUS_FRACTION * 100)
    assert circle.centre == pytest.approx(
        ((0.5 + CENTRE_OFFSET[0]) * 100, (0.5 + CENTRE_OFFSET[1]) * 100)
    )
    # The circle stays off the image border, so the contour is one closed ring.
    contours = marching_squares(circle.image, circle.iso)
    assert len(contours) == 1 and contours.closed.all()
    assert contours.vertices.min() > 0 and contours.vertices.max() < 100


@pytest.mark.parametrize(
    "args, kwargs, error, match",
    [
        ((2,), {}, ValueError, "at least 3"),
        ((7.5,), {}, ValueError, "7.5"),
        ((True,), {}, ValueError, "True"),
        ((16, 0.0), {}, ValueError, "radius_fraction must be positive, got 0.0"),
        ((16, 0.45, (0.06, 0.0)), {}, ValueError, "fit inside the image"),
        ((16, 0.2, (0.0, -0.31)), {}, ValueError, "-0.31"),
        ((16, 0.2, 0.1), {}, TypeError, "centre_offset"),
        ((16,), {"field": "gaussian"}, ValueError, "'gaussian'"),
    ],
)
def test_sampled_circle_rejects_bad_input(args, kwargs, error, match):
    with pytest.raises(error, match=match):
        sampled_circle(*args, **kwargs)


# -- circle_errors -----------------------------------------------------------------


@pytest.mark.parametrize("k", [4, 7, 40])
def test_inscribed_regular_polygon(k):
    centre, radius = (3.0, -2.0), 5.0
    errors = circle_errors(regular_polygon(k, centre, radius), centre, radius)
    sagitta = radius * (1 - math.cos(math.pi / k))  # every side's midpoint
    area = 0.5 * k * radius**2 * math.sin(2 * math.pi / k)
    assert errors.max_vertex_distance == pytest.approx(0.0, abs=1e-12)
    assert errors.mean_vertex_distance == pytest.approx(0.0, abs=1e-12)
    assert errors.max_midpoint_distance == pytest.approx(sagitta)
    assert errors.mean_midpoint_distance == pytest.approx(sagitta)
    assert errors.area == pytest.approx(area)
    assert errors.area_error == pytest.approx(area / (math.pi * radius**2) - 1)
    assert errors.n_vertices == k


def test_polygon_on_a_larger_circle_and_orientation():
    centre, radius = (0.0, 0.0), 2.0
    bigger = regular_polygon(12, centre, 2.5)
    errors = circle_errors(bigger, centre, radius)
    assert errors.max_vertex_distance == pytest.approx(0.5)
    assert errors.mean_vertex_distance == pytest.approx(0.5)
    # The midpoints of the sides are at 2.5 cos(pi / 12) from the centre.
    assert errors.max_midpoint_distance == pytest.approx(2.5 * math.cos(math.pi / 12) - 2.0)
    clockwise = circle_errors(regular_polygon(12, centre, 2.5, clockwise=True), centre, radius)
    assert clockwise.area == pytest.approx(-errors.area)


def test_several_rings_and_open_chains():
    centre, radius = (0.0, 0.0), 1.0
    outer = regular_polygon(6, centre, 1.0).vertices
    hole = regular_polygon(4, centre, 0.5, clockwise=True).vertices
    chain = np.array([[0.0, 3.0], [4.0, 3.0]])  # open: one edge, no closing edge
    contours = SimpleNamespace(
        vertices=np.vstack([outer, hole, chain]),
        offsets=np.array([0, 6, 10, 12]),
        closed=np.array([True, True, False]),
    )
    errors = circle_errors(contours, centre, radius)
    distances = np.abs(np.hypot(*contours.vertices.T) - 1.0)
    assert errors.max_vertex_distance == pytest.approx(distances.max())
    assert errors.mean_vertex_distance == pytest.approx(distances.mean())
    # Edges: 6 of the hexagon, 4 of the square, 1 of the chain (not 2).
    midpoints = np.vstack(
        [
            (outer + np.roll(outer, -1, axis=0)) / 2,
            (hole + np.roll(hole, -1, axis=0)) / 2,
            chain.mean(axis=0, keepdims=True),
        ]
    )
    midpoint_distances = np.abs(np.hypot(*midpoints.T) - 1.0)
    assert errors.max_midpoint_distance == pytest.approx(midpoint_distances.max())
    assert errors.mean_midpoint_distance == pytest.approx(midpoint_distances.mean())
    hexagon_area = 1.5 * math.sqrt(3)
    square_area = 2 * 0.5**2
    assert errors.area == pytest.approx(hexagon_area - square_area)  # the chain adds nothing


def test_library_polygon_against_shapely():
    shapely = pytest.importorskip("shapely")
    circle = sampled_circle(37, field="quadratic")
    contours = marching_squares(circle.image, circle.iso)
    errors = circle_errors(contours, circle.centre, circle.radius)
    assert errors.area == pytest.approx(shapely.Polygon(contours.vertices).area)
    exact = shapely.Point(circle.centre).buffer(circle.radius, quad_segs=256).exterior
    polygon_line = shapely.LineString(np.vstack([contours.vertices, contours.vertices[:1]]))
    # The polygon lies just inside the circle, so the Hausdorff distance is
    # the distance of its farthest point from the circle: about the middle of
    # its longest chord (up to the buffer's own discretisation).
    hausdorff = shapely.hausdorff_distance(polygon_line, exact, densify=0.05)
    assert errors.max_midpoint_distance <= hausdorff + 1e-4
    assert errors.max_midpoint_distance == pytest.approx(hausdorff, abs=1e-3)


def test_circle_errors_rejects_bad_input():
    empty = marching_squares(np.zeros((4, 4)), 0.5)
    with pytest.raises(ValueError, match="no vertices"):
        circle_errors(empty, (0.0, 0.0), 1.0)
    with pytest.raises(ValueError, match="radius must be positive, got -1.0"):
        circle_errors(regular_polygon(5, (0, 0), 1.0), (0.0, 0.0), -1.0)


# -- convergence and its order ----------------------------------------------------------


def test_convergence_matches_a_direct_measurement():
    sizes = [9, 20, 33]
    for interpolate in (True, False):
        table = convergence(sizes, interpolate=interpolate, field="quadratic")
        assert table["size"].tolist() == sizes
        for index, n in enumerate(sizes):
            circle = sampled_circle(n, field="quadratic")
            contours = marching_squares(circle.image, 0.0, interpolate=interpolate)
            errors = circle_errors(contours, circle.centre, circle.radius)
            assert table["radius"][index] == circle.radius
            for key in ERROR_KEYS:
                expected = getattr(errors, key)
                if key != "area_error":
                    expected /= circle.radius
                assert table[key][index] == pytest.approx(expected, rel=1e-12)


def test_interpolation_is_second_order_and_midpoints_first_order():
    sizes = np.array([12, 17, 24, 34, 48, 68, 96])
    interpolated = convergence(sizes, interpolate=True)
    midpoints = convergence(sizes, interpolate=False)
    for key in ("max_vertex_distance", "max_midpoint_distance", "area_error"):
        assert 1.8 < convergence_order(sizes, interpolated[key]).order < 2.2, key
    assert 0.8 < convergence_order(sizes, midpoints["max_vertex_distance"]).order < 1.2
    # The interpolated polygon lies inside the circle: always too small.
    assert (interpolated["area_error"] < 0).all()
    # Midpoints are up to half a grid edge off, never more.
    assert (midpoints["max_vertex_distance"] * midpoints["radius"] <= 0.5 + 1e-12).all()


def test_convergence_rejects_bad_sizes():
    with pytest.raises(ValueError, match="non-empty"):
        convergence([])
    with pytest.raises(ValueError, match="at least 3"):
        convergence([8, 2])


def test_convergence_order_recovers_a_power_law():
    n = np.array([10.0, 15.0, 31.0, 64.0])
    fit = convergence_order(n, -7.0 * n**-1.5)  # the sign is ignored
    assert fit.order == pytest.approx(1.5)
    assert fit.constant == pytest.approx(7.0)
    assert fit.scatter == pytest.approx(0.0, abs=1e-12)


def test_convergence_order_scatter_against_lstsq():
    n = np.array([8.0, 16.0, 32.0, 64.0, 128.0])
    errors = n**-2.0 * np.array([1.0, 5.0, 0.5, 2.0, 1.0])
    design = np.column_stack([np.log10(n), np.ones(n.size)])
    (slope, intercept), *_ = np.linalg.lstsq(design, np.log10(errors), rcond=None)
    residual = np.log10(errors) - design @ [slope, intercept]
    fit = convergence_order(n, errors)
    assert fit.order == pytest.approx(-slope)
    assert fit.constant == pytest.approx(10**intercept)
    assert fit.scatter == pytest.approx(np.abs(residual).max())


@pytest.mark.parametrize(
    "sizes, errors, match",
    [
        ([1, 2], [1.0], "differ in length"),
        ([4, 4], [1.0, 2.0], "two distinct sizes"),
        ([0, 4], [1.0, 2.0], "positive"),
        ([2, 4], [1.0, 0.0], "non-zero"),
        ([2, 4], [1.0, np.nan], "non-zero and finite"),
    ],
)
def test_convergence_order_rejects_bad_input(sizes, errors, match):
    with pytest.raises(ValueError, match=match):
        convergence_order(sizes, errors)
