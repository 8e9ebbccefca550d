"""The kernel's clean-up: merge coincident vertices, drop collapsed rings.

Values exactly at iso, the border closure and missing pixels put vertices on
pixel centres, where two consecutive vertices of a ring can coincide and a
ring can collapse to fewer than three distinct points.  The rules are those
of :mod:`marching_squares.reference.cleanup`; a test holds the two equal.
"""

from __future__ import annotations

import numpy as np

from .._exact import EPS, UNDERFLOW, rational_orientation
from .._rings import ring_of_vertex, rings_kept, rings_taken, successors, zero_area_rings

__all__ = [
    "centre_positions",
    "clean_rings",
    "collapsed_rings",
    "compact",
    "kept_positions",
    "remove_spikes",
    "tidy_rings",
]


def centre_positions(vertices, near_centre) -> np.ndarray:
    """The positions of the vertices that lie exactly on a pixel centre.

    `near_centre` marks where the crossing fraction t is 0 or 1, or so close
    to it that a coordinate may round to an integer
    (:func:`.vertices.near_pixel_centre`); the coordinates confirm.
    """
    near_index = np.flatnonzero(near_centre)
    near_xy = vertices[near_index]
    return near_index[np.all(near_xy == np.rint(near_xy), axis=1)]


def clean_rings(vertices, candidates, offsets, closed, width, height, keep_flat=False):
    """Merge consecutive coincident vertices and drop collapsed rings.

    Parameters are the vertices ring after ring, (N, 2) as (x, y), the
    sorted positions of those on a pixel centre (`candidates`, from
    :func:`centre_positions`), and the rings' `offsets` and `closed`.
    Returns ``(kept, offsets, closed)``: `kept` is None when every vertex
    stays, else the kept positions as ``(starts, stops)`` blocks (see
    :func:`_take_intervals`); then the new `offsets` and `closed`.

    Two vertices can only coincide on a pixel centre (values equal to iso,
    border closure, missing pixels): distinct grid edges have disjoint
    interiors.  So only the `candidates` are examined, each identified by
    its pixel.  Closed rings need three distinct vertices and a non-zero
    area (:func:`_flat_rings`), as the polygon contract says; open chains
    need two distinct vertices.  With `keep_flat`, rings of zero area are
    kept: a filled band needs a level's strips of zero width, which cut
    the other level's strips out of the band.

    Examples
    --------
    >>> strip = np.array([[2.0, 0.0], [2.0, 1.0], [2.0, 2.0], [2.0, 1.0]])
    >>> args = strip, np.arange(4), np.array([0, 4]), np.array([True]), 5, 3
    >>> clean_rings(*args)[1].tolist()  # a strip there and back: no area
    [0]
    """
    n = len(vertices)
    if candidates.size == 0:
        return None, offsets, closed
    survival = _survival(vertices, candidates, offsets, closed, width, height, keep_flat)
    ring, duplicate, alive, closed = survival
    if not duplicate.any() and alive.all():
        return None, offsets, closed

    # Removed: the duplicates, and every vertex of a collapsed ring.  Their
    # number is usually tiny, so the kept vertices are copied as blocks.
    lengths = np.diff(offsets)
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


def collapsed_rings(vertices, candidates, offsets, width, height) -> np.ndarray:
    """The closed rings that :func:`clean_rings` drops, as a mask over the rings.

    For ``pad=False``: the unpadded result is the padded one cut at the
    border, so a ring the padded result drops (fewer than three distinct
    vertices, or zero area) must leave no pieces either; the kernel finds
    these rings before it cuts (:func:`.border.split_at_border`, `dropped`).
    Parameters as for :func:`clean_rings`, every ring closed.

    Examples
    --------
    >>> strip = np.array([[2.0, 0.0], [2.0, 1.0], [2.0, 2.0], [2.0, 1.0]])
    >>> collapsed_rings(strip, np.arange(4), np.array([0, 4]), 5, 3).tolist()
    [True]
    """
    offsets = np.asarray(offsets, dtype=np.int64)
    closed = np.ones(offsets.size - 1, dtype=bool)
    if candidates.size == 0:
        return ~closed
    return ~_survival(vertices, candidates, offsets, closed, width, height)[2]


