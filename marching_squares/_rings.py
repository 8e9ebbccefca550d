"""Small helpers on rings stored flat: ``vertices`` (N, 2) and ``offsets`` (R + 1,).

Ring ``k`` is ``vertices[offsets[k]:offsets[k + 1]]``, without repeating its
first vertex.  These helpers are written once here and used by every module
that walks rings (results, hierarchy, bands, export, accuracy); they take
plain arrays, so they work on a :class:`~marching_squares.Contours`, a
:class:`~marching_squares.Band` or anything with the same attributes.
"""

from __future__ import annotations

import numpy as np

from ._exact import EPS, UNDERFLOW, rational_twice_area

__all__ = [
    "running_sum",
    "ranges",
    "successors",
    "ring_of_vertex",
    "rings_kept",
    "signed_areas",
    "zero_area_rings",
    "zero_areas_and_lattice_keys",
    "rings_taken",
    "reversed_order",
    "lattice_keys",
    "at_inside_pixel",
    "require_closed",
]


def running_sum(values: np.ndarray) -> np.ndarray:
    """The running sum of an integer array, in a new array of its dtype.

    Written so that NumPy lets the GIL go while it sums: NumPy 2 holds the
    GIL through a cumulative sum written over its own input, or one that
    casts (int32 or bool summed in int64), like a Python loop, and releases
    it otherwise.  Other threads (dask's, contouring other tiles) then run
    meanwhile.

    >>> running_sum(np.array([1, 2, 3], dtype=np.int32))
    array([1, 3, 6], dtype=int32)
    """
    return np.cumsum(values, dtype=values.dtype)


def ranges(starts, lengths) -> np.ndarray:
    """``start, start + 1, ..., start + length - 1`` of each range, one after another.

    As the running sum of steps: 1 within a range, the jump from the last
    value of one range to the first of the next at its start (three passes
    over the result, a third of the time of ``np.repeat`` and ``np.arange``).

    >>> ranges([5, 0, 9], [2, 0, 3]).tolist()
    [5, 6, 9, 10, 11]
    """
    starts, lengths = np.asarray(starts, np.int64), np.asarray(lengths, np.int64)
    some = lengths > 0
    starts, lengths = starts[some], lengths[some]
    steps = np.ones(int(lengths.sum()), dtype=np.int64)
    if steps.size:
        firsts = np.cumsum(lengths[:-1])
        steps[firsts] = starts[1:] - (starts[:-1] + lengths[:-1] - 1)
        steps[0] = starts[0]
    return running_sum(steps)


def successors(offsets) -> np.ndarray:
    """Index of the next vertex of every vertex in its ring, wrapping around.

    The last vertex of a ring is followed by the ring's first vertex (for an
    open chain too: mask its last vertex if that edge must not count).

    Parameters
    ----------
    offsets : array_like of int, shape (R + 1,)

    Returns
    -------
    ndarray of int64, shape (N,)

    Examples
    --------
    >>> successors([0, 3, 5]).tolist()
    [1, 2, 0, 4, 3]
    """
    offsets = np.asarray(offsets, dtype=np.int64)
    following = np.arange(1, int(offsets[-1]) + 1, dtype=np.int64)
    nonempty = offsets[1:] > offsets[:-1]
    following[offsets[1:][nonempty] - 1] = offsets[:-1][nonempty]
    return following


def rings_taken(vertices, offsets, rings) -> tuple[np.ndarray, np.ndarray]:
    """The vertices and offsets of the chosen `rings` only, one after another.

    Examples
    --------
    >>> vertices = np.arange(10.0).reshape(5, 2)
    >>> picked, picked_offsets = rings_taken(vertices, np.array([0, 2, 5]), np.array([1]))
    >>> picked[:, 0].tolist(), picked_offsets.tolist()
    ([4.0, 6.0, 8.0], [0, 3])
    """
    starts, stops = offsets[rings], offsets[rings + 1]
    lengths = stops - starts
    picked = ranges(starts, lengths)
    return vertices.take(picked, axis=0), np.concatenate([[0], np.cumsum(lengths)]).astype(np.int64)


