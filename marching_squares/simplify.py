"""Fewer vertices, the same shapes: lossless clean-up and topology-safe simplification.

:meth:`marching_squares.Contours.simplify` calls :func:`kept_vertices`, which
keeps a subset of the vertices of every ring, in their order:

* ``tolerance=0`` drops the vertices that lie *exactly* on the straight
  segment between their two neighbours (the runs along grid lines and the
  image border that binary images are full of).  The region is the same
  point set, so no area changes, in exact arithmetic.
* A positive tolerance runs Douglas-Peucker on every ring at once
  (vectorized over the rings), then repairs what it broke: every new
  segment (a *shortcut* over dropped vertices) that touches another
  segment, folds back on its neighbour, flips its ring's orientation or
  moves its ring across another ring gets back the dropped vertex farthest
  from it, and the checks run again until nothing is left to repair.
  Every step only adds vertices back, so this ends, at worst with the
  original rings.

Guarantees
----------
For every tolerance: kept vertices are original vertices (with their
``vertex_pixels``), in the original order; open chains keep both end
points; closed rings keep at least three distinct vertices and no two
consecutive coincident ones; vertices that several rings (or a ring twice)
share, where rings touch, are kept.  For a positive tolerance also their
ring neighbours are kept, so every stretch where rings touch stays as it
was, and:

* no new segment touches or crosses any other segment (of its own ring or
  another), so the rings stay as valid for shapely as the originals;
* every ring keeps the sign of its area and the side of every other ring
  it lay on (so ``parents`` and ``depth`` are unchanged);
* every dropped vertex is within `tolerance` of the new segment that
  replaces it, so the Hausdorff distance between a ring and its simplified
  form is at most `tolerance` (up to floating-point rounding of that
  distance).

Exactness
---------
"On the segment", "touches" and "which side" are decided exactly: the sign
of the orientation determinant is taken from floating point where
Shewchuk's error bound proves it, else from an error-free expansion
(Dekker's product, Knuth's sum), else from Python fractions.  Candidate
pairs (segment with segment, point with dropped stretch) come from a
uniform grid of their bounding boxes, in NumPy, with no per-ring Python
loop.
"""

from __future__ import annotations

import numbers

import numpy as np

from ._exact import rational_orientation, sign_of_sum, two_product, two_sum
from ._rings import ring_of_vertex, signed_areas, successors
from ._validation import nonnegative_finite

__all__ = ["kept_vertices", "check_tolerance", "orientation"]

#: Shewchuk's bound on the rounding error of the 2-D orientation determinant.
_ORIENT_BOUND = (3.0 + 16.0 * 2.0**-53) * 2.0**-53
#: Dekker's splitter for float64: 2**27 + 1.
#: Differences whose products stay clear of overflow and underflow.
_SAFE_SMALL, _SAFE_LARGE = 2.0**-450, 2.0**450


# -- exact orientation -----------------------------------------------------------------


def _exact_orientation(a, b, c) -> np.ndarray:
    """Exact orientation signs where the floating-point filter could not decide."""
    differences = [a[:, 0] - c[:, 0], b[:, 1] - c[:, 1], a[:, 1] - c[:, 1], b[:, 0] - c[:, 0]]
    pairs = ((a[:, 0], c[:, 0]), (b[:, 1], c[:, 1]), (a[:, 1], c[:, 1]), (b[:, 0], c[:, 0]))
    exact = np.ones(len(a), dtype=bool)
    for difference, (left, right) in zip(differences, pairs, strict=True):
        magnitude = np.abs(difference)
        exact &= two_sum(left, -right)[1] == 0
        exact &= (magnitude == 0) | ((magnitude > _SAFE_SMALL) & (magnitude < _SAFE_LARGE))
    sign = np.zeros(len(a), dtype=np.int8)
    acx, bcy, acy, bcx = (d[exact] for d in differences)
    left, left_error = two_product(acx, bcy)
    right, right_error = two_product(acy, bcx)
    sign[exact] = sign_of_sum([left_error, -right_error, left, -right])
    for k in np.flatnonzero(~exact):
        sign[k] = rational_orientation(a[k], b[k], c[k])
    return sign


