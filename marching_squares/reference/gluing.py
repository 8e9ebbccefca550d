"""Step 6 (notebook 06): glue the oriented edges into rings.

Every vertex lies on one grid edge, and (with the mask padded, see
:mod:`marching_squares.reference.border`) exactly one oriented edge leaves
it and exactly one arrives.  So the edges define a *successor array*:
``successor[i]`` is the vertex that follows vertex ``i``.  The rings are
found by following it from vertex to vertex, marking each vertex visited.
"""

from __future__ import annotations

import numpy as np

__all__ = ["successors_from_edges", "glue_rings"]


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
        If a vertex has two outgoing or two incoming edges.

    Examples
    --------
    >>> successors_from_edges([0, 1, 2], [1, 2, 0], 3)
    array([1, 2, 0])
    """
    successor = np.full(n_vertices, -1, dtype=np.int64)
    has_predecessor = np.zeros(n_vertices, dtype=bool)
    for tail, head in zip(
        np.asarray(edge_from).tolist(), np.asarray(edge_to).tolist(), strict=True
    ):
        if successor[tail] != -1:
            raise ValueError(f"vertex {tail} has more than one outgoing edge")
        if has_predecessor[head]:
            raise ValueError(f"vertex {head} has more than one incoming edge")
        successor[tail] = head
        has_predecessor[head] = True
    return successor


def _check_successor(successor: np.ndarray) -> np.ndarray:
    """Which vertices have a predecessor; raises for an invalid successor array."""
    if successor.ndim != 1:
        raise ValueError(f"successor must be 1-D, got shape {successor.shape}")
    n = successor.size
    if n and (successor.min() < -1 or successor.max() >= n):
        raise ValueError(
            f"successor ids must lie in [-1, {n}), got {successor.min()}..{successor.max()}"
        )
    has_predecessor = np.zeros(n, dtype=bool)
    for head in successor[successor >= 0].tolist():
        if has_predecessor[head]:
            raise ValueError(f"successor gives vertex {head} more than one predecessor")
        has_predecessor[head] = True
    return has_predecessor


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
    Open chains are walked first, each from its head (a vertex without a
    predecessor); then each cycle from its smallest vertex.  Every vertex is
    visited once, so the cost is O(N).

    Examples
    --------
    >>> order, offsets, closed = glue_rings([2, 0, 1, -1, 5, 3])
    >>> order.tolist(), offsets.tolist(), closed.tolist()
    ([4, 5, 3, 0, 2, 1], [0, 3, 6], [False, True])
    """
    successor = np.asarray(successor, dtype=np.int64)
    has_predecessor = _check_successor(successor)
    heads = np.flatnonzero(~has_predecessor).tolist()
    visited = np.zeros(successor.size, dtype=bool)
    order, offsets, closed = [], [0], []
    for start in heads + list(range(successor.size)):
        if visited[start]:
            continue
        vertex = start
        while vertex != -1 and not visited[vertex]:
            visited[vertex] = True
            order.append(vertex)
            vertex = int(successor[vertex])
        offsets.append(len(order))
        closed.append(vertex != -1)  # back at the start: a cycle
    return (
        np.array(order, dtype=np.int64),
        np.array(offsets, dtype=np.int64),
        np.array(closed, dtype=bool),
    )
