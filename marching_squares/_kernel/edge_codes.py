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

from ..case_table import BOTTOM, RIGHT, SADDLE_CASES, edge_lookup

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
