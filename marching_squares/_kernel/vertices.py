"""Step 4 of the kernel: place every vertex on its grid edge, in ring order.

The vertex of an edge lies on the grid edge of the side where the edge
starts, between that side's outside corner and its inside corner, at the
fraction ``t = (iso - v_out) / (v_in - v_out)`` from the outside corner; the
rules for non-finite values, missing pixels and the padding are those of
:func:`marching_squares.reference.interpolation.edge_fraction`, and a test
holds the two equal.
"""

from __future__ import annotations

import functools
from typing import NamedTuple

import numpy as np

from .blocks import blocks
from .edge_codes import EDGE_TABLES, cell_of, entry_of

__all__ = [
    "place_vertices",
    "place_vertices_in_frame",
    "PlacedVertices",
    "edge_pixels",
    "edge_fraction",
    "QUIET",
    "SMALLEST_NORMAL",
]

#: The floating point errors that :func:`edge_fraction` expects and handles.
QUIET = {"invalid": "ignore", "divide": "ignore", "over": "ignore"}

_CENTRE_TOLERANCE = 4 * np.finfo(np.float64).eps

#: The smallest normal float64: a crossing fraction below it is taken as 0.
#: Only at pixel coordinate 0 would it survive the sum ``t + column`` (and
#: give a coordinate so small that products of two of them underflow, which
#: no geometry library can orient).
SMALLEST_NORMAL = np.finfo(np.float64).smallest_normal


def edge_fraction(value_out, value_in, iso, interpolate):
    """Where the iso line crosses each grid edge, from its outside end.

    For float64 arrays, under ``np.errstate(**QUIET)`` (the kernel calls it
    block after block inside one ``errstate``).  `value_out` NaN means a
    missing or padding pixel: the vertex goes on the inside pixel, t = 1.

    Examples
    --------
    >>> with np.errstate(**QUIET):
    ...     edge_fraction(np.array([1.0, np.nan, 1.5]), np.array([3.0, 2.0, 2.0]), 1.5, True)
    array([0.25, 1.  , 0.  ])
    """
    if not interpolate:
        return np.where(np.isnan(value_out), 1.0, 0.5)
    t = np.subtract(iso, value_out)
    span = value_in - value_out
    t /= span
    # With value_out <= iso < value_in the result is finite or NaN (never
    # inf), and finite values lie in [0, 1]: one sum detects any NaN.  A
    # span that overflows (finite ends 1e308 apart) makes t wrongly 0 or
    # NaN: it is marked NaN, so that the halved formula below recomputes it.
    if np.isinf(np.add.reduce(span)):
        t[np.isinf(span) & np.isfinite(value_out) & np.isfinite(value_in)] = np.nan
    # t = 1 puts the vertex on the inside pixel, but exactly t < 1 (the
    # inside value is above iso): when it rounds to 1, 1 - t is measured
    # from the inside end instead, which keeps it below 1 where it can.
    rounded_up = np.flatnonzero(t == 1.0)
    if rounded_up.size:
        inn, out = value_in[rounded_up], value_out[rounded_up]
        t[rounded_up] = np.where(
            np.isfinite(inn) & np.isfinite(out), 1.0 - (inn - iso) / (inn - out), 1.0
        )
    if np.isnan(np.add.reduce(t)):
        bad = np.isnan(t)
        # Only the edges with a non-finite end or iso end up here.
        out, inn = value_out[bad], value_in[bad]
        fixed = np.where(out == -np.inf, np.where(inn == np.inf, 0.5, 1.0), 0.0)
        # Finite ends whose differences overflow: the same formula, halved.
        big = np.isfinite(out) & np.isfinite(inn)
        out_half, in_half = out[big] / 2, inn[big] / 2
        fixed[big] = (iso / 2 - out_half) / (in_half - out_half)
        fixed[np.isnan(out)] = 1.0
        fixed[out == iso] = 0.0
        t[bad] = fixed
    # A subnormal t is 0: the vertex is on the outside pixel, as it is
    # wherever the pixel's coordinate is not 0 and the sum rounds.
    np.copyto(t, 0.0, where=t < SMALLEST_NORMAL)
    return t


