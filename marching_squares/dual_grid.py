"""Step 2 of the method: the dual grid of cells and their case numbers.

The cells of the dual grid have their corners at pixel centres: an image of
shape (H, W) has (H - 1) x (W - 1) cells, and cell (r, c) has the corners
D = (r, c), C = (r, c + 1), A = (r + 1, c) and B = (r + 1, c + 1) (row, column).
Its case number adds A = 1, B = 2, C = 4 and D = 8 for every corner that is
outside (at or below iso), see :mod:`marching_squares.case_table`.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "cell_cases",
    "cases_from_outside",
    "strided_cases",
    "crossed_cells",
    "cases_at",
    "cell_corner_pixels",
]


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
    cases = np.empty((outside.shape[0] - 1, outside.shape[1] - 1), np.uint8)
    d, c = outside[:-1, :-1], outside[:-1, 1:]
    a, b = outside[1:, :-1], outside[1:, 1:]
    return _weigh_corners(d, c, b, a, out=cases)


def _weigh_corners(d, c, b, a, out):
    """Write ``8 d + 4 c + 2 b + a`` of 0/1 uint8 arrays into `out`.

    Horner's scheme, ``((2 d + c) 2 + b) 2 + a``: six passes with no
    temporary.  Additions, not bit shifts: NumPy vectorizes uint8
    additions but not uint8 shifts, which are several times slower.
    """
    np.add(d, d, out=out)
    out += c
    out += out
    out += b
    out += out
    out += a
    return out


def strided_cases(inside: np.ndarray) -> np.ndarray:
    """Case numbers of all cells, stored with the pixel grid's row stride.

    Parameters
    ----------
    inside : ndarray of uint8 or bool, shape (H, W), H, W >= 2
        1 where a pixel is inside, 0 elsewhere (a padded mask in the kernel).

    Returns
    -------
    ndarray of uint8, shape (H - 1, W)
        ``[r, c]`` is the case number of cell (r, c) for ``c < W - 1``; the
        last column, where no cell starts, holds 15 (no crossing).  So the
        flat index of a cell in this array is the flat pixel index of its
        corner D, as :func:`crossed_cells` numbers cells.

    Notes
    -----
    With that layout, the corners of every cell are four flat, contiguous
    views of the mask, shifted by 0 (D), 1 (C), W (A) and W + 1 (B): each
    pass is one long vectorized loop instead of one short loop per row.
    The entries of the last column combine pixels of two rows; they are
    overwritten with 15.

    Examples
    --------
    >>> strided_cases(np.array([[1, 0, 0], [0, 0, 0]], dtype=np.uint8))
    array([[ 7, 15, 15]], dtype=uint8)
    """
    inside = np.ascontiguousarray(inside)
    inside = inside.view(np.uint8) if inside.dtype == bool else inside
    height, width = inside.shape
    cases = np.empty((height - 1, width), dtype=np.uint8)
    pixels, out = inside.reshape(-1), cases.reshape(-1)
    n = out.size - 1  # the last entry has no corner B in the mask
    d, c = pixels[:n], pixels[1 : n + 1]
    a, b = pixels[width : width + n], pixels[width + 1 : width + 1 + n]
    real = _weigh_corners(d, c, b, a, out=out[:n])  # inside weights ...
    np.subtract(np.uint8(15), real, out=real)  # ... complemented: outside weights
    cases[:, -1] = 15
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
    A cell is crossed when it has one, two or three inside corners.  The
    counts come from two additions of shifted views, pixel plus right
    neighbour, then that plus the same one row down, computed in place
    (reading ahead of the position being written needs no temporary) with
    the pixel grid's row stride, so the positions ``flatnonzero`` returns
    are pixel indices.  In uint8 arithmetic ``count - 1`` wraps 0 round to
    255, so ``count - 1 < 3`` picks the crossed cells as a boolean array,
    NumPy's fastest to scan.  The views are flat and contiguous (one long
    vectorized loop per pass, not one short loop per row), and the image is
    taken in bands of rows: one small scratch buffer, reused and kept in the
    CPU cache, instead of a fresh one the size of the image.

    Examples
    --------
    >>> crossed_cells(np.array([[1, 0, 0], [0, 0, 0]], dtype=np.uint8))
    array([0])
    """
    inside = np.ascontiguousarray(inside)
    inside = inside.view(np.uint8) if inside.dtype == bool else inside
    height, width = inside.shape
    pixels = inside.reshape(-1)
    band_rows = max(1, min(_BAND_PIXELS // width, height - 1))  # rows of cells per band
    count = np.empty((band_rows + 1) * width, dtype=np.uint8)  # one band's scratch
    pieces = [np.zeros(0, dtype=np.intp)]
    for top in range(0, height - 1, band_rows):
        rows = min(band_rows, height - 1 - top)
        band = pixels[top * width : (top + rows + 1) * width]  # the corners of its cells
        np.add(band[:-1], band[1:], out=count[: band.size - 1])  # D + C, for every pixel
        n = rows * width - 1  # the last cell position has no corner B in the band
        corners = count[:n]
        np.add(corners, count[width : width + n], out=corners)  # + A + B
        np.subtract(corners, np.uint8(1), out=corners)
        np.less(corners, np.uint8(3), out=corners.view(bool))  # 1, 2 or 3 inside corners
        crossed = count[: n + 1].view(bool).reshape(rows, width)
        crossed[:, -1] = False  # no cell starts in the last column
        piece = np.flatnonzero(crossed)
        piece += top * width
        pieces.append(piece)
    return pieces[-1] if len(pieces) == 2 else np.concatenate(pieces)


#: Pixels per band of :func:`crossed_cells`.
_BAND_PIXELS = 1 << 18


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

    Notes
    -----
    Four gathers, one per corner, from views of the flat mask shifted by 0,
    1, W and W + 1 (so no index array is computed).  When many cells are
    asked for, ``strided_cases(inside).reshape(-1)[cells]`` is cheaper: a
    few passes over the mask and one gather.

    Examples
    --------
    >>> cases_at(np.array([[1, 0], [0, 0]], dtype=np.uint8), np.array([0]))
    array([7], dtype=uint8)
    """
    inside = np.ascontiguousarray(inside)
    pixels = inside.reshape(-1).view(np.uint8)
    width = inside.shape[1]
    cells = np.asarray(cells, dtype=np.intp)
    corners = [pixels[shift:].take(cells) for shift in (0, 1, width + 1, width)]  # D C B A
    cases = _weigh_corners(*corners, out=corners[0])  # inside weights ...
    return np.subtract(np.uint8(15), cases, out=cases)  # ... complemented: outside weights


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
