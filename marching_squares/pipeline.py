"""The marching squares pipeline: it only composes the steps."""

from __future__ import annotations

import numpy as np

from . import case_table
from ._options import SaddleRule, as_option
from ._validation import as_image, as_iso
from .border import padded_inside, split_at_border
from .case_table import BOTTOM, RIGHT
from .contours import Contours
from .dual_grid import cases_at, cell_cases, crossed_cells
from .gluing import _glue_cycles, link_cell_edges
from .interpolation import edge_fraction
from .saddles import resolve_saddles

__all__ = ["marching_squares", "traced_marching_squares", "STEPS"]

_EDGES = case_table.edge_lookup()
#: Edges between a cell's bottom and right sides.  Every ring has one: in the
#: ring's top row of cells, its leftmost cell can be left neither through the
#: top nor through the left side.  They seed the ring traversal.
_RING_SEED = ((_EDGES["from_side"] == BOTTOM) & (_EDGES["to_side"] == RIGHT)) | (
    (_EDGES["from_side"] == RIGHT) & (_EDGES["to_side"] == BOTTOM)
)


#: The steps of the pipeline, in order; :func:`traced_marching_squares`
#: reports the end of each.
STEPS = (
    "check input",  # as_image, as_iso, the saddle rule
    "threshold",  # padded_inside: values > iso into a padded mask
    "crossed cells",  # crossed_cells: cells whose corners disagree
    "cases",  # cases_at: case numbers of the crossed cells
    "saddles",  # resolve_saddles on cases 5 and 10
    "case table",  # oriented edges of every crossed cell
    "link edges",  # link_cell_edges: the successor of every edge
    "glue rings",  # the cycles of the successor array
    "interpolation",  # edge_fraction and the vertex coordinates
    "border",  # pad=False: cut the rings open at the border
    "clean up",  # merge coincident vertices, drop collapsed rings
    "ring order",  # gather the vertices ring after ring, build Contours
)


def _no_step(name: str) -> None:
    pass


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
    return traced_marching_squares(
        image, iso, interpolate=interpolate, pad=pad, saddle=saddle, on_step=_no_step
    )


