"""The marching squares pipeline: it only composes the steps."""

from __future__ import annotations

import functools

import numpy as np

from . import case_table
from ._options import SaddleRule, as_option
from ._validation import as_image, as_iso
from .border import padded_inside, split_at_border
from .case_table import BOTTOM, RIGHT, SADDLE_CASES
from .contours import Contours
from .dual_grid import cases_at, cell_cases, crossed_cells, strided_cases
from .gluing import _blocks, _glue_cycles, _link_edge_codes
from .interpolation import _QUIET, _edge_fraction
from .saddles import resolve_saddles

__all__ = ["marching_squares", "traced_marching_squares", "STEPS"]

_EDGES = case_table.edge_lookup()
#: Edges between a cell's bottom and right sides.  Every ring has one: in the
#: ring's top row of cells, its leftmost cell can be left neither through the
#: top nor through the left side.  They seed the ring traversal.
_RING_SEED = ((_EDGES["from_side"] == BOTTOM) & (_EDGES["to_side"] == RIGHT)) | (
    (_EDGES["from_side"] == RIGHT) & (_EDGES["to_side"] == BOTTOM)
)
#: The non-saddle cases whose (only) edge is a ring seed: 2 and 13.  (No
#: saddle's slot-1 edge, an odd table entry, is a seed.)
_SEED_CASES = tuple(
    case for case in range(16) if case not in SADDLE_CASES and _RING_SEED[4 * case]
)
if _RING_SEED[1::2].any():  # pragma: no cover - the table is fixed data
    raise AssertionError("a slot-1 edge is a ring seed: _ring_seeds misses it")


