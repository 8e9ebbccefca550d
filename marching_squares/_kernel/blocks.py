"""Work on long arrays in blocks that fit the CPU cache.

A loop over blocks, not over elements: each block's temporaries stay in the
cache instead of streaming full-size arrays through memory.
"""

from __future__ import annotations

#: Elements per block.
BLOCK_SIZE = 1 << 13


def blocks(n: int):
    """Slices that cover ``range(n)`` in blocks of :data:`BLOCK_SIZE`.

    >>> [(s.start, s.stop) for s in blocks(BLOCK_SIZE + 1)]
    [(0, 8192), (8192, 8193)]
    """
    return (slice(start, min(start + BLOCK_SIZE, n)) for start in range(0, n, BLOCK_SIZE))
