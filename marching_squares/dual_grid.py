"""Step 2 of the method: the dual grid of cells and their case numbers.

The cells of the dual grid have their corners at pixel centres: an image of
shape (H, W) has (H - 1) x (W - 1) cells, and cell (r, c) has the corners
D = (r, c), C = (r, c + 1), A = (r + 1, c) and B = (r + 1, c + 1) (row, column).
Its case number adds A = 1, B = 2, C = 4 and D = 8 for every corner that is
outside (at or below iso), see :mod:`marching_squares.case_table`.
"""

from __future__ import annotations

import numpy as np

__all__ = ["cell_cases", "cases_from_outside", "cell_corner_pixels"]


def cases_from_outside(outside: np.ndarray) -> np.ndarray:
    """Case numbers from a uint8 mask that is 1 at outside pixels.

    Parameters
    ----------
    outside : ndarray of uint8 (or bool), shape (H, W), H, W >= 1
        1 where a pixel is at or below iso (the blog's mask).

    Returns
    -------
    ndarray of uint8, shape (H - 1, W - 1)
    """
    outside = np.asarray(outside).view(np.uint8) if outside.dtype == bool else outside
    # Four shifted views, one per corner, OR-ed into one array with a single
    # reusable temporary: A (lower left) = 1, B = 2, C = 4, D (upper left) = 8.
    cases = np.left_shift(outside[:-1, :-1], 3)  # D
    shifted = np.left_shift(outside[:-1, 1:], 2)  # C
    cases |= shifted
    np.left_shift(outside[1:, 1:], 1, out=shifted)  # B
    cases |= shifted
    cases |= outside[1:, :-1]  # A
    return cases


def cell_cases(inside) -> np.ndarray:
    """Return the case number of every cell of the dual grid.

    Parameters
    ----------
    inside : array_like of bool, shape (H, W)
        The mask from :func:`marching_squares.threshold.threshold`.

    Returns
    -------
    cases : ndarray of uint8, shape (H - 1, W - 1)
        ``cases[r, c]`` is the case of the cell with upper-left corner
        (r, c); 0 means all four corners inside, 15 all outside.  Empty when
        the image has fewer than two rows or columns.

    Raises
    ------
    ValueError
        If `inside` is not 2-D.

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
    if inside.shape[0] < 2 or inside.shape[1] < 2:
        return np.zeros((max(inside.shape[0] - 1, 0), max(inside.shape[1] - 1, 0)), np.uint8)
    return cases_from_outside((~inside).view(np.uint8))


def cell_corner_pixels(cell_rows, cell_cols):
    """Return the (row, column) pixel of each corner A, B, C, D of the cells.

    Parameters
    ----------
    cell_rows, cell_cols : array_like of int
        Cell indices.

    Returns
    -------
    dict
        Maps ``"A"``, ``"B"``, ``"C"``, ``"D"`` to ``(rows, cols)`` arrays.

    Examples
    --------
    >>> cell_corner_pixels(0, 0)["B"]
    (1, 1)
    """
    from .case_table import CORNER_WEIGHTS

    rows, cols = np.asarray(cell_rows), np.asarray(cell_cols)
    corners = {}
    for name, (dr, dc, _) in CORNER_WEIGHTS.items():
        r, c = rows + dr, cols + dc
        corners[name] = (r.item() if r.ndim == 0 else r, c.item() if c.ndim == 0 else c)
    return corners