def rings_kept(offsets, keep) -> tuple[np.ndarray, np.ndarray]:
    """Which vertices lie on the rings that the boolean mask `keep` marks,
    and the offsets of those rings alone.

    The vertex mask is ``keep[ring_of_vertex(offsets)]``, made without the
    int64 ring index of every vertex: each ring's flag repeated over its
    vertices.  ``np.repeat`` holds the GIL, but fills a whole ring at a
    time, so its time goes mostly with the rings, not the vertices: on
    2,300 rings of 352,000 vertices, a twentieth of the time of the
    ring-index route.

    Examples
    --------
    >>> offsets, keep = np.array([0, 2, 2, 3, 6]), np.array([True, True, False, True])
    >>> on_kept, kept_offsets = rings_kept(offsets, keep)
    >>> on_kept.tolist(), kept_offsets.tolist()
    ([True, True, False, True, True, True], [0, 2, 2, 5])
    """
    offsets = np.asarray(offsets, dtype=np.int64)
    keep = np.asarray(keep, dtype=bool)
    lengths = offsets[1:] - offsets[:-1]
    kept_offsets = np.zeros(np.count_nonzero(keep) + 1, dtype=np.int64)
    np.cumsum(lengths[keep], out=kept_offsets[1:])
    return np.repeat(keep, lengths), kept_offsets


def ring_of_vertex(offsets) -> np.ndarray:
    """The ring that each vertex belongs to.

    Parameters
    ----------
    offsets : array_like of int, shape (R + 1,)

    Returns
    -------
    ndarray of int64, shape (N,)

    Examples
    --------
    >>> ring_of_vertex([0, 3, 5]).tolist()
    [0, 0, 0, 1, 1]
    """
    offsets = np.asarray(offsets, dtype=np.int64)
    n = int(offsets[-1]) if offsets.size else 0
    # One step up at each ring's first vertex (several where rings are
    # empty): the running sum of the steps (``np.repeat`` holds the GIL).
    steps = np.bincount(offsets[1:-1], minlength=n + 1)[:n]
    return running_sum(steps.astype(np.int64, copy=False))


def signed_areas(vertices, offsets) -> np.ndarray:
    """Signed area of every ring by the shoelace formula.

    Positive for a ring that runs counter-clockwise with the y axis up (an
    outer boundary), negative for a clockwise one (a hole).  An open chain
    is measured as if closed by the segment from its last vertex to its
    first.  Each ring is measured about its first vertex, so that rings far
    from the origin keep their digits, and the sign is exact: a ring whose
    area is within the rounding error of the sum is measured again in
    rational arithmetic (slivers, rings a few ulps wide).

    Parameters
    ----------
    vertices : array_like of float, shape (N, 2)
    offsets : array_like of int, shape (R + 1,)

    Returns
    -------
    ndarray of float64, shape (R,)

    Examples
    --------
    >>> square = [[0, 0], [2, 0], [2, 2], [0, 2]]
    >>> signed_areas(square, [0, 4]).tolist()
    [4.0]
    """
    vertices = np.asarray(vertices, dtype=np.float64).reshape(-1, 2)
    offsets = np.asarray(offsets, dtype=np.int64)
    areas = np.zeros(offsets.size - 1)
    nonempty = offsets[1:] > offsets[:-1]
    if not nonempty.any():
        return areas
    # About each ring's first vertex, as GEOS does: far from the origin (a
    # DEM in degrees, a tile in metres) the products of absolute
    # coordinates would cancel most of their digits.
    ring = ring_of_vertex(offsets)
    # take, not fancy indexing: NumPy gathers rows of an (N, 2) array by
    # ``take(axis=0)`` several times faster.
    local = vertices - vertices.take(offsets[:-1].take(ring), axis=0)
    x, y = local[:, 0], local[:, 1]
    following = successors(offsets)
    forward, backward = x * y[following], x[following] * y
    starts = offsets[:-1][nonempty]
    areas[nonempty] = 0.5 * np.add.reduceat(forward - backward, starts)
    # The sign must be right also for slivers whose area is lost in rounding:
    # a float filter (the rounding error of every product, difference and
    # sum is below `bound`), then exact arithmetic for the rings within it.
    magnitude = np.add.reduceat(np.abs(forward) + np.abs(backward), starts)
    lengths = np.diff(offsets)[nonempty]
    # The last term covers products that underflow (rings a few ulps wide).
    bound = (lengths + 8) * EPS * magnitude + (lengths + 1) * UNDERFLOW
    undecided = np.flatnonzero(nonempty)[np.abs(2 * areas[nonempty]) <= bound]
    if undecided.size:
        exact = _exactly_summed(vertices, offsets, undecided)
        for k in undecided[~exact]:
            areas[k] = _rational_area(vertices[offsets[k] : offsets[k + 1]])
    return areas