def orientation(a, b, c) -> np.ndarray:
    """Exact sign of the turn a -> b -> c for arrays of points.

    Parameters
    ----------
    a, b, c : array_like of float, shape (K, 2)
        Points (x, y).

    Returns
    -------
    ndarray of int8, shape (K,)
        +1 where c lies left of the line a -> b (a counter-clockwise turn
        with the y axis up), -1 right of it, 0 exactly on it.

    Examples
    --------
    >>> orientation([[0, 0], [0, 0]], [[1, 1], [1, 1]], [[0.1, 0.1], [0, 1]]).tolist()
    [0, 1]
    >>> a, b, c = [0.1, 0.2], [0.3, 0.7], [0.2, 0.45]    # as floats, not quite on a line
    >>> (a[0] - c[0]) * (b[1] - c[1]) - (a[1] - c[1]) * (b[0] - c[0])   # rounded to zero
    0.0
    >>> orientation([a], [b], [c]).tolist()
    [-1]
    """
    a, b, c = (np.asarray(p, dtype=np.float64).reshape(-1, 2) for p in (a, b, c))
    left = (a[:, 0] - c[:, 0]) * (b[:, 1] - c[:, 1])
    right = (a[:, 1] - c[:, 1]) * (b[:, 0] - c[:, 0])
    det = left - right
    sign = np.sign(det).astype(np.int8)
    unsure = np.abs(det) <= _ORIENT_BOUND * (np.abs(left) + np.abs(right))
    if unsure.any():
        sign[unsure] = _exact_orientation(a[unsure], b[unsure], c[unsure])
    return sign


# -- rings, shared vertices and the lossless pass -------------------------------------


def _shared_vertices(vertices) -> np.ndarray:
    """Whether each vertex's position is also the position of another vertex."""
    # Complex numbers sort by real part, then imaginary part: (x, y) order.
    order = np.argsort(vertices[:, 0] + 1j * vertices[:, 1], kind="stable")
    ordered = vertices[order]
    same = np.all(ordered[1:] == ordered[:-1], axis=1)
    shared = np.zeros(len(vertices), dtype=bool)
    shared[order[1:][same]] = True
    shared[order[:-1][same]] = True
    return shared


def _open_ends(offsets, closed) -> np.ndarray:
    """Indices of the first and last vertex of every open chain."""
    starts, stops = offsets[:-1][~closed], offsets[1:][~closed]
    nonempty = stops > starts
    return np.concatenate([starts[nonempty], stops[nonempty] - 1])


def _predecessors(offsets) -> np.ndarray:
    """Index of the previous vertex of every vertex in its ring, wrapping around."""
    following = successors(offsets)
    previous = np.empty_like(following)
    previous[following] = np.arange(following.size)
    return previous


def _collinear_between(vertices, offsets) -> np.ndarray:
    """Whether each vertex lies exactly on the segment between its two neighbours."""
    previous, following = vertices[_predecessors(offsets)], vertices[successors(offsets)]
    on_line = orientation(previous, vertices, following) == 0
    # On the line, it lies between them iff it is not a turn back: the
    # neighbours lie on opposite sides of it along some axis (exact signs).
    toward_previous = np.sign(previous - vertices)
    toward_following = np.sign(following - vertices)
    opposite = np.any(toward_previous * toward_following < 0, axis=1)
    return on_line & opposite


def _lossless_keep(vertices, offsets, closed) -> np.ndarray:
    """The vertices that ``tolerance=0`` keeps: all but the exactly collinear ones."""
    keep = ~_collinear_between(vertices, offsets) | _shared_vertices(vertices)
    keep[_open_ends(offsets, closed)] = True
    ring = ring_of_vertex(offsets)
    too_few = closed & (np.bincount(ring[keep], minlength=closed.size) < 3)
    keep[too_few[ring]] = True  # cannot happen for valid rings; a safety net
    return keep


