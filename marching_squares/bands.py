"""Filled bands: the region ``lo < value <= hi`` as polygons with holes.

A band is what contourpy's ``filled(lo, hi)`` draws.  It is built from the
rings of marching squares at the two levels:

* the region above `lo` is bounded by the rings at `lo` (outer boundaries
  positive, holes negative);
* the region above `hi` lies inside it, and is bounded by the rings at `hi`;
* the band is the first minus the second, so its boundary is the rings at
  `lo` together with the rings at `hi` *reversed*: a reversed outer boundary
  at `hi` is a hole of the band, a reversed hole at `hi` an outer boundary.

Both sets of rings never cross, and a ring at `lo` never crosses a ring at
`hi` (on every grid edge the `lo` crossing lies on the low side of the `hi`
crossing, and in a saddle cell the two levels' decisions are nested for every
saddle rule), so the band's area is exactly ``area(lo) - area(hi)``.

Pixels exactly at `hi` are in the band (``value <= hi``): the `hi` rings run
through their centres, so such a pixel is on the band's boundary, and a row of
them between two regions above `hi` is a band of zero width.  Pixels exactly
at `lo` are outside, on the band's boundary likewise.

One place needs care.  Where a region above `hi` reaches the image border
(or a missing pixel), the rings at both levels run along the same pixel
centres, in the same direction: the band there has zero width and must
vanish, not become a ring and its reversed copy.  (The same happens at
pixels exactly at `hi` there, and, without interpolation, at the midpoints
of grid edges from below `lo` to above `hi`, where both levels put their
vertex.)  At those shared points the rings are re-linked, vectorized over
the points concerned:

1. an edge between two shared points that appears at `lo` and, reversed, at
   `hi` cancels;
2. an incoming edge of one level and an outgoing edge of the other along the
   same ray bound a sliver of zero width, and are joined;
3. the edges left without a partner at a point are paired by angle, each
   incoming edge with the first free outgoing edge clockwise from it (the
   one that bounds the same wedge of the band), which never makes two rings
   cross; a zero-width strip of one level is placed by whether it is inside
   the band;
4. spikes left behind (an edge that runs straight back over the previous
   one) are removed, and only the rings through shared points are glued
   again.

None of this changes the band's area: the edges are only re-linked, and the
cancelled and removed parts have zero area.

The result is a :class:`Band`, a :class:`~marching_squares.Contours` whose
rings bound the band: ``parents``, ``depth``, ``shapes()``, ``to_shapely()``
and the other exporters work on it as on any other result.
"""

from __future__ import annotations

import numpy as np

from ._kernel.gluing import glue_cycles
from ._rings import at_inside_pixel, lattice_keys, reversed_order, ring_of_vertex, successors
from ._validation import as_image, as_iso
from .contours import Band
from .pipeline import marching_squares
from .reference.cells import cell_cases

__all__ = ["bands", "Band"]