def zero_area_rings(vertices, offsets) -> np.ndarray:
    """Which rings have zero area: where :func:`signed_areas` gives 0.0, found cheaply.

    A floating-point filter decides almost every ring: twice the area as a
    sum of trapezoids, ``(x_i + x_{i+1}) (y_{i+1} - y_i)`` over the edges,
    with a rigorous bound on its rounding error.  A ring whose sum exceeds
    the bound has a non-zero area; only the others (slivers, strips of zero
    width, rings a few ulps wide) are measured by :func:`signed_areas`,
    exactly.  Empty rings have zero area.

    Parameters
    ----------
    vertices : array_like of float, shape (N, 2)
    offsets : array_like of int, shape (R + 1,)

    Returns
    -------
    ndarray of bool, shape (R,)

    Examples
    --------
    >>> spike = [[1.75, 2.0], [2.0, 2.0], [2.25, 2.0], [2.0, 2.0]]
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> zero_area_rings(spike + square, [0, 4, 8, 8]).tolist()
    [True, False, True]
    """
    return _zero_areas(*_as_rings(vertices, offsets), None)[0]


def zero_areas_and_lattice_keys(vertices, offsets, width):
    """:func:`zero_area_rings` and :func:`lattice_keys` of the same rings, in
    one pass over the vertices (block by block, so each block's coordinates
    are read from the cache the second time).

    Returns
    -------
    zero : ndarray of bool, shape (R,)
    indices, keys : ndarray of int64
        As :func:`lattice_keys` gives them.

    Examples
    --------
    >>> zero, indices, keys = zero_areas_and_lattice_keys(
    ...     [[0.5, 0.0], [1.3, 0.0], [1.0, 1.0]], [0, 3], 2
    ... )
    >>> zero.tolist(), indices.tolist(), keys.tolist()
    ([False], [0, 2], [1, 12])
    """
    return _zero_areas(*_as_rings(vertices, offsets), int(width))


def _as_rings(vertices, offsets) -> tuple[np.ndarray, np.ndarray]:
    vertices = np.asarray(vertices, dtype=np.float64).reshape(-1, 2)
    return vertices, np.asarray(offsets, dtype=np.int64)


def _zero_areas(vertices, offsets, width):
    """Both functions above; the lattice keys are None when `width` is."""
    terms, lattice = _edge_terms(vertices, width)
    zero = np.ones(offsets.size - 1, dtype=bool)
    nonempty = np.flatnonzero(offsets[1:] > offsets[:-1])
    if nonempty.size:
        twice, bound = _trapezoid_sums(vertices, terms, offsets[nonempty], offsets[nonempty + 1])
        decided = np.abs(twice) > bound
        zero[nonempty[decided]] = False
        undecided = nonempty[~decided]
    else:
        undecided = nonempty
    if undecided.size:
        zero[undecided] = signed_areas(*rings_taken(vertices, offsets, undecided)) == 0
    if lattice is None:
        return zero, None, None
    doubled = 2.0 * vertices[lattice]
    keys = doubled[:, 1].astype(np.int64) * (2 * width + 1) + doubled[:, 0].astype(np.int64)
    return zero, lattice, keys


