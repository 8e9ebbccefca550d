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

from ._chunked import (
    ChunkedCases,
    _checked_array,
    chunked_pixels,
    contour_chunked_levels,
    dask_data,
)
from ._coordinates import image_grid
from ._kernel import contour_levels
from ._kernel.cells import PackedCases
from ._kernel.cleanup import remove_spikes, tidy_rings
from ._kernel.gluing import glue_cycles
from ._kernel.pixels import VertexPixels, centre_pixel_pairs
from ._options import SaddleRule, as_option
from ._rings import (
    at_inside_pixel,
    ranges,
    reversed_order,
    rings_kept,
    successors,
    zero_areas_and_lattice_keys,
)
from ._validation import as_flag, as_image, as_iso, threshold_scalar
from .contours import Band
from .reference.cells import cell_cases

__all__ = ["bands", "Band"]


def bands(image, lo=None, hi=None, *, levels=None, interpolate=True, saddle="mean", x=None, y=None):
    """Filled band(s) of an image: polygons with holes of ``lo < value <= hi``.

    Parameters
    ----------
    image : array_like, shape (H, W)
        As for :func:`marching_squares.marching_squares`; NaN and masked
        pixels belong to no band.  A dask array (also in a DataArray) is
        contoured chunk by chunk, as there, and gives the same bands.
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
    x, y : array_like, optional
        World coordinates of the columns and rows, as for
        :func:`marching_squares.marching_squares` (an xarray DataArray's own
        by default).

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
        If ``lo >= hi``, a level is NaN or too large for a float64, or both
        or neither of (`lo`, `hi`) and `levels` are given.
    TypeError
        For a bad image or level type (as for marching_squares), or an
        `interpolate` that is not True or False.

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
    else:
        if lo is None or hi is None:
            raise ValueError("bands needs lo and hi (or levels=[...])")
        values = [as_iso(lo), as_iso(hi)]
        if not values[0] < values[1]:
            raise ValueError(f"lo must be below hi, got lo={lo!r} and hi={hi!r}")
    rule = as_option(saddle, SaddleRule, "saddle")
    interpolate = as_flag(interpolate, "interpolate")
    lazy = dask_data(image)
    if lazy is not None:  # chunk by chunk: the levels from the chunked engine
        pixels, invalid = chunked_pixels(_checked_array(lazy))
        results = contour_chunked_levels(
            lazy, values, interpolate=interpolate, pad=True, saddle=rule, keep_flat=True
        )
    else:
        pixels, invalid = as_image(image)
        results = None
    grid = image_grid(image, x, y, pixels.shape)
    result = _bands_of_levels(pixels, invalid, values, rule, interpolate, results)
    result = [band._located(grid) for band in result]
    return result if levels is not None else result[0]


def _bands_of_levels(pixels, invalid, levels, rule, interpolate, results=None) -> list[Band]:
    """The bands between consecutive `levels` of checked input.

    Each level is contoured once and bounds two bands, from below as it is
    and from above reversed; only two levels are held at a time, so each
    level's arrays are released before the next band is made.  `results`
    are the levels' closed contours when they are made elsewhere (the
    chunked engine for a dask array, whose `pixels` then read only what
    is indexed).
    """
    width = pixels.shape[1]
    if results is None:
        # The levels keep their rings of zero area: a strip of one level
        # (pixels above hi between missing ones, say) cuts the same strip
        # of the other out of the band.
        results = contour_levels(pixels, invalid, levels, rule, interpolate, True, keep_flat=True)
    results = iter(results)
    low = next(results)
    below = _Rings.of(low, width)
    bands_made = []
    for high in results:
        above = _Rings.of(high, width)
        bands_made.append(_band(pixels, invalid, low, high, below, above.reversed()))
        low, below = high, above
    return bands_made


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


class _Rings:
    """The rings of one level as a band uses them, prepared once per level.

    Position p holds the vertex ``source[p]``, or ``source[index[p]]`` for
    the reversed rings; `offsets` are the ring boundaries.  `lattice` are
    the sorted positions of the vertices on the half-integer lattice
    (:func:`~marching_squares._rings.lattice_keys`) and `lattice_key` their keys; `centre_at` and
    `centre_pixels` the positions of the vertices on a pixel centre and
    their pixel pairs (all a band needs to rebuild ``vertex_pixels``);
    `zero_area` which rings have zero area (found once per level: a ring
    and its reversal have it alike).  A level bounds two bands: from below
    as it is, from above :meth:`reversed`.
    """

    __slots__ = (
        "source",
        "index",
        "offsets",
        "lattice",
        "lattice_key",
        "centre_at",
        "centre_pixels",
        "zero_area",
    )

    def __init__(self, source, index, offsets, lattice, lattice_key, centres, zero_area):
        self.source, self.index, self.offsets = source, index, offsets
        self.lattice, self.lattice_key = lattice, lattice_key
        self.centre_at, self.centre_pixels = centres
        self.zero_area = zero_area

    @classmethod
    def of(cls, result, width) -> _Rings:
        """The rings of a kernel result (a :class:`~marching_squares.Contours`)."""
        zero_area, lattice, lattice_key = zero_areas_and_lattice_keys(
            result.vertices, result.offsets, width
        )
        return cls(
            result.vertices,
            None,
            result.offsets,
            lattice,
            lattice_key,
            centre_pixel_pairs(result),
            zero_area,
        )

    def reversed(self) -> _Rings:
        """The same rings, each run backwards (so outer boundaries become holes)."""
        reverse = reversed_order(self.offsets)  # its own inverse: old position -> new
        lattice = reverse[self.lattice]
        by_position = np.argsort(lattice)
        return _Rings(
            self.source,
            reverse,
            self.offsets,
            lattice[by_position],
            self.lattice_key[by_position],
            (reverse[self.centre_at], self.centre_pixels),
            self.zero_area,
        )

    def __len__(self) -> int:
        return len(self.source)

    def take(self, positions) -> np.ndarray:
        """The vertices at `positions`, (K, 2)."""
        return self.source.take(self._index(positions), axis=0)

    def copy_runs(self, starts, stops, out) -> None:
        """Write the vertices at positions ``start:stop`` of each run, one run
        after another, into `out`: slice by slice when the runs are few or
        long (a band's untouched rings are a few hundred runs of thousands
        of vertices), else with one gather."""
        if starts.size > 64 and len(out) < 256 * starts.size:
            index = self._index(ranges(starts, stops - starts))
            np.take(self.source, index, axis=0, out=out, mode="clip")
            return
        at = 0
        for start, stop in zip(starts.tolist(), stops.tolist(), strict=True):
            if self.index is None:
                out[at : at + stop - start] = self.source[start:stop]
            else:
                np.take(
                    self.source,
                    self.index[start:stop],
                    axis=0,
                    out=out[at : at + stop - start],
                    mode="clip",
                )
            at += stop - start

    def _index(self, positions) -> np.ndarray:
        return positions if self.index is None else self.index.take(positions)


class _AboveLevel:
    """The mask ``values > level`` of valid pixels, read only where indexed.

    ``mask[rows, cols]`` is what ``(values > level) & ~invalid`` holds there:
    the re-linking asks about a few pixels, so no image-sized mask is made.
    """

    def __init__(self, values, invalid, level):
        self.values, self.invalid = values, invalid
        self.level = threshold_scalar(values.dtype, level)

    def __getitem__(self, index) -> np.ndarray:
        with np.errstate(invalid="ignore"):
            above = np.asarray(self.values[index] > self.level)
        if self.invalid is not None:
            above &= ~self.invalid[index]
        return above


def _band_cases(values, invalid, lower, upper) -> np.ndarray:
    with np.errstate(invalid="ignore"):
        low, high = threshold_scalar(values.dtype, lower), threshold_scalar(values.dtype, upper)
        mask = (values > low) & (values <= high)
    if invalid is not None:
        mask &= ~invalid
    return cell_cases(mask)


def _lazy_band_cases(values, invalid, low, high):
    """The band's cases: built on first use from the two levels' packed masks
    when the kernel made them, else computed now from the image."""
    low_cases, high_cases = low._cases, high._cases
    if isinstance(low_cases, PackedCases) and isinstance(high_cases, PackedCases):
        return low_cases.without(high_cases)
    if isinstance(low_cases, ChunkedCases) and isinstance(high_cases, ChunkedCases):
        return low_cases.without(high_cases)
    return _band_cases(values, invalid, low.iso, high.iso)


def _band_of(
    vertices, offsets, centres, cases, low, high, above_high, head_zero, relinked_from=None
) -> Band:
    """The Band of the given rings, between the results `low` and `high`.

    `centres` are the positions and pixel pairs of its vertices on a pixel
    centre, from which ``vertex_pixels`` is built if it is asked for.  The
    rings from vertex `relinked_from` on (default: none) were re-linked from
    both levels and are tidied (:func:`~marching_squares._kernel.cleanup.tidy_rings`):
    the two levels' vertices can coincide after rounding, which must leave
    no repeated vertex, spike or collapsed ring.  The rings before it are
    one level's rings as the kernel made them, which keep the polygon
    contract already; of them only those of zero area (`head_zero`, one
    flag per ring) are dropped.  `above_high` (an :class:`_AboveLevel` at
    hi) says which of the centres are pixels above hi, for the nesting.
    """
    start = len(vertices) if relinked_from is None else relinked_from
    keep, offsets = _tidied(vertices, offsets, start, head_zero)
    if keep is not None:
        position, pairs = centres
        new_position = np.cumsum(keep) - 1
        survives = keep[position]
        vertices = vertices[keep]
        centres = new_position[position[survives]], pairs[survives]
    closed = np.ones(len(offsets) - 1, dtype=bool)
    pixels = VertexPixels(vertices, *centres, low.shape[1])  # type: ignore[call-arg]
    return Band(
        vertices,
        offsets,
        closed,
        pixels,
        cases,
        low.iso,
        low.shape,
        low.saddle,
        upper=high.iso,
        centres_above_upper=_centres_above(vertices[centres[0]], above_high, low.shape[1]),
        _copy=False,
    )


def _centres_above(points, above, width) -> np.ndarray:
    """Flat indices of the pixels whose centres are `points` and lie above a level."""
    if points.size == 0:
        return np.zeros(0, np.int64)
    hit = points[at_inside_pixel(points[:, 0], points[:, 1], above)].astype(np.int64)
    return np.unique(hit[:, 1] * width + hit[:, 0])


def _tidied(vertices, offsets, start, head_zero):
    """``tidy_rings`` for the rings from vertex `start` on; before it, the
    rings flagged in `head_zero` dropped.

    Returns ``(keep, offsets)`` as :func:`tidy_rings` does (keep None if
    every vertex stays).
    """
    first = int(np.searchsorted(offsets, start))
    head = offsets[: first + 1]
    head_counts = np.diff(head)
    # Zero-area rings (strips along missing pixels, slits of at-iso pixels).
    head_counts[head_zero] = 0
    head_keep = np.repeat(head_counts > 0, np.diff(head))
    tail_keep, tail_counts = None, np.diff(offsets[first:])
    if start < len(vertices):
        tail_keep, tail_offsets = tidy_rings(vertices[start:], offsets[first:] - start)
        if tail_keep is not None:
            tail_counts = np.diff(tail_offsets)
    if tail_keep is None and head_keep.all():
        return None, offsets
    if tail_keep is None:
        tail_keep = np.ones(len(vertices) - start, dtype=bool)
    counts = np.concatenate([head_counts, tail_counts])
    counts = counts[counts > 0]
    keep = np.concatenate([head_keep, tail_keep])
    return keep, np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)


def _band(values, invalid, low, high, below, above) -> Band:
    """The band between the results `low` (at lo) and `high` (at hi).

    `below` are the rings of `low` and `above` the reversed rings of `high`
    (:class:`_Rings`); the band's boundary is both, re-linked where they
    share points.
    """
    lower, upper = low.iso, high.iso
    shape, saddle = low.shape, low.saddle
    cases = _lazy_band_cases(values, invalid, low, high)
    if shape[0] < 2 or shape[1] < 2:
        return Band.empty(shape, lower, saddle, cases, upper=upper)
    n_low = len(below)
    if n_low + len(above) == 0:
        return Band.empty(shape, lower, saddle, cases, upper=upper)
    above_high = _AboveLevel(values, invalid, upper)
    # Points where a vertex at lo and a vertex at hi coincide: pixel centres
    # above hi next to the border or a missing pixel, pixels exactly at hi
    # there, and (without interpolation) the midpoints of grid edges from
    # below lo to above hi.  All lie on the half-integer lattice.
    common = np.intersect1d(below.lattice_key, above.lattice_key)
    shared_below = np.isin(below.lattice_key, common)
    shared_above = np.isin(above.lattice_key, common)
    if not (shared_below.any() or shared_above.any()):
        vertices = np.empty((n_low + len(above), 2))
        for rings, out in ((below, vertices[:n_low]), (above, vertices[n_low:])):
            rings.copy_runs(np.array([0]), np.array([len(rings)]), out)
        offsets = np.concatenate([below.offsets, above.offsets[1:] + n_low])
        centres = (
            np.concatenate([below.centre_at, above.centre_at + n_low]),
            np.concatenate([below.centre_pixels, above.centre_pixels]),
        )
        head_zero = np.concatenate([below.zero_area, above.zero_area])
        return _band_of(vertices, offsets, centres, cases, low, high, above_high, head_zero)
    inside = _AboveLevel(values, invalid, lower), above_high
    sides = (
        _Side(below, below.lattice[shared_below], below.lattice_key[shared_below]),
        _Side(above, above.lattice[shared_above], above.lattice_key[shared_above]),
    )
    vertices, offsets, centres = _relinked_rings(sides, inside)
    relinked_from = sides[0].kept_count + sides[1].kept_count
    head_zero = np.concatenate([side.rings.zero_area[~side.touched] for side in sides])
    return _band_of(
        vertices, offsets, centres, cases, low, high, above_high, head_zero, relinked_from
    )


class _Side:
    """One side of a band (the rings at lo, or the reversed rings at hi),
    split into the rings through a shared point ("touched") and the others.

    `shared` are the positions of the shared points among the `rings`
    (sorted) and `keys` their lattice keys.
    """

    def __init__(self, rings, shared, keys):
        self.rings, self.shared, self.keys = rings, shared, keys
        offsets = rings.offsets
        self.lengths = np.diff(offsets)
        self.touched = np.zeros(self.lengths.size, dtype=bool)
        self.touched[np.searchsorted(offsets, shared, side="right") - 1] = True
        touched_rings = np.flatnonzero(self.touched)
        # The positions of the touched rings' vertices, in order.
        self.taken = ranges(offsets[touched_rings], self.lengths[touched_rings])
        # The untouched rings, as runs of positions between touched rings.
        starts = np.concatenate([[0], offsets[touched_rings + 1]])
        stops = np.concatenate([offsets[touched_rings], [offsets[-1]]])
        nonempty = stops > starts
        self.kept_starts, self.kept_stops = starts[nonempty], stops[nonempty]
        self.kept_lengths = self.lengths[~self.touched]
        self.kept_count = int(offsets[-1]) - self.taken.size

    def kept_centres(self, shift) -> tuple[np.ndarray, np.ndarray]:
        """Positions (plus `shift`) and pixel pairs of the untouched rings' centres."""
        centre_at, pairs = self.rings.centre_at, self.rings.centre_pixels
        ring = np.searchsorted(self.rings.offsets, centre_at, side="right") - 1
        keep = ~self.touched[ring]
        removed = np.where(self.touched, self.lengths, 0)
        removed_before = np.cumsum(removed) - removed
        position = centre_at[keep] - removed_before[ring[keep]] + shift
        return position, pairs[keep]

    def touched_centres(self, shift) -> tuple[np.ndarray, np.ndarray]:
        """Positions among the touched vertices (plus `shift`) and pairs of their centres."""
        centre_at, pairs = self.rings.centre_at, self.rings.centre_pixels
        at = np.minimum(np.searchsorted(self.taken, centre_at), max(self.taken.size - 1, 0))
        hit = self.taken[at] == centre_at if self.taken.size else np.zeros(centre_at.size, bool)
        return at[hit] + shift, pairs[hit]