# -- spans: the stretches between consecutive kept vertices ----------------------------


class _Spans:
    """The segments between consecutive kept vertices of every ring.

    Span ``k`` runs from local index ``start[k]`` to ``stop[k]`` of its ring
    (``stop`` may pass the ring's end and wrap around, for the span that
    closes a ring); the vertices strictly between are the dropped ones.
    """

    def __init__(self, ring_start, ring_length, ring, start, stop):
        self.ring_start, self.ring_length, self.ring = ring_start, ring_length, ring
        self.start, self.stop = start, stop

    def subset(self, which) -> _Spans:
        return _Spans(
            self.ring_start[which],
            self.ring_length[which],
            self.ring[which],
            self.start[which],
            self.stop[which],
        )

    def vertex(self, local) -> np.ndarray:
        """Global vertex index of local index `local` (one per span)."""
        return self.ring_start + local % self.ring_length

    def shortcut(self) -> np.ndarray:
        """Whether each span drops at least one vertex."""
        return self.stop - self.start > 1

    def stretch(self, *, ends: bool):
        """Per vertex of every span's stretch: its span and its global index.

        The stretch holds the dropped vertices, plus both end points if `ends`.
        """
        first = self.start + (0 if ends else 1)
        counts = self.stop + (1 if ends else 0) - first
        span = np.repeat(np.arange(counts.size), counts)
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
        local = first[span] + np.arange(span.size) - starts[span]
        return span, self.ring_start[span] + local % self.ring_length[span], counts


def _spans(keep, offsets, closed) -> _Spans:
    """The spans between consecutive kept vertices (closed rings wrap around)."""
    kept = np.flatnonzero(keep)
    ring = ring_of_vertex(offsets)[kept]
    ring_start, ring_length = offsets[:-1][ring], np.diff(offsets)[ring]
    local = kept - ring_start
    last = np.ones(kept.size, dtype=bool)
    last[:-1] = ring[1:] != ring[:-1]
    first = np.flatnonzero(np.concatenate([[True], last[:-1]]))
    stop = np.empty_like(local)
    stop[:-1] = local[1:]
    stop[last] = local[first] + ring_length[last]  # wrap to the ring's first kept
    use = ~last | closed[ring]
    return _Spans(ring_start[use], ring_length[use], ring[use], local[use], stop[use])


def _segment_distances(points, a, b) -> np.ndarray:
    """Distance of each point to the segment a-b; infinite if a and b coincide."""
    dx, dy = b[:, 0] - a[:, 0], b[:, 1] - a[:, 1]
    px, py = points[:, 0] - a[:, 0], points[:, 1] - a[:, 1]
    length2 = dx * dx + dy * dy
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.clip((px * dx + py * dy) / length2, 0.0, 1.0)
    distance = np.hypot(px - t * dx, py - t * dy)
    distance[~(length2 > 0)] = np.inf
    return distance


def _farthest(vertices, spans: _Spans):
    """Per span with dropped vertices: the largest distance and its local index.

    Returns ``(which, distance, local)``: the spans that drop something, and
    for each the distance of its farthest dropped vertex from the span's
    segment and that vertex's local index (the first of equals).
    """
    which = np.flatnonzero(spans.shortcut())
    inner = spans.subset(which)
    span, vertex, counts = inner.stretch(ends=False)
    a = vertices[inner.vertex(inner.start)][span]
    b = vertices[inner.vertex(inner.stop)][span]
    distance = _segment_distances(vertices[vertex], a, b)
    if not distance.size:
        return which, distance, np.zeros(0, np.int64)
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    largest = np.maximum.reduceat(distance, starts)
    hits = np.flatnonzero(distance == largest[span])
    position = hits[np.concatenate([[True], span[hits][1:] != span[hits][:-1]])]
    return which, largest, inner.start[span[position]] + 1 + position - starts[span[position]]


# -- Douglas-Peucker on every ring at once ---------------------------------------------


def _first_per_ring(hits, ring) -> np.ndarray:
    """The first of the ascending vertex indices `hits` in each ring."""
    owner = ring[hits]
    return hits[np.concatenate([[True], owner[1:] != owner[:-1]])] if hits.size else hits


