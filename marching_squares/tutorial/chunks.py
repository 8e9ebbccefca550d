"""Notebook 14: what the chunked engine does to one image, tile by tile.

The chunked engine (``marching_squares._chunked``) contours a dask array
tile by tile and stitches the pieces.  The helpers here run the engine's
own steps on an in-memory image, without dask, so that a notebook can look
at the pieces: :func:`chunk_sizes` and :func:`chunk_tiles` give the tiles
of a chunking, :func:`chunk_pieces` contours every tile with the engine's
``_tile_pieces`` and stitches them with its ``_stitch``, and
:func:`fragment_end_edges` names the grid edges where fragments end, both
by the engine's key and by notebook 04's closed-form edge id.
:func:`border_crossings` counts, independently of the engine, the crossed
grid edges on the tiles' shared borders, and :func:`canonical_rings` puts
rings in a form that compares exactly.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .._chunked import Tile, _stitch, _tile_pieces, _tiles
from .._options import SaddleRule, as_option
from .._validation import as_image
from ..contours import Contours
from ..pipeline import marching_squares
from ..reference.vertex_ids import pixel_pair_edge_id

__all__ = [
    "ChunkPieces",
    "blob_image",
    "border_crossings",
    "canonical_rings",
    "chunk_pieces",
    "chunk_sizes",
    "chunk_tiles",
    "fragment_end_edges",
]


def chunk_sizes(length: int, chunk: int) -> tuple[int, ...]:
    """The chunk sizes of one axis of `length` pixels cut every `chunk` pixels.

    As dask cuts an axis for ``chunks=chunk``: full chunks, then the rest.

    Examples
    --------
    >>> chunk_sizes(16, 6)
    (6, 6, 4)
    """
    if int(chunk) < 1 or int(length) < 1:
        raise ValueError(f"need a length and a chunk size of at least 1, got {length}, {chunk}")
    full, rest = divmod(int(length), int(chunk))
    return (int(chunk),) * full + ((rest,) if rest else ())


def chunk_tiles(shape, chunks) -> list[Tile]:
    """The tiles of an image of `shape` in chunks of `chunks` = (rows, columns) pixels.

    The engine's own tiles (``_chunked._tiles``): a chunk plus the first
    row of the chunk below and the first column of the chunk to the right.

    Examples
    --------
    >>> [(t.row0, t.col0, t.height, t.width) for t in chunk_tiles((4, 5), (2, 3))]
    [(0, 0, 3, 4), (0, 3, 3, 2), (2, 0, 2, 4), (2, 3, 2, 2)]
    """
    rows, cols = (chunks, chunks) if np.isscalar(chunks) else chunks
    sizes = (chunk_sizes(shape[0], rows), chunk_sizes(shape[1], cols))
    return [tile for _, _, tile in _tiles(sizes)]


@dataclass(frozen=True)
class ChunkPieces:
    """What the engine makes of one image in one chunking (:func:`chunk_pieces`).

    Attributes
    ----------
    shape : (int, int)
    chunks : (int, int)
        Rows and columns of a chunk.
    tiles : list of Tile
    closed : list of list of ndarray
        Per tile, the rings that close inside it, as (K, 2) (x, y) arrays.
    fragments : list of list of ndarray
        Per tile, the open fragments, in order along the ring.
    start_keys, end_keys : list of ndarray of int64
        Per tile, the engine's key of the grid edge each fragment starts
        and ends on.
    result : Contours
        The engine's stitched result.
    tile_seconds, stitch_seconds : float
        Wall time of contouring all tiles (one after another) and of the stitch.
    """

    shape: tuple
    chunks: tuple
    tiles: list
    closed: list
    fragments: list
    start_keys: list
    end_keys: list
    result: Contours
    tile_seconds: float = 0.0
    stitch_seconds: float = 0.0

    @property
    def closed_count(self) -> int:
        """Number of rings that close inside a tile."""
        return sum(len(rings) for rings in self.closed)

    @property
    def fragment_count(self) -> int:
        """Number of fragments over all tiles."""
        return sum(len(pieces) for pieces in self.fragments)

    @property
    def stitched_count(self) -> int:
        """Number of rings of the result made by stitching fragments."""
        return len(self.result) - self.closed_count

    @property
    def fragment_end_count(self) -> int:
        """Fragment ends, starts and ends alike: each continues in another tile."""
        return int(sum(k.size for k in self.start_keys + self.end_keys))

    def text(self) -> str:
        """One line: the counts."""
        return (
            f"{len(self.tiles)} tiles, {self.closed_count} rings closed in a tile, "
            f"{self.fragment_count} fragments, {self.stitched_count} stitched rings"
        )


def _split(vertices, offsets) -> list[np.ndarray]:
    return [vertices[a:b] for a, b in zip(offsets[:-1], offsets[1:], strict=True)]


def chunk_pieces(image, iso, chunks, *, saddle="mean", interpolate=True, pad=True) -> ChunkPieces:
    """Contour `image` tile by tile with the chunked engine's own steps, then stitch.

    Each tile is cut out of the in-memory image and handed to the engine's
    ``_tile_pieces``, as a dask task would; ``_stitch`` joins the pieces.

    Parameters
    ----------
    image : array_like, shape (H, W)
    iso : float
    chunks : int or (int, int)
        Rows and columns of a chunk.
    saddle, interpolate, pad
        As for :func:`marching_squares.marching_squares`.

    Returns
    -------
    ChunkPieces

    Examples
    --------
    >>> image = np.zeros((6, 7)); image[1:5, 1:6] = 1.0
    >>> pieces = chunk_pieces(image, 0.5, (2, 3))
    >>> len(pieces.tiles), pieces.closed_count, pieces.fragment_count, pieces.stitched_count
    (6, 0, 6, 1)
    """
    values, invalid = as_image(image)
    rule = as_option(saddle, SaddleRule, "saddle")
    chunks = (int(chunks), int(chunks)) if np.isscalar(chunks) else tuple(map(int, chunks))
    tiles = chunk_tiles(values.shape, chunks)
    start = time.perf_counter()
    pieces = []
    for tile in tiles:
        rows = slice(tile.row0, tile.row0 + tile.height)
        cols = slice(tile.col0, tile.col0 + tile.width)
        part = np.ascontiguousarray(values[rows, cols])
        mask = None if invalid is None else np.ascontiguousarray(invalid[rows, cols])
        pieces.append(_tile_pieces(part, mask, tile, float(iso), rule, interpolate, pad))

    def cases():  # the in-memory call's, built only if asked for
        return marching_squares(image, iso, saddle=rule, interpolate=interpolate, pad=pad).cases

    stitch_start = time.perf_counter()
    result = _stitch(pieces, float(iso), values.shape, rule, cases, pad)
    done = time.perf_counter()
    return ChunkPieces(
        values.shape,
        chunks,
        tiles,
        [_split(p.rings_vertices, p.rings_offsets) for p in pieces],
        [_split(p.fragment_vertices, p.fragment_offsets) for p in pieces],
        [p.start_keys for p in pieces],
        [p.end_keys for p in pieces],
        result,
        stitch_start - start,
        done - stitch_start,
    )


def fragment_end_edges(keys, shape) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The grid edges the engine's `keys` name: two pixels each and notebook 04's id.

    A key is ``2 * p + horizontal``, with ``p`` the flat index of the edge's
    upper (or left) pixel in the image padded by one pixel all round.

    Returns
    -------
    first, second : ndarray of int64, shape (N, 2)
        The (row, column) of the edge's two pixels.
    edge_ids : ndarray of int64, shape (N,)
        The closed-form id of notebook 04
        (:func:`marching_squares.reference.vertex_ids.pixel_pair_edge_id`);
        -1 for an edge out to the padding (a ring along the image border).

    Examples
    --------
    >>> first, second, ids = fragment_end_edges([2 * (2 * 6 + 3) + 1], (3, 4))
    >>> first.tolist(), second.tolist(), ids.tolist()
    ([[1, 2]], [[1, 3]], [5])
    """
    keys = np.asarray(keys, dtype=np.int64).reshape(-1)
    if np.any(keys < 0):
        raise ValueError("a key names a grid edge by a non-negative number; got a negative key")
    height, width = shape
    padded = keys // 2
    horizontal = (keys % 2).astype(bool)
    first = np.column_stack([padded // (width + 2) - 1, padded % (width + 2) - 1])
    second = first + np.where(horizontal[:, None], [0, 1], [1, 0])
    real = np.all((first >= 0) & (second < [height, width]), axis=1)
    ids = np.full(keys.size, -1, dtype=np.int64)
    ids[real] = pixel_pair_edge_id(
        first[real, 0] * width + first[real, 1], second[real, 0] * width + second[real, 1], shape
    )
    return first, second, ids


def _crossed(a, b, iso) -> np.ndarray:
    """Whether exactly one of two pixel values is inside (``> iso``; NaN outside)."""
    with np.errstate(invalid="ignore"):
        return (a > iso) != (b > iso)


def border_crossings(image, iso, chunks) -> int:
    """Crossed grid edges on the borders that neighbouring tiles share.

    Counted from the pixels alone: a border is the first pixel row (or
    column) of a chunk other than the first, when a tile starts there; its
    grid edges along the row (or column) are crossed when exactly one of
    their two pixels is inside.  The image is first padded with one outside
    pixel all round (notebook 07), so a ring running along the image border
    crosses a tile border on the edge out to the padding: the engine
    contours the tiles of the padded grid whatever ``pad`` asks for, and
    ``pad=False`` cuts the stitched rings open at the image border
    afterwards, so that the unpadded result is exactly the padded one cut
    there.  Each crossed edge carries one vertex where a ring passes from
    one tile into the next.

    Examples
    --------
    >>> image = np.zeros((6, 7)); image[1:5, 1:6] = 1.0
    >>> border_crossings(image, 0.5, (2, 3))
    6
    """
    values = np.asarray(image, dtype=np.float64)
    rows, cols = (chunks, chunks) if np.isscalar(chunks) else chunks
    height, width = values.shape
    starts_rows = np.cumsum(chunk_sizes(height, rows))[:-1]
    starts_cols = np.cumsum(chunk_sizes(width, cols))[:-1]
    margin = 1
    padded = np.pad(values, margin, constant_values=-np.inf)
    total = 0
    for row in starts_rows[starts_rows <= height - 2] + margin:
        total += int(np.count_nonzero(_crossed(padded[row, :-1], padded[row, 1:], iso)))
    for col in starts_cols[starts_cols <= width - 2] + margin:
        total += int(np.count_nonzero(_crossed(padded[:-1, col], padded[1:, col], iso)))
    return total


def canonical_rings(contours) -> list[tuple]:
    """Rings as comparable cycles: each from its smallest vertex, the list sorted.

    A closed ring's repeated last vertex is dropped; open chains keep
    their order and ends.  Two results with the same rings, whatever
    their order and start vertices, give equal lists, vertex for vertex.

    Examples
    --------
    >>> from marching_squares import marching_squares
    >>> image = np.zeros((4, 4)); image[1:3, 1:3] = 1.0
    >>> ring = canonical_rings(marching_squares(image, 0.5))[0]
    >>> len(ring), ring[:2]
    (9, (True, (0.5, 1.0)))
    """
    rings = []
    for ring, closed in zip(contours.rings(), contours.closed, strict=True):
        points = [tuple(map(float, point)) for point in ring]
        if closed:
            if len(points) > 1 and points[0] == points[-1]:
                points = points[:-1]
            start = points.index(min(points))
            points = points[start:] + points[:start]
        rings.append((bool(closed), *points))
    return sorted(rings)


def blob_image(shape=(12, 16)) -> np.ndarray:
    """A small image with a few blobs for drawing tiles: a sum of Gaussians.

    Examples
    --------
    >>> image = blob_image()
    >>> image.shape, round(float(image.max()), 2)
    ((12, 16), 1.0)
    """
    height, width = shape
    rows, cols = np.mgrid[0:height, 0:width].astype(np.float64)
    blobs = [(0.2, 0.2, 0.08), (0.55, 0.62, 0.2), (0.3, 0.85, 0.1), (0.8, 0.25, 0.1)]
    field = np.zeros(shape)
    for row, col, radius in blobs:
        distance2 = ((rows - row * height) / height) ** 2 + ((cols - col * width) / width) ** 2
        field += np.exp(-distance2 / (2 * radius**2))
    return field / field.max()
