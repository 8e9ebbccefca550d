"""Steps 1 and 2 of the kernel: the padded mask, the crossed cells and their cases.

The mask is padded with one ring of outside pixels, so that every ring
closes (see :mod:`marching_squares.reference.border` for why the mask and
not the image).  Cells are named by the padded flat index of their corner D;
their other corners are then at ``+ 1`` (C), ``+ W`` (A) and ``+ W + 1``
(B), with W the padded row length.  Only the crossed cells, those with one
to three inside corners, are ever listed.
"""

from __future__ import annotations

import numpy as np

from .._validation import threshold_scalar
from ..saddles import resolve_saddles

__all__ = [
    "padded_inside",
    "crossed_cells",
    "strided_cases",
    "cases_at",
    "crossed_cases",
    "saddle_joins",
    "PackedCases",
]


def padded_inside(values, iso, invalid=None) -> np.ndarray:
    """Threshold straight into a mask padded with one ring of outside pixels.

    This is the first pass of the kernel: the comparison ``values > iso``
    writes into the middle of a zero-bordered buffer, so padding costs no
    extra pass over the image.

    Parameters
    ----------
    values : ndarray, shape (H, W)
        Checked real data.
    iso : float
        The iso value.
    invalid : ndarray of bool, shape (H, W), optional
        Pixels to treat as missing (outside).

    Returns
    -------
    ndarray of uint8, shape (H + 2, W + 2)
        1 where a pixel is inside, 0 outside and on the padding.

    Examples
    --------
    >>> padded_inside(np.array([[0.0, 2.0]]), 1.0)
    array([[0, 0, 0, 0],
           [0, 0, 1, 0],
           [0, 0, 0, 0]], dtype=uint8)
    """
    height, width = values.shape
    inside = np.empty((height + 2, width + 2), dtype=np.uint8)
    inside[0] = inside[-1] = inside[:, 0] = inside[:, -1] = 0  # the padding
    middle = inside[1:-1, 1:-1].view(bool)
    # Exact for every dtype (see reference.threshold): float64 or, for 64-bit
    # integers, floor(iso) in their own dtype.
    np.greater(values, threshold_scalar(values.dtype, iso), out=middle)
    if invalid is not None:
        middle &= ~invalid
    return inside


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
    cases = _weigh_corners(*corners, out=corners[0])  # type: ignore[misc]  # inside weights ...
    return np.subtract(np.uint8(15), cases, out=cases)  # ... complemented: outside weights


def crossed_cases(inside, cells) -> np.ndarray:
    """The case numbers of the crossed `cells` of the padded mask `inside`.

    Many cells: the cases of all cells, then one gather; few: a gather of
    the four corners of each.
    """
    if cells.size * 10 > inside.size:
        return strided_cases(inside).reshape(-1).take(cells)
    return cases_at(inside, cells)


def saddle_joins(cases, cells, flat_values, invalid, iso, rule, padded_width):
    """Positions of the saddle cells among `cells`, and whether each is joined.

    Saddle cells never touch the padding, so all four corners are real
    pixels; a missing (masked) corner is passed as NaN, which keeps the cell
    separate (:func:`marching_squares.saddles.resolve_saddles`).
    """
    saddle_at = np.flatnonzero((cases == 5) | (cases == 10))
    joined = np.zeros(saddle_at.size, dtype=np.uint8)
    if saddle_at.size:
        width = padded_width - 2
        row, col = np.divmod(cells[saddle_at], padded_width)
        corner_d = (row - 1) * width + (col - 1)  # unpadded flat index of D
        corner_values = []
        for flat in (corner_d + width, corner_d + width + 1, corner_d + 1, corner_d):  # A B C D
            values = flat_values[flat].astype(np.float64)
            if invalid is not None:
                values[invalid.reshape(-1)[flat]] = np.nan
            corner_values.append(values)
        joined[:] = resolve_saddles(cases[saddle_at], *corner_values, iso, rule)  # type: ignore[call-arg]
    return saddle_at, joined


class PackedCases:
    """The cases of every real cell, computed when first asked for.

    Holds the padded mask packed to one bit per pixel, about H W / 8 bytes,
    instead of the kernel's padded mask itself (packing the contiguous
    padded mask, not its real part, needs no copy).

    Examples
    --------
    >>> mask = np.array([[1, 0], [0, 0]], dtype=bool)
    >>> PackedCases(np.pad(mask, 1))()
    array([[7]], dtype=uint8)
    """

    def __init__(self, padded_inside):
        self.padded_shape = padded_inside.shape
        self.bits = np.packbits(padded_inside, axis=None)

    def without(self, other: PackedCases) -> PackedCases:
        """The cases of the pixels inside this mask and outside `other`, also lazy.

        This is the mask of a filled band between two levels: inside the
        lower level's mask and outside the upper one's.  The packed bits are
        combined directly (one pass over H W / 8 bytes), with no unpacking.

        Examples
        --------
        >>> low = PackedCases(np.pad(np.array([[1, 1], [0, 0]], dtype=bool), 1))
        >>> high = PackedCases(np.pad(np.array([[0, 1], [0, 0]], dtype=bool), 1))
        >>> low.without(high)()
        array([[7]], dtype=uint8)
        """
        if other.padded_shape != self.padded_shape:
            raise ValueError(f"masks of shapes {self.padded_shape} and {other.padded_shape}")
        band = PackedCases.__new__(PackedCases)
        band.padded_shape = self.padded_shape
        band.bits = self.bits & ~other.bits
        return band

    def __call__(self) -> np.ndarray:
        height, width = (n - 2 for n in self.padded_shape)
        if height < 2 or width < 2:
            return np.full((max(height - 1, 0), max(width - 1, 0)), 15, dtype=np.uint8)
        size = self.padded_shape[0] * self.padded_shape[1]
        padded = np.unpackbits(self.bits, count=size).reshape(self.padded_shape)
        return strided_cases(padded[1:-1, 1:-1])[:, :-1]