def _anchors(vertices, offsets, ring, rings) -> tuple[np.ndarray, np.ndarray]:
    """Per ring of `rings` (non-empty): its lowest (x, y) vertex, the farthest from it."""
    starts = offsets[:-1]
    x, y = vertices[:, 0], vertices[:, 1]
    lowest_x = np.minimum.reduceat(x, starts[rings])[np.searchsorted(rings, ring)]
    leftmost = x == lowest_x
    lowest_y = np.full(len(offsets) - 1, np.inf)
    np.minimum.at(lowest_y, ring[leftmost], y[leftmost])
    anchor = _first_per_ring(np.flatnonzero(leftmost & (y == lowest_y[ring])), ring)
    gap = vertices - vertices[anchor][np.searchsorted(rings, ring)]
    distance2 = gap[:, 0] ** 2 + gap[:, 1] ** 2
    largest = np.maximum.reduceat(distance2, starts[rings])[np.searchsorted(rings, ring)]
    return anchor, _first_per_ring(np.flatnonzero(distance2 == largest), ring)


def _initial_keep(vertices, offsets, closed, shared) -> np.ndarray:
    """The vertices every positive tolerance keeps, before Douglas-Peucker.

    Shared vertices and their ring neighbours (so touching stretches stay as
    they are), open chains' end points, and two anchors per closed ring: its
    lowest (x, y) vertex and the vertex farthest from it.
    """
    keep = shared.copy()
    shared = np.flatnonzero(shared)
    keep[successors(offsets)[shared]] = True
    keep[_predecessors(offsets)[shared]] = True
    keep[_open_ends(offsets, closed)] = True
    ring = ring_of_vertex(offsets)
    rings = np.flatnonzero(np.diff(offsets) > 0)
    anchor, farthest = _anchors(vertices, offsets, ring, rings)
    keep[anchor[closed[rings]]] = True
    keep[farthest[closed[rings]]] = True
    return keep


def _split(keep, vertices, spans: _Spans, which) -> np.ndarray:
    """Keep the farthest dropped vertex of each span in `which`; return them."""
    spans = spans.subset(which)
    selected, _, local = _farthest(vertices, spans)
    added = spans.subset(selected).vertex(local)
    keep[added] = True
    return added


def _refine_next_to(keep, vertices, doubled, offsets, closed, added, tolerance) -> None:
    """Douglas-Peucker again on the spans that end at a newly kept vertex.

    A dropped vertex within `tolerance` of a span's segment need not be
    within it of the two shorter segments that replace it.
    """
    new = np.zeros(len(vertices), dtype=bool)
    new[added] = True
    spans = _spans(keep, offsets, closed)
    touched = new[spans.vertex(spans.start)] | new[spans.vertex(spans.stop)]
    _douglas_peucker(keep, doubled, offsets, spans.subset(touched), tolerance)


def _doubled_rings(vertices, offsets) -> tuple[np.ndarray, np.ndarray]:
    """x and y with every ring stored twice in a row.

    Local index ``k`` of ring ``r`` (``k`` below twice its length) is then
    at ``2 * offsets[r] + k``: a span's vertices are one contiguous run even
    where the span wraps past its ring's end.
    """
    lengths = np.diff(offsets)
    within = np.arange(2 * len(vertices)) - np.repeat(2 * offsets[:-1], 2 * lengths)
    source = np.repeat(offsets[:-1], 2 * lengths) + within % np.repeat(lengths, 2 * lengths)
    return vertices[source, 0].copy(), vertices[source, 1].copy()