def _relinked_rings(sides, inside):
    """The band's rings when the two sides share points: the untouched rings
    of both as they are, then the touched ones re-linked (:func:`_relink`)
    and glued again.  Returns ``(vertices, offsets, centres)``."""
    below, above = sides
    n_low = below.taken.size
    vertices = np.concatenate([below.rings.take(below.taken), above.rings.take(above.taken)])
    offsets = np.zeros(below.touched.sum() + above.touched.sum() + 1, dtype=np.int64)
    np.cumsum(
        np.concatenate([below.lengths[below.touched], above.lengths[above.touched]]),
        out=offsets[1:],
    )
    shared = np.concatenate(
        [
            np.searchsorted(below.taken, below.shared),
            n_low + np.searchsorted(above.taken, above.shared),
        ]
    )
    key = np.full(len(vertices), -1, dtype=np.int64)
    key[shared] = np.concatenate([below.keys, above.keys])
    successor = _relink(vertices, successors(offsets), shared, key, n_low, *inside)
    order, glued_offsets = _glue(successor)
    kept = below.kept_count + above.kept_count
    out_vertices = np.empty((kept + order.size, 2))
    below.rings.copy_runs(below.kept_starts, below.kept_stops, out_vertices[: below.kept_count])
    above.rings.copy_runs(
        above.kept_starts, above.kept_stops, out_vertices[below.kept_count : kept]
    )
    np.take(vertices, order, axis=0, out=out_vertices[kept:], mode="clip")
    out_offsets = np.concatenate(
        [
            np.cumsum(np.concatenate([[0], below.kept_lengths, above.kept_lengths])),
            glued_offsets[1:] + kept,
        ]
    )
    return out_vertices, out_offsets, _relinked_centres(sides, order, kept)


