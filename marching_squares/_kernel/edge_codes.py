"""The kernel's encoding of an oriented edge as one integer, named once.

The case table (:mod:`marching_squares.case_table`) is flattened into
64-entry lookup tables, one entry per ``(case, joined, slot)``::

    entry = (2 * case + joined) * 2 + slot          0 <= entry < 64

where `joined` only matters for the saddle cases 5 and 10 and `slot` is 0
for a cell's first edge and 1 for a saddle cell's second.  An edge of the
kernel is its cell and its entry packed into one int64::

    code = cell << ENTRY_BITS | entry,    cell = code >> ENTRY_BITS,    entry = code & ENTRY_MASK

where `cell` is the padded flat index of the cell's corner D.  Every other
module reads and writes codes through the names below, never through bare
``64``, ``63`` or ``>> 6``.
"""

from __future__ import annotations

import numpy as np

from ..case_table import BOTTOM, RIGHT, SADDLE_CASES, edge_lookup
from .blocks import blocks

__all__ = [
    "ENTRY_BITS",
    "ENTRY_MASK",
    "CASE_STRIDE",
    "JOINED_STRIDE",
    "SLOT_STRIDE",
    "EDGE_TABLES",
    "RING_SEED",
    "SEED_CASES",
    "entry_index",
    "cell_of",
    "entry_of",
    "cells_and_entries",
    "SplitCodes",
]

#: Bits of a code that hold the table entry.
ENTRY_BITS = 6
#: The mask of those bits.
ENTRY_MASK = (1 << ENTRY_BITS) - 1
#: What one step of case, joined and slot adds to an entry.
CASE_STRIDE, JOINED_STRIDE, SLOT_STRIDE = 4, 2, 1


def entry_index(case, joined=0, slot=0):
    """The table entry of an edge: ``(2 * case + joined) * 2 + slot``.

    >>> entry_index(14), entry_index(5, joined=1, slot=1)
    (56, 23)
    """
    return case * CASE_STRIDE + joined * JOINED_STRIDE + slot * SLOT_STRIDE


def cell_of(code):
    """The cell (padded flat index of corner D) of each edge code."""
    return code >> ENTRY_BITS


def entry_of(code):
    """The table entry of each edge code."""
    return code & ENTRY_MASK


#: The case table as 64-entry arrays indexed by entry: ``from_side``,
#: ``to_side``, and the outside corner and inside step of the vertex on the
#: starting side (:func:`marching_squares.case_table.edge_lookup`).
EDGE_TABLES = edge_lookup()
for _table in EDGE_TABLES.values():
    _table.flags.writeable = False
if EDGE_TABLES["from_side"].size != 1 << ENTRY_BITS:  # pragma: no cover - fixed data
    raise AssertionError("the edge tables do not have one entry per code entry")

#: Entries whose edge runs between the cell's bottom and right sides.  Every
#: ring has one: in the ring's top row of cells, its leftmost cell can be left
#: neither through the top nor through the left side.  They seed the ring
#: traversal.
RING_SEED = ((EDGE_TABLES["from_side"] == BOTTOM) & (EDGE_TABLES["to_side"] == RIGHT)) | (
    (EDGE_TABLES["from_side"] == RIGHT) & (EDGE_TABLES["to_side"] == BOTTOM)
)
RING_SEED.flags.writeable = False

#: The non-saddle cases whose (only) edge is a ring seed: 2 and 13.
SEED_CASES = tuple(
    case for case in range(16) if case not in SADDLE_CASES and RING_SEED[entry_index(case)]
)
if RING_SEED[SLOT_STRIDE::2].any():  # pragma: no cover - the table is fixed data
    raise AssertionError("a slot-1 edge is a ring seed: ring_seeds misses it")


class SplitCodes:
    """Edge codes held as int32 cells and uint8 entries: 5 bytes an edge, not 8.

    What the kernel reads of an int64 code array is offered: :attr:`size`,
    :meth:`take` (int64 codes), and the two parts of a slice
    (:meth:`cells_and_entries`).  For images of up to 2**31 padded pixels.

    Examples
    --------
    >>> code = np.array([5 << ENTRY_BITS | 56, 7 << ENTRY_BITS | 23])
    >>> split = SplitCodes.of(code)
    >>> split.take(np.array([1, 0])).tolist() == code[::-1].tolist()
    True
    """

    def __init__(self, cell, entry):
        if cell.dtype != np.int32 or entry.dtype != np.uint8 or cell.shape != entry.shape:
            raise ValueError("SplitCodes needs int32 cells and uint8 entries of one shape")
        self.cell, self.entry = cell, entry
        self.size = cell.size

    @classmethod
    def of(cls, code) -> SplitCodes:
        """The split form of int64 codes, converted block by block."""
        split = cls(np.empty(code.size, dtype=np.int32), np.empty(code.size, dtype=np.uint8))
        for block in blocks(code.size):
            split.cell[block] = cell_of(code[block])
            split.entry[block] = entry_of(code[block])
        return split

    def take(self, indices) -> np.ndarray:
        """The int64 codes at `indices`."""
        code = self.cell.take(indices).astype(np.int64)
        code <<= ENTRY_BITS
        code |= self.entry.take(indices)
        return code

    def cells_and_entries(self, where):
        """Cells (int64) and entries of the codes at `where` (a slice or indices)."""
        return self.cell[where].astype(np.int64), self.entry[where]


def cells_and_entries(code, where):
    """Cells and table entries of ``code[where]``, for int64 codes or :class:`SplitCodes`."""
    if isinstance(code, SplitCodes):
        return code.cells_and_entries(where)
    part = code[where]
    return cell_of(part), entry_of(part)
