"""Step 3b of the kernel: the successor of every edge.

An edge that ends on a side of its cell continues in the neighbouring cell
across that side, with the edge that starts on the opposite side: slot 0 of
that cell, unless the cell is a saddle whose slot 0 starts elsewhere.  So the
successor of an edge is found from its code alone, with no search: the
neighbouring cell's position in the sorted list of crossed cells comes from a
rank table (or a binary search when few cells are crossed).

Edge ``e < K`` is slot 0 of crossed cell ``e``; edge ``K + s`` is slot 1 of
saddle cell ``s`` (see :mod:`.edge_codes`).
"""

from __future__ import annotations

import numpy as np

from .blocks import blocks
from .edge_codes import EDGE_TABLES, cells_and_entries

__all__ = ["link_edges"]


def link_edges(code, cells, padded_width, out=None, block_size=None):
    """The successor of every edge, as positions into `code`.

    Parameters
    ----------
    code : ndarray of int64, shape (E,), or :class:`.edge_codes.SplitCodes`
        The edges (:mod:`.edge_codes`): the K slot-0 edges of the crossed
        cells, then the slot-1 edges of the saddle cells.
    cells : ndarray of int64, shape (K,)
        The crossed cells, sorted (padded flat index of corner D).
    padded_width : int
        Row length of the padded mask.
    out : ndarray, shape (E,), optional
        Where to write the result (a :func:`.gluing.cycle_buffer`'s front),
        of the dtype below.
    block_size : int, optional
        Edges per block (:func:`.blocks.blocks`; default its :data:`.blocks.BLOCK_SIZE`).

    Returns
    -------
    successor : ndarray of int32 (int64 for 2**31 edges or more), shape (E,)

    Examples
    --------
    >>> from marching_squares._kernel.edge_codes import ENTRY_BITS, entry_index
    >>> cells = np.array([0, 1, 3, 4])   # around the one inside pixel of a padded 3 x 3 grid
    >>> cases = np.array([13, 14, 11, 7])
    >>> link_edges(cells << ENTRY_BITS | entry_index(cases), cells, 3)
    array([1, 3, 0, 2], dtype=int32)
    """
    n_cells = cells.size
    to_side, from_side = EDGE_TABLES["to_side"], EDGE_TABLES["from_side"]
    step = _side_steps(padded_width)
    # The step across the side where each table entry ends (0: no edge).
    to_step = np.where(to_side >= 0, step.take(np.maximum(to_side, 0)), 0)
    rank_of = _rank_lookup(cells, code.size)
    dtype = np.int32 if code.size < 2**31 else np.int64
    if out is None:
        out = np.empty(code.size, dtype=dtype)
    elif out.shape != (code.size,) or out.dtype != dtype:
        raise ValueError(
            f"out must be {dtype.__name__} of shape ({code.size},), got {out.dtype} {out.shape}"
        )
    successor = out
    for block in blocks(code.size, block_size):
        neighbour, entry = cells_and_entries(code, block)  # the cell ...
        neighbour += to_step.take(entry)  # ... across the end side
        successor[block] = rank_of(neighbour)
    second_cell, second_entry = cells_and_entries(code, slice(n_cells, None))
    _enter_second_edges(
        successor,
        rank_of,
        second_cell,
        from_side.take(second_entry),
        lambda ranks: to_side.take(cells_and_entries(code, ranks)[1]),
        n_cells,
        step,
    )
    return successor


def _side_steps(width) -> np.ndarray:
    """Flat index steps to the neighbouring cell across each side (B, R, T, L)."""
    return np.array([width, 1, -width, -1], dtype=np.intp)


def _rank_lookup(cells: np.ndarray, n_edges: int):
    """A function giving the position in the sorted `cells` of crossed cells.

    A dense int32 rank table when many cells are crossed (half the memory of
    int64 to touch), a binary search when few are (the table would cost
    more to fill than the search) or the ranks would not fit in int32.
    """
    total = int(cells[-1]) + 1
    if cells.size * 16 < total or n_edges >= 2**31:
        return lambda cell: np.searchsorted(cells, cell)
    rank = np.empty(total, dtype=np.int32)
    rank[cells] = np.arange(cells.size, dtype=np.int32)
    return rank.take


def _enter_second_edges(successor, rank_of, saddle_cell, second_from, slot0_to, n_cells, step):
    """Point the edges that enter a saddle cell's slot-1 edge at it, in place.

    `successor` points every edge at slot 0 of the next cell.  The edge
    before slot-1 edge K + s lies in the neighbour across the side where
    K + s starts, and ends on the shared side: it is that neighbour's slot-0
    edge, or its slot-1 edge if the neighbour is a saddle whose slot 0 ends
    elsewhere.  This costs O(saddles).

    `saddle_cell` and `second_from` are the cells and start sides of the
    slot-1 edges, ``slot0_to(ranks)`` the end sides of the slot-0 edges of
    those cells.
    """
    n_saddles = saddle_cell.size
    if n_saddles == 0:
        return
    start = np.asarray(second_from, dtype=np.intp)
    before = rank_of(saddle_cell + step.take(start))
    saddle_rank = rank_of(saddle_cell)  # sorted, like the saddle cells
    s = np.minimum(np.searchsorted(saddle_rank, before), n_saddles - 1)
    shared = (start + 2) & 3  # the side opposite to where K + s starts
    second = (saddle_rank[s] == before) & (slot0_to(before) != shared)
    predecessor = np.where(second, n_cells + s, before)
    successor[predecessor] = np.arange(n_cells, n_cells + n_saddles)
