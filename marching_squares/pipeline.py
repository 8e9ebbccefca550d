"""The marching squares pipeline: it only composes the steps."""

from __future__ import annotations

import numpy as np

from . import case_table
from ._options import SaddleRule, as_option
from ._validation import as_image, as_iso
from .border import padded_inside, split_at_border
from .contours import Contours
from .dual_grid import cases_at, cell_cases, crossed_cells
from .gluing import glue_rings, link_cell_edges
from .interpolation import edge_fraction
from .saddles import resolve_saddles

__all__ = ["marching_squares"]

_FROM_SIDE, _TO_SIDE = case_table.segment_tables()


def marching_squares(image, iso, *, interpolate=True, pad=True, saddle="mean") -> Contours:
    """Extract the iso contours of a 2-D image as oriented polygons.

    Parameters
    ----------
    image : array_like, shape (H, W)
        Real 2-D data: bool, any integer or floating dtype, a masked array,
        or nested lists.  It is never modified.
    iso : float
        The iso value.  Pixels with a value strictly above it are inside.
    interpolate : bool, optional
        Place each vertex where the linear interpolant along its grid edge
        equals `iso` (default).  If False, use the edge midpoints.
    pad : bool, optional
        If True (default), every ring is closed: where a shape reaches the
        image border, or a NaN or masked pixel, its ring runs through the
        centres of the outermost valid pixels.  If False, such rings are cut
        open at the border, as scikit-image returns them.
    saddle : {"mean", "separate", "join", "asymptotic"}, optional
        How the saddle cases 5 and 10 are resolved; see
        :mod:`marching_squares.saddles`.

    Returns
    -------
    Contours
        The rings, their vertices and the case number of every cell.

    Raises
    ------
    TypeError
        If `image` is complex or not numeric, or `iso` is not a number.
    ValueError
        If `image` is not 2-D, `iso` is NaN or not a scalar, or `saddle`
        names no rule.

    Notes
    -----
    The polygon contract:

    * Coordinates are (x, y) = (column, row) with pixel centres at integers,
      so ``image[r, c]`` sits at (c, r).  No vertex leaves the image extent
      [0, W - 1] x [0, H - 1]; every vertex lies on the grid edge between the
      two pixels named in ``vertex_pixels``.
    * The inside is ``image > iso``; NaN, masked pixels and -inf are outside,
      +inf is inside.  Coordinates are always finite.
    * Orientation: the inside lies to the left of every edge in the (x, y)
      frame.  Outer boundaries have positive signed area, holes negative,
      as GeoJSON and shapely expect.  On screen with row 0 at the top the y
      axis points down, which mirrors the picture: outer boundaries then
      look clockwise.
    * With ``pad=True`` every ring is closed, and the rings together cover
      exactly the region that contourpy's ``filled(iso, inf)`` covers (for
      ``saddle="mean"``).
    * Saddle cells follow `saddle`; a saddle cell with a NaN or masked corner
      is always kept separate.
    * Values exactly at iso put vertices exactly on pixel centres; repeated
      consecutive vertices are merged and rings with fewer than three
      distinct vertices are dropped.

    Case numbers follow the blog post this project grew from: for the cell
    with upper-left pixel (r, c), the corners A = (r + 1, c), B = (r + 1, c + 1),
    C = (r, c + 1) and D = (r, c) add 1, 2, 4 and 8 when they are at or below
    iso.  (Wikipedia's numbering is the complement, 15 - k.)

    The cost is O(H W) time and memory, with no Python loop over cells,
    edges or vertices.

    References
    ----------
    .. [1] W. E. Lorensen and H. E. Cline, "Marching cubes: a high resolution
       3D surface construction algorithm", SIGGRAPH 1987.
    .. [2] G. M. Nielson and B. Hamann, "The asymptotic decider: resolving
       the ambiguity in marching cubes", IEEE Visualization 1991.

    Examples
    --------
    >>> import numpy as np
    >>> image = np.zeros((4, 4)); image[1:3, 1:3] = 1.0
    >>> c = marching_squares(image, 0.5)
    >>> len(c), c.signed_areas()
    (1, array([3.5]))
    >>> c.vertices[:3]
    array([[0.5, 1. ],
           [1. , 0.5],
           [2. , 0.5]])
    """
    values, invalid = as_image(image)
    iso = as_iso(iso)
    rule = as_option(saddle, SaddleRule, "saddle")
    height, width = values.shape
    if height < 2 or width < 2:
        return Contours.empty(values.shape, iso, rule.value)
    values = np.ascontiguousarray(values)
    flat_values = values.reshape(-1)

    # Step 1: threshold into a mask padded with one ring of outside pixels.
    inside = padded_inside(values, iso, invalid)
    padded_width = width + 2
    flat_inside = inside.reshape(-1)
    real_inside = inside[1:-1, 1:-1].view(bool)
    lazy_cases = _LazyCases(real_inside)

    # Step 2: the dual grid.  Only the crossed cells are needed, named by
    # the padded flat index of their upper-left corner D.
    cells = crossed_cells(inside)
    if cells.size == 0:
        return Contours.empty(values.shape, iso, rule.value, lazy_cases)
    kase = cases_at(inside, cells)

    # Saddles: decide cases 5 and 10 from the corner values.  Saddle cells
    # never touch the padding, so all four corners are real pixels.
    saddle_at = np.flatnonzero((kase == 5) | (kase == 10))
    joined = np.zeros(cells.size, dtype=np.uint8)
    if saddle_at.size:
        row, col = np.divmod(cells[saddle_at], padded_width)
        corner_d = (row - 1) * width + (col - 1)  # unpadded flat index of D
        corner = [corner_d + width, corner_d + width + 1, corner_d + 1, corner_d]  # A B C D
        corner_values = []
        for flat in corner:
            vals = flat_values[flat].astype(np.float64)
            if invalid is not None:
                vals[invalid.reshape(-1)[flat]] = np.nan
            corner_values.append(vals)
        joined[saddle_at] = resolve_saddles(kase[saddle_at], *corner_values, iso, rule)

    # Step 3: oriented edges from the case table: slot 0 of every crossed
    # cell, then slot 1 of the saddle cells.
    from_side = _FROM_SIDE[kase, joined, 0]
    to_side = _TO_SIDE[kase, joined, 0]
    saddle_kase, saddle_joined = kase[saddle_at], joined[saddle_at]
    second_from = _FROM_SIDE[saddle_kase, saddle_joined, 1]
    second_to = _TO_SIDE[saddle_kase, saddle_joined, 1]

    # Step 5 (before 4, so that vertices are computed in ring order): link
    # every edge to the next one and glue the rings.
    successor = link_cell_edges(
        cells, kase, from_side, to_side, saddle_at, second_from, second_to, padded_width
    )
    order, offsets, _ = glue_rings(successor)

    # Step 4: each vertex lies on the grid edge that its edge starts from.
    cell = cells[np.concatenate([np.arange(cells.size), saddle_at])[order]]
    side = np.concatenate([from_side, second_from])[order].astype(np.intp)
    # The grid edge's two pixels, from corner D: bottom A-B, right C-B,
    # top D-C, left D-A (padded flat indices).
    w = padded_width
    first = cell + np.array([w, 1, 0, 0])[side]
    last = cell + np.array([w + 1, w + 1, 1, w])[side]
    first_in = flat_inside[first].view(bool)
    pixel_in = np.where(first_in, first, last)
    pixel_out = np.where(first_in, last, first)
    row_out, col_out = np.divmod(pixel_out, padded_width)
    row_out -= 1  # unpadded coordinates from here on
    col_out -= 1
    horizontal = (side & 1) == 0  # bottom and top sides are horizontal grid edges
    towards = np.where(pixel_in > pixel_out, 1, -1)  # +1: right or down
    out_is_real = (row_out >= 0) & (row_out < height) & (col_out >= 0) & (col_out < width)
    flat_out = row_out * width + col_out
    flat_in = flat_out + towards * np.where(horizontal, 1, width)
    value_in = flat_values.take(flat_in).astype(np.float64, copy=False)
    border = np.flatnonzero(~out_is_real)
    flat_out[border] = flat_in[border]
    value_out = flat_values.take(flat_out).astype(np.float64, copy=False)
    if border.size:
        value_out[border] = np.nan  # padding: the vertex goes on the valid pixel
    if invalid is not None:
        value_out[invalid.reshape(-1)[flat_out]] = np.nan
    t = edge_fraction(value_out, value_in, iso, interpolate=interpolate)
    shift = t * towards
    vertices = np.empty((t.size, 2))
    vertices[:, 0] = np.where(horizontal, col_out + shift, col_out)
    vertices[:, 1] = np.where(horizontal, row_out, row_out + shift)

    # Border: with pad=False the rings are cut open where they follow padding.
    if pad:
        closed = np.ones(offsets.size - 1, dtype=bool)
    else:
        index, offsets, closed = split_at_border(offsets, ~out_is_real)
        vertices, flat_in, flat_out = vertices[index], flat_in[index], flat_out[index]

    vertices, flat_in, flat_out, offsets, closed = _clean_rings(
        vertices, flat_in, flat_out, offsets, closed, width
    )
    return Contours(
        vertices, offsets, closed, _LazyPixels(flat_in, flat_out), lazy_cases,
        iso, values.shape, rule.value,
    )


