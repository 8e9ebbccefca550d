"""Step 2 (notebook 02): the dual grid of cells and their case numbers.

The cells have their corners at pixel centres: an image of shape (H, W) has
(H - 1) x (W - 1) cells, and cell (r, c) has the corners D = (r, c),
C = (r, c + 1), A = (r + 1, c) and B = (r + 1, c + 1) as (row, column).  Its
case number adds A = 1, B = 2, C = 4 and D = 8 for every corner that is *not*
inside (at or below iso); see :mod:`marching_squares.case_table`.
"""

from __future__ import annotations

import numpy as np

from ..case_table import CORNER_WEIGHTS

__all__ = ["cell_cases", "cell_corner_pixels"]


def cell_cases(inside) -> np.ndarray:
    """Return the case number of every cell of the dual grid.

    Parameters
    ----------
    inside : array_like of bool, shape (H, W)
        The mask from :func:`marching_squares.reference.threshold`.

    Returns
    -------
    cases : ndarray of uint8, shape (H - 1, W - 1)
        ``cases[r, c]`` is the case of the cell with upper-left pixel (r, c);
        0 means all four corners inside, 15 all outside.

    Raises
    ------
    ValueError
        If `inside` is not 2-D.

    Notes
    -----
    Each corner is one shifted slice of the outside mask, so the four
    weights are added for all cells at once.

    Examples
    --------
    >>> cell_cases([[True, False], [False, False]])   # only D = (0, 0) inside
    array([[7]], dtype=uint8)
    """
    inside = np.asarray(inside, dtype=bool)
    if inside.ndim != 2:
        raise ValueError(
            f"inside must be a two-dimensional mask, got ndim={inside.ndim} "
            f"and shape {inside.shape}"
        )
    outside = (~inside).astype(np.uint8)
    corner_a = outside[1:, :-1]
    corner_b = outside[1:, 1:]
    corner_c = outside[:-1, 1:]
    corner_d = outside[:-1, :-1]
    return 1 * corner_a + 2 * corner_b + 4 * corner_c + 8 * corner_d


def cell_corner_pixels(cell_rows, cell_cols):
    """Return the (row, column) pixel of each corner A, B, C, D of the cells.

    Parameters
    ----------
    cell_rows, cell_cols : array_like of int
        Cell indices (the cell's upper-left pixel D).

    Returns
    -------
    dict
        Maps ``"A"``, ``"B"``, ``"C"``, ``"D"`` to ``(rows, cols)``: Python
        ints for scalar input, arrays otherwise.

    Examples
    --------
    >>> cell_corner_pixels(0, 0)["B"]
    (1, 1)
    """
    rows, cols = np.asarray(cell_rows), np.asarray(cell_cols)
    corners = {}
    for name, (row_offset, col_offset, _) in CORNER_WEIGHTS.items():
        r, c = rows + row_offset, cols + col_offset
        corners[name] = (r.item() if r.ndim == 0 else r, c.item() if c.ndim == 0 else c)
    return corners
