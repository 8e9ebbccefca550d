"""Step 2 of the method: the dual grid of cells and their case numbers.

The cells of the dual grid have their corners at pixel centres: an image of
shape (H, W) has (H - 1) x (W - 1) cells, and cell (r, c) has the corners
D = (r, c), C = (r, c + 1), A = (r + 1, c) and B = (r + 1, c + 1) (row, column).
Its case number adds A = 1, B = 2, C = 4 and D = 8 for every corner that is
outside (at or below iso), see :mod:`marching_squares.case_table`.
"""

from __future__ import annotations

import numpy as np

__all__ = ["cell_cases", "cases_from_outside", "crossed_cells", "cases_at", "cell_corner_pixels"]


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


def crossed_cells(inside: np.ndarray) -> np.ndarray:
    """The cells that the contour crosses: not all four corners alike.

    Parameters
    ----------
    inside : ndarray of uint8, shape (H, W)
        1 where a pixel is inside, 0 elsewhere (a padded mask in the kernel).

    Returns
    -------
    ndarray of int64
        Each crossed cell as the flat pixel index ``r * W + c`` of its corner
        D = (r, c), in increasing order.  Its other corners are then at
        ``+ 1`` (C), ``+ W`` (A) and ``+ W + 1`` (B).

    Notes
    -----
    A cell is crossed when its top side, its bottom side or its left side
    joins an inside and an outside pixel: if none does, all four corners
    agree.  That is three XORs of shifted views OR-ed together, written into
    a buffer with the pixel grid's row stride so that the positions
    ``flatnonzero`` returns are already pixel indices.  The buffer holds only
    0 and 1, so it is scanned as a boolean array (NumPy's fastest
    ``nonzero``).

    Examples
    --------
    >>> crossed_cells(np.array([[1, 0, 0], [0, 0, 0]], dtype=np.uint8))
    array([0])
    """
    height, width = inside.shape
    across = inside[:, :-1] ^ inside[:, 1:]  # horizontal grid edges crossed
    crossed = np.empty((height - 1, width), dtype=np.uint8)
    crossed[:, -1] = 0  # no cell starts in the last column
    np.bitwise_or(across[:-1], across[1:], out=crossed[:, :-1])  # top or bottom
    left = np.bitwise_xor(inside[:-1, :-1], inside[1:, :-1], out=across[:-1])  # reuse
    crossed[:, :-1] |= left  # left side
    return np.flatnonzero(crossed.view(bool))


def cases_at(inside: np.ndarray, cells: np.ndarray) -> np.ndarray:
    """Case numbers of the given cells, gathered from their four corners.

    Parameters
    ----------
    inside : ndarray of uint8, shape (H, W)
        1 where a pixel is inside.
    cells : ndarray of int
        Flat pixel indices of the cells' D corners (see :func:`crossed_cells`).

    Returns
    -------
    ndarray of uint8

    Examples
    --------
    >>> cases_at(np.array([[1, 0], [0, 0]], dtype=np.uint8), np.array([0]))
    array([7], dtype=uint8)
    """
    flat = inside.reshape(-1)
    width = inside.shape[1]
    inside_weight = (
        flat[cells + width]  # A = 1
        + (flat[cells + width + 1] << 1)  # B = 2
        + (flat[cells + 1] << 2)  # C = 4
        + (flat[cells] << 3)  # D = 8
    )
    return np.uint8(15) - inside_weight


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