def _relinked_centres(sides, order, kept):
    """Positions and pixel pairs of the band's vertices on a pixel centre."""
    below, above = sides
    new_position = np.full(below.taken.size + above.taken.size, -1, dtype=np.int64)
    new_position[order] = np.arange(order.size) + kept
    parts = [
        below.kept_centres(0),
        above.kept_centres(below.kept_count),
        below.touched_centres(0),
        above.touched_centres(below.taken.size),
    ]
    positions = np.concatenate([parts[0][0], parts[1][0]] + [new_position[p] for p, _ in parts[2:]])
    pairs = np.concatenate([pairs for _, pairs in parts])
    survives = positions >= 0
    return positions[survives], pairs[survives]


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

    # 3. The rest: an in keeps its own out if it survives and is free, and
    #    if its point is not the centre of a pixel above hi; otherwise it is
    #    an orphan, paired by angle with the orphan outs.  Such a pixel lies
    #    in the region above hi with a neighbourhood, so every pass of a
    #    ring through its centre bounds a wedge of its own: the passes only
    #    meet there because vertices at hi were rounded onto the centre (or
    #    the stretch of border that they cut out of the band collapsed).
    keeps = (
        ~sliver
        & ~out_cut[ins]
        & ~taken[ins]
        & ~at_inside_pixel(vertices[ins, 0], vertices[ins, 1], inside_high)
    )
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
        s_group = groups[sort]
        position = np.arange(sort.size)
        new_group = np.concatenate([[True], s_group[1:] != s_group[:-1]])
        group_of = np.cumsum(new_group) - 1
        group_start = np.flatnonzero(new_group)
        group_end = np.append(group_start[1:], sort.size) - 1
        _alternate_strips(sort, angles, is_out, group_of, group_start, group_end)
        s_out = is_out[sort]
        last_out = np.maximum.accumulate(np.where(s_out, position, -1))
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
    return remove_spikes(vertices, new_successor, relinked)