def bands(image, lo=None, hi=None, *, levels=None, interpolate=True, saddle="mean"):
    """Filled band(s) of an image: polygons with holes of ``lo < value <= hi``.

    Parameters
    ----------
    image : array_like, shape (H, W)
        As for :func:`marching_squares.marching_squares`; NaN and masked
        pixels belong to no band.
    lo, hi : float
        The band's levels, ``lo < hi``; ``-inf`` and ``inf`` are allowed
        (``bands(image, iso, inf)`` is the region above `iso`).
    levels : sequence of float, optional
        Instead of `lo` and `hi`: increasing levels ``l0 < l1 < ... < ln``,
        for the n bands ``(l0, l1], (l1, l2], ...``.  Each level is contoured
        once and shared by the two bands it bounds.
    interpolate : bool, optional
        As for :func:`marching_squares.marching_squares`.
    saddle : {"mean", "separate", "join", "asymptotic"}, optional
        The saddle rule, applied at both levels.  With ``"mean"`` the bands
        are contourpy's ``filled`` bands.

    Returns
    -------
    Band or list of Band
        One :class:`Band` for `lo` and `hi`; a list of ``len(levels) - 1``
        bands for `levels`.  Outer boundaries have positive area and holes
        negative; the band's area is the sum of its signed ring areas, equal
        to the area above `lo` minus the area above `hi`.

    Raises
    ------
    ValueError
        If ``lo >= hi``, a level is NaN, or both or neither of (`lo`, `hi`)
        and `levels` are given.
    TypeError
        For a bad image or level type (as for marching_squares).

    Notes
    -----
    See the module docstring.  Cost: one marching squares per level, plus
    O(N) for the rings that run along the border or missing pixels above
    `hi`.

    Examples
    --------
    >>> import numpy as np
    >>> yy, xx = np.mgrid[:9, :9]
    >>> hill = 4.0 - np.hypot(xx - 4, yy - 4)
    >>> band = bands(hill, 1.0, 2.5)
    >>> len(band), band.depth.tolist(), bool(band.signed_areas().sum() > 0)
    (2, [0, 1], True)
    >>> [len(b) for b in bands(hill, levels=[0.0, 1.0, 2.5, 9.0])]
    [2, 2, 1]
    """
    if levels is not None:
        if lo is not None or hi is not None:
            raise ValueError("give either lo and hi, or levels, not both")
        values = _check_levels(levels)
        contours = [
            marching_squares(image, level, interpolate=interpolate, pad=True, saddle=saddle)
            for level in values
        ]
        pixels, invalid = as_image(image)
        return [
            _band(pixels, invalid, contours[k], contours[k + 1]) for k in range(len(values) - 1)
        ]
    if lo is None or hi is None:
        raise ValueError("bands needs lo and hi (or levels=[...])")
    lower, upper = as_iso(lo), as_iso(hi)
    if not lower < upper:
        raise ValueError(f"lo must be below hi, got lo={lo!r} and hi={hi!r}")
    pixels, invalid = as_image(image)
    low = marching_squares(image, lower, interpolate=interpolate, pad=True, saddle=saddle)
    high = marching_squares(image, upper, interpolate=interpolate, pad=True, saddle=saddle)
    return _band(pixels, invalid, low, high)


def _check_levels(levels) -> list[float]:
    try:
        values = [as_iso(level) for level in levels]
    except TypeError:
        raise TypeError(f"levels must be a sequence of real numbers, got {levels!r}") from None
    if len(values) < 2:
        raise ValueError(f"levels needs at least two values, got {list(levels)!r}")
    for a, b in zip(values[:-1], values[1:], strict=True):
        if not a < b:
            raise ValueError(f"levels must be strictly increasing, got {a!r} before {b!r}")
    return values


def _band_cases(values, invalid, lower, upper) -> np.ndarray:
    with np.errstate(invalid="ignore"):
        mask = (values > np.float64(lower)) & (values <= np.float64(upper))
    if invalid is not None:
        mask &= ~invalid
    return cell_cases(mask)


def _band_of(vertices, offsets, pixels, cases, low, high) -> Band:
    """The Band of the given rings, between the results `low` and `high`."""
    closed = np.ones(len(offsets) - 1, dtype=bool)
    return Band(
        vertices, offsets, closed, pixels, cases, low.iso, low.shape, low.saddle, upper=high.iso
    )