def traced_marching_squares(
    image, iso, *, interpolate=True, pad=True, saddle="mean", on_step=_no_step
) -> Contours:
    """:func:`marching_squares`, calling ``on_step(name)`` after each step.

    The names are those of :data:`STEPS`, in that order; a step with nothing
    to do still reports.  An image that the contour does not cross returns
    early, after "crossed cells".  This is how the tutorial times the steps
    (:func:`marching_squares.widgets.performance.step_times`) without a
    second copy of the pipeline.

    Examples
    --------
    >>> seen = []
    >>> _ = traced_marching_squares([[0, 1], [1, 1]], 0.5, on_step=seen.append)
    >>> seen[:3]
    ['check input', 'threshold', 'crossed cells']
    """
    values, invalid = as_image(image)
    iso = as_iso(iso)
    rule = as_option(saddle, SaddleRule, "saddle")
    height, width = values.shape
    if height < 2 or width < 2:
        return Contours.empty(values.shape, iso, rule.value)
    values = np.ascontiguousarray(values)
    flat_values = values.reshape(-1)
    on_step("check input")

    # Step 1: threshold into a mask padded with one ring of outside pixels.
    inside = padded_inside(values, iso, invalid)
    padded_width = width + 2
    real_inside = inside[1:-1, 1:-1].view(bool)
    lazy_cases = _LazyCases(real_inside)
    on_step("threshold")

    # Step 2: the dual grid.  Only the crossed cells are needed, named by
    # the padded flat index of their upper-left corner D.
    cells = crossed_cells(inside)
    on_step("crossed cells")
    if cells.size == 0:
        return Contours.empty(values.shape, iso, rule.value, cases=lazy_cases)
    kase = cases_at(inside, cells)
    on_step("cases")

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
    on_step("saddles")

    # Step 3: oriented edges from the case table.  Edge e is slot 0 of
    # crossed cell e, and edge K + s is slot 1 of saddle cell s.
    slot0 = (kase * np.uint8(2) + joined) * np.uint8(2)
    entry = np.concatenate([slot0, slot0[saddle_at] + np.uint8(1)])  # table index
    edge_cell = np.concatenate([cells, cells[saddle_at]])
    from_side = _EDGES["from_side"].take(entry)
    to_side = _EDGES["to_side"].take(entry)
    on_step("case table")

    # Step 3b and 5: link every edge to the next one and glue the rings.
    successor = link_cell_edges(edge_cell, cells, to_side, from_side, padded_width)
    on_step("link edges")
    order, offsets = _glue_cycles(successor, np.flatnonzero(_RING_SEED.take(entry)))
    on_step("glue rings")

    # Step 4: the vertex of each edge lies on the grid edge it starts from,
    # between that side's outside corner and its inside corner.
    out_row, out_col = np.divmod(edge_cell, padded_width)
    out_row += _EDGES["out_row"].take(entry) - 1  # unpadded from here on
    out_col += _EDGES["out_col"].take(entry) - 1
    step_row = _EDGES["in_drow"].take(entry)
    step_col = _EDGES["in_dcol"].take(entry)
    on_padding = ~((out_row.view(np.uint64) < height) & (out_col.view(np.uint64) < width))
    flat_out = out_row * width + out_col
    flat_in = flat_out + step_col + step_row * np.int64(width)
    border = np.flatnonzero(on_padding)
    flat_out[border] = flat_in[border]
    value_in = flat_values.take(flat_in).astype(np.float64, copy=False)
    value_out = flat_values.take(flat_out).astype(np.float64, copy=False)
    value_out[border] = np.nan  # padding: the vertex goes on the valid pixel
    if invalid is not None:
        value_out[invalid.reshape(-1)[flat_out]] = np.nan
    t = edge_fraction(value_out, value_in, iso, interpolate=interpolate)
    x = t * step_col
    x += out_col
    y = t * step_row
    y += out_row
    on_step("interpolation")

    # Border: with pad=False the rings are cut open where they follow padding.
    if pad:
        closed = np.ones(offsets.size - 1, dtype=bool)
    else:
        index, offsets, closed = split_at_border(offsets, on_padding[order])
        order = order[index]
    on_step("border")

    order, offsets, closed = _clean_rings(x, y, t, order, offsets, closed, width, height)
    on_step("clean up")
    vertices = np.empty((order.size, 2))
    x.take(order, out=vertices[:, 0])
    y.take(order, out=vertices[:, 1])
    result = Contours._from_kernel(
        vertices, offsets, closed, _LazyPixels(flat_in, flat_out, order), lazy_cases,
        iso, values.shape, rule.value,
    )
    on_step("ring order")
    return result


class _LazyCases:
    """Computes the cases of all real cells only when they are asked for."""

    def __init__(self, real_inside):
        self.real_inside = real_inside

    def __call__(self):
        return cell_cases(self.real_inside)


class _LazyPixels:
    """Builds ``vertex_pixels`` from the two flat pixel indices on demand."""

    def __init__(self, flat_in, flat_out, order):
        self.flat_in, self.flat_out, self.order = flat_in, flat_out, order

    def __call__(self):
        flat_in, flat_out = self.flat_in[self.order], self.flat_out[self.order]
        pixels = np.empty((self.order.size, 2), dtype=np.int64)
        np.minimum(flat_in, flat_out, out=pixels[:, 0])
        np.maximum(flat_in, flat_out, out=pixels[:, 1])
        return pixels


