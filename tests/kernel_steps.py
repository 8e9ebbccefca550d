"""The kernel's steps up to the linked edges, for the tests that look inside it.

The fast kernel (``marching_squares._kernel``) composes these steps in
``contour``; tests of one later step (the traversal, the vertex placement,
the chunked engine's copy of them) start from their results, made here once.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from marching_squares import SaddleRule
from marching_squares._kernel import _edge_codes, _split_edge_codes
from marching_squares._kernel.cells import (
    crossed_cases,
    crossed_cells,
    padded_inside,
    saddle_joins,
)
from marching_squares._kernel.edge_codes import SplitCodes
from marching_squares._kernel.gluing import ring_seeds
from marching_squares._kernel.linking import link_edges


class KernelEdges(NamedTuple):
    """What the kernel knows of an image once its edges are linked."""

    cells: np.ndarray
    cases: np.ndarray
    saddle_at: np.ndarray
    joined: np.ndarray
    code: np.ndarray
    successor: np.ndarray
    seeds: np.ndarray

    def split_codes(self) -> SplitCodes:
        """The edge codes as the kernel holds them for images under 2**31 pixels."""
        return _split_edge_codes(self.cells, self.cases, self.saddle_at, self.joined)


def kernel_edges(values, iso, rule=SaddleRule.MEAN, invalid=None) -> KernelEdges | None:
    """The kernel's cells, cases, saddles, edge codes, successors and ring seeds
    of a float image; None if no cell is crossed."""
    width = values.shape[1]
    inside = padded_inside(values, iso, invalid)
    cells = crossed_cells(inside)
    if cells.size == 0:
        return None
    cases = crossed_cases(inside, cells)
    saddle_at, joined = saddle_joins(
        cases, cells, values.reshape(-1), invalid, iso, rule, width + 2
    )
    code = _edge_codes(cells, cases, saddle_at, joined)
    successor = link_edges(code, cells, width + 2)
    return KernelEdges(
        cells, cases, saddle_at, joined, code, successor, ring_seeds(cases, code, saddle_at)
    )
