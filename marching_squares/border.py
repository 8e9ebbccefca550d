"""The image border: padding, and open chains when there is none.

Without care, rings that reach the image border stop there: the cells that
would close them do not exist.  The blog post pads the image with a constant
that is outside.  That closes every ring, but a vertex between a border
pixel and the padding is then interpolated towards a pixel that does not
exist, off the image and off its grid edge.

This library pads the *mask* instead: one ring of outside pixels all round.
A vertex on a grid edge between a valid pixel and a padding pixel is put on
the valid pixel's centre, so the closed rings run along the outermost pixel
centres and never leave the image (the same rule applies next to NaN and
masked pixels, see :func:`marching_squares.interpolation.edge_fraction`).
The region they enclose is exactly the region that contourpy's
``filled(iso, inf)`` covers.

With ``pad=False`` the rings are computed the same way and then cut open at
the border: the vertices that lie on padding edges are removed, which leaves
the open chains that an unpadded marching squares would give, ending on the
border grid edges.
"""

from __future__ import annotations

import numpy as np

__all__ = ["pad_outside", "padded_inside", "split_at_border"]


def pad_outside(inside) -> np.ndarray:
    """Return the outside mask padded with one ring of outside pixels.

    Parameters
    ----------
    inside : array_like of bool, shape (H, W)

    Returns
    -------
    ndarray of uint8, shape (H + 2, W + 2)
        1 where a pixel is outside (at or below iso, NaN, or padding).

    Examples
    --------
    >>> pad_outside([[True]])
    array([[1, 1, 1],
           [1, 0, 1],
           [1, 1, 1]], dtype=uint8)
    """
    inside = np.asarray(inside, dtype=bool)
    height, width = inside.shape
    outside = np.ones((height + 2, width + 2), dtype=np.uint8)
    np.logical_not(inside, out=outside[1:-1, 1:-1].view(bool))
    return outside


def padded_inside(values, iso, invalid=None) -> np.ndarray:
    """Threshold straight into a mask padded with one ring of outside pixels.

    This is the first pass of the kernel: the comparison ``values > iso``
    writes into the middle of a zero-bordered buffer, so padding costs no
    extra pass over the image.

    Parameters
    ----------
    values : ndarray, shape (H, W)
        Checked real data.
    iso : float
        The iso value.
    invalid : ndarray of bool, shape (H, W), optional
        Pixels to treat as missing (outside).

    Returns
    -------
    ndarray of uint8, shape (H + 2, W + 2)
        1 where a pixel is inside, 0 outside and on the padding.

    Examples
    --------
    >>> padded_inside(np.array([[0.0, 2.0]]), 1.0)
    array([[0, 0, 0, 0],
           [0, 0, 1, 0],
           [0, 0, 0, 0]], dtype=uint8)
    """
    height, width = values.shape
    inside = np.empty((height + 2, width + 2), dtype=np.uint8)
    inside[0] = inside[-1] = inside[:, 0] = inside[:, -1] = 0  # the padding
    middle = inside[1:-1, 1:-1].view(bool)
    # A float64 scalar makes every dtype compare in float64 (see threshold).
    np.greater(values, np.float64(iso), out=middle)
    if invalid is not None:
        middle &= ~invalid
    return inside


def split_at_border(offsets, on_border):
    """Cut closed rings open where they run along the padding.

    Parameters
    ----------
    offsets : ndarray of int, shape (R + 1,)
        Ring boundaries of vertices stored ring after ring.
    on_border : ndarray of bool, shape (N,)
        True for vertices on a grid edge to a padding pixel.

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
    """
    offsets = np.asarray(offsets, dtype=np.int64)
    on_border = np.asarray(on_border, dtype=bool)
    n = on_border.size
    starts, lengths = offsets[:-1], np.diff(offsets)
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
