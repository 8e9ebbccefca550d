"""Work on long arrays in blocks that fit the CPU cache.

A loop over blocks, not over elements: each block's temporaries stay in the
cache instead of streaming full-size arrays through memory.
"""

from __future__ import annotations

#: Elements per block: 2**15, where a 2048 x 2048 image ran fastest (from
#: 2**12 to 2**16, on a 2-core machine): larger blocks spend less time in
#: NumPy's per-call overhead, smaller ones keep more of their temporaries in
#: the cache.
BLOCK_SIZE = 1 << 15


def blocks(n: int, size: int | None = None):
    """Slices that cover ``range(n)`` in blocks of `size` elements
    (default :data:`BLOCK_SIZE`, read at each call).

    >>> [(s.start, s.stop) for s in blocks(BLOCK_SIZE + 1)]
    [(0, 32768), (32768, 32769)]
    >>> [(s.start, s.stop) for s in blocks(5, size=4)]
    [(0, 4), (4, 5)]
    """
    size = BLOCK_SIZE if size is None else size
    return (slice(start, min(start + size, n)) for start in range(0, n, size))