def _farthest_in_runs(x, y, first, start, stop):
    """Per span: the largest squared distance of a dropped vertex, and its local index.

    `first` is where each span's ring starts in the doubled arrays; every
    span must drop at least one vertex.  A span whose ends coincide gets an
    infinite distance, so it always splits.
    """
    counts = stop - start - 1
    ax, ay = x[first + start], y[first + start]
    dx, dy = x[first + stop] - ax, y[first + stop] - ay
    length2 = dx * dx + dy * dy
    runs = np.cumsum(counts) - counts
    where = np.arange(int(counts.sum())) + np.repeat(first + start + 1 - runs, counts)
    px, py = x[where] - np.repeat(ax, counts), y[where] - np.repeat(ay, counts)
    dx, dy = np.repeat(dx, counts), np.repeat(dy, counts)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.clip((px * dx + py * dy) / np.repeat(length2, counts), 0.0, 1.0)
    ex, ey = px - t * dx, py - t * dy
    distance2 = ex * ex + ey * ey
    distance2[np.repeat(~(length2 > 0), counts)] = np.inf
    largest = np.maximum.reduceat(distance2, runs)
    hits = np.flatnonzero(distance2 == np.repeat(largest, counts))
    owner = np.searchsorted(runs, hits, side="right") - 1
    position = hits[np.concatenate([[True], owner[1:] != owner[:-1]])]
    return largest, position - runs + start + 1


def _douglas_peucker(keep, doubled, offsets, spans: _Spans, tolerance: float) -> None:
    """Keep, in place, every vertex Douglas-Peucker needs within each span.

    All spans are refined at once: one vectorized pass per level of the
    recursion, over the spans still farther than `tolerance` from a vertex.
    `doubled` is :func:`_doubled_rings` of the vertices.
    """
    x, y = doubled
    ring, start, stop = spans.ring, spans.start, spans.stop
    limit = tolerance * tolerance
    while True:
        active = stop - start > 1
        ring, start, stop = ring[active], start[active], stop[active]
        if not ring.size:
            return
        largest, middle = _farthest_in_runs(x, y, 2 * offsets[ring], start, stop)
        split = largest > limit
        ring, start, stop, middle = ring[split], start[split], stop[split], middle[split]
        keep[offsets[ring] + middle % np.diff(offsets)[ring]] = True
        ring = np.concatenate([ring, ring])
        start, stop = np.concatenate([start, middle]), np.concatenate([middle, stop])


def _three_per_ring(keep, vertices, offsets, closed) -> np.ndarray:
    """Give every closed ring that kept only two vertices a third; return them."""
    ring = ring_of_vertex(offsets)
    two = closed & (np.bincount(ring[keep], minlength=closed.size) == 2)
    if not two.any():
        return np.zeros(0, dtype=np.int64)
    spans = _spans(keep & two[ring], offsets, closed)
    which, distance, local = _farthest(vertices, spans)
    order = np.lexsort((-distance, spans.ring[which]))
    chosen = order[np.concatenate([[True], np.diff(spans.ring[which][order]) != 0])]
    added = spans.subset(which[chosen]).vertex(local[chosen])
    keep[added] = True
    return added


# -- candidate pairs from a grid of bounding boxes -------------------------------------


def _cells(points, origin, cell) -> np.ndarray:
    """Grid cell (column, row) of each point."""
    return np.floor((points - origin) / cell).astype(np.int64)


def _cell_keys(column, row) -> np.ndarray:
    return row * (1 << 31) + column


def _box_cells(low, high, origin, cell):
    """Every grid cell that each box covers: (box index, cell key) pairs."""
    first, last = _cells(low, origin, cell), _cells(high, origin, cell)
    size = last - first + 1
    counts = size[:, 0] * size[:, 1]
    box = np.repeat(np.arange(len(low)), counts)
    within = np.arange(box.size) - np.repeat(np.cumsum(counts) - counts, counts)
    column = first[box, 0] + within % size[box, 0]
    row = first[box, 1] + within // size[box, 0]
    return box, _cell_keys(column, row)


