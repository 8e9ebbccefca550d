"""Which ring encloses which: the nesting of the rings, in one sorting pass.

The rings of marching squares never cross, so they nest like the contour
lines of a map: every ring has a *nearest enclosing ring* (its parent) or
none, and the rings form a forest.  Outer boundaries sit at even depth and
have positive area; holes sit at odd depth and have negative area; an outer
boundary's holes are its children.

How it is computed
------------------
Testing every ring against every other costs O(R^2) point-in-polygon tests.
Instead the rings are cut by horizontal scan lines, and all crossings are
sorted once:

1. Every edge of a ring lies in one cell of the dual grid, so it spans at
   most one cell row, and it can only meet the horizontal line through the
   pixel row ``y = r`` at one of its end points.  The scan lines are taken an
   infinitesimal distance *below* each pixel row, ``y = r + 0``: an edge
   crosses one iff its upper end point lies exactly on the row and its lower
   end point below it.  Where such a line crosses an edge, its position is
   ``x_up + 0 * slope``, so the crossings of a line are ordered exactly by
   ``(x_up, slope)`` - no floating-point intersection is ever computed.
2. Two edges can only tie in both keys where they overlap: along a grid edge
   or a saddle cell's diagonal whose end pixels are exactly at iso (a strip
   of zero width outside), or next to a missing pixel or the border (inside).
   The strip is inside iff one of its ends is the centre of an inside pixel
   (read from ``cases``) or, in a band, iff exactly one end is a pixel
   above the upper level, and that says which of the two opposite edges is
   on the left.
3. The crossings are sorted line by line, top to bottom (an ``argsort`` of a
   float key, refined exactly where keys are within rounding error, over a
   chunk of whole lines at a time, so that the order of all crossings is
   never held at once; only one int64 per crossing, its line and edge, is
   kept for all lines).  The first
   crossing of ring *k* in that order is its leftmost crossing on its
   topmost line; the open interval just to its left touches ring *k* from
   outside, and the crossing just before it, of ring *j*, bounds the same
   face.  If that face lies on the enclosing side of *j* (the inside of an
   outer boundary, the outside of a hole: read off the direction of *j*'s
   edge there, and whether *j* is an outer boundary), then *j* is the parent of *k*;
   otherwise *j* is a sibling of *k* and they share a parent.  No crossing
   before it means the face is the unbounded one: no parent.
4. The few rings that cross no such line hang from a pixel row (they lie
   within one cell row and touch its lower row only; this happens next to
   missing pixels, the border, or pixels exactly at iso).  They are handled
   the same way with lines an infinitesimal distance *above* those rows.
   Rings of zero height (a strip one pixel wide lying on a row) cross
   neither and are queried from just below the midpoint of one of their
   edges.
   Whether a ring is an outer boundary or a hole is read off the grid the
   same way, never from a rounded area: at its own first crossing the
   region the ring encloses lies to the right (+x), and the inside lies to
   the left of the edge's direction, so the ring is an outer boundary iff
   that edge runs upwards (towards smaller y).
5. "Same parent as *j*" links are resolved by pointer jumping, and depths by
   list ranking: O(log R) vectorized passes, no Python loop per ring.

Cost: O(N log N) time and O(N) memory for N vertices (the sort dominates;
about 8 bytes per crossing, nothing else per vertex over all N at once),
whatever the number or the nesting of the rings.  Rings that touch each other
or themselves at a pixel centre (values exactly at iso, missing pixels) are
handled exactly by step 2 and the topological rule of step 3: the parent is
always the outer boundary of the connected region that a ring bounds from
outside.

The rings must be closed (``pad=True``, the default): an open chain cut at the
image border encloses nothing, so :func:`ring_hierarchy` raises a
``ValueError`` for a result with open chains.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from ._kernel.blocks import BLOCK_SIZE, blocks
from ._rings import at_inside_pixel, require_closed, signed_areas
from ._validation import as_index

__all__ = [
    "ring_hierarchy",
    "hierarchy_of",
    "inside_from_cases",
    "shape_index",
    "holes_of",
    "shapes",
    "shape_groups",
]


def inside_from_cases(cases, shape) -> np.ndarray:
    """Recover the inside mask of the image from the case numbers of its cells.

    Parameters
    ----------
    cases : ndarray of uint8, shape (H - 1, W - 1)
        Case numbers; bit 8 / 4 / 2 / 1 set means corner D / C / B / A is
        outside.
    shape : (int, int)
        (H, W), both at least 2.

    Returns
    -------
    ndarray of bool, shape (H, W)

    Examples
    --------
    >>> inside_from_cases(np.array([[7]], np.uint8), (2, 2)).astype(int)
    array([[1, 0],
           [0, 0]])
    """
    cases = np.asarray(cases, dtype=np.uint8)
    height, width = shape
    if cases.shape != (height - 1, width - 1) or height < 2 or width < 2:
        raise ValueError(
            f"cases must have shape (H - 1, W - 1) = {(height - 1, width - 1)} "
            f"for an image of shape {shape}, got {cases.shape}"
        )
    inside = np.empty((height, width), dtype=bool)
    inside[:-1, :-1] = (cases & 8) == 0  # D, upper left
    inside[-1, :-1] = (cases[-1] & 1) == 0  # A, lower left, of the last cell row
    inside[:-1, -1] = (cases[:, -1] & 4) == 0  # C, upper right, of the last column
    inside[-1, -1] = (cases[-1, -1] & 2) == 0  # B
    return inside


def ring_hierarchy(contours) -> tuple[np.ndarray, np.ndarray]:
    """Nearest enclosing ring and nesting depth of every ring.

    Parameters
    ----------
    contours : Contours
        A result of :func:`marching_squares.marching_squares` with closed
        rings (or of :func:`marching_squares.bands`).

    Returns
    -------
    parents : ndarray of int64, shape (R,)
        The index of the nearest ring that encloses each ring, -1 for none.
    depth : ndarray of int64, shape (R,)
        How many rings enclose each ring: 0 for the outermost.  Outer
        boundaries (positive area) have even depth, holes (negative area)
        odd depth, and the parent of a ring at depth d > 0 has depth d - 1.

    Raises
    ------
    ValueError
        If some ring is an open chain (``pad=False``).

    Notes
    -----
    See the module docstring for the method.  Cost: one sort of the edges
    that cross the scan lines, O(N log N) for N vertices, and O(log R)
    vectorized passes to resolve sibling links and depths.

    A ring is "enclosed" in the topological sense that holds even where
    rings touch at a pixel centre: the parent of an outer boundary is the
    hole (or nothing) that bounds the outside region around it, and the
    parent of a hole is the outer boundary of the region the hole is cut
    out of.  A degenerate ring of zero area (a strip of zero width next to
    missing pixels or made of pixels exactly at iso) counts as an outer
    boundary if it runs through inside pixel centres, else as a hole.

    Examples
    --------
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((7, 7)); image[1:6, 1:6] = 1; image[2:5, 2:5] = 0
    >>> image[3, 3] = 1                      # a square, its hole, an island
    >>> parents, depth = ring_hierarchy(marching_squares(image, 0.5))
    >>> parents.tolist(), depth.tolist()
    ([-1, 0, 1], [0, 1, 2])
    """
    count = len(contours)
    if count == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    require_closed(contours.closed, "the ring hierarchy (parents, depth)")
    edges = _Edges(contours.vertices, contours.offsets)
    inside = inside_from_cases(contours.cases, contours.shape)
    width = contours.shape[1]
    pixels = _Pixels(inside, getattr(contours, "centres_above_upper", None))

    # Outer boundary or hole, by construction (module docstring, step 3): at
    # a ring's leftmost crossing of its topmost line, the region it encloses
    # lies on the +x side, so the ring is an outer boundary iff the inside
    # (on the left of every edge) lies there too: iff that edge runs upwards.
    # Rings of zero height are strips: outer iff through inside pixel centres.
    outer = np.zeros(count, dtype=bool)

    # Lines just below each pixel row (y = r + 0): every ring but the few
    # that hang from a row (or lie flat on it) crosses one.
    neighbour, inside_right, queried, upwards = _nearest_on_lines(edges, pixels, width, below=True)
    outer[queried] = upwards[queried]
    lonely = np.flatnonzero(~queried)
    if lonely.size:
        # Lines just above the rows (y = r - 0), only on the rows where a
        # lonely ring ends: every ring that hangs from a row crosses one.
        y = edges.vertices[:, 1]
        rows = np.unique(np.floor(np.maximum.reduceat(y, edges.offsets[:-1])[lonely]))
        near, right, hit, upwards = _nearest_on_lines(edges, pixels, width, below=False, rows=rows)
        take = lonely[hit[lonely]]
        neighbour[take], inside_right[take] = near[take], right[take]
        outer[take] = upwards[take]
        flat_rings = lonely[~hit[lonely]]
        if flat_rings.size:
            # Rings of zero height: seen from just below the midpoint of one
            # of their edges.
            near, right = _query_points_below(edges, pixels, width, flat_rings)
            neighbour[flat_rings], inside_right[flat_rings] = near, right
            x = edges.vertices[:, 0]
            outer[flat_rings] = _through_inside_centres(x, y, edges.offsets, flat_rings, inside)
    direct = (neighbour >= 0) & (inside_right == outer[np.maximum(neighbour, 0)])
    parents = _resolve_siblings(neighbour, direct)
    return parents, _depths(parents)


class _Edges:
    """The edges of closed rings, read where they are needed, never all at once.

    Edge *i* runs from vertex *i* to the next vertex of its ring.  Nothing
    per vertex is stored (no ring index, successor or end point arrays over
    all N vertices): the edges that cross the scan lines are found block by
    block, and their ends are gathered by position.
    """

    def __init__(self, vertices, offsets):
        self.vertices = np.asarray(vertices, dtype=np.float64)
        self.offsets = np.asarray(offsets, dtype=np.int64)
        self.size = len(self.vertices)

    def rings(self, positions) -> np.ndarray:
        """The ring of each vertex position."""
        return np.searchsorted(self.offsets, positions, side="right") - 1

    def ends(self, positions):
        """``(x0, y0, x1, y1, ring)`` of the edges that start at `positions`."""
        ring = self.rings(positions)
        following = positions + 1
        wraps = following == self.offsets.take(ring + 1)
        following[wraps] = self.offsets.take(ring[wraps])
        start, end = self.vertices.take(positions, axis=0), self.vertices.take(following, axis=0)
        return start[:, 0], start[:, 1], end[:, 0], end[:, 1], ring

    def crossing_chunks(self, *, below, rows=None):
        """The edges that cross the lines y = r + 0 (`below`) or y = r - 0, line by line.

        Yields ``(positions, rows)`` of the crossing edges in chunks of about
        :data:`.blocks.BLOCK_SIZE` crossings that hold whole lines, sorted by
        row, then by position.  The crossings are found block by block and
        kept as one int64 each, ``(row - lowest row) * N + position``, sorted
        in place: 8 bytes per crossing, about 4 per vertex.
        """
        n = self.size
        lowest = float(np.floor(self.vertices[:, 1].min()))
        pieces = []
        for block in blocks(n):
            positions = np.arange(block.start, block.stop, dtype=np.int64)
            _, y0, _, y1, _ = self.ends(positions)
            y_up, y_down = np.minimum(y0, y1), np.maximum(y0, y1)
            on_row = y_up if below else y_down  # the end point that must lie on the row
            crossing = (y_down > y_up) & (on_row == np.floor(on_row))
            if rows is not None:
                crossing &= np.isin(on_row, rows)
            at = np.flatnonzero(crossing)
            key = (on_row[at] - lowest).astype(np.int64)
            key *= n
            key += positions[at]
            pieces.append(key)
        keys = np.empty(sum(piece.size for piece in pieces), dtype=np.int64)
        filled = 0
        while pieces:  # each piece is freed as soon as it is copied
            piece = pieces.pop(0)
            keys[filled : filled + piece.size] = piece
            filled += piece.size
        keys.sort()
        start = 0
        while start < keys.size:
            stop = min(start + BLOCK_SIZE, keys.size)
            if stop < keys.size:  # back to the start of the line at `stop`, or on to its end
                line_start = keys[stop] - keys[stop] % n
                stop = int(np.searchsorted(keys, line_start, side="left"))
                if stop == start:
                    stop = int(np.searchsorted(keys, line_start + n, side="left"))
            chunk = keys[start:stop]
            yield chunk % n, chunk // n + int(lowest)
            start = stop


def _crossings(edges, positions, rows, pixels, *, below):
    """What the sort needs of the edges at `positions`, which cross the lines at `rows`.

    The lines are y = r + 0 (`below`) or y = r - 0.  Returns, per crossing
    edge: its ring, x on the row, slope (the change of x per unit of distance
    from the row), tie key, whether the edge runs downwards (towards larger
    y), and its far end ``(x, y)``.
    """
    x0, y0, x1, y1, ring = edges.ends(positions)
    down = y1 > y0
    starts_on_row = down if below else ~down  # the start point is on the row
    x_row = np.where(starts_on_row, x0, x1)
    x_far = np.where(starts_on_row, x1, x0)
    y_far = np.where(starts_on_row, y1, y0)
    with np.errstate(over="ignore"):  # a subnormal height: an infinite slope still sorts
        slope = (x_far - x_row) / np.abs(y_far - rows)
    # Tie break between two overlapping edges (a strip of zero width): the
    # inside lies on the left of every edge, so an edge running downwards has
    # the inside on its -x side.  Of an outside strip's two edges the left
    # one runs downwards; of an inside strip's, the left one runs upwards.
    # Which strips are inside: :meth:`_Pixels.strip_inside`.
    strip_inside = pixels.strip_inside(x_row, rows, x_far, y_far)
    tie = (down == strip_inside).astype(np.int8)  # 0 for the left edge
    return ring, x_row, slope, tie, down, (x_far, y_far)


class _Pixels:
    """What the tie rule of step 2 reads of the pixels.

    `inside` is the mask of the region; `above_upper` (a band's, else
    empty) the sorted flat indices of the pixels above the band's upper
    level through whose centres a ring runs.
    """

    def __init__(self, inside, above_upper=None):
        self.inside = inside
        self.width = inside.shape[1]
        self.above_upper = np.zeros(0, np.int64) if above_upper is None else above_upper

    def strip_inside(self, x0, y0, x1, y1) -> np.ndarray:
        """Whether the strip of zero width from (x0, y0) to (x1, y1) is inside.

        The segment between the two ends holds no vertex, so it is inside or
        outside all along.  Between two pixel centres it is inside iff one
        end is an inside pixel (pixels exactly at iso make outside strips,
        pixels next to a missing one or the border inside strips), or, in a
        band, iff exactly one end lies above the upper level: the values
        along it then run from above the band to below it (or to its lower
        level exactly), through the band, and its vertices at the upper
        level were rounded onto that end's centre.

        Edges of one level only overlap between pixel centres.  Two edges
        that overlap between other points are a band's: its two levels'
        crossings coincide after rounding, and the strip between them is in
        the band.
        """
        strip = at_inside_pixel(x0, y0, self.inside) | at_inside_pixel(x1, y1, self.inside)
        strip |= ~(_is_centre(x0, y0) & _is_centre(x1, y1))
        if self.above_upper.size:
            strip |= self._above_upper(x0, y0) != self._above_upper(x1, y1)
        return strip

    def _above_upper(self, x, y) -> np.ndarray:
        centre = _is_centre(x, y)
        flat = y[centre].astype(np.int64) * self.width + x[centre].astype(np.int64)
        result = np.zeros(x.shape, dtype=bool)
        at = np.minimum(np.searchsorted(self.above_upper, flat), self.above_upper.size - 1)
        result[centre] = self.above_upper[at] == flat
        return result


def _through_inside_centres(x, y, offsets, rings, inside) -> np.ndarray:
    """Whether each of `rings` has a vertex on the centre of an inside pixel."""
    lengths = offsets[rings + 1] - offsets[rings]
    ends = np.concatenate([[0], np.cumsum(lengths)])
    at = np.repeat(offsets[rings] - ends[:-1], lengths) + np.arange(int(ends[-1]))
    hits = at_inside_pixel(x[at], y[at], inside)
    return np.bincount(np.repeat(np.arange(rings.size), lengths)[hits], minlength=rings.size) > 0


def _is_centre(x, y) -> np.ndarray:
    """Whether each point has integer coordinates (is a pixel centre)."""
    return (x == np.floor(x)) & (y == np.floor(y))


def _nearest_on_lines(edges, pixels, width, *, below, rows=None):
    """For each ring, the ring crossed just left of its leftmost crossing.

    The lines are sorted chunk by chunk (:meth:`_Edges.crossing_chunks`):
    the rings first met in a chunk are queried there, so the order of all
    crossings of all lines is never held at once.

    Returns
    -------
    neighbour : ndarray of int64, shape (R,)
        The ring whose crossing comes just before the first crossing of each
        ring on the same line, -1 if none (or if the ring crosses no line).
    inside_right : ndarray of bool, shape (R,)
        Whether the inside of that neighbour lies on its +x side there (its
        edge runs upwards).
    queried : ndarray of bool, shape (R,)
        Whether the ring crosses a line at all.
    upwards : ndarray of bool, shape (R,)
        Whether the ring's own first crossing runs upwards (towards smaller
        y): then the region it encloses is inside, an outer boundary.
    """
    count = edges.offsets.size - 1
    neighbour = np.full(count, -1, dtype=np.int64)
    inside_right = np.zeros(count, dtype=bool)
    queried = np.zeros(count, dtype=bool)
    upwards = np.zeros(count, dtype=bool)
    first = np.empty(count, dtype=np.int64)  # scratch: a ring's first place in a chunk
    for positions, row in edges.crossing_chunks(below=below, rows=rows):
        ring, x_row, slope, tie, down, far = _crossings(edges, positions, row, pixels, below=below)
        order = _sort_crossings(row, x_row, slope, tie, width, far)
        sorted_ring, sorted_row, sorted_down = ring[order], row[order], down[order]
        places = np.arange(order.size)
        first[sorted_ring[::-1]] = places[::-1]  # the first occurrence wins
        at = np.flatnonzero(first[sorted_ring] == places)
        at = at[~queried[sorted_ring[at]]]  # rings met in an earlier chunk are done
        rings = sorted_ring[at]
        queried[rings] = True
        upwards[rings] = ~sorted_down[at]
        before = at - 1
        same_line = before >= 0
        same_line[same_line] = sorted_row[before[same_line]] == sorted_row[at[same_line]]
        found = rings[same_line]
        neighbour[found] = sorted_ring[before[same_line]]
        inside_right[found] = ~sorted_down[before[same_line]]
    return neighbour, inside_right, queried, upwards


def _query_points_below(edges, pixels, width, targets):
    """Nearest crossing left of a point just below an edge of each target.

    For rings of zero height (all vertices on one row): the point is the
    midpoint of their first edge, moved an infinitesimal distance down.
    The lines are taken chunk by chunk, with the points on them.
    """
    x0, y0, x1, _, _ = edges.ends(edges.offsets[targets])
    q_row = y0.astype(np.int64)
    q_x = 0.5 * (x0 + x1)
    by_row = np.argsort(q_row, kind="stable")
    neighbour = np.full(targets.size, -1, dtype=np.int64)
    inside_right = np.zeros(targets.size, dtype=bool)
    for positions, row in edges.crossing_chunks(below=True, rows=np.unique(q_row)):
        lo = np.searchsorted(q_row[by_row], row[0], side="left")
        hi = np.searchsorted(q_row[by_row], row[-1], side="right")
        points = by_row[lo:hi]
        if points.size == 0:
            continue
        near, right = _nearest_left_of_points(
            edges, pixels, width, positions, row, q_row[points], q_x[points]
        )
        neighbour[points], inside_right[points] = near, right
    return neighbour, inside_right


def _nearest_left_of_points(edges, pixels, width, positions, row, q_row, q_x):
    """The crossing just left of each point (q_x, q_row + 0), among those of one chunk."""
    ring, x_row, slope, tie, down, far = _crossings(edges, positions, row, pixels, below=True)
    n_cross, n_points = positions.size, q_row.size
    rows = np.concatenate([row, q_row])
    order = _sort_crossings(
        rows,
        np.concatenate([x_row, q_x]),
        np.concatenate([slope, np.zeros(n_points)]),
        np.concatenate([tie, np.zeros(n_points, np.int8)]),
        width,
        tuple(np.concatenate([f, np.full(n_points, np.nan)]) for f in far),
    )
    is_real = order < n_cross
    places = np.arange(order.size)
    last_real = np.maximum.accumulate(np.where(is_real, places, -1))
    where = np.empty(n_points, dtype=np.int64)
    where[order[~is_real] - n_cross] = places[~is_real]
    before = np.where(where > 0, last_real[np.maximum(where - 1, 0)], -1)
    ok = before >= 0
    ok[ok] = rows[order[before[ok]]] == q_row[ok]
    neighbour = np.full(n_points, -1, dtype=np.int64)
    inside_right = np.zeros(n_points, dtype=bool)
    hit = order[before[ok]]
    neighbour[ok] = ring[hit]
    inside_right[ok] = ~down[hit]
    return neighbour, inside_right


def _sort_crossings(rows, xs, slopes, ties, width, far=None) -> np.ndarray:
    """The order of the crossings by (row, x, slope, tie), exactly.

    A four-key ``np.lexsort`` is several times slower than one ``argsort`` of
    the float key ``row * (W + 1) + x``, which orders all crossings correctly
    except possibly those whose keys lie within rounding error of each other
    (exact ties at pixel centres, and coordinates closer than about 1e-9).
    Those runs of near-equal keys are re-sorted exactly with ``lexsort``.
    Two edges from one point whose slopes round to the same float (one of
    them ends 1e-315 from a pixel centre) are then ordered by their exact
    slopes, from their far ends `far` (``(x, y)``, NaN for query points).
    """
    key = rows * (width + 1.0) + xs
    order = np.argsort(key, kind="stable")
    if order.size < 2:
        return order
    sorted_key = key[order]
    tolerance = 8 * np.finfo(np.float64).eps * max(float(sorted_key[-1]), 1.0)
    close = np.diff(sorted_key) <= tolerance
    if close.any():
        in_run = np.zeros(order.size, dtype=bool)
        in_run[:-1] |= close
        in_run[1:] |= close
        run = np.cumsum(np.concatenate([[True], ~close]))
        picked = np.flatnonzero(in_run)
        sub = order[picked]
        exact = np.lexsort((ties[sub], slopes[sub], xs[sub], rows[sub], run[picked]))
        order[picked] = sub[exact]
    if far is not None:
        _order_rounded_slopes(order, rows, xs, slopes, ties, far)
    return order


def _order_rounded_slopes(order, rows, xs, slopes, ties, far) -> None:
    """Re-sort, in place, the runs of `order` tied in (row, x, slope) by exact slope.

    Such runs are rare (distinct directions whose float slopes coincide):
    each is sorted in rational arithmetic, then by tie.
    """
    if order.size < 2:
        return
    a, b = order[:-1], order[1:]
    same = (rows[a] == rows[b]) & (xs[a] == xs[b]) & (slopes[a] == slopes[b])
    same &= ~(np.isnan(far[0][a]) | np.isnan(far[0][b]))
    same &= (far[0][a] != far[0][b]) | (far[1][a] != far[1][b])
    if not same.any():
        return
    for start in np.flatnonzero(same & ~np.concatenate([[False], same[:-1]])):
        stop = start + 1
        while stop < same.size and same[stop]:
            stop += 1
        run = order[start : stop + 1].tolist()

        def exact_key(k):
            dx = Fraction(float(far[0][k])) - Fraction(float(xs[k]))
            return (dx / abs(Fraction(float(far[1][k])) - int(rows[k])), int(ties[k]))

        order[start : stop + 1] = sorted(run, key=exact_key)


def _resolve_siblings(neighbour, direct) -> np.ndarray:
    """Parents from "parent is j" (direct) and "same parent as j" links."""
    parents = np.where(direct, neighbour, -1).astype(np.int64)
    pending = np.flatnonzero((neighbour >= 0) & ~direct)
    link = neighbour.astype(np.int64).copy()
    resolved = np.ones(neighbour.size, dtype=bool)
    resolved[pending] = False
    limit = 2 * int(np.log2(max(neighbour.size, 2))) + 8
    for _ in range(limit):
        if pending.size == 0:
            return parents
        target = link[pending]
        ready = resolved[target]
        done = pending[ready]
        parents[done] = parents[target[ready]]
        resolved[done] = True
        waiting = pending[~ready]
        link[waiting] = link[target[~ready]]
        pending = waiting
    raise RuntimeError("ring hierarchy: sibling links do not terminate (a bug; please report)")


def _depths(parents) -> np.ndarray:
    """Number of ancestors of every node of a forest, by list ranking."""
    depth = (parents >= 0).astype(np.int64)
    jump = parents.copy()
    while True:
        active = np.flatnonzero(jump >= 0)
        if active.size == 0:
            return depth
        targets = jump[active]
        depth[active] = depth[active] + depth[targets]
        jump[active] = jump[targets]


def shape_index(parents, depth) -> tuple[np.ndarray, np.ndarray]:
    """Which shape every ring belongs to.

    Parameters
    ----------
    parents, depth : ndarray of int64, shape (R,)
        From :func:`ring_hierarchy`.

    Returns
    -------
    outers : ndarray of int64, shape (S,)
        The outer ring of each shape, in ring order.
    shape : ndarray of int64, shape (R,)
        The shape of each ring: its own for an outer ring, its parent's for a
        hole.

    Examples
    --------
    >>> shape_index(np.array([-1, 0, 1, -1]), np.array([0, 1, 2, 0]))
    (array([0, 2, 3]), array([0, 0, 1, 2]))
    """
    parents = np.asarray(parents, dtype=np.int64)
    depth = np.asarray(depth, dtype=np.int64)
    is_outer = depth % 2 == 0
    outers = np.flatnonzero(is_outer)
    number = np.full(parents.size, -1, dtype=np.int64)
    number[outers] = np.arange(outers.size)
    owner = np.where(is_outer, np.arange(parents.size), parents)
    return outers, number[owner]


def holes_of(parents, depth, ring: int) -> np.ndarray:
    """The holes of outer ring `ring`: its children, in ring order.

    Raises
    ------
    TypeError
        If `ring` is not an integer (a float such as 0.5 is refused).
    IndexError
        If `ring` is out of range.
    ValueError
        If `ring` is itself a hole.

    Examples
    --------
    >>> holes_of(np.array([-1, 0, 0]), np.array([0, 1, 1]), 0)
    array([1, 2])
    """
    k = as_index(ring, len(parents), "ring")
    if depth[k] % 2:
        raise ValueError(
            f"ring {k} is a hole (depth {int(depth[k])}); holes_of takes an outer ring, "
            f"for example its parent {int(parents[k])}"
        )
    return np.flatnonzero(np.asarray(parents) == k)


def shapes(parents, depth) -> list[tuple[int, np.ndarray]]:
    """Every outer ring with its holes, as ``(outer, holes)`` index pairs.

    Examples
    --------
    >>> [(o, h.tolist()) for o, h in shapes(np.array([-1, 0, -1]), np.array([0, 1, 0]))]
    [(0, [1]), (2, [])]
    """
    outers, shape = shape_index(parents, depth)
    is_hole = np.asarray(depth) % 2 == 1
    holes = np.flatnonzero(is_hole)
    holes = holes[np.argsort(shape[holes], kind="stable")]
    counts = np.bincount(shape[holes], minlength=outers.size)
    pieces = np.split(holes, np.cumsum(counts)[:-1]) if outers.size else []
    return [(int(o), h) for o, h in zip(outers, pieces, strict=True)]


def hierarchy_of(contours) -> tuple[np.ndarray, np.ndarray]:
    """``(parents, depth)`` of `contours`, from its cache when it has one.

    A :class:`~marching_squares.Contours` computes its hierarchy once and
    keeps it (its ``parents`` and ``depth``); any other object with the
    same ring attributes gets :func:`ring_hierarchy` computed afresh.

    Examples
    --------
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((5, 5)); image[1:4, 1:4] = 1
    >>> [a.tolist() for a in hierarchy_of(marching_squares(image, 0.5))]
    [[-1], [0]]
    """
    if hasattr(contours, "parents") and hasattr(contours, "depth"):
        return contours.parents, contours.depth
    return ring_hierarchy(contours)


def _contains(polygon, points) -> np.ndarray:
    """Whether each point lies inside `polygon` (K, 2), by the even-odd rule."""
    x, y = points[:, 0, None], points[:, 1, None]
    x0, y0 = polygon[:, 0], polygon[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    straddles = (y0 > y) != (y1 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return np.count_nonzero(straddles & (x < x_cross), axis=1) % 2 == 1


def _groups_by_containment(contours) -> list[list[int]]:
    """:func:`shape_groups` for a result with open chains: containment tests.

    Each hole (closed, negative area) joins the smallest outer ring (closed,
    positive area) that contains its first vertex; a hole inside no outer
    ring is a group of its own.  Open chains and rings of zero area are
    left out.
    """
    vertices = np.asarray(contours.vertices, dtype=np.float64).reshape(-1, 2)
    offsets = np.asarray(contours.offsets, dtype=np.int64)
    closed = np.asarray(contours.closed, dtype=bool)
    areas = signed_areas(vertices, offsets)
    outers = np.flatnonzero(closed & (areas > 0))
    holes = np.flatnonzero(closed & (areas < 0))
    owner = np.full(holes.size, -1, dtype=np.int64)
    if holes.size and outers.size:
        probes = vertices[offsets[holes]]
        smallest = np.full(holes.size, np.inf)
        for k in outers:
            inside = _contains(vertices[offsets[k] : offsets[k + 1]], probes)
            better = inside & (areas[k] < smallest)
            smallest[better], owner[better] = areas[k], k
    groups = {int(k): [int(k)] for k in outers}
    for hole, parent in zip(holes.tolist(), owner.tolist(), strict=True):
        groups.setdefault(parent if parent >= 0 else hole, []).append(hole)
    return [groups[k] for k in sorted(groups)]


def shape_groups(contours) -> list[list[int]]:
    """Group the closed rings into shapes: an outer ring with its holes.

    A hole belongs to the outer ring of the region it is cut out of; a
    shape inside a hole is a shape of its own.  When every ring is closed
    this is :func:`shapes` of the ring hierarchy; with open chains
    (``pad=False``), which have no hierarchy, each hole (negative signed
    area) joins the smallest outer ring (positive signed area) that
    contains it, and the open chains are left out.

    Parameters
    ----------
    contours : Contours
        Or anything with ``vertices``, ``offsets``, ``closed``, ``cases``
        and ``shape``.

    Returns
    -------
    list of list of int
        One list per shape: the outer ring index first, then its holes, in
        ring order.  Shapes are sorted by their outer ring index; a hole
        with no enclosing ring (only possible with open chains around it)
        makes a group of its own.

    Examples
    --------
    >>> from marching_squares import marching_squares
    >>> ring = np.zeros((9, 9)); ring[1:8, 1:8] = 1; ring[3:6, 3:6] = 0
    >>> ring[4, 4] = 1                      # a dot inside the hole
    >>> shape_groups(marching_squares(ring, 0.5))
    [[0, 1], [2]]
    """
    if not np.asarray(contours.closed, dtype=bool).all():
        return _groups_by_containment(contours)
    return [
        [outer, *(int(hole) for hole in holes)] for outer, holes in shapes(*hierarchy_of(contours))
    ]