#: The steps of the pipeline, in order; :func:`traced_marching_squares`
#: reports the end of each.
STEPS = (
    "check input",  # as_image, as_iso, the saddle rule
    "threshold",  # padded_inside: values > iso into a padded mask
    "crossed cells",  # crossed_cells: cells with one to three inside corners
    "cases",  # cases_at (or strided_cases): case numbers of the crossed cells
    "saddles",  # resolve_saddles on cases 5 and 10
    "case table",  # every edge as one code: its cell and its table entry
    "link edges",  # the successor of every edge (link_cell_edges)
    "glue rings",  # the cycles of the successor array, in ring order
    "interpolation",  # edge_fraction and the vertex coordinates, in ring order
    "border",  # pad=False: cut the rings open at the border
    "clean up",  # merge coincident vertices, drop collapsed rings
    "ring order",  # build Contours (the vertices are in ring order already)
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
    if cells.size * 10 > inside.size:  # many: the cases of all cells, then one gather
        kase = strided_cases(inside).reshape(-1).take(cells)
    else:  # few: gather the four corners of each
        kase = cases_at(inside, cells)
    on_step("cases")

    # Saddles: decide cases 5 and 10 from the corner values.  Saddle cells
    # never touch the padding, so all four corners are real pixels.
    saddle_at = np.flatnonzero((kase == 5) | (kase == 10))
    joined = np.zeros(saddle_at.size, dtype=np.uint8)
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
        joined[:] = resolve_saddles(kase[saddle_at], *corner_values, iso, rule)
    on_step("saddles")

    # Step 3: oriented edges from the case table.  Edge e is slot 0 of
    # crossed cell e, and edge K + s is slot 1 of saddle cell s.  Each edge
    # is one int64 code, cell * 64 + entry: its cell (the padded flat index
    # of corner D) and its index (2 * case + joined) * 2 + slot into the
    # 64-entry edge tables.
    n_cells = cells.size
    code = np.empty(n_cells + saddle_at.size, dtype=np.int64)
    slot0 = np.multiply(cells, 64, out=code[:n_cells])
    slot0 += kase * np.uint8(4)
    slot0[saddle_at] += 2 * joined
    code[n_cells:] = slot0[saddle_at] + 1
    on_step("case table")

    # Step 3b and 5: link every edge to the next one and glue the rings.
    successor = _link_edge_codes(code, cells, padded_width, _EDGES)
    on_step("link edges")
    order, offsets = _glue_cycles(successor, _ring_seeds(kase, code, saddle_at))
    del successor
    on_step("glue rings")

    # Step 4, in ring order: the vertex of each edge lies on the grid edge
    # it starts from, between that side's outside corner and its inside
    # corner.  Placed vertex after vertex along the rings, the vertices need
    # no gather into ring order at the end.
    vertices, near_centre, on_padding = _place_vertices(
        code, order, flat_values, invalid, iso, interpolate, width, height
    )
    on_step("interpolation")

    # Border: with pad=False the rings are cut open where they follow padding.
    if pad:
        closed = np.ones(offsets.size - 1, dtype=bool)
    else:
        index, offsets, closed = split_at_border(offsets, on_padding)
        vertices = vertices.take(index, axis=0)
        near_centre, order = near_centre.take(index), order.take(index)
    on_step("border")

    kept, offsets, closed = _clean_rings(vertices, near_centre, offsets, closed, width, height)
    if kept is not None:
        vertices = _compact(vertices, kept)
    on_step("clean up")

    # The vertices are already in ring order: wrap them up.
    pixels = _LazyPixels(code, order, kept, width, height)
    result = Contours._from_kernel(
        vertices, offsets, closed, pixels, lazy_cases, iso, values.shape, rule.value
    )
    on_step("ring order")
    return result


def _ring_seeds(kase, code, saddle_at) -> np.ndarray:
    """The edges that may start a ring (see ``_RING_SEED``), in increasing order.

    They are all slot-0 edges: those of the non-saddle cases whose edge is a
    seed, and of the saddle cells whose slot-0 edge is one.
    """
    seed = np.zeros(kase.size, dtype=bool)
    for case in _SEED_CASES:
        seed |= kase == case
    seed[saddle_at] = _RING_SEED.take(code[saddle_at] & 63)
    return np.flatnonzero(seed)


def _place_vertices(code, order, flat_values, invalid, iso, interpolate, width, height):
    """Step 4: the vertex of every edge, in ring order.

    Parameters
    ----------
    code : ndarray of int64, shape (E,)
        The edges as ``cell * 64 + entry`` (see step 3 of the kernel).
    order : ndarray of int, shape (N,)
        The edges ring after ring.
    flat_values : ndarray, shape (H * W,)
        The image.
    invalid : ndarray of bool, shape (H, W), or None
        Missing pixels.
    iso, interpolate : float, bool
        As for :func:`marching_squares`.
    width, height : int
        The image shape.

    Returns
    -------
    vertices : ndarray of float64, shape (N, 2)
        (x, y) of each vertex.
    near_centre : ndarray of bool, shape (N,)
        Where the vertex may lie on a pixel centre (see :func:`_clean_rings`).
    on_padding : ndarray of bool, shape (N,)
        Where the vertex's outside pixel is padding.

    Notes
    -----
    The edges are taken in blocks of ring positions that fit the CPU cache:
    each block's temporaries stay there instead of streaming full-size
    arrays through memory, and only the three results are full size.
    """
    n_vertices = order.size
    vertices = np.empty((n_vertices, 2))
    near_centre = np.empty(n_vertices, dtype=bool)
    on_padding = np.empty(n_vertices, dtype=bool)
    tables = _vertex_tables(width)
    tolerance = _CENTRE_TOLERANCE * (max(width, height) + 1)
    with np.errstate(**_QUIET):  # the NaN and inf that _edge_fraction handles
        for block in _blocks(n_vertices):
            edges = order[block].astype(np.intp)  # NumPy's take converts other indices slowly
            padding = on_padding[block]
            flat_out, flat_in, row, col, entry = _edge_pixels(
                code.take(edges), tables, width, height, padding
            )
            value_in = flat_values.take(flat_in).astype(np.float64, copy=False)
            value_out = flat_values.take(flat_out).astype(np.float64, copy=False)
            if padding.any():
                value_out[padding] = np.nan  # padding: the vertex goes on the valid pixel
            if invalid is not None:
                value_out[invalid.reshape(-1)[flat_out]] = np.nan
            t = _edge_fraction(value_out, value_in, iso, interpolate)
            x, y = vertices[block, 0], vertices[block, 1]
            np.multiply(t, tables["in_dcol"].take(entry), out=x)
            x += col
            np.multiply(t, tables["in_drow"].take(entry), out=y)
            y += row
            _near_pixel_centre(t, tolerance, out=near_centre[block])
    return vertices, near_centre, on_padding


@functools.lru_cache(maxsize=16)
def _vertex_tables(width: int) -> dict[str, np.ndarray]:
    """The 64-entry edge tables of step 4, for an image of this width.

    ``out_offset`` is the padded flat offset from corner D to the outside
    corner of the edge's starting side, less one padded row; ``in_step`` is
    the unpadded flat step from there to the inside corner, ``in_drow`` and
    ``in_dcol`` that step as float64 row and column offsets (-1, 0 or 1).
    Cached per width: the tables are read only.
    """
    padded_width = np.intp(width + 2)
    tables = {
        "out_offset": (_EDGES["out_row"] - 1) * padded_width + _EDGES["out_col"],
        "in_step": _EDGES["in_drow"] * np.intp(width) + _EDGES["in_dcol"],
        "in_drow": _EDGES["in_drow"].astype(np.float64),
        "in_dcol": _EDGES["in_dcol"].astype(np.float64),
    }
    for table in tables.values():
        table.flags.writeable = False
    return tables


def _edge_pixels(code, tables, width, height, on_padding):
    """The two pixels of the grid edge on which each edge's vertex lies.

    Parameters
    ----------
    code : ndarray of int64
        Edges as ``cell * 64 + entry`` (see the kernel's step 3).
    tables : dict
        From :func:`_vertex_tables`.
    width, height : int
        The image shape.
    on_padding : ndarray of bool, like `code`
        Filled with True where the outside pixel is padding.

    Returns
    -------
    flat_out, flat_in : ndarray of int64
        Unpadded flat indices of the outside and the inside pixel; where the
        outside pixel is padding, `flat_out` is the inside pixel too.
    row, col : ndarray of int64
        Row and column of the outside pixel (-1 or H, W on the padding).
    entry : ndarray of int64
        The table entries.
    """
    entry = code & 63
    padded_width = width + 2
    # The outside corner's padded flat index, less one padded row: floor
    # division then gives its unpadded row directly (its column is >= 0).
    pixel = code >> 6
    pixel += tables["out_offset"].take(entry)
    row = pixel // padded_width
    col = np.multiply(row, -padded_width)
    col += pixel
    col -= 1
    np.greater_equal(row.view(np.uint64), height, out=on_padding)
    on_padding |= col.view(np.uint64) >= width
    flat_out = np.multiply(row, width, out=pixel)
    flat_out += col
    flat_in = tables["in_step"].take(entry)
    flat_in += flat_out
    if on_padding.any():
        np.copyto(flat_out, flat_in, where=on_padding)
    return flat_out, flat_in, row, col, entry


def _near_pixel_centre(t, tolerance, out):
    """Where t is 0 or 1, or so close to it that the vertex may be on a pixel centre.

    `tolerance` is ``_CENTRE_TOLERANCE * (max(width, height) + 1)``: a
    coordinate that large absorbs a t that small.
    """
    np.less_equal(t, tolerance, out=out)
    out |= t >= 1.0 - tolerance
    return out


_CENTRE_TOLERANCE = 4 * np.finfo(np.float64).eps


def _compact(array, blocks):
    """Keep the ``array[a:b]`` of the kept blocks, moved down in place.

    Returns the front part of `array` (a view) that now holds them; `array`
    itself is made read-only, so that the result cannot be written through
    its base.  Few blocks are moved slice by slice (removed vertices are
    usually a handful, so this beats copying everything); many are gathered
    with one mask.
    """
    starts, stops = blocks
    if starts.size > 64:
        return _take_intervals(array, blocks)
    line = array.reshape(-1)  # one dimension: NumPy then copies overlapping
    row = line.size // len(array)  # data correctly without a temporary
    size = 0
    for start, stop in zip(starts.tolist(), stops.tolist(), strict=True):
        if start != size:
            line[size * row : (size + stop - start) * row] = line[start * row : stop * row]
        size += stop - start
    array.flags.writeable = False
    return array[:size]


class _LazyCases:
    """Computes the cases of all real cells only when they are asked for."""

    def __init__(self, real_inside):
        self.real_inside = real_inside

    def __call__(self):
        return cell_cases(self.real_inside)


class _LazyPixels:
    """Builds ``vertex_pixels`` on demand, from the edge codes in ring order.

    `kept` are the blocks of ring positions that the clean-up kept (None:
    all of them).
    """

    def __init__(self, code, order, kept, width, height):
        self.code, self.order, self.kept = code, order, kept
        self.width, self.height = width, height

    def __call__(self):
        tables = _vertex_tables(self.width)
        pixels = np.empty((self.order.size, 2), dtype=np.int64)
        for block in _blocks(self.order.size):
            edges = self.order[block].astype(np.intp)
            on_padding = np.empty(edges.size, dtype=bool)
            flat_out, flat_in, *_ = _edge_pixels(
                self.code.take(edges), tables, self.width, self.height, on_padding
            )
            np.minimum(flat_in, flat_out, out=pixels[block, 0])
            np.maximum(flat_in, flat_out, out=pixels[block, 1])
        return pixels if self.kept is None else _compact(pixels, self.kept)


def _clean_rings(vertices, near_centre, offsets, closed, width, height):
    """Merge consecutive coincident vertices and drop collapsed rings.

    Parameters are the vertices ring after ring, (N, 2) as (x, y), where
    their crossing fraction t is near 0 or 1 (`near_centre`, see
    :func:`_near_pixel_centre`), and the rings' `offsets` and `closed`.
    Returns ``(kept, offsets, closed)``: `kept` is None when every vertex
    stays, else the kept positions as ``(starts, stops)`` blocks (see
    :func:`_take_intervals`); then the new `offsets` and `closed`.

    Two vertices can only coincide on a pixel centre (values equal to iso,
    border closure, missing pixels): distinct grid edges have disjoint
    interiors.  So only the vertices whose coordinates are both integers are
    examined (found cheaply from t, then confirmed on the coordinates), and
    each is identified by its pixel.  Closed rings need three distinct
    vertices, open chains two.
    """
    n = near_centre.size
    if n == 0:
        return None, offsets, closed
    # A vertex is on a pixel centre when t is 0 or 1, or so close to it that
    # the coordinate rounds to an integer.
    near_index = np.flatnonzero(near_centre)
    if near_index.size == 0:
        return None, offsets, closed
    near_xy = vertices[near_index]
    candidates = near_index[np.all(near_xy == np.rint(near_xy), axis=1)]
    if candidates.size == 0:
        return None, offsets, closed
    on_centre = np.zeros(n, dtype=bool)
    on_centre[candidates] = True

    def centre_pixel(position):
        xy = np.rint(vertices[position]).astype(np.int64)
        return xy[:, 1] * width + xy[:, 0]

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
        return None, offsets, closed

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
    return kept, new_offsets, closed[alive]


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
    """Concatenate ``array[a:b]`` for the kept blocks, gathered with one mask."""
    starts, stops = blocks
    mask = np.zeros(len(array) + 1, dtype=np.int8)
    np.add.at(mask, starts, 1)
    np.add.at(mask, stops, -1)
    return array[np.cumsum(mask[:-1]).astype(bool)]
