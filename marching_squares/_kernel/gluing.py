"""Step 5 of the kernel: glue the linked edges into rings.

The successor array of :mod:`.linking` is a permutation (with the mask
padded, every vertex has exactly one edge out and one in), so the rings are
its cycles.  They are walked by one call of SciPy's compiled depth-first
traversal, started from one seed edge per ring, in O(E).
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import depth_first_order

from .edge_codes import RING_SEED, SEED_CASES, entry_of

__all__ = ["glue_cycles", "glue_linked", "cycle_buffer", "ring_seeds"]


def ring_seeds(cases, code, saddle_at) -> np.ndarray:
    """The edges that may start a ring (:data:`.edge_codes.RING_SEED`), in order.

    They are all slot-0 edges: those of the non-saddle cases whose edge is a
    seed, and of the saddle cells whose slot-0 edge is one.
    """
    seed = np.zeros(cases.size, dtype=bool)
    for case in SEED_CASES:
        seed |= cases == case
    seed[saddle_at] = RING_SEED.take(entry_of(code.take(saddle_at)))
    starts = np.flatnonzero(seed)
    return starts.astype(np.int32) if code.size < 2**31 else starts


def glue_cycles(successor: np.ndarray, starts=None) -> tuple[np.ndarray, np.ndarray]:
    """The rings of a permutation: its cycles, walked by one depth-first search.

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

    Examples
    --------
    >>> order, offsets = glue_cycles(np.array([2, 0, 1, 3, 5, 4], dtype=np.int32))
    >>> order.tolist(), offsets.tolist()
    ([0, 2, 1, 3, 4, 5], [0, 3, 4, 6])
    """
    n = successor.size
    if n == 0:
        return np.zeros(0, dtype=np.int32), np.zeros(1, dtype=np.int64)
    if starts is None:
        starts = np.arange(n)
    indices = cycle_buffer(n, starts.size)
    indices[:n] = successor
    return glue_linked(indices, n, starts)


def cycle_buffer(n: int, n_starts: int) -> np.ndarray:
    """An int32 buffer for :func:`glue_linked`: the successors of `n` vertices, then the spine.

    The caller writes the permutation into its first `n` entries (the
    kernel's :func:`.linking.link_edges` writes straight there, so that no
    separate successor array is alive during the traversal).

    >>> cycle_buffer(4, 2).shape
    (7,)
    """
    return np.empty(n + 2 * max(n_starts, 1) - 1, dtype=np.int32)


def glue_linked(indices: np.ndarray, n: int, starts) -> tuple[np.ndarray, np.ndarray]:
    """:func:`glue_cycles` of the permutation in ``indices[:n]`` (a :func:`cycle_buffer`).

    The rest of `indices` is overwritten with the spine.

    >>> indices = cycle_buffer(3, 1)
    >>> indices[:3] = [1, 2, 0]
    >>> [a.tolist() for a in glue_linked(indices, 3, np.array([0]))]
    [[0, 1, 2], [0, 3]]
    """
    m = starts.size
    if m == 0:
        raise RuntimeError("ring traversal failed: no start candidate for the rings")
    successor = indices[:n]
    spine = indices[n:]
    spine[0::2] = starts
    spine[1::2] = np.arange(n + 1, n + m, dtype=np.int32)
    indptr = np.arange(n + m + 1, dtype=np.int32)  # one edge per vertex ...
    indptr[n + 1 :] = np.arange(n + 2, n + 2 * m + 1, 2, dtype=np.int32)  # two per spine node
    indptr[-1] = indices.size
    weights = np.broadcast_to(np.float64(1.0), indices.shape)
    graph = csr_matrix((weights, indices, indptr), shape=(n + m, n + m))
    nodes = depth_first_order(graph, n, directed=True, return_predecessors=False)
    del graph
    is_vertex = nodes < n
    order = nodes[is_vertex]
    if order.size != n:
        raise RuntimeError("ring traversal failed: a ring has no start candidate")
    # A ring starts at each vertex listed right after spine node k; before
    # it come spine nodes 0..k, so it sits k + 1 places earlier in `order`.
    after_spine = np.flatnonzero(is_vertex[1:] > is_vertex[:-1]) + 1
    del is_vertex
    offsets = np.empty(after_spine.size + 1, dtype=np.int64)
    np.subtract(after_spine, nodes[after_spine - 1] - (n - 1), out=offsets[:-1])
    offsets[-1] = n
    del nodes, after_spine
    # Invariant: every ring closes on itself (R checks, cheap).
    if np.any(successor[order[offsets[1:] - 1]] != order[offsets[:-1]]):
        raise RuntimeError("ring traversal failed: a ring does not close on itself")
    return order, offsets
