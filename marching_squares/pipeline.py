"""The marching squares pipeline: it only composes the steps."""

from __future__ import annotations

import numpy as np

from . import case_table
from ._options import SaddleRule, as_option
from ._validation import as_image, as_iso
from .border import pad_outside, split_at_border
from .case_table import BOTTOM, RIGHT, TOP
from .contours import Contours
from .dual_grid import cases_from_outside
from .gluing import glue_rings
from .interpolation import edge_fraction
from .saddles import resolve_saddles
from .threshold import _inside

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

    # Step 1: threshold, and pad the (outside) mask with one ring of outside.
    outside = pad_outside(_inside(values, iso, invalid))
    padded_width = width + 2

    # Step 2: case numbers of the padded dual grid; the real cells are inside.
    padded_cases = cases_from_outside(outside)
    cases = padded_cases[1:-1, 1:-1].copy()
    cell_width = width + 1  # cells per row of the padded dual grid
    flat_cases = padded_cases.reshape(-1)
    # Cells crossed by the contour: case 1..14 (uint8 wraps 0 to 255).
    cells = np.flatnonzero((flat_cases - np.uint8(1)) < 14)
    if cells.size == 0:
        return Contours.empty(values.shape, iso, rule.value, cases)
    kase = flat_cases[cells]

    # Saddles: decide cases 5 and 10 from the corner values.  Saddle cells
    # never touch the padding, so all four corners are real pixels.
    saddle_at = np.flatnonzero((kase == 5) | (kase == 10))
    joined = np.zeros(cells.size, dtype=np.uint8)
    if saddle_at.size:
        cell_row, cell_col = np.divmod(cells[saddle_at], cell_width)
        upper_left = (cell_row - 1) * width + (cell_col - 1)  # pixel D, unpadded
        corner = {
            "A": upper_left + width, "B": upper_left + width + 1,
            "C": upper_left + 1, "D": upper_left,
        }
        corner_values = {}
        for name, flat in corner.items():
            vals = flat_values[flat].astype(np.float64)
            if invalid is not None:
                vals[invalid.reshape(-1)[flat]] = np.nan
            corner_values[name] = vals
        joined[saddle_at] = resolve_saddles(
            kase[saddle_at], corner_values["A"], corner_values["B"],
            corner_values["C"], corner_values["D"], iso, rule,
        )

    # Step 3: oriented edges from the case table.  Slot 0 of every crossed
    # cell, then slot 1 of the saddle cells.
    from_side = _FROM_SIDE[kase, joined, 0]
    to_side = _TO_SIDE[kase, joined, 0]
    seg_cell = np.concatenate([cells, cells[saddle_at]])
    seg_from = np.concatenate([from_side, _FROM_SIDE[kase[saddle_at], joined[saddle_at], 1]])
    seg_to = np.concatenate([to_side, _TO_SIDE[kase[saddle_at], joined[saddle_at], 1]])

    # Step 3b: link each edge to the edge that leaves the grid edge it ends
    # on.  That edge lives in the neighbouring cell across its end side and
    # starts on the opposite side, in slot 0 unless the neighbour is a saddle
    # whose slot 0 starts elsewhere.
    step = np.array([cell_width, 1, -cell_width, -1])  # bottom, right, top, left
    neighbour = seg_cell + step[seg_to]
    entry_side = (seg_to + 2) % 4
    rank = np.empty(flat_cases.size, dtype=np.int64)
    rank[cells] = np.arange(cells.size)
    successor = rank[neighbour]
    if saddle_at.size:
        saddle_rank = np.full(cells.size, -1, dtype=np.int64)
        saddle_rank[saddle_at] = np.arange(saddle_at.size)
        into_saddle = np.flatnonzero(saddle_rank[successor] >= 0)
        target = successor[into_saddle]
        second = from_side[target] != entry_side[into_saddle]
        successor[into_saddle[second]] = cells.size + saddle_rank[target[second]]

    # Step 5: glue the edges into rings (the cycles of the successor array).
    order, offsets, _ = glue_rings(successor)

    # Step 4: place every vertex on the grid edge its edge starts from.
    cell_row, cell_col = np.divmod(seg_cell[order], cell_width)
    side = seg_from[order]
    row0 = cell_row + (side == BOTTOM)  # first pixel of the grid edge, padded
    col0 = cell_col + (side == RIGHT)
    horizontal = (side == BOTTOM) | (side == TOP)
    row1 = row0 + ~horizontal
    col1 = col0 + horizontal
    first_inside = outside.reshape(-1)[row0 * padded_width + col0] == 0
    row_in = np.where(first_inside, row0, row1) - 1  # unpadded from here on
    col_in = np.where(first_inside, col0, col1) - 1
    row_out = np.where(first_inside, row1, row0) - 1
    col_out = np.where(first_inside, col1, col0) - 1
    out_is_real = (row_out >= 0) & (row_out < height) & (col_out >= 0) & (col_out < width)
    flat_in = row_in * width + col_in
    flat_out = np.where(out_is_real, row_out * width + col_out, flat_in)
    value_in = flat_values[flat_in].astype(np.float64)
    value_out = flat_values[flat_out].astype(np.float64)
    value_out[~out_is_real] = np.nan  # padding: the vertex goes on the valid pixel
    if invalid is not None:
        value_out[invalid.reshape(-1)[flat_out]] = np.nan
    t = edge_fraction(value_out, value_in, iso, interpolate=interpolate)
    x = col_out + t * (col_in - col_out)
    y = row_out + t * (row_in - row_out)
    vertices = np.stack([x, y], axis=1)
    pixels = np.stack([np.minimum(flat_in, flat_out), np.maximum(flat_in, flat_out)], axis=1)

    # Border: with pad=False the rings are cut open where they follow padding.
    if pad:
        index = None
        closed = np.ones(offsets.size - 1, dtype=bool)
    else:
        index, offsets, closed = split_at_border(offsets, ~out_is_real)
        vertices, pixels, t = vertices[index], pixels[index], t[index]

    vertices, pixels, offsets, closed = _clean_rings(vertices, pixels, t, offsets, closed)
    return Contours(vertices, offsets, closed, pixels, cases, iso, values.shape, rule.value)


