"""How close the extracted polygon is to the true curve: a sampled circle.

A circle is the simplest curve whose exact position, length and area are
known, so it is the test case for the accuracy of marching squares.  This
module samples a field whose zero level set is a circle, measures how far
the polygon extracted from it lies from the circle, and fits the rate at
which that error shrinks as the resolution grows.

==============================  ==================================================
function                        does
==============================  ==================================================
:func:`sampled_circle`          an n x n image whose level set at 0 is a circle
:func:`circle_errors`           distance of vertices and edge midpoints from the
                                circle, and the area error
:func:`convergence`             the relative errors over a range of resolutions
:func:`convergence_order`       the fitted rate p of ``error ~ C n**-p``
==============================  ==================================================

The image covers the unit square: pixel ``(r, c)`` samples the point
``(c, r) / (n - 1)``, so the circle keeps its place and its size in the
picture as `n` grows while the pixels get smaller.  In pixel coordinates
(the library's, (x, y) = (column, row)) the radius is
``radius_fraction * (n - 1)`` pixels.

Examples
--------
>>> from marching_squares import marching_squares
>>> circle = sampled_circle(64)
>>> contours = marching_squares(circle.image, circle.iso)
>>> errors = circle_errors(contours, circle.centre, circle.radius)
>>> bool(errors.max_vertex_distance < 0.01), bool(abs(errors.area_error) < 1e-3)
(True, True)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ._rings import signed_areas, successors

__all__ = [
    "RADIUS_FRACTION",
    "CENTRE_OFFSET",
    "FIELDS",
    "ERROR_KEYS",
    "SampledCircle",
    "CircleErrors",
    "OrderFit",
    "sampled_circle",
    "circle_errors",
    "convergence",
    "convergence_order",
]

#: Default radius of the circle, as a fraction of the image side.
RADIUS_FRACTION = 0.35
#: Default offset (x, y) of the centre from the middle of the image, as a
#: fraction of the image side: off every symmetry axis of the pixel grid, so
#: that errors do not cancel by symmetry.
CENTRE_OFFSET = (0.0371, 0.0213)
#: The fields :func:`sampled_circle` can sample.
FIELDS = ("distance", "quadratic")


class SampledCircle(NamedTuple):
    """What :func:`sampled_circle` returns (a named tuple, so it unpacks)."""

    image: np.ndarray
    """ndarray of float64, shape (n, n): the sampled field, positive inside."""
    iso: float
    """The iso value whose level set is the circle (0.0)."""
    centre: tuple[float, float]
    """Centre (x, y) of the circle, in pixels."""
    radius: float
    """Radius of the circle, in pixels."""


@dataclass(frozen=True)
class CircleErrors:
    """How far a polygon lies from a circle; what :func:`circle_errors` returns.

    Distances are in the units of the coordinates (pixels for the library's
    output) and unsigned; `area_error` is relative and signed.

    Attributes
    ----------
    max_vertex_distance, mean_vertex_distance : float
        Largest and mean distance of a vertex from the circle.
    max_midpoint_distance, mean_midpoint_distance : float
        The same for the midpoints of the polygon's edges: the polygon lies
        between its vertices too, and a chord of a circle bulges away from it
        most at its middle.
    area : float
        Total signed (shoelace) area of the closed rings.
    area_error : float
        ``(area - pi r**2) / (pi r**2)``: negative when the polygon is too small.
    n_vertices : int
        Number of vertices measured.
    """

    max_vertex_distance: float
    mean_vertex_distance: float
    max_midpoint_distance: float
    mean_midpoint_distance: float
    area: float
    area_error: float
    n_vertices: int


class OrderFit(NamedTuple):
    """What :func:`convergence_order` returns."""

    order: float
    """The fitted p of ``|error| ~ C n**-p``: 2 is second order."""
    constant: float
    """The fitted C."""
    scatter: float
    """Largest distance of a point from the fitted line, in decades
    (powers of ten) of the error: small for a clean power law."""


def _check_geometry(radius_fraction, centre_offset):
    radius_fraction = float(radius_fraction)
    try:
        dx, dy = (float(v) for v in centre_offset)
    except (TypeError, ValueError):
        raise TypeError(
            f"centre_offset must be a pair of numbers (dx, dy), got {centre_offset!r}"
        ) from None
    if not radius_fraction > 0:
        raise ValueError(f"radius_fraction must be positive, got {radius_fraction!r}")
    if not radius_fraction + max(abs(dx), abs(dy)) < 0.5:
        raise ValueError(
            "the circle must fit inside the image: radius_fraction + max(|dx|, |dy|) "
            f"must be below 0.5, got radius_fraction={radius_fraction!r}, "
            f"centre_offset={centre_offset!r}"
        )
    return radius_fraction, dx, dy


def sampled_circle(
    n, radius_fraction=RADIUS_FRACTION, centre_offset=CENTRE_OFFSET, *, field="distance"
) -> SampledCircle:
    """Sample a field whose level set at 0 is a circle on an n x n image.

    Parameters
    ----------
    n : int
        Pixels per side, at least 3.
    radius_fraction : float, optional
        Radius of the circle as a fraction of the image side (the distance
        between the first and the last pixel centre).
    centre_offset : (float, float), optional
        Offset (dx, dy) of the centre from the middle of the image, as
        fractions of the image side.  The circle must stay inside the image:
        ``radius_fraction + max(|dx|, |dy|) < 0.5``.
    field : {"distance", "quadratic"}, optional
        ``"distance"`` samples the signed distance to the circle,
        ``r - |p - c|`` (in pixels, positive inside).  ``"quadratic"``
        samples ``(r**2 - |p - c|**2) / (2 r)``, a polynomial with the same
        zero set and the same gradient on it, smooth everywhere.

    Returns
    -------
    SampledCircle
        ``(image, iso, centre, radius)``: the image, the iso value 0.0, and
        the centre (x, y) and radius of the circle in pixels.

    Raises
    ------
    ValueError
        If `n` is not an integer of at least 3, `radius_fraction` is not
        positive, the circle leaves the image, or `field` is unknown.
    TypeError
        If `centre_offset` is not a pair of numbers.

    Examples
    --------
    >>> circle = sampled_circle(5, 0.25, (0.0, 0.0))
    >>> circle.centre, circle.radius
    ((2.0, 2.0), 1.0)
    >>> circle.image[2]
    array([-1.,  0.,  1.,  0., -1.])
    """
    if isinstance(n, bool) or int(n) != n or n < 3:
        raise ValueError(f"n must be an integer of at least 3, got {n!r}")
    n = int(n)
    if field not in FIELDS:
        raise ValueError(f"field must be one of {FIELDS}, got {field!r}")
    radius_fraction, dx, dy = _check_geometry(radius_fraction, centre_offset)
    scale = n - 1
    cx, cy = (0.5 + dx) * scale, (0.5 + dy) * scale
    radius = radius_fraction * scale
    coords = np.arange(n, dtype=np.float64)
    if field == "distance":
        image = radius - np.hypot(coords[None, :] - cx, coords[:, None] - cy)
    else:
        squared = (coords[None, :] - cx) ** 2 + (coords[:, None] - cy) ** 2
        image = (radius**2 - squared) / (2.0 * radius)
    return SampledCircle(image=image, iso=0.0, centre=(cx, cy), radius=radius)


def circle_errors(contours, centre, radius) -> CircleErrors:
    """Measure how far the polygon of `contours` lies from a circle.

    Parameters
    ----------
    contours : Contours
        The polygon(s), e.g. from :func:`marching_squares.marching_squares`.
        Anything with ``vertices`` (N, 2), ``offsets`` (R + 1,) and ``closed``
        (R,) attributes works.
    centre : (float, float)
        Centre (x, y) of the circle, in the units of the vertices.
    radius : float
        Its radius; positive.

    Returns
    -------
    CircleErrors

    Raises
    ------
    ValueError
        If there are no vertices or `radius` is not positive.

    Notes
    -----
    The distance of a point p from the circle is ``| |p - c| - r |``.  The
    edge midpoints are those of the edges between consecutive vertices of a
    ring, including the closing edge of a closed ring.  The area is the sum
    of the shoelace areas of the closed rings only (positive for outer
    rings, negative for holes); open chains enclose nothing.

    Examples
    --------
    A square inscribed in the unit circle: its corners are on the circle,
    the middles of its sides are 1 - 1/sqrt(2) inside, its area is 2.

    >>> from types import SimpleNamespace
    >>> square = SimpleNamespace(vertices=np.array([[1.0, 0], [0, 1], [-1, 0], [0, -1]]),
    ...                          offsets=np.array([0, 4]), closed=np.array([True]))
    >>> e = circle_errors(square, (0.0, 0.0), 1.0)
    >>> e.max_vertex_distance, round(e.max_midpoint_distance, 4), e.area
    (0.0, 0.2929, 2.0)
    >>> round(e.area_error, 4)          # 2 / pi - 1
    -0.3634
    """
    vertices = np.asarray(contours.vertices, dtype=np.float64).reshape(-1, 2)
    offsets = np.asarray(contours.offsets, dtype=np.int64)
    closed = np.asarray(contours.closed, dtype=bool)
    radius = float(radius)
    if not radius > 0:
        raise ValueError(f"radius must be positive, got {radius!r}")
    n = vertices.shape[0]
    if n == 0:
        raise ValueError("the contours have no vertices: nothing to measure")
    cx, cy = (float(v) for v in centre)
    vertex_distance = np.abs(np.hypot(vertices[:, 0] - cx, vertices[:, 1] - cy) - radius)

    following = successors(offsets)
    has_next = np.ones(n, dtype=bool)
    has_next[offsets[1:][~closed] - 1] = False  # the last vertex of an open chain
    start = np.flatnonzero(has_next)
    midpoints = 0.5 * (vertices[start] + vertices[following[start]])
    midpoint_distance = np.abs(np.hypot(midpoints[:, 0] - cx, midpoints[:, 1] - cy) - radius)

    area = float(signed_areas(vertices, offsets)[closed].sum())
    true_area = np.pi * radius**2
    return CircleErrors(
        max_vertex_distance=float(vertex_distance.max()),
        mean_vertex_distance=float(vertex_distance.mean()),
        max_midpoint_distance=float(midpoint_distance.max(initial=0.0)),
        mean_midpoint_distance=float(midpoint_distance.mean()) if start.size else 0.0,
        area=area,
        area_error=(area - true_area) / true_area,
        n_vertices=int(n),
    )


#: The keys of the table :func:`convergence` returns, besides "size" and "radius".
ERROR_KEYS = (
    "max_vertex_distance",
    "mean_vertex_distance",
    "max_midpoint_distance",
    "mean_midpoint_distance",
    "area_error",
)


def convergence(
    sizes,
    *,
    interpolate=True,
    radius_fraction=RADIUS_FRACTION,
    centre_offset=CENTRE_OFFSET,
    field="distance",
) -> dict[str, np.ndarray]:
    """Relative errors of the extracted circle over a range of resolutions.

    For every size n the circle is sampled with :func:`sampled_circle`,
    contoured with :func:`marching_squares.marching_squares` and measured
    with :func:`circle_errors`.

    Parameters
    ----------
    sizes : sequence of int
        Pixels per side, each at least 3.
    interpolate : bool, optional
        Passed to :func:`marching_squares.marching_squares`: interpolated
        vertices (True) or grid edge midpoints (False).
    radius_fraction, centre_offset, field
        Passed to :func:`sampled_circle`.

    Returns
    -------
    dict of str -> ndarray of float64, shape (len(sizes),)
        ``"size"`` and ``"radius"`` (in pixels), and for every key of
        :data:`ERROR_KEYS` the error of that size.  Distances are divided by
        the radius, so they are fractions of it and comparable between
        sizes; ``"area_error"`` is relative and signed.

    Examples
    --------
    >>> table = convergence([16, 32])
    >>> sorted(table)[:3], table["radius"]
    (['area_error', 'max_midpoint_distance', 'max_vertex_distance'], array([ 5.25, 10.85]))
    >>> bool(table["max_vertex_distance"][1] < table["max_vertex_distance"][0] / 3)
    True
    """
    from .pipeline import marching_squares  # here: the pipeline imports nothing from us

    sizes = np.asarray(sizes)
    if sizes.ndim != 1 or sizes.size == 0:
        raise ValueError(f"sizes must be a non-empty 1-D sequence, got {sizes!r}")
    table = {key: np.empty(sizes.size) for key in ("size", "radius", *ERROR_KEYS)}
    for index, n in enumerate(sizes.tolist()):
        circle = sampled_circle(n, radius_fraction, centre_offset, field=field)
        contours = marching_squares(circle.image, circle.iso, interpolate=bool(interpolate))
        errors = circle_errors(contours, circle.centre, circle.radius)
        table["size"][index] = n
        table["radius"][index] = circle.radius
        for key in ERROR_KEYS:
            value = getattr(errors, key)
            table[key][index] = value if key == "area_error" else value / circle.radius
    return table


def convergence_order(sizes, errors) -> OrderFit:
    """Fit ``|error| = C n**-p`` by least squares on a log-log scale.

    Parameters
    ----------
    sizes : array_like, shape (K,)
        Resolutions n, positive; at least two distinct values.
    errors : array_like, shape (K,)
        Errors at those resolutions; their absolute values are fitted and
        must be positive.

    Returns
    -------
    OrderFit
        ``(order, constant, scatter)``: the fitted p (2 for second order), C,
        and the largest distance of a point from the fitted line in decades.

    Raises
    ------
    ValueError
        If the arrays differ in length, have fewer than two distinct sizes,
        or a size or an error is zero, negative or not finite.

    Examples
    --------
    >>> n = np.array([10.0, 20.0, 40.0])
    >>> fit = convergence_order(n, 3.0 / n**2)
    >>> round(fit.order, 12), round(fit.constant, 12), round(fit.scatter, 12)
    (2.0, 3.0, 0.0)
    """
    sizes = np.asarray(sizes, dtype=np.float64).reshape(-1)
    errors = np.abs(np.asarray(errors, dtype=np.float64).reshape(-1))
    if sizes.size != errors.size:
        raise ValueError(f"sizes and errors differ in length: {sizes.size} and {errors.size}")
    if not (np.isfinite(sizes).all() and (sizes > 0).all()):
        raise ValueError(f"sizes must be positive and finite, got {sizes}")
    if np.unique(sizes).size < 2:
        raise ValueError(f"need at least two distinct sizes, got {sizes}")
    if not (np.isfinite(errors).all() and (errors > 0).all()):
        raise ValueError(f"errors must be non-zero and finite, got {errors}")
    log_n, log_e = np.log10(sizes), np.log10(errors)
    slope, intercept = np.polyfit(log_n, log_e, 1)
    scatter = float(np.abs(log_e - (slope * log_n + intercept)).max())
    return OrderFit(order=float(-slope), constant=float(10.0**intercept), scatter=scatter)
