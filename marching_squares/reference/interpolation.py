"""Step 5 (notebook 05): place each vertex on its grid edge.

A vertex lies on the grid edge between an outside pixel (value v_out, at or
below iso, or missing) and an inside pixel (v_in, above iso).  Linear
interpolation puts it where the line through the two values crosses iso::

    t = (iso - v_out) / (v_in - v_out),        p = p_out + t (p_in - p_out)

Without interpolation the vertex sits at the midpoint, t = 1/2.
"""

from __future__ import annotations

import numpy as np

from .threshold import values_with_gaps
from .vertex_ids import edge_pixels

__all__ = ["edge_fraction", "interpolate_vertices", "grid_edge_positions"]


def edge_fraction(value_out, value_in, iso, *, interpolate: bool = True) -> np.ndarray:
    """Where the iso line crosses a grid edge, measured from its outside end.

    Parameters
    ----------
    value_out : array_like of float
        Values at the outside ends (at or below `iso`, or NaN for missing).
    value_in : array_like of float
        Values at the inside ends (above `iso`).
    iso : float
    interpolate : bool, optional
        If False, every crossing with a valid outside end is the midpoint.

    Returns
    -------
    t : ndarray of float64, broadcast shape of the values
        0 at the outside pixel, 1 at the inside pixel; always in [0, 1].

    Notes
    -----
    The rules, first match wins:

    * a missing (NaN) outside end puts the vertex on the inside pixel, 1;
    * without interpolation: 1/2;
    * an outside end exactly at iso: 0 (also for iso = -inf);
    * -inf against +inf: 1/2; an outside end at -inf: 1; an inside end at
      +inf: 0;
    * finite values so far apart that a difference overflows (1e308 and
      -1e308): the same formula on halved values;
    * otherwise the formula above; where it rounds to 1 (a value a hair
      above iso), ``1 - (v_in - iso) / (v_in - v_out)`` instead, which is
      below 1 when a float can say so;

    and a result below the smallest normal float (about 2.2e-308) is 0.
    Anywhere but at pixel coordinate 0 such a t is lost when it is added to
    the coordinate; there it would give a coordinate whose products
    underflow, and the polygon could not be oriented reliably.

    Examples
    --------
    >>> edge_fraction([1.0, 1.0, float("nan")], [3.0, 2.0, 3.0], 1.5)
    array([0.25, 0.5 , 1.  ])
    """
    value_out, value_in = np.broadcast_arrays(
        np.asarray(value_out, dtype=np.float64), np.asarray(value_in, dtype=np.float64)
    )
    missing = np.isnan(value_out)
    if not interpolate:
        return np.where(missing, 1.0, 0.5)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        span = value_in - value_out  # inf when finite ends are ~1e308 apart
        linear = (iso - value_out) / span
        # Exactly t < 1: where it rounds to 1, measure from the inside end.
        from_inside = 1.0 - (value_in - iso) / span
        halved = (iso / 2 - value_out / 2) / (value_in / 2 - value_out / 2)
    out_minus_inf, in_plus_inf = value_out == -np.inf, value_in == np.inf
    rules = [
        (missing, 1.0),
        (value_out == iso, 0.0),
        (out_minus_inf & in_plus_inf, 0.5),
        (out_minus_inf, 1.0),
        (in_plus_inf, 0.0),
        (np.isnan(linear) | np.isinf(span), halved),
        (linear == 1.0, from_inside),
    ]
    conditions, choices = zip(*rules, strict=True)
    t = np.select(conditions, choices, default=linear)
    return np.where(t < np.finfo(np.float64).smallest_normal, 0.0, t)


def interpolate_vertices(p0, p1, v0, v1, iso, *, interpolate: bool = True) -> np.ndarray:
    """Positions where the iso line crosses the segments from `p0` to `p1`.

    Parameters
    ----------
    p0, p1 : array_like, shape (K, 2)
        End points of K grid edges, in any coordinate order.
    v0, v1 : array_like, shape (K,)
        Values at `p0` and `p1`; exactly one of each pair must be above
        `iso` (NaN counts as outside).
    iso : float
    interpolate : bool, optional
        If False, return midpoints (a vertex next to a NaN still goes on the
        valid pixel).

    Returns
    -------
    ndarray of float64, shape (K, 2)

    Raises
    ------
    ValueError
        If a pair does not straddle `iso`, or the shapes do not match.

    Examples
    --------
    >>> interpolate_vertices([[0, 0]], [[1, 0]], [1.0], [3.0], 1.5)
    array([[0.25, 0.  ]])
    """
    p0, p1, v0, v1 = (np.asarray(a, dtype=np.float64) for a in (p0, p1, v0, v1))
    if p0.shape != p1.shape or p0.ndim != 2 or p0.shape[1] != 2:
        raise ValueError(f"p0 and p1 must both have shape (K, 2), got {p0.shape} and {p1.shape}")
    if v0.shape != (len(p0),) or v1.shape != (len(p0),):
        raise ValueError(f"v0 and v1 must have shape ({len(p0)},), got {v0.shape} and {v1.shape}")
    first_inside = v0 > iso
    straddles = first_inside != (v1 > iso)
    if not straddles.all():
        k = int(np.flatnonzero(~straddles)[0])
        raise ValueError(f"edge {k} does not cross iso={iso}: its values are {v0[k]} and {v1[k]}")
    # Measure from the outside end, then walk towards the inside end.
    p_out = np.where(first_inside[:, None], p1, p0)
    p_in = np.where(first_inside[:, None], p0, p1)
    t = edge_fraction(
        np.where(first_inside, v1, v0),
        np.where(first_inside, v0, v1),
        iso,
        interpolate=interpolate,
    )
    return p_out + t[:, None] * (p_in - p_out)


def grid_edge_positions(image, iso, edge_ids, *, interpolate=True) -> np.ndarray:
    """Positions (x, y) of the vertices on the given grid edges.

    Parameters
    ----------
    image : array_like, shape (H, W)
    iso : float
    edge_ids : array_like of int
        Ids (see :mod:`marching_squares.reference.vertex_ids`) of grid edges
        that the contour crosses.
    interpolate : bool, optional

    Returns
    -------
    ndarray of float64, shape (K, 2)

    Examples
    --------
    >>> grid_edge_positions([[0.0, 1.0]], 0.25, [0])
    array([[0.25, 0.  ]])
    """
    values = values_with_gaps(image)
    ids = np.asarray(edge_ids, dtype=np.int64).ravel()
    (r0, c0), (r1, c1) = edge_pixels(ids, values.shape)
    p0, p1 = np.column_stack([c0, r0]), np.column_stack([c1, r1])
    return interpolate_vertices(
        p0, p1, values[r0, c0], values[r1, c1], iso, interpolate=interpolate
    )