def _box_pairs(low_a, high_a, low_b, high_b):
    """All pairs (i, j) whose closed boxes ``a[i]`` and ``b[j]`` overlap.

    Boxes are bucketed into a uniform grid with cells about the size of the
    boxes of `a`; pairs that share a cell are compared.  A pair is reported
    only from the cell that holds the lower corner of the boxes'
    intersection, so each pair once, with no deduplication.
    """
    if not len(low_a) or not len(low_b):
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    origin = np.minimum(low_a.min(axis=0), low_b.min(axis=0))
    span = np.maximum(high_a.max(axis=0), high_b.max(axis=0)) - origin
    extent = np.max(high_a - low_a, axis=1)
    cell = max(float(np.percentile(extent, 75)), float(span.max()) / 2**20, 1e-300)
    box_a, key_a = _box_cells(low_a, high_a, origin, cell)
    box_b, key_b = _box_cells(low_b, high_b, origin, cell)
    order = np.argsort(key_b, kind="stable")
    box_b, key_b = box_b[order], key_b[order]
    begin = np.searchsorted(key_b, key_a, side="left")
    counts = np.searchsorted(key_b, key_a, side="right") - begin
    left = np.repeat(box_a, counts)
    at = np.repeat(key_a, counts)
    right = box_b[np.repeat(begin - np.cumsum(counts) + counts, counts) + np.arange(left.size)]
    overlap = np.all((low_a[left] <= high_b[right]) & (low_b[right] <= high_a[left]), axis=1)
    left, right, at = left[overlap], right[overlap], at[overlap]
    corner = _cells(np.maximum(low_a[left], low_b[right]), origin, cell)
    once = _cell_keys(corner[:, 0], corner[:, 1]) == at
    return left[once], right[once]


# -- the checks: contacts, folds, orientation, sides -----------------------------------


def _on_segment_box(p, q, r) -> np.ndarray:
    """Whether r lies in the bounding box of segment p-q (exact comparisons)."""
    return np.all((np.minimum(p, q) <= r) & (r <= np.maximum(p, q)), axis=1)


def _segments_meet(p1, p2, q1, q2) -> np.ndarray:
    """Whether the closed segments p1-p2 and q1-q2 share a point, exactly."""
    o1, o2 = orientation(p1, p2, q1), orientation(p1, p2, q2)
    o3, o4 = orientation(q1, q2, p1), orientation(q1, q2, p2)
    crossing = (o1 * o2 < 0) & (o3 * o4 < 0)
    touching = (
        ((o1 == 0) & _on_segment_box(p1, p2, q1))
        | ((o2 == 0) & _on_segment_box(p1, p2, q2))
        | ((o3 == 0) & _on_segment_box(q1, q2, p1))
        | ((o4 == 0) & _on_segment_box(q1, q2, p2))
    )
    return crossing | touching


def _folds(before, corner, after) -> np.ndarray:
    """Whether the path before -> corner -> after turns straight back on itself."""
    on_line = orientation(before, corner, after) == 0
    same_way = np.any(np.sign(before - corner) * np.sign(after - corner) > 0, axis=1)
    return on_line & same_way


def _contacts(vertices, spans: _Spans) -> np.ndarray:
    """Spans whose segment meets a segment it should not, or folds back.

    Only pairs with at least one shortcut are tested: two original edges
    meet exactly as they did before.  Consecutive segments of a ring may
    only share their common end point.
    """
    head = spans.vertex(spans.start)
    tail = spans.vertex(spans.stop)
    p, q = vertices[head], vertices[tail]
    low, high = np.minimum(p, q), np.maximum(p, q)
    shortcuts = np.flatnonzero(spans.shortcut())
    left, right = _box_pairs(low[shortcuts], high[shortcuts], low, high)
    left = shortcuts[left]
    keep = (left != right) & ~(spans.shortcut()[right] & (right < left))  # each pair once
    left, right = left[keep], right[keep]
    follows = tail[left] == head[right]
    precedes = tail[right] == head[left]
    apart = ~follows & ~precedes
    bad = np.zeros(len(head), dtype=bool)
    meet = _segments_meet(p[left[apart]], q[left[apart]], p[right[apart]], q[right[apart]])
    bad[left[apart][meet]] = bad[right[apart][meet]] = True
    for first, second in ((left[follows], right[follows]), (right[precedes], left[precedes])):
        fold = _folds(p[first], q[first], q[second])
        bad[first[fold]] = bad[second[fold]] = True
    return bad