def _band(values, invalid, low, high) -> Band:
    """The band between the rings `low` (at lo) and `high` (at hi)."""
    lower, upper = low.iso, high.iso
    shape, saddle = low.shape, low.saddle
    cases = _band_cases(values, invalid, lower, upper)
    if shape[0] < 2 or shape[1] < 2:
        return Band.empty(shape, lower, saddle, cases, upper=upper)
    reverse = reversed_order(high.offsets)
    n_low = len(low.vertices)
    vertices = np.concatenate([low.vertices, high.vertices[reverse]])
    pixels = np.concatenate([low.vertex_pixels, high.vertex_pixels[reverse]])
    offsets = np.concatenate([low.offsets, high.offsets[1:] + n_low])
    if len(vertices) == 0:
        return Band.empty(shape, lower, saddle, cases, upper=upper)

    # Points where a vertex at lo and a vertex at hi coincide: pixel centres
    # above hi next to the border or a missing pixel, pixels exactly at hi
    # there, and (without interpolation) the midpoints of grid edges from
    # below lo to above hi.  All lie on the half-integer lattice.
    lattice, lattice_key = lattice_keys(vertices, shape[1])
    key = np.full(len(vertices), -1, dtype=np.int64)
    key[lattice] = lattice_key
    from_low = lattice < n_low
    common = np.intersect1d(key[lattice[from_low]], key[lattice[~from_low]])
    shared = lattice[np.isin(key[lattice], common)]
    if shared.size == 0:
        return _band_of(vertices, offsets, pixels, cases, low, high)
    successor = successors(offsets)
    with np.errstate(invalid="ignore"):
        inside_low = values > np.float64(lower)
        inside_high = values > np.float64(upper)
    if invalid is not None:
        inside_low &= ~invalid
        inside_high &= ~invalid
    successor = _relink(vertices, successor, shared, key, n_low, inside_low, inside_high)
    # Only the rings through a shared point change: re-glue just those, and
    # keep every other ring as it is.
    lengths = np.diff(offsets)
    ring = ring_of_vertex(offsets)
    touched = np.zeros(lengths.size, dtype=bool)
    touched[ring[shared]] = True
    is_touched = touched[ring]
    order, new_offsets = _glue(successor, np.flatnonzero(is_touched))
    kept = np.flatnonzero(~is_touched)
    order = np.concatenate([kept, order])
    new_offsets = np.concatenate(
        [np.cumsum(np.concatenate([[0], lengths[~touched]])), new_offsets[1:] + kept.size]
    )
    return _band_of(vertices[order], new_offsets, pixels[order], cases, low, high)