#: Vertices per block of :func:`_edge_terms` (as in ``_kernel.blocks``).
_BLOCK = 1 << 15


def _edge_terms(vertices, width):
    """The trapezoid term ``(x_i + x_{i+1}) (y_{i+1} - y_i)`` of every vertex
    and the next one along the flat array (the last entry is left for the
    caller), and, if `width` is not None, the positions of the vertices on
    the half-integer lattice; block by block."""
    n = len(vertices)
    terms = np.empty(n)
    lattice = [np.zeros(0, dtype=np.int64)]
    for lo in range(0, n, _BLOCK):
        hi = min(lo + _BLOCK, n)
        x, y = vertices[lo : hi + 1, 0], vertices[lo : hi + 1, 1]  # one vertex past the block
        pairs = len(x) - 1
        block_terms = terms[lo : lo + pairs]
        np.add(x[:pairs], x[1:], out=block_terms)
        block_terms *= y[1:] - y[:pairs]
        if width is not None:
            x2, y2 = 2.0 * x[: hi - lo], 2.0 * y[: hi - lo]
            on_lattice = x2 == np.floor(x2)
            on_lattice &= y2 == np.floor(y2)
            lattice.append(np.flatnonzero(on_lattice) + lo)
    return terms, None if width is None else np.concatenate(lattice)


def _trapezoid_sums(vertices, terms, starts, stops):
    """Twice the signed area of the non-empty rings ``starts[k]:stops[k]``
    (which follow one another with nothing between them), and a bound on its
    rounding error.

    Each term ``(x_i + x_{i+1}) (y_{i+1} - y_i)`` is within three roundings
    of its exact value and the sum of n terms within n - 1 more (relative to
    the sum of their magnitudes), plus the absolute error of products that
    underflow; the bound takes twice that.  The `terms` are those of
    :func:`_edge_terms` along the flat array; each ring's closing edge is
    corrected here (in place).
    """
    x, y = vertices[:, 0], vertices[:, 1]
    last = stops - 1
    terms[last] = (x[last] + x[starts]) * (y[starts] - y[last])
    first, ring_terms = starts - starts[0], terms[starts[0] : stops[-1]]
    twice = np.add.reduceat(ring_terms, first)
    np.abs(ring_terms, out=ring_terms)
    magnitude = np.add.reduceat(ring_terms, first)
    lengths = stops - starts
    return twice, (lengths + 8) * EPS * magnitude + (lengths + 1) * UNDERFLOW


def _exactly_summed(vertices, offsets, rings) -> np.ndarray:
    """Which of `rings` had an exact shoelace sum above: every coordinate a
    multiple of 1/2 below 2**23 (pixel centres and grid-edge midpoints), so
    that the coordinates about the first vertex are multiples of 1/2 below
    2**24 without rounding, and every product and partial sum is a float
    without rounding.  (The coordinates about the first vertex alone would
    not do: the subtraction can round a coordinate onto the lattice.)  Only
    the vertices of `rings` are looked at."""
    starts, lengths = offsets[rings], offsets[rings + 1] - offsets[rings]
    owner = np.repeat(np.arange(rings.size), lengths)
    positions = np.arange(int(lengths.sum())) - np.repeat(np.cumsum(lengths) - lengths, lengths)
    picked = vertices[np.repeat(starts, lengths) + positions]
    doubled = 2.0 * picked
    on_lattice = (doubled == np.floor(doubled)) & (np.abs(picked) < 2.0**23)
    on_lattice = on_lattice[:, 0] & on_lattice[:, 1]
    return np.bincount(owner[~on_lattice], minlength=rings.size) == 0


def _rational_area(ring) -> float:
    """The signed area of one ring (K, 2) in exact rational arithmetic, rounded once."""
    return float(rational_twice_area(ring.tolist()) / 2)