def _clean_rings(x, y, t, order, offsets, closed, width, height):
    """Merge consecutive coincident vertices and drop collapsed rings.

    Parameters are the vertex coordinates `x`, `y` and crossing fractions
    `t` per edge, and `order`, the edges ring after ring.  Returns the new
    `order`, `offsets` and `closed`.

    Two vertices can only coincide on a pixel centre (values equal to iso,
    border closure, missing pixels): distinct grid edges have disjoint
    interiors.  So only the vertices whose coordinates are both integers are
    examined (found cheaply from t, then confirmed on the coordinates), and
    each is identified by its pixel.  Closed rings need three distinct
    vertices, open chains two.
    """
    n = order.size
    if n == 0:
        return order, offsets, closed
    # A vertex is on a pixel centre when t is 0 or 1, or so close to it that
    # the coordinate rounds to an integer.
    tolerance = 4 * np.finfo(np.float64).eps * (max(width, height) + 1)
    near = (t <= tolerance) | (t >= 1.0 - tolerance)
    if not near.any():
        return order, offsets, closed
    near_index = np.flatnonzero(near)
    exact = (x[near_index] == np.rint(x[near_index])) & (y[near_index] == np.rint(y[near_index]))
    on_centre_edge = np.zeros(t.size, dtype=bool)
    on_centre_edge[near_index[exact]] = True
    on_centre = on_centre_edge[order]
    candidates = np.flatnonzero(on_centre)
    if candidates.size == 0:
        return order, offsets, closed

    def centre_pixel(position):
        edge = order[position]
        return np.rint(y[edge]).astype(np.int64) * width + np.rint(x[edge]).astype(np.int64)

    lengths = np.diff(offsets)
    ring = np.searchsorted(offsets, candidates, side="right") - 1
    is_start = candidates == offsets[ring]
    previous = np.where(is_start, offsets[ring + 1] - 1, candidates - 1)
    has_previous = ~is_start | closed[ring]
    pixel = centre_pixel(candidates)
    duplicate = has_previous & on_centre[previous] & (pixel == centre_pixel(previous))
    # An open chain that ends where it starts is a closed ring: drop its
    # last kept vertex and close it.
    open_rings = np.flatnonzero(~closed)
    if open_rings.size:
        first = offsets[open_rings]
        last = offsets[open_rings + 1] - 1
        last_kept = _before_trailing_run(candidates[duplicate], last)
        returns = (last_kept > first) & on_centre[first] & on_centre[last_kept]
        returns[returns] = centre_pixel(first[returns]) == centre_pixel(last_kept[returns])
        if returns.any():
            duplicate[np.searchsorted(candidates, last_kept[returns])] = True
            closed = closed.copy()
            closed[open_rings[returns]] = True

    # Distinct points per ring: vertices off pixel centres are all distinct;
    # count the distinct centres only where that could matter.
    need = np.where(closed, 3, 2)
    centre_count = np.bincount(ring, minlength=lengths.size)
    off_centre = lengths - centre_count
    suspect = (off_centre < need) & (centre_count > 0)
    alive = (off_centre >= need) | suspect
    if suspect.any():
        pick = suspect[ring] & ~duplicate
        stride = np.int64(width) * (height + 1)
        key = np.unique(ring[pick] * stride + pixel[pick])
        distinct = off_centre + np.bincount(key // stride, minlength=lengths.size)
        alive &= distinct >= need
    if not duplicate.any() and alive.all():
        return order, offsets, closed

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
    return _take_intervals(order, kept), new_offsets, closed[alive]


def _before_trailing_run(dropped, last):
    """For each position in `last`, the last position not in `dropped` up to it.

    `dropped` is sorted; a run of consecutive dropped positions ending at a
    ring's last vertex is stepped over.
    """
    if dropped.size == 0:
        return last
    run_start = np.ones(dropped.size, dtype=bool)
    run_start[1:] = dropped[1:] != dropped[:-1] + 1
    run_first = dropped[run_start][np.cumsum(run_start) - 1]
    at = np.minimum(np.searchsorted(dropped, last), dropped.size - 1)
    return np.where(dropped[at] == last, run_first[at] - 1, last)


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
    if starts.size == 0:
        return array[:0]
    if starts.size <= 64:
        pieces = zip(starts.tolist(), stops.tolist(), strict=True)
        return np.concatenate([array[a:b] for a, b in pieces])
    mask = np.zeros(len(array) + 1, dtype=np.int8)
    np.add.at(mask, starts, 1)
    np.add.at(mask, stops, -1)
    return array[np.cumsum(mask[:-1]).astype(bool)]