def _survival(vertices, candidates, offsets, closed, width, height, keep_flat=False):
    """``(ring, duplicate, alive, closed)`` of :func:`clean_rings`' candidates.

    `ring` is the ring of each candidate, `duplicate` whether it repeats the
    vertex before it, `alive` which rings survive, `closed` the rings closed
    once an open chain that returns to its start is closed.
    """
    on_centre = np.zeros(len(vertices), dtype=bool)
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
    if not keep_flat:
        suspect = alive & closed & (centre_count > 0)
        alive &= ~_flat_rings(vertices, offsets, suspect, on_centre)
    return ring, duplicate, alive, closed


def _flat_rings(vertices, offsets, suspect, on_centre) -> np.ndarray:
    """Which of the `suspect` rings have zero area (a mask over all rings).

    Only rings with a vertex on a pixel centre (`on_centre`) can: a ring's
    piece of a cell (the inside corners and the crossings of the cell's
    sides) has a positive area unless a crossing lies on a corner, and a
    ring bounds the pieces beside it.  In a ring of zero area, moreover, a
    vertex off the centres (strictly inside its grid edge) is the tip of a
    degenerate piece: the vertices before and after it are both at the
    centre of its inside pixel.  So a ring with an off-centre vertex whose
    neighbours differ has an area; a few vertices of each ring are looked
    at for one, and only the rings left (a strip of pixels one wide between
    missing pixels, or of pixels exactly at iso) are measured exactly
    (:func:`~marching_squares._rings.zero_area_rings`), duplicates included:
    they add nothing to an area.
    """
    flat = np.zeros(suspect.size, dtype=bool)
    rings = np.flatnonzero(suspect)
    if rings.size == 0:
        return flat
    starts, stops = offsets[rings], offsets[rings + 1]
    lengths = stops - starts
    rings = rings[~_turns_off_centre(vertices, starts, lengths, on_centre, _LOOK_AT)]
    if rings.size:
        flat[rings] = zero_area_rings(*rings_taken(vertices, offsets, rings))
    return flat


#: Vertices of each ring :func:`_flat_rings` looks at before measuring it.
_LOOK_AT = 8


def _turns_off_centre(vertices, starts, lengths, on_centre, count) -> np.ndarray:
    """Whether one of the first `count` vertices of each ring is off the pixel
    centres with different vertices before and after it (see :func:`_flat_rings`)."""
    local = np.arange(count)
    at = starts[:, None] + local % np.maximum(lengths, 1)[:, None]
    before = starts[:, None] + (local - 1) % np.maximum(lengths, 1)[:, None]
    after = starts[:, None] + (local + 1) % np.maximum(lengths, 1)[:, None]
    differ = np.any(vertices[before] != vertices[after], axis=2)
    return np.any(~on_centre[at] & differ & (lengths[:, None] >= 3), axis=1)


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


def compact(array, blocks):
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


def _take_intervals(array, blocks):
    """Concatenate ``array[a:b]`` for the kept blocks, gathered with one mask."""
    starts, stops = blocks
    mask = np.zeros(len(array) + 1, dtype=np.int8)
    np.add.at(mask, starts, 1)
    np.add.at(mask, stops, -1)
    return array[np.cumsum(mask[:-1]).astype(bool)]


def kept_positions(positions, kept):
    """Where the sorted ring `positions` went once :func:`compact` kept `kept`.

    Returns ``(survives, new_positions)``: a mask of the positions that were
    kept, and their new positions.  `kept` None means all stayed.
    """
    if kept is None:
        return np.ones(positions.size, dtype=bool), positions
    starts, stops = kept
    if starts.size == 0:  # nothing kept
        return np.zeros(positions.size, dtype=bool), positions[:0]
    block = np.searchsorted(stops, positions, side="right")
    block_clipped = np.minimum(block, starts.size - 1)
    survives = (block < starts.size) & (positions >= starts.take(block_clipped))
    before = np.concatenate([[0], np.cumsum(stops - starts)])  # kept positions before each block
    block = block_clipped[survives]
    return survives, positions[survives] - starts.take(block) + before.take(block)