def place_vertices(code, order, flat_values, invalid, iso, interpolate, width, height):
    """Step 4: the vertex of every edge, in ring order.

    Parameters
    ----------
    code : ndarray of int64, shape (E,), or :class:`.edge_codes.SplitCodes`
        The edges as edge codes (:mod:`.edge_codes`).
    order : ndarray of int, shape (N,)
        The edges ring after ring.
    flat_values : ndarray, shape (H * W,)
        The image.
    invalid : ndarray of bool, shape (H, W), or None
        Missing pixels.
    iso, interpolate : float, bool
        As for :func:`marching_squares`.
    width, height : int
        The image shape.

    Returns
    -------
    vertices : ndarray of float64, shape (N, 2)
        (x, y) of each vertex.
    near_centre : ndarray of bool, shape (N,)
        Where the vertex may lie on a pixel centre (see :func:`.cleanup.clean_rings`).
    on_padding : ndarray of bool, shape (N,)
        Where the vertex's outside pixel is padding.

    Notes
    -----
    The image's own frame: :func:`place_vertices_in_frame` with its
    defaults, of whose four results this returns the first three.
    """
    placed = place_vertices_in_frame(
        code, order, flat_values, invalid, iso, interpolate, width, height
    )
    return placed.vertices, placed.near_centre, placed.on_padding


class PlacedVertices(NamedTuple):
    """The results of :func:`place_vertices_in_frame`."""

    vertices: np.ndarray
    near_centre: np.ndarray
    on_padding: np.ndarray
    on_cut: np.ndarray | None


def place_vertices_in_frame(
    code,
    order,
    flat_values,
    invalid,
    iso,
    interpolate,
    width,
    height,
    *,
    origin=(0, 0),
    image_shape=None,
    cut_sides=None,
    block_size=None,
) -> PlacedVertices:
    """Step 4 for an image that may be a tile of a larger one.

    Parameters
    ----------
    code, order, flat_values, invalid, iso, interpolate, width, height
        As for :func:`place_vertices`, for the tile.
    origin : (int, int), optional
        (row, column) of the tile's first pixel in the larger image, whose
        frame the vertices are placed in: the coordinates are
        ``t * step + (column + origin column)`` (and row), the very
        operations of the whole image's call, so the same bits.
    image_shape : (int, int), optional
        (H, W) of the larger image, whose size sets the pixel-centre
        tolerance, as it does for the whole image; default the tile's own.
    cut_sides : (bool, bool, bool, bool), optional
        Which sides of the tile (top, bottom, left, right) are cuts through
        the larger image rather than its border.
    block_size : int, optional
        Vertices per block (see the notes; default :data:`.blocks.BLOCK_SIZE`).

    Returns
    -------
    PlacedVertices
        `vertices`, `near_centre` and `on_padding` as for
        :func:`place_vertices`, and `on_cut`: where the vertex's outside
        pixel is padding beyond one of the `cut_sides` (None when no side
        is cut).

    Notes
    -----
    The edges are taken in blocks of ring positions that fit the CPU cache:
    each block's temporaries stay there instead of streaming full-size
    arrays through memory, and only the results are full size.

    Examples
    --------
    >>> from marching_squares._kernel.edge_codes import ENTRY_BITS, entry_index
    >>> cell = 1 * 4 + 1   # corner D of the padded 4 x 4 mask's middle cell
    >>> code = np.array([cell << ENTRY_BITS | entry_index(14)])   # only A inside
    >>> values = np.array([1.0, 1.0, 3.0, 1.0])   # a 2 x 2 tile, A = 3, iso 2
    >>> placed = place_vertices_in_frame(
    ...     code, np.array([0]), values, None, 2.0, True, 2, 2, origin=(10, 20)
    ... )
    >>> placed.vertices.tolist(), placed.on_cut is None
    ([[20.0, 10.5]], True)
    """
    n_vertices = order.size
    placed = PlacedVertices(
        np.empty((n_vertices, 2)),
        np.empty(n_vertices, dtype=bool),
        np.empty(n_vertices, dtype=bool),
        None if cut_sides is None or not any(cut_sides) else np.zeros(n_vertices, dtype=bool),
    )
    frame_height, frame_width = (height, width) if image_shape is None else image_shape
    tolerance = _CENTRE_TOLERANCE * (max(frame_width, frame_height) + 1)
    row0, col0 = origin
    tile = _Tile(width, height, row0, col0, cut_sides, vertex_tables(width))
    with np.errstate(**QUIET):  # type: ignore[arg-type]  # the NaN and inf edge_fraction handles
        for block in blocks(n_vertices, block_size):
            edges = order[block].astype(np.intp)  # NumPy's take converts other indices slowly
            t, row, col, entry = _crossing_fractions(
                code.take(edges), flat_values, invalid, iso, interpolate, tile, placed, block
            )
            x, y = placed.vertices[block, 0], placed.vertices[block, 1]
            np.multiply(t, tile.tables["in_dcol"].take(entry), out=x)
            if tile.col0:
                col += tile.col0  # in the integers, exactly: the global column
            x += col
            np.multiply(t, tile.tables["in_drow"].take(entry), out=y)
            if tile.row0:
                row += tile.row0
            y += row
            near_pixel_centre(t, tolerance, out=placed.near_centre[block])
    return placed


