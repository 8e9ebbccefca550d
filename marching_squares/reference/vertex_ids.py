"""Step 4 (notebook 04): one id per vertex, computed from its grid edge.

Every vertex of marching squares lies on a *grid edge*: the segment between
two neighbouring pixel centres.  The blog post finds each vertex's id by
looking its pair of pixel indices up in a table (a sparse matrix).  Here the
id is a closed-form function of the grid edge, so no table is needed and two
cells that share a grid edge compute the same id independently.

For a pixel grid of shape (H, W) the grid edges are numbered as follows::

    horizontal edge between (r, c) and (r, c + 1):  r * (W - 1) + c
    vertical edge between (r, c) and (r + 1, c):    H * (W - 1) + r * W + c

so ids run from 0 to ``H * (W - 1) + (H - 1) * W - 1``.
"""

from __future__ import annotations

import numpy as np

from ..case_table import BOTTOM, LEFT, RIGHT, TOP

__all__ = [
    "edge_count",
    "horizontal_edge_id",
    "vertical_edge_id",
    "cell_side_edge",
    "edge_pixels",
    "pixel_pair_edge_id",
    "vertex_edge_ids",
]


def edge_count(shape: tuple[int, int]) -> int:
    """Number of grid edges of a pixel grid of shape (H, W).

    >>> edge_count((3, 4))
    17
    """
    height, width = shape
    return height * (width - 1) + (height - 1) * width


def horizontal_edge_id(rows, cols, shape):
    """Id of the horizontal grid edge from pixel (r, c) to (r, c + 1).

    >>> int(horizontal_edge_id(1, 2, (3, 4)))
    5
    """
    return np.asarray(rows) * (shape[1] - 1) + np.asarray(cols)


def vertical_edge_id(rows, cols, shape):
    """Id of the vertical grid edge from pixel (r, c) to (r + 1, c).

    >>> int(vertical_edge_id(0, 1, (3, 4)))
    10
    """
    height, width = shape
    return height * (width - 1) + np.asarray(rows) * width + np.asarray(cols)


def cell_side_edge(cell_rows, cell_cols, sides, shape):
    """Grid edge id of side `sides` of cell (r, c), for a pixel grid `shape`.

    Parameters
    ----------
    cell_rows, cell_cols : array_like of int
        Cell indices (the cell's upper-left pixel).
    sides : array_like of int
        :data:`~marching_squares.case_table.BOTTOM`, ``RIGHT``, ``TOP`` or
        ``LEFT``.
    shape : (int, int)
        Shape of the pixel grid.

    Returns
    -------
    ndarray of int64

    Examples
    --------
    >>> from marching_squares.case_table import BOTTOM, TOP
    >>> int(cell_side_edge(0, 0, TOP, (2, 2))), int(cell_side_edge(0, 0, BOTTOM, (2, 2)))
    (0, 1)
    """
    rows = np.asarray(cell_rows, dtype=np.int64)
    cols = np.asarray(cell_cols, dtype=np.int64)
    sides = np.asarray(sides)
    row = rows + (sides == BOTTOM)
    col = cols + (sides == RIGHT)
    horizontal = (sides == BOTTOM) | (sides == TOP)
    if np.any((sides != LEFT) & ~horizontal & (sides != RIGHT)):
        raise ValueError(f"sides must be 0 (bottom), 1 (right), 2 (top) or 3 (left), got {sides}")
    return np.where(
        horizontal, horizontal_edge_id(row, col, shape), vertical_edge_id(row, col, shape)
    )


def edge_pixels(edge_ids, shape):
    """The two pixels, as (row, column), at the ends of each grid edge.

    Parameters
    ----------
    edge_ids : array_like of int
        Ids from :func:`horizontal_edge_id` or :func:`vertical_edge_id`.
    shape : (int, int)
        Shape of the pixel grid.

    Returns
    -------
    (r0, c0), (r1, c1) : tuple of ndarray
        The first pixel is the upper (or left) one, so its flat index
        ``r0 * W + c0`` is the smaller.

    Raises
    ------
    ValueError
        If an id is out of range for `shape`.

    Examples
    --------
    >>> edge_pixels([5, 10], (3, 4))
    ((array([1, 0]), array([2, 1])), (array([1, 1]), array([3, 1])))
    """
    height, width = shape
    ids = np.asarray(edge_ids, dtype=np.int64)
    n_horizontal = height * (width - 1)
    if ids.size and (ids.min() < 0 or ids.max() >= edge_count(shape)):
        raise ValueError(
            f"edge ids must lie in [0, {edge_count(shape)}) for shape {tuple(shape)}, "
            f"got values from {ids.min()} to {ids.max()}"
        )
    horizontal = ids < n_horizontal
    vertical_ids = ids - n_horizontal
    r0 = np.where(horizontal, ids // max(width - 1, 1), vertical_ids // width)
    c0 = np.where(horizontal, ids % max(width - 1, 1), vertical_ids % width)
    r1 = r0 + ~horizontal
    c1 = c0 + horizontal
    return (r0, c0), (r1, c1)


def pixel_pair_edge_id(first, second, shape) -> np.ndarray:
    """Grid edge id of the segment between two neighbouring pixels.

    Parameters
    ----------
    first, second : array_like of int
        Flat pixel indices ``row * W + column``, in either order.
    shape : (int, int)
        Shape (H, W) of the pixel grid.

    Returns
    -------
    ndarray of int64
        The ids of :func:`horizontal_edge_id` and :func:`vertical_edge_id`.

    Raises
    ------
    ValueError
        If a pair is not two horizontally or vertically neighbouring pixels
        of the grid.

    Examples
    --------
    >>> pixel_pair_edge_id([8, 1], [7, 8], (6, 7))     # (1, 0)-(1, 1) and (0, 1)-(1, 1)
    array([ 6, 37])
    """
    height, width = (int(n) for n in shape)
    low = np.minimum(first, second).astype(np.int64)
    high = np.maximum(first, second).astype(np.int64)
    row, col = np.divmod(low, width)
    horizontal = (high - low == 1) & (col < width - 1)
    vertical = high - low == width
    bad = ~(horizontal | vertical) | (low < 0) | (high >= height * width)
    if np.any(bad):
        k = int(np.flatnonzero(np.ravel(bad))[0])
        raise ValueError(
            f"pixels {np.ravel(low)[k]} and {np.ravel(high)[k]} are not neighbours "
            f"in a grid of shape {(height, width)}"
        )
    return np.where(
        horizontal,
        row * (width - 1) + col,
        height * (width - 1) + row * width + col,
    ).astype(np.int64)


def vertex_edge_ids(contours) -> np.ndarray:
    """Grid edge id of every vertex of a :class:`~marching_squares.Contours`.

    Uses :attr:`~marching_squares.Contours.vertex_pixels`.  A vertex that
    lies on a pixel centre because it closes a ring along the image border
    (both of its pixels are the same pixel) lies on no grid edge and gets -1.

    Parameters
    ----------
    contours : Contours

    Returns
    -------
    ndarray of int64, shape (N,)

    Examples
    --------
    >>> from marching_squares.reference import marching_squares
    >>> vertex_edge_ids(marching_squares([[0, 0, 0], [0, 1, 0], [0, 0, 0]], 0.5)).tolist()
    [2, 7, 3, 10]
    """
    pixels = np.asarray(contours.vertex_pixels, dtype=np.int64).reshape(-1, 2)
    ids = np.full(len(pixels), -1, dtype=np.int64)
    real = pixels[:, 0] != pixels[:, 1]
    ids[real] = pixel_pair_edge_id(pixels[real, 0], pixels[real, 1], contours.shape)
    return ids