def remove_spikes(vertices, successor, candidates) -> np.ndarray:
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
    candidates = _distinct(candidates, len(successor))
    while candidates.size:
        candidates = candidates[successor[candidates] >= 0]
        before = predecessor[candidates]
        after = successor[candidates]
        ok = (before >= 0) & (after >= 0) & (before != candidates)
        candidates, before, after = candidates[ok], before[ok], after[ok]
        incoming = vertices[candidates] - vertices[before]
        outgoing = vertices[after] - vertices[candidates]
        remove = _turns_back(vertices, (before, candidates, after), incoming, outgoing)
        # Never remove two neighbours in the same pass: of marked neighbours,
        # the one at the lower position goes (so a ring whose vertices are
        # all marked still loses some).
        victims = candidates[remove]
        if victims.size == 0:
            break
        marked = np.zeros(len(successor), dtype=bool)
        marked[victims] = True
        marked_only = victims
        before, after = predecessor[victims], successor[victims]
        lowest = (~marked[before] | (before > victims)) & (~marked[after] | (after > victims))
        victims = victims[lowest]
        victims = victims[successor[victims] != victims]
        if victims.size == 0:
            break
        before = predecessor[victims]
        after = successor[victims]
        successor[before] = after
        predecessor[after] = before
        successor[victims] = -2
        predecessor[victims] = -1
        # The neighbours of the removed ones, and those held back this pass.
        candidates = _distinct(np.concatenate([before, after, marked_only]), len(successor))
    return successor


def _turns_back(vertices, triples, incoming, outgoing) -> np.ndarray:
    """Whether a vertex is a repeat of a neighbour or the tip of a spike, exactly.

    `triples` are the positions ``(before, at, after)`` of each vertex and
    its neighbours, `incoming` and `outgoing` the two edges as floats.  A
    repeat has a zero edge (a float difference is zero only for equal
    coordinates); a spike tip has edges exactly on one line pointing
    opposite ways.  The signs of the edge components are exact too, and for
    edges on one line they give the sign of the dot product (which a product
    of two tiny differences could underflow).  Whether the edges are on one
    line is decided exactly: by the components that are zero, else by the
    float cross product when its rounding error bound (the differences, the
    products, the underflow) leaves no doubt, else in rational arithmetic
    from the vertices (:func:`_exactly_on_a_line`).
    """
    ix, iy, ox, oy = incoming[:, 0], incoming[:, 1], outgoing[:, 0], outgoing[:, 1]
    zero_in = (ix == 0) & (iy == 0)
    zero_out = (ox == 0) & (oy == 0)
    opposite = np.sign(ix) * np.sign(ox) + np.sign(iy) * np.sign(oy) < 0
    some_zero = (ix == 0) | (iy == 0) | (ox == 0) | (oy == 0)
    # With an edge component zero (and no zero edge), the cross product is one
    # product of non-zero differences, or none.
    axis_line = ((ix == 0) & (ox == 0)) | ((iy == 0) & (oy == 0))
    result = zero_in | zero_out | (opposite & some_zero & axis_line)
    forward, backward = ix * oy, iy * ox
    bound = 8 * EPS * (np.abs(forward) + np.abs(backward)) + UNDERFLOW
    doubt = np.flatnonzero(opposite & ~some_zero & ~(np.abs(forward - backward) > bound))
    if doubt.size:
        before, at, after = (np.asarray(position)[doubt] for position in triples)
        result[doubt] = _exactly_on_a_line(vertices, before, at, after)
    return result


def _exactly_on_a_line(vertices, before, at, after) -> np.ndarray:
    """Whether each three vertices lie exactly on one line (rational arithmetic)."""
    on_line = np.zeros(before.size, dtype=bool)
    for k, (a, b, c) in enumerate(zip(before.tolist(), at.tolist(), after.tolist(), strict=True)):
        on_line[k] = rational_orientation(vertices[a], vertices[b], vertices[c]) == 0
    return on_line