def reversed_order(offsets) -> np.ndarray:
    """The vertex order that reverses every ring in place.

    ``vertices[reversed_order(offsets)]`` holds each ring backwards (its last
    vertex first), with the ring boundaries unchanged; the signs of the
    areas flip.

    Parameters
    ----------
    offsets : array_like of int, shape (R + 1,)

    Returns
    -------
    ndarray of int64, shape (N,)

    Examples
    --------
    >>> reversed_order([0, 3, 5]).tolist()
    [2, 1, 0, 4, 3]
    """
    offsets = np.asarray(offsets, dtype=np.int64)
    # Two passes over the vertices: each ring's start + stop - 1, less the position.
    reverse = np.repeat(offsets[:-1] + offsets[1:] - 1, np.diff(offsets))
    reverse -= np.arange(reverse.size, dtype=np.int64)
    return reverse


def lattice_keys(vertices, width) -> tuple[np.ndarray, np.ndarray]:
    """The vertices on the half-integer lattice and an integer key of each.

    Vertices that several rings (or a ring twice) may share are pixel
    centres or midpoints of grid edges: both coordinates are multiples of
    1/2.  Comparing their integer keys finds coincident vertices exactly.

    Parameters
    ----------
    vertices : array_like of float, shape (N, 2)
        (x, y) within the image extent, ``0 <= x <= width - 1``.
    width : int
        The image width W; keys are unique for points within the image.

    Returns
    -------
    indices : ndarray of int64
        The vertices whose coordinates are both multiples of 1/2.
    keys : ndarray of int64
        ``2y * (2W + 1) + 2x`` of each: equal keys mean equal points.

    Examples
    --------
    >>> indices, keys = lattice_keys([[0.5, 1.0], [0.3, 1.0], [1.0, 0.0]], 2)
    >>> indices.tolist(), keys.tolist()
    ([0, 2], [11, 2])
    """
    doubled = 2.0 * np.asarray(vertices, dtype=np.float64).reshape(-1, 2)
    x2, y2 = doubled[:, 0], doubled[:, 1]
    on_lattice = x2 == np.floor(x2)  # column by column: a reduction over axis 1 is slow
    on_lattice &= y2 == np.floor(y2)
    indices = np.flatnonzero(on_lattice)
    x2, y2 = x2[indices].astype(np.int64), y2[indices].astype(np.int64)
    return indices, y2 * (2 * int(width) + 1) + x2


def at_inside_pixel(x, y, inside) -> np.ndarray:
    """Whether each point (x, y) is the centre of a pixel where `inside` is True.

    Parameters
    ----------
    x, y : array_like of float, same shape
        Points within the image.
    inside : ndarray of bool, shape (H, W)

    Returns
    -------
    ndarray of bool, the shape of `x`

    Examples
    --------
    >>> inside = np.array([[True, False]])
    >>> at_inside_pixel([0.0, 1.0, 0.5], [0.0, 0.0, 0.0], inside).tolist()
    [True, False, False]
    """
    x, y = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    centre = (x == np.floor(x)) & (y == np.floor(y))
    result = np.zeros(x.shape, dtype=bool)
    result[centre] = inside[y[centre].astype(np.int64), x[centre].astype(np.int64)]
    return result


def require_closed(closed, what: str) -> None:
    """Raise the one "needs closed rings" error if some ring is an open chain.

    Parameters
    ----------
    closed : array_like of bool, shape (R,)
        Whether each ring is closed.
    what : str
        What needs them, as the subject of the message (``"to_svg"``,
        ``"parents and depth"``, ...).

    Raises
    ------
    ValueError
        If some entry of `closed` is False; the message says how many and
        what to call instead.

    Examples
    --------
    >>> require_closed([True, True], "to_svg")
    >>> require_closed([True, False], "to_svg")
    Traceback (most recent call last):
        ...
    ValueError: to_svg needs closed rings, but 1 of the 2 rings are open chains cut at the image border; call marching_squares(..., pad=True) (the default) to close them
    """  # noqa: E501
    closed = np.asarray(closed, dtype=bool)
    if not closed.all():
        raise ValueError(
            f"{what} needs closed rings, but {int((~closed).sum())} of the {closed.size} "
            "rings are open chains cut at the image border; call "
            "marching_squares(..., pad=True) (the default) to close them"
        )