def _flipped(vertices, offsets, closed, keep, spans: _Spans) -> np.ndarray:
    """Spans of closed rings whose signed area changed sign (or became zero)."""
    ring = ring_of_vertex(offsets)
    counts = np.bincount(ring[keep], minlength=closed.size)
    before = np.sign(signed_areas(vertices, offsets))
    after = np.sign(signed_areas(vertices[keep], np.concatenate([[0], np.cumsum(counts)])))
    flipped = closed & (after != before)
    return flipped[spans.ring] & spans.shortcut()


def _probes(keep, shared, offsets):
    """One kept vertex per non-empty ring: an unshared one where the ring has one."""
    ring = ring_of_vertex(offsets)
    kept = np.flatnonzero(keep)
    # Unshared vertices sort first within each ring.
    order = kept[np.lexsort((kept, shared[kept], ring[kept]))]
    first = np.ones(order.size, dtype=bool)
    first[1:] = ring[order][1:] != ring[order][:-1]
    return order[first], ring[order[first]]


def _windings(vertices, stretch_vertex, stretch_start, counts, pocket, point):
    """Winding number of pocket ``pocket[k]`` around point ``point[k]``, exactly.

    A pocket is a span's original stretch of vertices, closed by the span's
    segment back to its first vertex.  Also returns whether each point lies
    on its pocket's boundary (where the winding number means nothing).
    """
    edges = counts[pocket]
    pair = np.repeat(np.arange(pocket.size), edges)
    step = np.arange(pair.size) - np.repeat(np.cumsum(edges) - edges, edges)
    base = stretch_start[pocket][pair]
    u = stretch_vertex[base + step]
    w = stretch_vertex[base + (step + 1) % edges[pair]]
    u, w, b = vertices[u], vertices[w], vertices[point][pair]
    upward = (u[:, 1] <= b[:, 1]) & (w[:, 1] > b[:, 1])
    downward = (u[:, 1] > b[:, 1]) & (w[:, 1] <= b[:, 1])
    # A shared probe may lie on the pocket's boundary (where its ring touches
    # the pocket's ring): it has no winding number there, which is flagged.
    near = np.flatnonzero(upward | downward | _on_segment_box(u, w, b))
    side = orientation(u[near], w[near], b[near])
    turn = np.zeros(pair.size, dtype=np.int64)
    turn[near] = np.where(upward[near] & (side > 0), 1, 0)
    turn[near] -= np.where(downward[near] & (side < 0), 1, 0)
    on_boundary = np.zeros(pocket.size, dtype=bool)
    on_boundary[pair[near[(side == 0) & _on_segment_box(u[near], w[near], b[near])]]] = True
    return np.bincount(pair, weights=turn, minlength=pocket.size).astype(np.int64), on_boundary


def _moved_sides(vertices, offsets, keep, shared, spans: _Spans) -> np.ndarray:
    """Spans whose dropped stretch carried another ring to its other side.

    The region of a ring changes by its *pockets* (each dropped stretch with
    the new segment).  No segments touch by now, so a ring lies wholly on
    one side of another; a probe vertex of ring B changed sides of ring A
    iff the winding numbers of A's pockets around it add up to non-zero.
    The probe is a kept vertex no other vertex shares, where B has one; a
    shared probe that lies on the boundary of one of A's pockets (B touches
    A there) leaves the pair A, B unchecked.
    """
    shortcuts = np.flatnonzero(spans.shortcut())
    pockets = spans.subset(shortcuts)
    span, stretch_vertex, counts = pockets.stretch(ends=True)
    stretch_start = np.cumsum(counts) - counts
    points = vertices[stretch_vertex]
    low = np.minimum.reduceat(points, stretch_start) if points.size else points
    high = np.maximum.reduceat(points, stretch_start) if points.size else points
    probe, probe_ring = _probes(keep, shared, offsets)
    pocket, which = _box_pairs(low, high, vertices[probe], vertices[probe])
    other = pockets.ring[pocket] != probe_ring[which]
    pocket, which = pocket[other], which[other]
    winding, on_boundary = _windings(
        vertices, stretch_vertex, stretch_start, counts, pocket, probe[which]
    )
    group = pockets.ring[pocket] * (len(offsets) - 1) + probe_ring[which]
    total = np.zeros(pocket.size, dtype=np.int64)
    touching = np.zeros(pocket.size, dtype=bool)
    if pocket.size:
        unique, inverse = np.unique(group, return_inverse=True)
        total = np.bincount(inverse, weights=winding, minlength=unique.size)[inverse]
        touching = np.bincount(inverse, weights=on_boundary, minlength=unique.size)[inverse] > 0
    bad = np.zeros(len(spans.start), dtype=bool)
    bad[shortcuts[pocket[(total != 0) & (winding != 0) & ~touching]]] = True
    return bad


