"""Step 4 of the method: place each vertex on its grid edge.

A vertex lies on the grid edge between two pixel centres p0 and p1 whose
values v0 and v1 straddle iso.  Linear interpolation puts it where the
straight line through (p0, v0) and (p1, v1) crosses iso::

    t = (iso - v0) / (v1 - v0),        p = p0 + t (p1 - p0)

Without interpolation the vertex sits at the midpoint, t = 1/2.
"""

from __future__ import annotations

import numpy as np

__all__ = ["edge_fraction", "interpolate_vertices"]


def edge_fraction(value_out, value_in, iso, *, interpolate: bool = True) -> np.ndarray:
    """Where the iso line crosses a grid edge, from its outside end.

    Parameters
    ----------
    value_out : array_like of float
        Values at the outside ends (at or below `iso`, or NaN).
    value_in : array_like of float
        Values at the inside ends (above `iso`).
    iso : float
        The iso value.
    interpolate : bool, optional
        If False, every finite crossing is put at the midpoint.

    Returns
    -------
    t : ndarray of float64
        0 at the outside pixel, 1 at the inside pixel, always finite and in
        [0, 1].

    Notes
    -----
    The non-finite cases are decided by limits, so that no coordinate is
    ever NaN or infinite:

    * an outside end that is NaN (or masked, or beyond the image border)
      puts the vertex on the inside pixel, ``t = 1``;
    * an outside end exactly at `iso` gives ``t = 0`` (also for iso = -inf);
    * an outside end at -inf gives ``t = 1``, an inside end at +inf ``t = 0``,
      and -inf against +inf the midpoint.

    Examples
    --------
    >>> edge_fraction([1.0, 1.0, float("nan")], [3.0, 2.0, 3.0], 1.5)
    array([0.25, 0.5 , 1.  ])
    >>> float(edge_fraction(float("nan"), 2.0, 1.5))
    1.0
    """
    value_out, value_in = np.broadcast_arrays(
        np.asarray(value_out, dtype=np.float64), np.asarray(value_in, dtype=np.float64)
    )
    shape = value_out.shape
    with np.errstate(**_QUIET):  # 1-D inside, so scalars work too
        t = _edge_fraction(value_out.reshape(-1), value_in.reshape(-1), iso, interpolate)
    return t.reshape(shape)


#: The floating point errors that :func:`_edge_fraction` expects and handles.
_QUIET = {"invalid": "ignore", "divide": "ignore", "over": "ignore"}


def _edge_fraction(value_out, value_in, iso, interpolate):
    """:func:`edge_fraction` for float64 arrays, under ``np.errstate(**_QUIET)``.

    The kernel calls it block after block inside one ``errstate``.
    """
    if not interpolate:
        return np.where(np.isnan(value_out), 1.0, 0.5)
    t = np.subtract(iso, value_out)
    t /= value_in - value_out
    # With value_out <= iso < value_in the result is finite or NaN (never
    # inf), and finite values lie in [0, 1]: one sum detects any NaN.
    if np.isnan(np.add.reduce(t)):
        bad = np.isnan(t)
        # Only the edges with a non-finite end or iso end up here.
        out, inn = value_out[bad], value_in[bad]
        fixed = np.where(out == -np.inf, np.where(inn == np.inf, 0.5, 1.0), 0.0)
        fixed[np.isnan(out)] = 1.0
        fixed[out == iso] = 0.0
        t[bad] = fixed
    return t


def interpolate_vertices(p0, p1, v0, v1, iso, *, interpolate: bool = True) -> np.ndarray:
    """Positions where the iso line crosses the segments from `p0` to `p1`.

    Parameters
    ----------
    p0, p1 : array_like, shape (K, 2)
        End points of K grid edges, in any coordinate order.
    v0, v1 : array_like, shape (K,)
        Values at `p0` and `p1`; exactly one of each pair must be above
        `iso` (a NaN end counts as outside).
    iso : float
        The iso value.
    interpolate : bool, optional
        If False, return midpoints (but a vertex next to a NaN stays on the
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
    p0 = np.asarray(p0, dtype=np.float64)
    p1 = np.asarray(p1, dtype=np.float64)
    v0 = np.asarray(v0, dtype=np.float64)
    v1 = np.asarray(v1, dtype=np.float64)
    if p0.shape != p1.shape or p0.ndim != 2 or p0.shape[1] != 2:
        raise ValueError(f"p0 and p1 must both have shape (K, 2), got {p0.shape} and {p1.shape}")
    if v0.shape != (len(p0),) or v1.shape != (len(p0),):
        raise ValueError(
            f"v0 and v1 must have shape ({len(p0)},), got {v0.shape} and {v1.shape}"
        )
    in0, in1 = v0 > iso, v1 > iso
    if np.any(in0 == in1):
        k = int(np.flatnonzero(in0 == in1)[0])
        raise ValueError(
            f"edge {k} does not cross iso={iso}: its values are {v0[k]} and {v1[k]}"
        )
    t_out = edge_fraction(np.where(in0, v1, v0), np.where(in0, v0, v1), iso,
                          interpolate=interpolate)
    t = np.where(in0, 1.0 - t_out, t_out)  # measured from p0
    return p0 + t[:, None] * (p1 - p0)
