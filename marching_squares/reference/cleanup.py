"""Step 8: clean up the rings.

Vertices coincide only on pixel centres: where a pixel is exactly at iso,
next to a missing pixel, or along the padding.  Repeated consecutive
vertices are merged, an open chain that comes back to its start becomes a
closed ring, and rings too small to enclose anything are dropped.
"""

from __future__ import annotations

from fractions import Fraction

from .._exact import rational_twice_area

__all__ = ["drop_repeated_vertices", "close_returning_chain", "clean_ring", "exact_area"]


def drop_repeated_vertices(ring, closed, positions) -> list[int]:
    """Remove every vertex at the same position as its predecessor.

    The first vertex of a closed ring follows the last one; the first of an
    open chain has no predecessor.  All comparisons are made on the ring as
    given, so of each run of equal vertices the first one stays.

    Examples
    --------
    >>> drop_repeated_vertices([0, 1, 2], True, [(0, 0), (1, 0), (0, 0)])
    [1, 2]
    """
    kept = []
    for k, vertex in enumerate(ring):
        has_predecessor = k > 0 or closed
        predecessor = ring[k - 1]  # for k = 0, the last vertex
        if not (has_predecessor and tuple(positions[vertex]) == tuple(positions[predecessor])):
            kept.append(vertex)
    return kept


def close_returning_chain(ring, closed, positions) -> tuple[list[int], bool]:
    """An open chain that ends where it starts is a closed ring.

    Examples
    --------
    >>> close_returning_chain([0, 1, 2], False, [(0, 0), (1, 0), (0, 0)])
    ([0, 1], True)
    """
    if not closed and len(ring) > 1 and tuple(positions[ring[0]]) == tuple(positions[ring[-1]]):
        return ring[:-1], True
    return ring, closed


def exact_area(ring, positions) -> Fraction:
    """The signed area of a closed ring, in exact rational arithmetic.

    Examples
    --------
    >>> exact_area([0, 1, 2], [(0, 0), (1, 0), (0, 1)])
    Fraction(1, 2)
    """
    return rational_twice_area([positions[vertex] for vertex in ring]) / 2


def clean_ring(ring, closed, positions) -> tuple[list[int], bool] | None:
    """Both clean-ups in order; None if the ring collapses.

    A closed ring needs three distinct positions and a non-zero area (a ring
    along a strip of pixels one wide between missing pixels runs there and
    back: it encloses nothing); an open chain needs two distinct positions.

    Examples
    --------
    >>> clean_ring([0, 1, 2, 3], True, [(0, 0), (0, 0), (1, 0), (1, 0)]) is None
    True
    >>> clean_ring([0, 1, 2, 3], True, [(2, 0), (2, 1), (2, 2), (2, 1)]) is None
    True
    """
    ring = drop_repeated_vertices(ring, closed, positions)
    ring, closed = close_returning_chain(ring, closed, positions)
    distinct = {tuple(positions[vertex]) for vertex in ring}
    if len(distinct) < (3 if closed else 2):
        return None
    if closed and exact_area(ring, positions) == 0:
        return None
    return ring, closed
