"""Step 5 of the method: glue the oriented edges into rings.

Every vertex of marching squares lies on one grid edge, and (with the image
padded, see :mod:`marching_squares.border`) exactly one oriented edge leaves
it and exactly one arrives.  So the edges define a *successor array*:
``successor[i]`` is the vertex that follows vertex ``i``.  The rings are the
cycles of that array, and finding them needs no search at all.

The blog post instead grows each polygon by scanning the list of remaining
edges for one that fits, which costs O(E^2) for E edges.  Here the cycles
are walked by SciPy's compiled depth-first traversal in O(E).
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import depth_first_order

__all__ = ["glue_rings", "successors_from_edges", "link_cell_edges"]


def successors_from_edges(edge_from, edge_to, n_vertices: int) -> np.ndarray:
    """Build the successor array from a list of oriented edges.

    Parameters
    ----------
    edge_from, edge_to : array_like of int, shape (E,)
        Vertex ids of each edge's tail and head.
    n_vertices : int
        Number of vertices.

    Returns
    -------
    successor : ndarray of int64, shape (n_vertices,)
        The head of the edge leaving each vertex, -1 where none leaves.

    Raises
    ------
    ValueError
        If a vertex has two outgoing or two incoming edges (the edges do not
        form disjoint chains).

    Examples
    --------
    >>> successors_from_edges([0, 1, 2], [1, 2, 0], 3)
    array([1, 2, 0])
    """
    edge_from = np.asarray(edge_from, dtype=np.int64)
    edge_to = np.asarray(edge_to, dtype=np.int64)
    if np.bincount(edge_from, minlength=n_vertices).max(initial=0) > 1:
        raise ValueError("a vertex has more than one outgoing edge")
    if np.bincount(edge_to, minlength=n_vertices).max(initial=0) > 1:
        raise ValueError("a vertex has more than one incoming edge")
    successor = np.full(n_vertices, -1, dtype=np.int64)
    successor[edge_from] = edge_to
    return successor


def glue_rings(successor):
    """Order vertices ring by ring by following a successor array.

    Parameters
    ----------
    successor : array_like of int, shape (N,)
        ``successor[i]`` is the vertex after vertex ``i``, or -1 where a
        chain ends.  Every vertex has at most one predecessor.

    Returns
    -------
    order : ndarray of int64, shape (N,)
        All vertices, ring after ring, each ring in the order of its edges.
    offsets : ndarray of int64, shape (R + 1,)
        Ring k is ``order[offsets[k]:offsets[k + 1]]``.
    closed : ndarray of bool, shape (R,)
        True for cycles; False for open chains, which start at a vertex
        without a predecessor and end at one without a successor.

    Raises
    ------
    ValueError
        If `successor` is not 1-D, has ids out of range, or gives a vertex
        two predecessors.

    Notes
    -----
    The traversal is a single call of
    :func:`scipy.sparse.csgraph.depth_first_order` on the graph of the
    successor edges plus a "spine" of auxiliary nodes: spine node k points
    first at the k-th start candidate (chain heads first, then every vertex
    in index order) and then at spine node k + 1.  Depth-first search from
    spine node 0 therefore walks each chain from its head and each cycle
    from its smallest vertex, completely, before it moves on.  Every node is
    scanned a bounded number of times, so the cost is O(N).

    Examples
    --------
    >>> order, offsets, closed = glue_rings([2, 0, 1, -1, 5, 3])
    >>> order.tolist(), offsets.tolist(), closed.tolist()
    ([4, 5, 3, 0, 2, 1], [0, 3, 6], [False, True])
    """
    successor = np.asarray(successor, dtype=np.int64)
    if successor.ndim != 1:
        raise ValueError(f"successor must be 1-D, got shape {successor.shape}")
    n = successor.size
    if n == 0:
        return np.zeros(0, np.int64), np.zeros(1, np.int64), np.zeros(0, bool)
    if successor.min() < -1 or successor.max() >= n:
        raise ValueError(
            f"successor ids must lie in [-1, {n}), got {successor.min()}..{successor.max()}"
        )
    has_next = successor >= 0
    incoming = np.bincount(successor[has_next], minlength=n)
    if incoming.max(initial=0) > 1:
        raise ValueError("successor gives a vertex more than one predecessor")
    heads = np.flatnonzero(incoming == 0)  # chain heads (none for pure cycles)
    if heads.size == 0:
        order, offsets = _glue_cycles(successor)
        order = order.astype(np.int64)
        return order, offsets, np.ones(offsets.size - 1, dtype=bool)

    # Graph: real nodes 0..n-1 (one edge each: to their successor, or none),
    # spine nodes n..n+m-1 (two edges each: a start candidate, the next spine).
    candidates = np.concatenate([heads, np.arange(n, dtype=np.int64)])
    m = candidates.size
    spine = n + np.arange(m, dtype=np.int64)
    real_targets = successor[has_next]
    spine_targets = np.empty(2 * m, dtype=np.int64)
    spine_targets[0::2] = candidates
    spine_targets[1::2] = spine + 1
    spine_targets = spine_targets[:-1]  # the last spine node has no next
    indices = np.concatenate([real_targets, spine_targets]).astype(np.int32)
    degree = np.concatenate([has_next.astype(np.int64), np.full(m, 2, np.int64)])
    degree[-1] = 1
    indptr = np.zeros(n + m + 1, dtype=np.int64)
    np.cumsum(degree, out=indptr[1:])
    graph = csr_matrix(
        (np.ones(indices.size, dtype=np.int8), indices, indptr.astype(np.int32)),
        shape=(n + m, n + m),
    )
    nodes, predecessors = depth_first_order(graph, n, directed=True, return_predecessors=True)
    # Keep the real nodes; a ring starts wherever the predecessor is a spine node.
    nodes = nodes[nodes < n]
    starts = np.flatnonzero(predecessors[nodes] >= n)
    order = nodes.astype(np.int64)
    offsets = np.append(starts, n).astype(np.int64)
    last = order[offsets[1:] - 1]
    closed = successor[last] >= 0
    # Invariant of the traversal: consecutive vertices follow the successor,
    # and a closed ring's last vertex leads back to its first.
    if np.any(successor[last[closed]] != order[offsets[:-1][closed]]):
        raise RuntimeError("ring traversal failed: a ring does not close on itself")
    return order, offsets, closed


def _glue_cycles(successor: np.ndarray, starts=None) -> tuple[np.ndarray, np.ndarray]:
    """:func:`glue_rings` for a permutation (every ring closed).

    Parameters
    ----------
    successor : ndarray of int, shape (N,)
        A permutation.
    starts : ndarray of int, optional
        Vertices such that every cycle contains at least one of them (the
        kernel passes one candidate per ring, see Notes).  Default: all.

    Returns
    -------
    order : ndarray of int32, shape (N,)
        The vertices ring after ring; each ring starts at its first vertex
        in `starts`, and the rings are in the order of those vertices.
    offsets : ndarray of int64, shape (R + 1,)

    Notes
    -----
    The graph is the permutation plus a spine of auxiliary nodes, one per
    start candidate: spine node k points first at candidate k, then at spine
    node k + 1.  Depth-first search from spine node 0 therefore walks each
    cycle completely, from the first candidate on it, before it moves on.
    It lists spine node k just before it steps down to candidate k, so the
    rings start exactly where a vertex follows a spine node in its visiting
    order: the ring boundaries come without a look at the successors.

    In marching squares every ring has such a candidate among the edges
    that run from a cell's bottom side to its right side or back: in the
    ring's top row, its leftmost cell cannot be left through the top or the
    left side.  Passing only those (about one edge in seven) keeps the graph
    small.

    The arrays are passed to SciPy as it works on them (int32 indices,
    float64 weights), so that it converts nothing; the weights, which the
    traversal never reads, are one value broadcast to every edge.
    """
    n = successor.size
    if starts is None:
        starts = np.arange(n)
    m = starts.size
    indices = np.empty(n + 2 * m - 1, dtype=np.int32)
    indices[:n] = successor
    spine = indices[n:]
    spine[0::2] = starts
    spine[1::2] = np.arange(n + 1, n + m, dtype=np.int32)
    indptr = np.arange(n + m + 1, dtype=np.int32)  # one edge per vertex ...
    indptr[n + 1 :] = np.arange(n + 2, n + 2 * m + 1, 2, dtype=np.int32)  # two per spine node
    indptr[-1] = indices.size
    weights = np.broadcast_to(np.float64(1.0), indices.shape)
    graph = csr_matrix((weights, indices, indptr), shape=(n + m, n + m))
    nodes = depth_first_order(graph, n, directed=True, return_predecessors=False)
    is_vertex = nodes < n
    order = nodes[is_vertex]
    if order.size != n:
        raise RuntimeError("ring traversal failed: a ring has no start candidate")
    # A ring starts at each vertex listed right after spine node k; before
    # it come spine nodes 0..k, so it sits k + 1 places earlier in `order`.
    after_spine = np.flatnonzero(is_vertex[1:] > is_vertex[:-1]) + 1
    offsets = np.empty(after_spine.size + 1, dtype=np.int64)
    np.subtract(after_spine, nodes[after_spine - 1] - (n - 1), out=offsets[:-1])
    offsets[-1] = n
    # Invariant: every ring closes on itself (R checks, cheap).
    if np.any(successor[order[offsets[1:] - 1]] != order[offsets[:-1]]):
        raise RuntimeError("ring traversal failed: a ring does not close on itself")
    return order, offsets


def link_cell_edges(edge_cell, cells, to_side, from_side, width):
    """Successor array of the oriented edges of the crossed cells.

    An edge that ends on a side of its cell continues in the neighbouring
    cell across that side, with the edge that starts on the opposite side:
    slot 0 of that cell, unless the cell is a saddle whose slot 0 starts
    elsewhere.

    Parameters
    ----------
    edge_cell : ndarray of int64, shape (E,)
        The cell of each edge (flat pixel index of its corner D in a padded
        grid of row length `width`).  Edge ``k < K`` is slot 0 of crossed
        cell ``k``; the edges from ``K`` on are the slot-1 edges of the
        saddle cells.
    cells : ndarray of int64, shape (K,)
        The crossed cells, sorted.
    to_side, from_side : ndarray of int, shape (E,)
        Where each edge ends and starts.
    width : int
        Row length of the padded pixel grid.

    Returns
    -------
    successor : ndarray of int64, shape (E,)

    Notes
    -----
    The neighbouring cell's position in `cells` comes from a dense rank table
    when many cells are crossed, and from a binary search when few are (the
    table would cost more to fill than the search).  The few edges that
    enter a saddle cell's second edge are found from the saddle side: the
    edge before a slot-1 edge lies in the neighbouring cell across the side
    where that edge starts.

    Examples
    --------
    >>> cells = np.array([0, 1, 3, 4])  # around the one inside pixel of a padded 3 x 3 grid
    >>> link_cell_edges(cells, cells, np.array([1, 0, 2, 3]), np.array([0, 3, 1, 2]), 3)
    array([1, 3, 0, 2])
    """
    edge_cell = np.asarray(edge_cell, dtype=np.int64)
    cells = np.asarray(cells, dtype=np.int64)
    to_side = np.asarray(to_side, dtype=np.intp)
    step = _side_steps(width)
    neighbour = step.take(to_side)
    neighbour += edge_cell
    rank_of = _rank_lookup(cells, edge_cell.size)
    successor = rank_of(neighbour)
    n_cells = cells.size
    _enter_second_edges(
        successor, rank_of, edge_cell[n_cells:], np.asarray(from_side)[n_cells:],
        to_side.take, n_cells, step,
    )
    return successor.astype(np.int64)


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

    Saddle cells have a second edge (slot 1, edge K + s), and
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


def _link_edge_codes(code, cells, width, edge_tables):
    """:func:`link_cell_edges` for edges packed as ``cell * 64 + entry``.

    This is the kernel's version: `code` holds each edge's cell and its
    index into the 64-entry `edge_tables` of
    :func:`marching_squares.case_table.edge_lookup`; `width` is the padded
    row length.  The edges are taken in blocks that fit the CPU cache, and
    the result is int32 when the ranks fit (what the graph traversal takes).
    """
    n_cells = cells.size
    to_side, from_side = edge_tables["to_side"], edge_tables["from_side"]
    step = _side_steps(width)
    # The step across the side where each table entry ends (0: no edge).
    to_step = np.where(to_side >= 0, step.take(np.maximum(to_side, 0)), 0)
    rank_of = _rank_lookup(cells, code.size)
    successor = np.empty(code.size, dtype=np.int32 if code.size < 2**31 else np.int64)
    for block in _blocks(code.size):
        neighbour = code[block] >> 6  # the cell ...
        neighbour += to_step.take(code[block] & 63)  # ... across the end side
        successor[block] = rank_of(neighbour)
    second = code[n_cells:]
    _enter_second_edges(
        successor, rank_of, second >> 6, from_side.take(second & 63),
        lambda ranks: to_side.take(code[ranks] & 63), n_cells, step,
    )
    return successor


#: Edges are processed in blocks of this many, so that the temporaries of a
#: block stay in the CPU cache instead of streaming full-size arrays
#: through memory (a loop over blocks, not over edges).
_BLOCK_SIZE = 1 << 13


def _blocks(n: int):
    """Slices that cover ``range(n)`` in blocks of ``_BLOCK_SIZE``."""
    return (slice(start, min(start + _BLOCK_SIZE, n)) for start in range(0, n, _BLOCK_SIZE))
