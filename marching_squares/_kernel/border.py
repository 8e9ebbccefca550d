"""The kernel's border step: with ``pad=False``, cut the rings open at the border.

The kernel always works on the padded mask, so every ring is closed.  For
``pad=False`` the vertices on grid edges to the padding are removed, which
leaves the open chains an unpadded marching squares gives, ending on the
border grid edges.
"""

from __future__ import annotations

import numpy as np

__all__ = ["split_at_border"]


def split_at_border(offsets, on_border, dropped=None):
    """Cut closed rings open where they run along the padding.

    Parameters
    ----------
    offsets : ndarray of int, shape (R + 1,)
        Ring boundaries of vertices stored ring after ring.
    on_border : ndarray of bool, shape (N,)
        True for vertices on a grid edge to a padding pixel.
    dropped : ndarray of bool, shape (R,), optional
        Rings that leave no chains at all: those the padded result drops
        (:func:`.cleanup.collapsed_rings`), so that the unpadded result is
        the padded one cut at the border.

    Returns
    -------
    index : ndarray of int64, shape (M,)
        Positions of the kept vertices, chain after chain.
    new_offsets : ndarray of int64, shape (C + 1,)
        Chain boundaries in `index`.
    closed : ndarray of bool, shape (C,)
        True for rings that never touched the border (kept whole).

    Notes
    -----
    Each ring that touches the border is first rotated to start just after
    its first border vertex, so that no run of kept vertices wraps around
    the ring's end; every maximal run of kept vertices is then one open
    chain.

    Examples
    --------
    >>> index, offs, closed = split_at_border(np.array([0, 6]),
    ...     np.array([False, True, True, False, False, False]))
    >>> index.tolist(), offs.tolist(), closed.tolist()
    ([3, 4, 5, 0], [0, 4], [False])
    >>> split_at_border(np.array([0, 2, 5]), np.array([False, False, True, False, False]),
    ...                 np.array([True, False]))[0].tolist()
    [3, 4]
    """
    offsets = np.asarray(offsets, dtype=np.int64)
    on_border = np.asarray(on_border, dtype=bool)
    n = on_border.size
    starts, lengths = offsets[:-1], np.diff(offsets)
    if dropped is not None and np.any(dropped):
        # A dropped ring is cut everywhere: no vertex of it is kept.
        on_border = on_border | np.repeat(np.asarray(dropped, dtype=bool), lengths)
    # The rings that touch the border, and the first border vertex of each.
    border_positions = np.flatnonzero(on_border)  # sorted, so grouped by ring
    border_rings = np.searchsorted(offsets, border_positions, side="right") - 1
    is_first = np.diff(border_rings, prepend=-1) != 0
    touching = border_rings[is_first]
    touches = np.zeros(lengths.size, dtype=bool)
    touches[touching] = True
    # Rotate those rings (only): the new position j of ring k holds the old
    # local index (j + shift_k) mod L_k, with shift_k one past the first
    # border vertex.  The other rings stay as they are.
    rotated = np.arange(n)
    if touching.size:
        ring_start, ring_length = starts[touching], lengths[touching]
        shift = border_positions[is_first] - ring_start + 1  # 1 <= shift <= L
        which = np.repeat(np.arange(touching.size), ring_length)
        ring_start, ring_length = ring_start.take(which), ring_length.take(which)
        position = np.flatnonzero(np.repeat(touches, lengths))  # = ring_start + j
        old = position + shift.take(which)  # ring_start + j + shift, then mod L:
        old -= ring_length * (old >= ring_start + ring_length)
        rotated[position] = old
    border = on_border[rotated]
    keep = ~border
    is_start = np.zeros(n, dtype=bool)
    is_start[starts[lengths > 0]] = True
    previous_border = np.concatenate([[True], border[:-1]])
    chain_start = keep & (is_start | previous_border)
    index = rotated[keep]
    new_starts = np.flatnonzero(chain_start[keep])
    new_offsets = np.append(new_starts, index.size).astype(np.int64)
    chain_ring = np.searchsorted(offsets, np.flatnonzero(chain_start), side="right") - 1
    closed = ~touches[chain_ring]
    return index, new_offsets, closed