class _LazyCases:
    """Computes the cases of all real cells only when they are asked for."""

    def __init__(self, real_inside):
        self.real_inside = real_inside

    def __call__(self):
        return cell_cases(self.real_inside)


class _LazyPixels:
    """Builds ``vertex_pixels`` from the two flat pixel indices on demand."""

    def __init__(self, flat_in, flat_out):
        self.flat_in, self.flat_out = flat_in, flat_out

    def __call__(self):
        pixels = np.empty((self.flat_in.size, 2), dtype=np.int64)
        np.minimum(self.flat_in, self.flat_out, out=pixels[:, 0])
        np.maximum(self.flat_in, self.flat_out, out=pixels[:, 1])
        return pixels


def _clean_rings(vertices, flat_in, flat_out, offsets, closed, width):
    """Merge consecutive coincident vertices and drop collapsed rings.

    Two vertices can only coincide on a pixel centre (values equal to iso,
    border closure, missing pixels): distinct grid edges have disjoint
    interiors.  So only the vertices whose coordinates are both integers are
    examined, and each is identified by its pixel.  Closed rings need three
    distinct vertices, open chains two.
    """
    n = len(vertices)
    if n == 0:
        return vertices, flat_in, flat_out, offsets, closed
    x, y = vertices[:, 0], vertices[:, 1]
    on_centre = (x == np.rint(x)) & (y == np.rint(y))
    candidates = np.flatnonzero(on_centre)
    if candidates.size == 0:
        return vertices, flat_in, flat_out, offsets, closed

    def centre_pixel(index):
        return np.rint(y[index]).astype(np.int64) * width + np.rint(x[index]).astype(np.int64)

    lengths = np.diff(offsets)
    ring = np.searchsorted(offsets, candidates, side="right") - 1
    is_start = candidates == offsets[ring]
    previous = np.where(is_start, offsets[ring + 1] - 1, candidates - 1)
    has_previous = ~is_start | closed[ring]
    pixel = centre_pixel(candidates)
    duplicate = has_previous & on_centre[previous] & (pixel == centre_pixel(previous))

    # Distinct points per ring: vertices off pixel centres are all distinct;
    # count the distinct centres only where that could matter.
    need = np.where(closed, 3, 2)
    centre_count = np.bincount(ring, minlength=lengths.size)
    off_centre = lengths - centre_count
    suspect = (off_centre < need) & (centre_count > 0)
    alive = (off_centre >= need) | suspect
    if suspect.any():
        pick = suspect[ring] & ~duplicate
        key = np.unique(ring[pick] * (np.int64(width) * (int(y.max()) + 2)) + pixel[pick])
        distinct_ring = key // (np.int64(width) * (int(y.max()) + 2))
        distinct = off_centre + np.bincount(distinct_ring, minlength=lengths.size)
        alive &= distinct >= need
    if not duplicate.any() and alive.all():
        return vertices, flat_in, flat_out, offsets, closed

    # Removed: the duplicates, and every vertex of a collapsed ring.  Their
    # number is usually tiny, so the kept vertices are copied as blocks.
    dead = np.flatnonzero(~alive)
    duplicate &= alive[ring]  # a collapsed ring goes whole
    removed_per_ring = np.bincount(ring[duplicate], minlength=lengths.size)
    removed_per_ring[dead] = lengths[dead]
    new_lengths = (lengths - removed_per_ring)[alive]
    new_offsets = np.zeros(new_lengths.size + 1, dtype=np.int64)
    np.cumsum(new_lengths, out=new_offsets[1:])
    # Removed positions as sorted half-open intervals [start, stop).
    starts = np.concatenate([candidates[duplicate], offsets[dead]])
    stops = np.concatenate([candidates[duplicate] + 1, offsets[dead + 1]])
    by_start = np.argsort(starts, kind="stable")
    kept = _complement_intervals(starts[by_start], stops[by_start], n)
    return (
        _take_intervals(vertices, kept), _take_intervals(flat_in, kept),
        _take_intervals(flat_out, kept), new_offsets, closed[alive],
    )


def _complement_intervals(starts, stops, n):
    """Kept [start, stop) blocks of 0..n once the given intervals are removed."""
    kept_starts = np.concatenate([[0], stops])
    kept_stops = np.concatenate([starts, [n]])
    nonempty = kept_stops > kept_starts
    return kept_starts[nonempty], kept_stops[nonempty]


def _take_intervals(array, blocks):
    """Concatenate ``array[a:b]`` for the kept blocks.

    Few blocks are copied slice by slice (cheaper than a full boolean mask);
    many are gathered with one mask.
    """
    starts, stops = blocks
    if starts.size <= 64:
        pieces = zip(starts.tolist(), stops.tolist(), strict=True)
        return np.concatenate([array[a:b] for a, b in pieces])
    mask = np.zeros(len(array) + 1, dtype=np.int8)
    np.add.at(mask, starts, 1)
    np.add.at(mask, stops, -1)
    return array[np.cumsum(mask[:-1]).astype(bool)]