def _clean_rings(vertices, pixels, t, offsets, closed):
    """Merge consecutive coincident vertices and drop collapsed rings.

    Coincident vertices only arise where a vertex sits exactly on a pixel
    centre (t is 0 or 1): values equal to iso, border closure and missing
    pixels.  Closed rings need three distinct vertices, open chains two.
    """
    n = len(vertices)
    if n == 0:
        return vertices, pixels, offsets, closed
    starts, ends = offsets[:-1], offsets[1:]
    lengths = ends - starts
    previous = np.arange(-1, n - 1)
    previous[starts] = np.where(closed, ends - 1, starts)  # open: compare with itself
    duplicate = np.all(vertices == vertices[previous], axis=1)
    duplicate[starts[~closed]] = False
    on_centre = (t == 0.0) | (t == 1.0)
    if not duplicate.any() and not on_centre.any():
        return vertices, pixels, offsets, closed

    ring = np.repeat(np.arange(lengths.size), lengths)
    keep = ~duplicate
    counts = np.bincount(ring[keep], minlength=lengths.size)
    # Rings with a vertex on a pixel centre may repeat points non-consecutively;
    # count their distinct points.
    suspect = np.zeros(lengths.size, dtype=bool)
    suspect[ring[on_centre]] = True
    distinct = counts.copy()
    if suspect.any():
        sel = np.flatnonzero(keep & suspect[ring])
        key = np.lexsort((vertices[sel, 1], vertices[sel, 0], ring[sel]))
        sorted_sel = sel[key]
        new_point = np.ones(sorted_sel.size, dtype=bool)
        new_point[1:] = (ring[sorted_sel][1:] != ring[sorted_sel][:-1]) | np.any(
            vertices[sorted_sel][1:] != vertices[sorted_sel][:-1], axis=1
        )
        distinct[suspect] = np.bincount(ring[sorted_sel][new_point], minlength=lengths.size)[
            suspect
        ]
    alive = np.where(closed, distinct >= 3, distinct >= 2)
    keep &= alive[ring]
    new_lengths = np.bincount(ring[keep], minlength=lengths.size)[alive]
    new_offsets = np.zeros(new_lengths.size + 1, dtype=np.int64)
    np.cumsum(new_lengths, out=new_offsets[1:])
    return vertices[keep], pixels[keep], new_offsets, closed[alive]