def _relink(vertices, successor, shared, key, n_low, inside_low, inside_high) -> np.ndarray:
    """Re-link the rings at the vertices `shared`.

    Vertices ``< n_low`` belong to the rings at lo, the others to the
    reversed rings at hi; `key` names the position of the shared ones;
    `inside_low` and `inside_high` are the masks of the two levels.  Returns
    the new successor array over all vertices, with -2 for the vertices that
    are dropped.

    Every vertex v stands for two edges: the one arriving at it, "in(v)",
    and the one leaving it, "out(v)"; a ring runs in(v) -> out(v).  At a
    shared point the band needs other pairs:

    1. an edge between two shared points that appears at lo and, reversed,
       at hi cancels: both copies go;
    2. an edge arriving at lo and one leaving at hi along the same ray (or
       arriving at hi and leaving at lo) bound a sliver of zero width: they
       are paired, which makes a spike that is then removed;
    3. the edges left without a partner by 1 and 2 at a point are paired by
       angle: each incoming edge takes the first free outgoing edge
       clockwise from the direction it comes from (the one that bounds the
       same wedge of the band);

    and every other vertex keeps its pair.
    """
    n = len(vertices)
    predecessor = np.empty(n, dtype=np.int64)
    predecessor[successor] = np.arange(n)
    is_shared = np.zeros(n, dtype=bool)
    is_shared[shared] = True
    is_low = np.arange(n) < n_low

    # 1. Cancel the edges between two shared points that appear once in each
    #    direction (an edge at lo and the same edge of a reversed ring at hi).
    tails = shared[is_shared[successor[shared]]]
    stride = np.int64(key.max() + 1)
    low_tails, high_tails = tails[is_low[tails]], tails[~is_low[tails]]
    low_edge = key[low_tails] * stride + key[successor[low_tails]]
    high_reversed = key[successor[high_tails]] * stride + key[high_tails]
    common = np.intersect1d(low_edge, high_reversed)
    cancelled = np.concatenate(
        [low_tails[np.isin(low_edge, common)], high_tails[np.isin(high_reversed, common)]]
    )
    out_cut = np.zeros(n, dtype=bool)  # out(v) is cancelled
    out_cut[cancelled] = True
    in_cut = np.zeros(n, dtype=bool)  # in(v) is cancelled
    in_cut[successor[np.flatnonzero(out_cut)]] = True

    # Directions of the surviving edges, seen from the shared point.
    ins = shared[~in_cut[shared]]
    outs = shared[~out_cut[shared]]
    new_successor = successor.copy()
    new_successor[shared[in_cut[shared]]] = -2
    if ins.size == 0:
        return new_successor
    back = vertices[predecessor[ins]] - vertices[ins]
    ahead = vertices[successor[outs]] - vertices[outs]
    in_angle = np.arctan2(back[:, 1], back[:, 0])
    out_angle = np.arctan2(ahead[:, 1], ahead[:, 0])

    # 2. Slivers: an incoming and an outgoing edge of different levels along
    #    the same ray.  (Two edges of one level never run the same way.)
    partner = np.full(n, -1, dtype=np.int64)  # in(v) -> out(partner[v])
    taken = np.zeros(n, dtype=bool)  # out(v) has been given to another in
    angle_rank = np.unique(np.concatenate([in_angle, out_angle]), return_inverse=True)[1]
    ray_in = (key[ins] * 2 * (angle_rank.max() + 2) + 2 * angle_rank[: ins.size]) * 2 + is_low[ins]
    ray_out = (key[outs] * 2 * (angle_rank.max() + 2) + 2 * angle_rank[ins.size :]) * 2 + ~is_low[
        outs
    ]
    order_out = np.argsort(ray_out, kind="stable")
    hit = np.searchsorted(ray_out[order_out], ray_in)
    hit = np.minimum(hit, max(outs.size - 1, 0))
    sliver = np.zeros(ins.size, dtype=bool)
    if outs.size:
        sliver = ray_out[order_out][hit] == ray_in
    sliver_in = ins[sliver]
    sliver_out = outs[order_out[hit[sliver]]]
    partner[sliver_in] = sliver_out
    taken[sliver_out] = True

    # 3. The rest: an in keeps its own out if it survives and is free;
    #    otherwise it is an orphan, paired by angle with the orphan outs.
    keeps = ~sliver & ~out_cut[ins] & ~taken[ins]
    partner[ins[keeps]] = ins[keeps]
    orphan_in = ~sliver & ~keeps
    own_in_free = np.zeros(n, dtype=bool)
    own_in_free[ins[keeps]] = True
    orphan_out = ~taken[outs] & ~own_in_free[outs]
    if orphan_in.sum() != orphan_out.sum():  # pragma: no cover - balanced by construction
        raise RuntimeError("bands: unbalanced edges at a shared point (a bug; please report)")
    if orphan_in.any():
        o_in, o_out = ins[orphan_in], outs[orphan_out]
        groups = np.concatenate([key[o_in], key[o_out]])
        angles = np.concatenate([in_angle[orphan_in], out_angle[orphan_out]])
        is_out = np.concatenate([np.zeros(o_in.size, bool), np.ones(o_out.size, bool)])
        # An incoming and an outgoing edge of one level along the same ray
        # bound a strip of zero width.  Counter-clockwise, the band lies just
        # after an outgoing edge and just before an incoming one, so the two
        # sort (out, in) if the strip is inside the band, else (in, out).  The
        # strip is inside its level iff an end is an inside pixel's centre.
        far = np.concatenate([predecessor[o_in], successor[o_out]])
        near = np.concatenate([o_in, o_out])
        low = is_low[near]
        ends = (vertices[near], vertices[far])
        in_low = _at_either_end(ends, inside_low)
        in_high = _at_either_end(ends, inside_high)
        level_inside = np.where(low, in_low, in_high)
        band_inside = np.where(low, level_inside, ~level_inside)
        tie = np.where(is_out, ~band_inside, band_inside)
        # Sort by (point, angle, tie): the outgoing edge just before an
        # incoming one is then the first one clockwise from it.
        sort = np.lexsort((tie, angles, groups))
        s_group, s_out = groups[sort], is_out[sort]
        position = np.arange(sort.size)
        last_out = np.maximum.accumulate(np.where(s_out, position, -1))
        new_group = np.concatenate([[True], s_group[1:] != s_group[:-1]])
        group_of = np.cumsum(new_group) - 1
        group_start = np.flatnonzero(new_group)
        group_end = np.append(group_start[1:], sort.size) - 1
        in_positions = np.flatnonzero(~s_out)
        candidate = last_out[in_positions]
        wrap = candidate < group_start[group_of[in_positions]]
        candidate[wrap] = last_out[group_end[group_of[in_positions[wrap]]]]
        chosen = o_out[sort[candidate] - o_in.size]
        if np.bincount(chosen - chosen.min()).max() > 1:  # pragma: no cover
            raise RuntimeError("bands: ambiguous re-linking at a shared point (a bug)")
        partner[o_in[sort[in_positions]]] = chosen

    new_successor[ins] = successor[partner[ins]]
    relinked = ins[partner[ins] != ins]
    return _remove_spikes(vertices, new_successor, relinked)