def _alternate_strips(sort, angles, is_out, group_of, group_start, group_end) -> None:
    """Order each strip's two edges at a shared point so that ins and outs alternate.

    `sort` orders the orphan edges by (point, angle, tie); `group_of`,
    `group_start` and `group_end` give each sorted place's point and the
    places where the points' runs start and end.  Counter-clockwise around
    a point the band lies after each outgoing edge and before the next
    incoming one, so the edges alternate.  An incoming and an outgoing edge
    along the same ray (a strip of zero width) may sort either way by their
    tie key, which reads the strip's own ends; where the strip lies within
    a wedge of the band (its ends rounded together with the band's other
    vertices) that key is wrong, and the edge before the pair says the
    right order: after an outgoing edge the pair must sort (in, out), after
    an incoming one (out, in).  Swaps the pairs in `sort` in place.
    """
    if sort.size < 3:
        return
    s_group, s_angle, s_out = group_of, angles[sort], is_out[sort]
    same = (s_group[1:] == s_group[:-1]) & (s_angle[1:] == s_angle[:-1])
    # Places k where exactly the two edges k, k + 1 share their ray, one in and one out.
    alone = same & np.concatenate([[True], ~same[:-1]]) & np.concatenate([~same[1:], [True]])
    pair = np.flatnonzero(alone & (s_out[1:] != s_out[:-1]))
    if pair.size == 0:
        return
    in_pair = np.zeros(sort.size, dtype=bool)
    in_pair[pair] = in_pair[pair + 1] = True
    position = np.arange(sort.size)
    last_free = np.maximum.accumulate(np.where(in_pair, -1, position))
    start, end = group_start[s_group[pair]], group_end[s_group[pair]]
    before = last_free[np.maximum(pair - 1, 0)]
    wrap = (pair == 0) | (before < start)
    before[wrap] = last_free[end[wrap]]  # cyclically: the last free edge of the point
    known = before >= start
    swap = known & (s_out[np.maximum(before, 0)] == s_out[pair])
    at = pair[swap]
    sort[at], sort[at + 1] = sort[at + 1], sort[at].copy()