# -- the public functions --------------------------------------------------------------


def _repair(keep, vertices, doubled, offsets, closed, shared, tolerance) -> int:
    """Add dropped vertices back until no check fails; return the rounds taken."""
    rounds = 0
    while True:
        spans = _spans(keep, offsets, closed)
        bad = _contacts(vertices, spans)
        if not bad.any():
            bad = _flipped(vertices, offsets, closed, keep, spans)
        if not bad.any():
            bad = _moved_sides(vertices, offsets, keep, shared, spans)
        if not bad.any():
            return rounds
        added = _split(keep, vertices, spans, np.flatnonzero(bad))
        _refine_next_to(keep, vertices, doubled, offsets, closed, added, tolerance)
        rounds += 1


def check_tolerance(tolerance) -> float:
    """Return a simplification tolerance as a float, or raise naming the problem.

    Raises
    ------
    TypeError
        If it is not a real number (booleans and strings are refused).
    ValueError
        If it is negative, infinite or NaN.

    Examples
    --------
    >>> check_tolerance(0.5)
    0.5
    """
    if isinstance(tolerance, (bool, np.bool_)) or not isinstance(tolerance, numbers.Real):
        raise TypeError(f"tolerance must be a real number, got {tolerance!r}")
    return nonnegative_finite(tolerance, "tolerance")


def kept_vertices(vertices, offsets, closed, tolerance=0.0) -> np.ndarray:
    """Which vertices a simplification with `tolerance` keeps.

    Parameters
    ----------
    vertices : array_like of float, shape (N, 2)
        The rings, stored flat as in :class:`~marching_squares.Contours`.
    offsets : array_like of int, shape (R + 1,)
    closed : array_like of bool, shape (R,)
    tolerance : float, optional
        0 (the default) drops only the vertices exactly on the segment
        between their neighbours; a positive value is the largest distance
        a dropped vertex may have from the segment that replaces it.

    Returns
    -------
    ndarray of bool, shape (N,)

    Examples
    --------
    >>> square = [[0, 0], [1, 0], [2, 0], [2, 2], [0, 2]]
    >>> kept_vertices(square, [0, 5], [True]).tolist()
    [True, False, True, True, True]
    """
    tolerance = check_tolerance(tolerance)
    vertices = np.asarray(vertices, dtype=np.float64).reshape(-1, 2)
    offsets = np.asarray(offsets, dtype=np.int64)
    closed = np.asarray(closed, dtype=bool)
    if not len(vertices):
        return np.zeros(0, dtype=bool)
    if tolerance == 0:
        return _lossless_keep(vertices, offsets, closed)
    shared = _shared_vertices(vertices)
    doubled = _doubled_rings(vertices, offsets)
    keep = _initial_keep(vertices, offsets, closed, shared)
    _douglas_peucker(keep, doubled, offsets, _spans(keep, offsets, closed), tolerance)
    added = _three_per_ring(keep, vertices, offsets, closed)
    _refine_next_to(keep, vertices, doubled, offsets, closed, added, tolerance)
    _repair(keep, vertices, doubled, offsets, closed, shared, tolerance)
    return keep