def _at_either_end(ends, inside) -> np.ndarray:
    """Whether either end point of each edge is the centre of an `inside` pixel."""
    near, far = ends
    return at_inside_pixel(near[:, 0], near[:, 1], inside) | at_inside_pixel(
        far[:, 0], far[:, 1], inside
    )


def _remove_spikes(vertices, successor, candidates) -> np.ndarray:
    """Unlink vertices where the ring turns back on itself, and duplicates.

    A vertex is removed when the edge leaving it runs back along the edge
    arriving (a spike of zero width) or when it coincides with the next
    vertex.  Removing one can expose another at its neighbours, so this
    repeats on the neighbours until nothing changes.
    """
    alive = successor >= 0
    predecessor = np.full(len(successor), -1, dtype=np.int64)
    predecessor[successor[alive]] = np.flatnonzero(alive)
    successor = successor.copy()
    candidates = np.unique(candidates)
    while candidates.size:
        candidates = candidates[successor[candidates] >= 0]
        before = predecessor[candidates]
        after = successor[candidates]
        ok = (before >= 0) & (after >= 0) & (before != candidates)
        candidates, before, after = candidates[ok], before[ok], after[ok]
        incoming = vertices[candidates] - vertices[before]
        outgoing = vertices[after] - vertices[candidates]
        cross = incoming[:, 0] * outgoing[:, 1] - incoming[:, 1] * outgoing[:, 0]
        dot = np.einsum("ij,ij->i", incoming, outgoing)
        duplicate = np.all(outgoing == 0, axis=1) | np.all(incoming == 0, axis=1)
        remove = duplicate | ((cross == 0) & (dot < 0))
        # Never remove two neighbours in the same pass.
        victims = candidates[remove]
        if victims.size == 0:
            break
        marked = np.zeros(len(successor), dtype=bool)
        marked[victims] = True
        victims = victims[~marked[predecessor[victims]] | (predecessor[victims] == victims)]
        victims = victims[successor[victims] != victims]
        if victims.size == 0:
            break
        before = predecessor[victims]
        after = successor[victims]
        successor[before] = after
        predecessor[after] = before
        successor[victims] = -2
        predecessor[victims] = -1
        candidates = np.unique(np.concatenate([before, after]))
    return successor


def _glue(successor, subset):
    """Rings through the vertices `subset` of a successor array.

    The successors of `subset` stay within it; -2 marks a dropped vertex.
    """
    alive = subset[successor[subset] >= 0]
    index = np.full(successor.size, -1, dtype=np.int64)
    index[alive] = np.arange(alive.size)
    compact = index[successor[alive]]
    if np.any(compact < 0):  # pragma: no cover - every live vertex is on a cycle
        raise RuntimeError("bands: a ring did not close (a bug; please report)")
    order, offsets = glue_cycles(compact)
    order = alive[order]
    # Drop rings with fewer than three distinct vertices.
    lengths = np.diff(offsets)
    keep = lengths >= 3
    if keep.all():
        return order, offsets
    order = order[keep[ring_of_vertex(offsets)]]
    new_offsets = np.concatenate([[0], np.cumsum(lengths[keep])])
    return order, new_offsets