def _turning_back(vertices, offsets) -> np.ndarray:
    """The positions of the vertices that repeat the next one or tip a spike.

    The pass over every vertex that :func:`remove_spikes` would make first
    (only these vertices, and then their neighbours, can be removed), with
    each vertex's edges found by slicing the flat array and correcting each
    ring's ends rather than by gathering through a successor array, and
    :func:`_turns_back` run only where the float dot product of the two
    edges is not positive (or not a number).
    """
    starts, stops = offsets[:-1], offsets[1:]
    nonempty = stops > starts
    first, last = starts[nonempty], stops[nonempty] - 1
    outgoing = np.empty_like(vertices)
    np.subtract(vertices[1:], vertices[:-1], out=outgoing[:-1])
    outgoing[last] = vertices[first] - vertices[last]
    incoming = np.empty_like(outgoing)
    incoming[1:] = outgoing[:-1]
    incoming[first] = outgoing[last]
    # A repeat has a zero dot product, a spike tip a negative one: on one
    # line, the edges' components have the signs of their exact values, so
    # the two products are never of opposite signs (underflow gives 0).
    dot = incoming[:, 0] * outgoing[:, 0]
    dot += incoming[:, 1] * outgoing[:, 1]
    near = np.flatnonzero(~(dot > 0))  # or NaN
    ring = np.searchsorted(offsets, near, side="right") - 1
    ring_start, ring_last = offsets[ring], offsets[ring + 1] - 1
    before = np.where(near == ring_start, ring_last, near - 1)
    after = np.where(near == ring_last, ring_start, near + 1)
    remove = _turns_back(vertices, (before, near, after), incoming[near], outgoing[near])
    return near[remove]


def _distinct(indices, count) -> np.ndarray:
    """The distinct values of `indices` (in 0..count-1), sorted, by a mask.

    ``np.unique`` sorts or hashes; for indices into a known range a mask is
    one pass (``np.unique`` of a million int64 took 0.9 s with NumPy 2.4,
    the mask 3 ms).
    """
    seen = np.zeros(count, dtype=bool)
    seen[indices] = True
    return np.flatnonzero(seen)


def tidy_rings(vertices, offsets):
    """The polygon contract for rings that may hold repeats, spikes or slivers.

    Rings made by combining rings (the two levels of a filled band) can,
    after rounding, repeat a vertex, turn straight back on themselves or
    collapse.  This removes every vertex equal to the next one or at the
    tip of a spike (:func:`remove_spikes`, from the vertices that
    :func:`_turning_back` finds), then drops the rings left with fewer than
    three vertices or with zero area
    (:func:`~marching_squares._rings.zero_area_rings`: a float filter, and
    exact arithmetic for the rings it cannot decide).  When nothing turns
    back, only that last step is made.  What
    remains has at least three distinct vertices, no consecutive
    duplicates, its first vertex not repeated at the end, and a non-zero
    area; no area is lost, since every part removed has none.

    Parameters
    ----------
    vertices : ndarray of float64, shape (N, 2)
    offsets : ndarray of int64, shape (R + 1,)

    Returns
    -------
    keep : ndarray of bool, shape (N,), or None
        The vertices kept, None if all are.
    offsets : ndarray of int64
        The offsets of the kept rings among the kept vertices.

    Examples
    --------
    >>> ring = np.array([[1.0, 1.0], [2.0, 0.0], [2.0, 0.0], [1.0, 1.0]])
    >>> keep, offsets = tidy_rings(ring, np.array([0, 4]))
    >>> keep.tolist(), offsets.tolist()
    ([False, False, False, False], [0])
    """
    offsets = np.asarray(offsets, dtype=np.int64)
    if len(vertices) == 0:
        return None, offsets
    candidates = _turning_back(vertices, offsets)
    if candidates.size == 0:
        # Usually nothing turns back (the bands' re-linking removed what it
        # made): only rings too short or of zero area go.
        dropped = (np.diff(offsets) < 3) | zero_area_rings(vertices, offsets)
        if not dropped.any():
            return None, offsets
        return rings_kept(offsets, ~dropped)
    linked = remove_spikes(vertices, successors(offsets), candidates)
    ring = ring_of_vertex(offsets)
    keep = linked >= 0
    counts = np.bincount(ring[keep], minlength=offsets.size - 1)
    keep &= (counts >= 3)[ring]
    counts = np.bincount(ring[keep], minlength=offsets.size - 1)
    tidy_offsets = np.concatenate([[0], np.cumsum(counts)])
    flat = zero_area_rings(vertices[keep], tidy_offsets)
    if flat.any():
        keep &= ~(flat & (counts > 0))[ring]
        counts = np.bincount(ring[keep], minlength=offsets.size - 1)
    if keep.all():
        return None, offsets
    counts = counts[counts > 0]
    return keep, np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