def _at_either_end(ends, inside) -> np.ndarray:
    """Whether either end point of each edge is the centre of an `inside` pixel."""
    near, far = ends
    return at_inside_pixel(near[:, 0], near[:, 1], inside) | at_inside_pixel(
        far[:, 0], far[:, 1], inside
    )


def _glue_runs(successor):
    """:func:`~marching_squares._kernel.gluing.glue_cycles` of a permutation,
    every vertex a start candidate, computed on its runs ``v -> v + 1 -> ...``."""
    n = successor.size
    if n == 0:
        return glue_cycles(successor)
    run_start = np.ones(n, dtype=bool)
    np.not_equal(successor[:-1], np.arange(1, n), out=run_start[1:])
    first = np.flatnonzero(run_start)
    last = np.append(first[1:], n) - 1
    run_of = np.cumsum(run_start) - 1
    run_order, run_offsets = glue_cycles(run_of.take(successor.take(last)))
    lengths = (last - first + 1).take(run_order)
    order = ranges(first.take(run_order), lengths)
    ends = np.zeros(lengths.size + 1, dtype=np.int64)
    np.cumsum(lengths, out=ends[1:])
    return order, ends.take(run_offsets)


def _glue(successor):
    """The rings of a successor array in which -2 marks a dropped vertex.

    The rings start at their smallest vertex and come in the order of those
    vertices, as :func:`~marching_squares._kernel.gluing.glue_cycles` orders
    them when every vertex may start a ring.  The re-linking changes few
    successors: most vertices are followed by the next position, so the
    array falls into long runs of consecutive positions.  Only the runs are
    traversed (a run's first vertex is the only one that can be a ring's
    smallest) and then expanded back into vertices.
    """
    alive = np.flatnonzero(successor >= 0)
    index = np.full(successor.size, -1, dtype=np.int64)
    index[alive] = np.arange(alive.size)
    compact = index[successor[alive]]
    if np.any(compact < 0):  # pragma: no cover - every live vertex is on a cycle
        raise RuntimeError("bands: a ring did not close (a bug; please report)")
    order, offsets = _glue_runs(compact)
    order = alive[order]
    # Drop rings with fewer than three distinct vertices.
    lengths = np.diff(offsets)
    keep = lengths >= 3
    if keep.all():
        return order, offsets
    on_kept, kept_offsets = rings_kept(offsets, keep)
    return order[on_kept], kept_offsets