class _Tile(NamedTuple):
    """What :func:`place_vertices_in_frame` knows of the tile, for each block."""

    width: int
    height: int
    row0: int
    col0: int
    cut_sides: tuple | None
    tables: dict


def _crossing_fractions(code, flat_values, invalid, iso, interpolate, tile, placed, block):
    """For one block of edges: t, and the outside pixel's row, column and table entry.

    Fills ``placed.on_padding[block]`` and, where sides are cut,
    ``placed.on_cut[block]``.
    """
    padding = placed.on_padding[block]
    flat_out, flat_in, row, col, entry = edge_pixels(
        code, tile.tables, tile.width, tile.height, padding
    )
    value_in = flat_values.take(flat_in).astype(np.float64, copy=False)
    value_out = flat_values.take(flat_out).astype(np.float64, copy=False)
    if padding.any():
        # Padding vertices are few (those where rings meet the tile's
        # sides), so what only they need is computed at their positions.
        at = np.flatnonzero(padding)
        value_out[at] = np.nan  # padding: the vertex goes on the valid pixel
        if placed.on_cut is not None:
            placed.on_cut[block][at] = _beyond_cut_side(row.take(at), col.take(at), tile)
    if invalid is not None:
        value_out[invalid.reshape(-1)[flat_out]] = np.nan
    return edge_fraction(value_out, value_in, iso, interpolate), row, col, entry


def _beyond_cut_side(row, col, tile) -> np.ndarray:
    """Whether each padding pixel (row, col) lies beyond one of the tile's cut sides."""
    top, bottom, left, right = tile.cut_sides
    return (
        ((row < 0) & top)
        | ((row >= tile.height) & bottom)
        | ((col < 0) & left)
        | ((col >= tile.width) & right)
    )


@functools.lru_cache(maxsize=16)
def vertex_tables(width: int) -> dict[str, np.ndarray]:
    """The per-entry edge tables of step 4, for an image of this width.

    ``out_offset`` is the padded flat offset from corner D to the outside
    corner of the edge's starting side, less one padded row; ``in_step`` is
    the unpadded flat step from there to the inside corner, ``in_drow`` and
    ``in_dcol`` that step as float64 row and column offsets (-1, 0 or 1).
    Cached per width: the tables are read only.
    """
    padded_width = np.intp(width + 2)
    tables = {
        "out_offset": (EDGE_TABLES["out_row"] - 1) * padded_width + EDGE_TABLES["out_col"],
        "in_step": EDGE_TABLES["in_drow"] * np.intp(width) + EDGE_TABLES["in_dcol"],
        "in_drow": EDGE_TABLES["in_drow"].astype(np.float64),
        "in_dcol": EDGE_TABLES["in_dcol"].astype(np.float64),
    }
    for table in tables.values():
        table.flags.writeable = False
    return tables


def edge_pixels(code, tables, width, height, on_padding):
    """The two pixels of the grid edge on which each edge's vertex lies.

    Parameters
    ----------
    code : ndarray of int64
        Edges as edge codes (:mod:`.edge_codes`).
    tables : dict
        From :func:`_vertex_tables`.
    width, height : int
        The image shape.
    on_padding : ndarray of bool, like `code`
        Filled with True where the outside pixel is padding.

    Returns
    -------
    flat_out, flat_in : ndarray of int64
        Unpadded flat indices of the outside and the inside pixel; where the
        outside pixel is padding, `flat_out` is the inside pixel too.
    row, col : ndarray of int64
        Row and column of the outside pixel (-1 or H, W on the padding).
    entry : ndarray of int64
        The table entries.
    """
    entry = entry_of(code)
    padded_width = width + 2
    # The outside corner's padded flat index, less one padded row: floor
    # division then gives its unpadded row directly (its column is >= 0).
    pixel = cell_of(code)
    pixel += tables["out_offset"].take(entry)
    row = pixel // padded_width
    col = np.multiply(row, -padded_width)
    col += pixel
    col -= 1
    np.greater_equal(row.view(np.uint64), height, out=on_padding)
    on_padding |= col.view(np.uint64) >= width
    flat_out = np.multiply(row, width, out=pixel)
    flat_out += col
    flat_in = tables["in_step"].take(entry)
    flat_in += flat_out
    if on_padding.any():
        np.copyto(flat_out, flat_in, where=on_padding)
    return flat_out, flat_in, row, col, entry


def near_pixel_centre(t, tolerance, out):
    """Where t is 0 or 1, or so close to it that the vertex may be on a pixel centre.

    `tolerance` is ``_CENTRE_TOLERANCE * (max(width, height) + 1)``: a
    coordinate that large absorbs a t that small.
    """
    np.less_equal(t, tolerance, out=out)
    out |= t >= 1.0 - tolerance
    return out
