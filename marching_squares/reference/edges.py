"""Step 3 (notebooks 03 and 08): the oriented edges of every crossed cell.

A cell is *crossed* when its case is neither 0 (all inside) nor 15 (all
outside).  The case table (:mod:`marching_squares.case_table`) gives its
edges as ``(from_side, to_side)`` pairs with the inside on the left.  The
saddle cases 5 and 10 have two answers; :mod:`marching_squares.saddles`
picks one from the corner values (a missing corner keeps them separate).
"""

from __future__ import annotations

import numpy as np

from .._options import SaddleRule, as_option
from .._validation import as_iso
from ..case_table import case_edges
from ..saddles import resolve_saddles
from .cells import cell_cases
from .threshold import threshold, values_with_gaps
from .vertex_ids import cell_side_edge

__all__ = ["saddle_joins", "cell_edges", "grid_edges_of", "oriented_grid_edges"]


def saddle_joins(cases, values, iso, rule="mean") -> np.ndarray:
    """Whether each cell's inside corners are joined (False except for saddles).

    Parameters
    ----------
    cases : ndarray of uint8, shape (H - 1, W - 1)
        From :func:`~marching_squares.reference.cell_cases`.
    values : ndarray of float64, shape (H, W)
        Pixel values, NaN where a pixel is missing.
    iso : float
    rule : {"mean", "separate", "join", "asymptotic"}

    Returns
    -------
    ndarray of bool, shape (H - 1, W - 1)

    Examples
    --------
    >>> values = np.array([[2.0, 0.0], [0.0, 2.0]])   # case 5, mean 1 > 0.5
    >>> saddle_joins(cell_cases(values > 0.5), values, 0.5).tolist()
    [[True]]
    """
    joined = np.zeros(cases.shape, dtype=bool)
    rows, cols = np.nonzero((cases == 5) | (cases == 10))
    corner_a = values[rows + 1, cols]
    corner_b = values[rows + 1, cols + 1]
    corner_c = values[rows, cols + 1]
    corner_d = values[rows, cols]
    saddle_cases = cases[rows, cols]
    joined[rows, cols] = resolve_saddles(
        saddle_cases, corner_a, corner_b, corner_c, corner_d, iso, rule
    )
    return joined


def cell_edges(cases, joined) -> list[tuple[int, int, int, int]]:
    """Every oriented edge of every crossed cell, as ``(row, col, from_side, to_side)``.

    The cells come row by row, left to right; a saddle cell's two edges one
    after the other, in the case table's order.

    Examples
    --------
    >>> cell_edges(np.array([[14, 15]], np.uint8), np.zeros((1, 2), bool))
    [(0, 0, 3, 0)]
    """
    edges = []
    crossed_rows, crossed_cols = np.nonzero((cases != 0) & (cases != 15))
    for row, col in zip(crossed_rows.tolist(), crossed_cols.tolist(), strict=True):
        for from_side, to_side in case_edges(int(cases[row, col]), bool(joined[row, col])):
            edges.append((row, col, from_side, to_side))
    return edges


def grid_edges_of(edges, shape) -> tuple[np.ndarray, np.ndarray]:
    """The grid edge ids where each cell edge starts (tail) and ends (head).

    `shape` is that of the pixel grid the cells belong to.

    Examples
    --------
    >>> grid_edges_of([(0, 0, 3, 0)], (2, 2))
    (array([2]), array([1]))
    """
    rows, cols, from_sides, to_sides = np.array(edges, dtype=np.int64).reshape(-1, 4).T
    tails = cell_side_edge(rows, cols, from_sides, shape)
    heads = cell_side_edge(rows, cols, to_sides, shape)
    return tails.astype(np.int64), heads.astype(np.int64)


def oriented_grid_edges(image, iso, *, saddle="mean"):
    """Every oriented edge of every cell, named by the grid edges it joins.

    Each crossed cell contributes the edges of its case (two for a saddle
    cell, decided by `saddle`), and each edge is the pair (grid edge it
    starts on, grid edge it ends on).  The image is *not* padded, so rings
    that reach the image border are open chains.

    Parameters
    ----------
    image : array_like, shape (H, W)
        Real 2-D data or a masked array.
    iso : float
    saddle : {"mean", "separate", "join", "asymptotic"}, optional

    Returns
    -------
    tails, heads : ndarray of int64, shape (E,)
        Grid edge ids of each edge's start and end, in cell order (row by
        row, left to right; a saddle cell's two edges one after the other).

    Examples
    --------
    >>> tails, heads = oriented_grid_edges([[0, 0, 0], [0, 1, 0], [0, 0, 0]], 0.5)
    >>> tails.tolist(), heads.tolist()
    ([2, 7, 10, 3], [7, 3, 2, 10])
    """
    rule = as_option(saddle, SaddleRule, "saddle")
    values = values_with_gaps(image)
    cases = cell_cases(threshold(image, iso))
    joined = saddle_joins(cases, values, as_iso(iso), rule)
    return grid_edges_of(cell_edges(cases, joined), values.shape)
