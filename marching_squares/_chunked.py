"""Contour a dask array chunk by chunk, then stitch the pieces exactly (private).

Each cell of marching squares needs only its four corners, so the cells can
be shared out among the chunks of a dask array: a *tile* is one chunk plus
the first row and column of its neighbours below and to the right, and it
owns exactly the cells whose upper-left pixel lies in its chunk.  Each tile
is contoured as its own dask task by the kernel's steps
(:mod:`marching_squares._kernel`), with two differences:

* vertices are placed in the image's global frame, with the same floating
  point operations the in-memory call performs, so they come out bitwise
  equal (shifting chunk-local coordinates afterwards would round twice);
* the kernel pads every tile with outside pixels; vertices on that padding
  are kept only where the tile side is the true image border, and the
  rings are cut open at the other sides.  So every stitched ring is a ring
  of the padded in-memory call, and ``pad=False`` cuts it open at the true
  border afterwards, as the kernel does (:func:`_cut_open`).

Rings that close inside a tile are final and cleaned up there.  The open
*fragments* end on a grid edge shared with a neighbouring tile, which names
it by the same key: the edge's lower pixel and direction in the padded
global grid (:func:`_edge_keys`).  One search pairs every fragment end with
the fragment that starts on the same key, one traversal orders them into
rings, and the kernel's clean-up then runs on the stitched rings
(:func:`_stitch`).  No task ever holds more than one tile of the image;
what is gathered is the output and the fragments, never the image.

Filled bands need, besides the levels' results, the image's values at a
few pixels and the band's cases: :class:`PixelReader` (``chunked_pixels``)
reads a dask array only where indexed, and :meth:`ChunkedCases.without`
makes a band's cases tile by tile when asked for.

A progress bar is dask's own: wrap the call in
``with dask.diagnostics.ProgressBar(): ...`` (threaded scheduler) or use
the dashboard of a ``dask.distributed`` client, which the computation uses
when one is active.
"""

from __future__ import annotations

import functools
import operator
import sys
from typing import NamedTuple

import numpy as np

from ._kernel import _edge_codes
from ._kernel.border import split_at_border
from ._kernel.cells import PackedCases, crossed_cases, crossed_cells, padded_inside, saddle_joins
from ._kernel.cleanup import (
    centre_positions,
    clean_rings,
    collapsed_rings,
    compact,
    kept_positions,
)
from ._kernel.edge_codes import EDGE_TABLES
from ._kernel.gluing import glue_cycles, ring_seeds
from ._kernel.linking import link_edges
from ._kernel.pixels import VertexPixels
from ._kernel.vertices import edge_pixels, place_vertices_in_frame, vertex_tables
from ._optional import import_optional
from ._rings import ranges, rings_kept, running_sum
from ._validation import as_image
from .contours import Contours

__all__ = [
    "is_dask_array",
    "dask_data",
    "contour_chunked",
    "contour_chunked_levels",
    "ChunkedCases",
    "PixelReader",
    "chunked_pixels",
]


def is_dask_array(obj) -> bool:
    """Whether `obj` is a dask array, without importing dask.

    A dask array can only exist once :mod:`dask.array` has been imported,
    so the check looks in :data:`sys.modules` and never imports it.

    Examples
    --------
    >>> is_dask_array(np.zeros((2, 2)))
    False
    """
    module = sys.modules.get("dask.array")
    return module is not None and isinstance(obj, module.Array)


def dask_data(image):
    """The dask array behind `image`: itself, or an xarray DataArray's data; else None.

    Examples
    --------
    >>> dask_data(np.zeros((2, 2))) is None
    True
    """
    if is_dask_array(image):
        return image
    data = getattr(image, "data", None) if hasattr(image, "dims") else None
    return data if is_dask_array(data) else None


def _dask(purpose: str):
    return import_optional("dask", extra="dask", purpose=purpose)


# -- the tiles ---------------------------------------------------------------


class Tile(NamedTuple):
    """Where a tile lies: its first pixel, its size and the image's.

    The tile holds pixel rows ``row0 .. row0 + height - 1`` (the chunk's
    rows plus the first row of the chunk below, if any) and likewise for
    columns.  A side is the *true* border when it is the image's.
    """

    row0: int
    col0: int
    height: int
    width: int
    image_height: int
    image_width: int

    @property
    def true_sides(self) -> tuple[bool, bool, bool, bool]:
        """(top, bottom, left, right): whether each side is the image border."""
        return (
            self.row0 == 0,
            self.row0 + self.height == self.image_height,
            self.col0 == 0,
            self.col0 + self.width == self.image_width,
        )


def _tiles(chunks) -> list[tuple[int, int, Tile]]:
    """The tiles of a chunking ``(row_chunks, col_chunks)``, with their block index.

    A tile one pixel high or wide owns no cell (it can only be the last
    chunk along an axis, whose row or column the tile before it holds): it
    is left out.
    """
    row_starts = np.cumsum((0, *chunks[0])).tolist()
    col_starts = np.cumsum((0, *chunks[1])).tolist()
    height, width = row_starts[-1], col_starts[-1]
    tiles = []
    for i, (top, bottom) in enumerate(zip(row_starts[:-1], row_starts[1:], strict=True)):
        for j, (left, right) in enumerate(zip(col_starts[:-1], col_starts[1:], strict=True)):
            tile_height = min(bottom + 1, height) - top
            tile_width = min(right + 1, width) - left
            if tile_height >= 2 and tile_width >= 2:
                tiles.append((i, j, Tile(top, left, tile_height, tile_width, height, width)))
    return tiles


#: The prefix of the keys of the tile tasks in the dask graph.
TILE_TASK = "contour-tile"


def _map_tiles(array, function, *arguments) -> list:
    """``function(values, invalid, tile, *arguments)`` for every tile, computed by dask.

    Returns the results in the order of :func:`_tiles`.  The graph has one
    task per tile, which takes its chunk and, from the chunks below and to
    the right, the first row, column or pixel (:func:`_run_tile`).  On a
    scheduler of this process (dask's threads, or synchronous) the tile
    task takes those chunks whole and slices them itself, for nothing: a
    slice is a view, which holds its chunk as long as a separate slice
    would.  On any other (``dask.distributed``, processes) small slicing
    tasks cut the pieces where the chunks are, so that a few bytes travel,
    not the chunks.  The tile task copies its pieces into one contiguous
    array, which the kernel's first pass then finds in the cache; a chunk
    of the last row and column of chunks is its own tile, with no copy.
    """
    tiles = _tiles(array.chunks)
    if not tiles:  # an image under two pixels high or wide has no cell
        return []
    dask = _dask("contouring a dask array")
    from dask.delayed import Delayed
    from dask.highlevelgraph import HighLevelGraph

    token = dask.base.tokenize(array, function, arguments)
    name, edge = f"{TILE_TASK}-{token}", f"{TILE_TASK}-edge-{token}"
    n_rows, n_cols = array.numblocks
    graph: dict = {}
    in_process = _runs_in_process(Delayed)

    def neighbour(i, j, rows, cols):
        """The key of chunk (i, j), or of the slice of it that a tile needs;
        None beyond the last chunk."""
        if i >= n_rows or j >= n_cols:
            return None
        if in_process:
            return (array.name, i, j)
        key = (edge, i, j, rows is _FIRST, cols is _FIRST)
        graph[key] = (operator.getitem, (array.name, i, j), (rows, cols))
        return key

    everything = slice(None)
    keys = []
    for i, j, tile in tiles:
        right = neighbour(i, j + 1, everything, _FIRST)
        below = neighbour(i + 1, j, _FIRST, everything)
        corner = neighbour(i + 1, j + 1, _FIRST, _FIRST)
        pieces = ((array.name, i, j), right, below, corner)
        # The tile as a plain tuple: dask rewrites named tuples in a task's arguments.
        graph[(name, i, j)] = (_run_tile, function, tuple(tile), arguments, *pieces)
        keys.append((name, i, j))
    graph[name] = (list, keys)  # one collection to compute: the results in tile order
    layers = HighLevelGraph.from_collections(name, graph, dependencies=[array])
    (results,) = dask.compute(Delayed(name, layers))
    return results


#: The first row or column of a chunk: what a tile takes of its neighbours.
_FIRST = slice(0, 1)


def _runs_in_process(collection_type) -> bool:
    """Whether dask computes a collection of this type in this process, on its
    threaded or synchronous scheduler (not ``dask.distributed``, processes or
    an executor, whose tasks may run elsewhere)."""
    from dask import local, threaded
    from dask.base import get_scheduler

    return get_scheduler(cls=collection_type) in (threaded.get, local.get_sync)


def _run_tile(function, tile, arguments, chunk, right, below, corner):
    """One task of :func:`_map_tiles`: `function` on the tile made of the pieces.

    `right`, `below` and `corner` are the neighbouring chunks or just their
    first column, row and pixel (either way, that is what is taken).
    """
    if right is not None:
        right = right[:, _FIRST]
    if below is not None:
        below = below[_FIRST, :]
    if corner is not None:
        corner = corner[_FIRST, _FIRST]
    values, invalid = as_image(_tile_pixels(chunk, right, below, corner))
    return function(values, invalid, Tile(*tile), *arguments)


def _tile_pixels(chunk, right, below, corner):
    """The chunk with its neighbours' first column, row and pixel (any may be None).

    One contiguous array (a masked array if any piece is masked).

    >>> _tile_pixels(np.zeros((2, 2)), np.ones((2, 1)), None, None).tolist()
    [[0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]
    """
    if right is None and below is None:
        return chunk
    rows, cols = chunk.shape
    pieces = [(chunk, 0, 0), (right, 0, cols), (below, rows, 0), (corner, rows, cols)]
    pieces = [(piece, row, col) for piece, row, col in pieces if piece is not None]
    shape = (rows + (below is not None), cols + (right is not None))
    dtype = np.result_type(*(piece.dtype for piece, _, _ in pieces))
    values = np.empty(shape, dtype=dtype)
    masked = any(isinstance(piece, np.ma.MaskedArray) for piece, _, _ in pieces)
    mask = np.zeros(shape, dtype=bool) if masked else None
    for piece, row, col in pieces:
        where = (slice(row, row + piece.shape[0]), slice(col, col + piece.shape[1]))
        values[where] = np.ma.getdata(piece)
        if mask is not None:
            mask[where] = np.ma.getmaskarray(piece)
    return values if mask is None else np.ma.masked_array(values, mask=mask)


# -- one tile ----------------------------------------------------------------


class Pieces(NamedTuple):
    """What one tile gives at one level.

    ``rings_*``: the rings that lie inside the tile, cleaned up (and, for
    ``pad=False``, cut open at the true border), in global coordinates,
    with the positions and pixel pairs of their vertices on a pixel centre,
    and whether each is closed.  ``fragment_*``: the open pieces of the
    rings that cross the tile's internal sides, not cleaned up, with a flag
    for each vertex on a pixel centre and the global pixel pairs of those, a
    flag for each vertex on the true border's padding, and the keys of the
    grid edges each fragment starts and ends on.
    """

    rings_vertices: np.ndarray
    rings_offsets: np.ndarray
    rings_centre_at: np.ndarray
    rings_centre_pixels: np.ndarray
    rings_closed: np.ndarray
    fragment_vertices: np.ndarray
    fragment_offsets: np.ndarray
    fragment_on_centre: np.ndarray
    fragment_centre_pixels: np.ndarray
    fragment_on_padding: np.ndarray
    start_keys: np.ndarray
    end_keys: np.ndarray


#: How many of the fields of :class:`Pieces` are the ``rings_*``.
RING_FIELDS = 5


def _no_pieces() -> Pieces:
    vertices, pairs, none = np.zeros((0, 2)), np.zeros((0, 2), np.int64), np.zeros(0, np.int64)
    start, flags = np.zeros(1, np.int64), np.zeros(0, bool)
    return Pieces(
        vertices, start, none, pairs, flags, vertices, start, flags, pairs, flags, none, none
    )


def _tile_levels(
    values, invalid, tile, levels, rule, interpolate, pad, keep_flat=False
) -> list[Pieces]:
    """:func:`_tile_pieces` at every level (the tile's pixels are read once)."""
    values = np.ascontiguousarray(values)
    return [
        _tile_pieces(values, invalid, tile, iso, rule, interpolate, pad, keep_flat)
        for iso in levels
    ]


def _tile_pieces(values, invalid, tile, iso, rule, interpolate, pad, keep_flat=False) -> Pieces:
    """Contour one tile: the kernel's steps up to the rings, then the cut
    (`keep_flat`: keep the rings of zero area, as for a band's levels)."""
    rings = _kernel_rings(values, invalid, iso, rule)
    if rings is None:
        return _no_pieces()
    code, order, offsets = rings
    vertices, near_centre, on_padding, internal = _place_vertices(
        code, order, values.reshape(-1), invalid, iso, interpolate, tile
    )
    centre_at = centre_positions(vertices, near_centre)
    del near_centre
    # The true border's padding vertices, where pad=False cuts the rings open
    # once they are whole; the tile's internal sides are cut now.
    border = None if pad else on_padding & ~internal
    touched = np.zeros(offsets.size - 1, dtype=bool)
    touched[np.searchsorted(offsets, np.flatnonzero(internal), side="right") - 1] = True
    if not touched.any():
        pixels = _global_pixel_pairs(code.take(order[centre_at]), tile)
        rings = _finished(vertices, offsets, centre_at, pixels, border, tile, keep_flat)
        return Pieces(*rings, *_no_pieces()[RING_FIELDS:])
    on_centre = np.zeros(len(vertices), dtype=bool)
    on_centre[centre_at] = True
    inner_rings = _inner_rings(
        vertices, offsets, touched, on_centre, code, order, border, tile, keep_flat
    )
    fragments = _fragments(vertices, on_centre, rings, internal, border, tile)
    return Pieces(*inner_rings, *fragments)


#: Edges per block in a tile's linking and vertex placement: twice the
#: in-memory kernel's :data:`._kernel.blocks.BLOCK_SIZE`.  A tile runs on a
#: thread beside others, and every NumPy call on a long array lets the GIL
#: go and waits to take it back, so fewer calls wait less often; much longer
#: blocks leave the cache.  On one 1024 x 1024 tile of a smoothed-noise
#: field (240,000 edges), vertex placement alone took 12.3, 12.0, 15.7 and
#: 25.9 ms (medians of 60) in blocks of 2**15, 2**16, 2**17 and 2**20 edges;
#: the whole 4096 x 4096 field on two dask threads gave 1.46, 1.59 and 1.49
#: times the in-memory call's speed with 2**15, 2**16 and 2**20 (medians of
#: 25 interleaved runs; the in-memory call itself ran as fast in blocks of
#: 2**15 as of 2**16).
TILE_BLOCK_SIZE = 1 << 16


def _kernel_rings(values, invalid, iso, rule):
    """The kernel's steps up to the rings, on a tile: the edge codes, the
    edges ring after ring and the ring offsets; None if nothing is crossed."""
    width = values.shape[1]
    flat_values = values.reshape(-1)
    inside = padded_inside(values, iso, invalid)
    cells = crossed_cells(inside)
    if cells.size == 0:
        return None
    cases = crossed_cases(inside, cells)
    del inside
    saddle_at, joined = saddle_joins(cases, cells, flat_values, invalid, iso, rule, width + 2)
    code = _edge_codes(cells, cases, saddle_at, joined)
    successor = link_edges(code, cells, width + 2, block_size=TILE_BLOCK_SIZE)
    order, offsets = _glue_runs(successor, ring_seeds(cases, code, saddle_at))
    return code, order, offsets


def _glue_runs(successor, seeds):
    """The rings of the permutation `successor`, as :func:`._kernel.gluing.glue_cycles`
    finds them, but with less of the work holding the GIL.

    Where a ring runs along a row of cells its edges have consecutive
    numbers (``successor[i] == i + 1``, or ``i - 1`` leftwards): about half
    of all edges.  Such runs are contracted to one node each by NumPy calls
    (which release the GIL), the depth-first search of ``glue_cycles``
    (which holds it) walks the permutation of the runs, half as long, and
    the runs are expanded again.  Each ring starts at the first edge of a
    run that holds a seed; the chunked result leaves ring order and start
    free.

    `seeds` (sorted) must hold the smallest edge of every ring, as the
    kernel's :func:`._kernel.gluing.ring_seeds` do: a ring's smallest edge
    is the slot-0 edge of its first cell in row-major order, the top row's
    leftmost, which is a seed.  So a seed run whose ring has a smaller edge
    just before or after it, or in it, cannot start a ring that no other
    seed starts, and is left out (four seed runs in five on a tile of
    smoothed noise), which keeps the traversal's spine short.
    """
    if successor.size < 2:
        return glue_cycles(successor, seeds)
    run_of, heads, tails, descending, lengths = _runs(successor)
    run_successor = run_of.take(successor.take(tails))
    seed_runs = run_of.take(seeds)
    once = np.ones(seed_runs.size, dtype=bool)
    once[1:] = seed_runs[1:] != seed_runs[:-1]  # seeds are sorted, so are their runs
    seed_runs, first_seeds = seed_runs[once].astype(np.intp), seeds[once]
    run_predecessor = np.empty(run_successor.size, dtype=np.intp)
    run_predecessor[run_successor.astype(np.intp)] = np.arange(run_successor.size)
    neighbours = (  # edges of the ring: the run's lowest, the edges after and before it
        np.minimum(heads.take(seed_runs), tails.take(seed_runs)),
        successor.take(tails.take(seed_runs).astype(np.intp)),
        tails.take(run_predecessor.take(seed_runs)),
    )
    lowest = functools.reduce(np.minimum, neighbours)
    starts = seed_runs[lowest >= first_seeds]
    run_order, run_offsets = glue_cycles(run_successor, starts)
    run_order = run_order.astype(np.intp)  # NumPy's take converts other indices slowly
    sizes = lengths.take(run_order).astype(np.intp)
    order, ends = _expanded_runs(
        heads.take(run_order), tails.take(run_order), descending.take(run_order), sizes
    )
    offsets = np.zeros(run_offsets.size, dtype=np.int64)
    offsets[1:] = ends[run_offsets[1:] - 1]
    return order, offsets


def _runs(successor):
    """The maximal runs of consecutive edge numbers that `successor` walks up or down.

    Returns each edge's run (int32) and, per run, its first and last edge
    in walking order, whether it walks down, and its length (of the dtype
    of `successor`).  Two edges that follow each other both ways (a cycle
    of two) are kept apart.
    """
    n = successor.size
    below = np.arange(n - 1, dtype=successor.dtype)
    backward = successor[1:] == below  # edge i + 1 is followed by edge i
    below += 1
    joined = backward != (successor[:-1] == below)
    new_run = np.empty(n, dtype=bool)
    new_run[0] = True
    np.logical_not(joined, out=new_run[1:])
    run_of = running_sum(new_run.astype(np.int32))
    run_of -= 1
    firsts = np.flatnonzero(new_run)
    lengths = np.empty(firsts.size, dtype=successor.dtype)
    np.subtract(firsts[1:], firsts[:-1], out=lengths[:-1], casting="unsafe")
    lengths[-1] = n - firsts[-1]
    last = lengths - 1
    # A run walks down when its first edge is followed by the one below it
    # (a run of one edge walks up; its first edge may be the last of all).
    descending = backward.take(np.minimum(firsts, n - 2)) & (last > 0)
    firsts = firsts.astype(successor.dtype)
    downward = last * descending
    heads = firsts + downward
    tails = firsts + (last - downward)
    return run_of, heads, tails, descending, lengths


def _expanded_runs(heads, tails, descending, sizes):
    """The edges of runs one after another: ``head, head +- 1, ..., tail`` for
    each run, and where each run ends (`sizes` of dtype intp).

    A running sum of steps (+1 or -1 within a run, the jump from one run's
    tail to the next run's head at its start), as :func:`._rings.ranges`
    does, in the dtype of `heads`.
    """
    step = descending.astype(heads.dtype)
    step *= -2
    step += 1  # +1 up, -1 down
    ends = running_sum(sizes)
    starts = ends[:-1]  # of every run but the first
    steps = np.zeros(int(ends[-1]), dtype=heads.dtype)
    steps[starts] = np.diff(step)
    steps[0] = step[0]
    steps = running_sum(steps)  # the step within each run
    steps[starts] = heads[1:] - tails[:-1]
    steps[0] = heads[0]
    return running_sum(steps), ends


def _fragments(vertices, on_centre, rings, internal, border, tile):
    """The open fragments of the rings cut at the tile's internal sides:
    the fragment fields of :class:`Pieces`."""
    code, order, offsets = rings
    original, fragment_offsets = _fragment_positions(offsets, np.flatnonzero(internal))
    fragment_on_centre = on_centre[original]
    centre_codes = code.take(order[original[fragment_on_centre]])
    starts, stops = original[fragment_offsets[:-1]], original[fragment_offsets[1:] - 1]
    return (
        _as_items(vertices).take(original).view(np.float64).reshape(-1, 2),
        fragment_offsets,
        fragment_on_centre,
        _global_pixel_pairs(centre_codes, tile),
        np.zeros(original.size, dtype=bool) if border is None else border[original],
        _edge_keys(code.take(order[starts]), tile),
        _edge_keys(code.take(order[stops]), tile),
    )


def _fragment_positions(offsets, cut):
    """The pieces left of rings when the vertices at positions `cut` are removed.

    Parameters
    ----------
    offsets : ndarray of int64, shape (R + 1,)
        Ring boundaries of vertices stored ring after ring.
    cut : ndarray of int, shape (C,)
        The removed vertices' positions, sorted (rings without one are
        left out).

    Returns
    -------
    positions : ndarray of int64
        Ring positions of the pieces' vertices, piece after piece.
    piece_offsets : ndarray of int64
        Piece boundaries in `positions`.

    Notes
    -----
    The pieces of :func:`._kernel.border.split_at_border` with every cut
    ring, in its order: a ring's pieces start after its first cut, and the
    piece after its last cut runs over the ring's end into its start.  The
    work is per cut and per kept vertex: each piece is one range of
    positions, or two where it runs over the end (a test holds the two
    functions equal).

    Examples
    --------
    >>> positions, pieces = _fragment_positions(np.array([0, 6, 9]), np.array([1, 3, 7]))
    >>> positions.tolist(), pieces.tolist()
    ([2, 4, 5, 0, 8, 6], [0, 1, 4, 6])
    """
    ring = np.searchsorted(offsets, cut, side="right") - 1
    last = np.ones(cut.size, dtype=bool)  # the ring's last cut
    last[:-1] = ring[1:] != ring[:-1]
    first = np.roll(last, 1)  # the ring's first cut
    ring_start = offsets.take(ring[last])
    # Each piece runs from after its cut up to the next cut of the ring; after
    # the ring's last cut, that is the first cut one ring length on.
    following = np.roll(cut, -1).astype(np.int64)
    following[last] = cut[first] + (offsets.take(ring[last] + 1) - ring_start)
    length = following - (cut + 1)
    # The piece after the last cut: from there to the ring's end, then
    # from the ring's start to its first cut.
    head_start = np.zeros(cut.size, dtype=np.int64)
    head_start[last] = ring_start
    head_length = np.zeros(cut.size, dtype=np.int64)
    head_length[last] = cut[first] - ring_start
    starts = np.column_stack([cut + 1, head_start]).reshape(-1)
    lengths = np.column_stack([length - head_length, head_length]).reshape(-1)
    piece_offsets = np.zeros(np.count_nonzero(length) + 1, dtype=np.int64)
    np.cumsum(length[length > 0], out=piece_offsets[1:])
    return ranges(starts, lengths), piece_offsets


def _inner_rings(vertices, offsets, touched, on_centre, code, order, border, tile, keep_flat):
    """The rings that no internal side cuts, finished (:func:`_finished`)."""
    kept, offsets = rings_kept(offsets, ~touched)
    kept_on_centre = on_centre[kept]
    original = np.flatnonzero(on_centre & kept)
    pixels = _global_pixel_pairs(code.take(order[original]), tile)
    centre_at = np.flatnonzero(kept_on_centre)
    kept_vertices = _as_items(vertices)[kept].view(np.float64).reshape(-1, 2)
    kept_border = None if border is None else border[kept]
    return _finished(kept_vertices, offsets, centre_at, pixels, kept_border, tile, keep_flat)


def _finished(vertices, offsets, centre_at, centre_pixels, border, tile, keep_flat=False):
    """Whole rings of the padded grid, cut open at the true `border` when
    given (``pad=False``), then cleaned up: the ``rings_*`` of :class:`Pieces`."""
    closed = np.ones(offsets.size - 1, dtype=bool)
    if border is not None:
        vertices, offsets, centre_at, centre_pixels, closed = _cut_open(
            vertices, offsets, centre_at, centre_pixels, border, tile
        )
    return _cleaned(vertices, offsets, closed, centre_at, centre_pixels, tile, keep_flat)


def _cut_open(vertices, offsets, centre_at, centre_pixels, border, tile):
    """``pad=False`` as the kernel does it: the padded rings cut open at the
    `border` vertices, and a ring the padded result drops leaves no pieces
    (:func:`._kernel.cleanup.collapsed_rings`).

    Returns the vertices, offsets, centre positions and pixel pairs of the
    pieces, and whether each is closed.
    """
    width, height = tile.image_width, tile.image_height
    dropped = collapsed_rings(vertices, centre_at, offsets, width, height)
    index, offsets, closed = split_at_border(offsets, border, dropped)
    on_centre = np.zeros(len(vertices), dtype=bool)
    on_centre[centre_at] = True
    kept_centre_at = np.flatnonzero(on_centre[index])
    centre_pixels = centre_pixels[np.searchsorted(centre_at, index[kept_centre_at])]
    pieces = _as_items(vertices).take(index).view(np.float64).reshape(-1, 2)
    return pieces, offsets, kept_centre_at, centre_pixels, closed


def _place_vertices(code, order, flat_values, invalid, iso, interpolate, tile):
    """The kernel's vertex placement (:func:`._kernel.vertices.place_vertices_in_frame`)
    in the image's global frame, plus which padding vertices lie on an
    internal side of the tile.

    The coordinates are ``t * step + global column`` (and row): the very
    operations of the in-memory call, so the same bits.  The centre
    tolerance is the whole image's, as there.
    """
    placed = place_vertices_in_frame(
        code,
        order,
        flat_values,
        invalid,
        iso,
        interpolate,
        tile.width,
        tile.height,
        origin=(tile.row0, tile.col0),
        image_shape=(tile.image_height, tile.image_width),
        cut_sides=tuple(not side for side in tile.true_sides),
        block_size=TILE_BLOCK_SIZE,
    )
    internal = placed.on_cut
    if internal is None:  # no side of the tile is cut
        internal = np.zeros(order.size, dtype=bool)
    return placed.vertices, placed.near_centre, placed.on_padding, internal


def _cleaned(vertices, offsets, closed, centre_at, centre_pixels, tile, keep_flat=False):
    """:func:`._kernel.cleanup.clean_rings`, applied: (vertices, offsets,
    centre_at, centre_pixels, closed)."""
    width, height = tile.image_width, tile.image_height
    kept, offsets, closed = clean_rings(
        vertices, centre_at, offsets, closed, width, height, keep_flat
    )
    if kept is not None:
        vertices = compact(vertices, kept)
        survives, centre_at = kept_positions(centre_at, kept)
        centre_pixels = centre_pixels[survives]
    return vertices, offsets, centre_at, centre_pixels, closed


def _local_edges(code, tile):
    """The outside and inside pixel, (row, col) in the tile, of each edge code's vertex.

    The outside pixel may be the tile's padding (row -1 or `height`, ...).
    """
    on_padding = np.empty(code.size, dtype=bool)
    _, _, row, col, entry = edge_pixels(
        code, vertex_tables(tile.width), tile.width, tile.height, on_padding
    )
    row_in = row + EDGE_TABLES["in_drow"].take(entry)
    col_in = col + EDGE_TABLES["in_dcol"].take(entry)
    return (row, col), (row_in, col_in), on_padding


def _global_pixel_pairs(code, tile) -> np.ndarray:
    """The global ``vertex_pixels`` pair (smaller first) of each edge code's vertex.

    As the kernel gives them: a vertex on the padding has its inside pixel twice.
    """
    (row, col), (row_in, col_in), on_padding = _local_edges(code, tile)
    width = tile.image_width
    inner = (row_in + tile.row0) * width + (col_in + tile.col0)
    outer = np.where(on_padding, inner, (row + tile.row0) * width + (col + tile.col0))
    return np.column_stack([np.minimum(inner, outer), np.maximum(inner, outer)])


def _edge_keys(code, tile) -> np.ndarray:
    """The key of the grid edge of each edge code's vertex.

    ``2 * p + horizontal``, with ``p`` the padded global flat index of the
    edge's upper (or left) pixel: the same number in both tiles that share
    the edge, padding edges along the true border included.
    """
    (row, col), (row_in, col_in), _ = _local_edges(code, tile)
    padded_width = tile.image_width + 2
    outer = (row + tile.row0 + 1) * padded_width + (col + tile.col0 + 1)
    inner = (row_in + tile.row0 + 1) * padded_width + (col_in + tile.col0 + 1)
    return 2 * np.minimum(outer, inner) + (np.abs(outer - inner) == 1)


# -- stitching ---------------------------------------------------------------


def _joined_fragments(pieces: list[Pieces]) -> Pieces:
    """The fragments of all tiles as one :class:`Pieces` (with no rings), but
    for their vertices, which stay in the tiles' arrays: ``fragment_vertices``
    is empty and ``fragment_offsets`` numbers the vertices of all tiles one
    after another."""
    field = {name: [getattr(p, name) for p in pieces] for name in Pieces._fields[RING_FIELDS:]}
    bases = np.cumsum([0, *(len(p.fragment_vertices) for p in pieces)])[:-1].tolist()
    ends = [p.fragment_offsets[1:] for p in pieces]
    return _no_pieces()._replace(
        fragment_offsets=np.concatenate([np.zeros(1, np.int64), _shifted(ends, bases)]),
        fragment_on_centre=np.concatenate(field["fragment_on_centre"]),
        fragment_centre_pixels=np.concatenate(field["fragment_centre_pixels"]),
        fragment_on_padding=np.concatenate(field["fragment_on_padding"]),
        start_keys=np.concatenate(field["start_keys"]),
        end_keys=np.concatenate(field["end_keys"]),
    )


def _fragment_successors(start_keys, end_keys) -> np.ndarray:
    """The fragment that follows each fragment: the one starting on its end key."""
    n = start_keys.size
    by_start = np.argsort(start_keys, kind="stable")
    sorted_starts = start_keys[by_start]
    at = np.minimum(np.searchsorted(sorted_starts, end_keys), max(n - 1, 0))
    if np.any(sorted_starts[at] != end_keys):
        raise RuntimeError("stitching failed: a fragment end has no fragment to continue it")
    successor = by_start[at]
    if np.bincount(successor, minlength=n).max(initial=1) != 1:
        raise RuntimeError("stitching failed: two fragments continue into the same one")
    return successor


class FragmentOrder(NamedTuple):
    """How the fragments of all tiles join into rings (:func:`_fragment_order`).

    Every fragment repeats its predecessor's last vertex, which the rings
    take once: fragment ``f`` gives the ring vertices ``lengths[f]`` from
    ``starts[f]`` on (all of its vertices but the first).  ``order`` lists
    the fragments in ring order, and ``ring_offsets`` are the offsets of the
    stitched rings.
    """

    order: np.ndarray
    starts: np.ndarray
    lengths: np.ndarray
    ring_offsets: np.ndarray

    def positions(self, flagged: np.ndarray, offsets: np.ndarray):
        """Where the fragment vertices `flagged` (sorted positions in the
        fragments' numbering, `offsets`) are in the rings.

        Returns the ring positions, sorted, and for each the index into
        `flagged` of the vertex there; a fragment's first vertex is not in
        the rings (its predecessor's last is).
        """
        fragment = np.searchsorted(offsets, flagged, side="right") - 1
        within = flagged - offsets[fragment]
        kept = np.flatnonzero(within > 0)
        at = self.starts[fragment[kept]] + within[kept] - 1
        by_position = np.argsort(at, kind="stable")
        return at[by_position], kept[by_position]


def _fragment_order(pieces: Pieces) -> FragmentOrder:
    """How the fragments of all tiles join into rings (:class:`FragmentOrder`)."""
    start_keys, end_keys = pieces.start_keys, pieces.end_keys
    none = np.zeros(0, np.int64)
    if start_keys.size == 0:
        return FragmentOrder(none, none, none, np.zeros(1, np.int64))
    successor = _fragment_successors(start_keys, end_keys)
    order, cycle_offsets = glue_cycles(successor.astype(np.int32), np.arange(start_keys.size))
    order = order.astype(np.intp)
    lengths = np.diff(pieces.fragment_offsets) - 1
    ends = np.cumsum(lengths.take(order))
    starts = np.empty(order.size, dtype=np.int64)
    starts[order] = ends - lengths.take(order)
    ring_offsets = np.zeros(cycle_offsets.size, dtype=np.int64)
    ring_offsets[1:] = ends[cycle_offsets[1:] - 1]
    return FragmentOrder(order, starts, lengths, ring_offsets)


def _copy_fragments(pieces: list[Pieces], offsets, stitched: FragmentOrder, out) -> None:
    """Write the fragments' vertices into `out` in ring order, each but its first.

    `offsets` number the fragment vertices of all tiles one after another
    (:func:`_joined_fragments`).  The copies are slices, one per fragment,
    straight from the tiles' arrays: fragments are few and long (a few
    thousand on a 4096 x 4096 field in 1024 x 1024 chunks, hundreds of
    vertices each), so this is a memory copy and no gather.  When they are
    short (chunks of a few pixels), one gather of positions is cheaper.
    """
    arrays = [piece.fragment_vertices for piece in pieces]
    if stitched.order.size > _SLICED_FRAGMENTS * len(out) // 1024:
        joined = np.concatenate([np.zeros((0, 2)), *arrays])
        first = offsets[:-1].take(stitched.order) + 1
        positions = ranges(first, stitched.lengths.take(stitched.order))
        np.take(_as_items(joined), positions, out=_as_items(out))
        return
    counts = [len(piece.fragment_offsets) - 1 for piece in pieces]
    rows = zip(
        np.repeat(np.arange(len(pieces)), counts).tolist(),  # each fragment's tile
        np.concatenate([piece.fragment_offsets[:-1] + 1 for piece in pieces]).tolist(),
        stitched.starts.tolist(),
        stitched.lengths.tolist(),
        strict=True,
    )
    for tile, second, start, length in rows:
        out[start : start + length] = arrays[tile][second : second + length]


#: Fragments per 1024 stitched vertices above which :func:`_copy_fragments`
#: gathers instead of copying slices (a slice costs about as much as
#: gathering a few hundred vertices).
_SLICED_FRAGMENTS = 8


def _stitch(pieces: list[Pieces], iso, shape, rule, cases, pad, keep_flat=False) -> Contours:
    """The result of one level from all tiles' pieces.

    The vertices are written once into the result's array: the rings of
    every tile, then the stitched fragments, cut open at the true border
    (``pad=False``) and cleaned up in place.
    """
    whole = Tile(0, 0, shape[0], shape[1], shape[0], shape[1])
    pieces = pieces or [_no_pieces()]
    fragments = _joined_fragments(pieces)
    stitched_order = _fragment_order(fragments)
    stitched_offsets = stitched_order.ring_offsets
    counts = [len(piece.rings_vertices) for piece in pieces]
    n_inner = sum(counts)
    buffer = np.empty((n_inner + int(stitched_offsets[-1]), 2))
    np.concatenate([piece.rings_vertices for piece in pieces], out=buffer[:n_inner])
    stitched = buffer[n_inner:]
    offsets = fragments.fragment_offsets
    _copy_fragments(pieces, offsets, stitched_order, stitched)
    centre_at, on_centre = stitched_order.positions(
        np.flatnonzero(fragments.fragment_on_centre), offsets
    )
    centre_pixels = fragments.fragment_centre_pixels[on_centre]
    border = None
    if not pad:
        border = np.zeros(len(stitched), dtype=bool)
        at, _ = stitched_order.positions(np.flatnonzero(fragments.fragment_on_padding), offsets)
        border[at] = True
    kept, stitched_offsets, centre_at, centre_pixels, stitched_closed = _finished(
        stitched, stitched_offsets, centre_at, centre_pixels, border, whole, keep_flat
    )
    if not np.shares_memory(kept, buffer):  # the cut or the clean-up gathered a new array
        buffer[n_inner : n_inner + len(kept)] = kept
    vertices = buffer[: n_inner + len(kept)]
    bases = np.cumsum([0, *counts]).tolist()
    ring_ends = [piece.rings_offsets[1:] for piece in pieces] + [stitched_offsets[1:]]
    offsets = np.concatenate([np.zeros(1, np.int64), _shifted(ring_ends, bases)])
    centre_positions_all = _shifted(
        [piece.rings_centre_at for piece in pieces] + [centre_at], bases
    )
    centre_pixels = np.concatenate(
        [piece.rings_centre_pixels for piece in pieces] + [centre_pixels]
    )
    closed = np.concatenate([piece.rings_closed for piece in pieces] + [stitched_closed])
    pixels = VertexPixels(vertices, centre_positions_all, centre_pixels, shape[1])
    return Contours._from_kernel(vertices, offsets, closed, pixels, cases, iso, shape, rule.value)


def _as_items(vertices) -> np.ndarray:
    """A C-contiguous (N, 2) float64 array viewed as N complex numbers."""
    return vertices.view(np.complex128).reshape(-1)


def _shifted(arrays, bases) -> np.ndarray:
    """The int arrays joined, each shifted by its base: ring offsets and
    vertex positions of sets of rings stored one after another."""
    return np.concatenate(
        [np.zeros(0, np.int64)]
        + [np.asarray(array, np.int64) + base for array, base in zip(arrays, bases, strict=True)]
    )


# -- cases, on demand ----------------------------------------------------------


def _tile_cases(values, invalid, tile, iso, upper):
    """The case numbers of the cells a tile owns: of ``values > iso``, or of
    the band ``iso < values <= upper`` when `upper` is given."""
    mask = PackedCases(padded_inside(values, iso, invalid))
    if upper is not None:
        mask = mask.without(PackedCases(padded_inside(values, upper, invalid)))
    return mask()


class ChunkedCases:
    """The ``cases`` of a chunked result, computed from the dask array when asked for.

    Held by the result instead of an image-sized array; calling it runs one
    more pass of dask over the array (the field is recomputed, only the
    mask of one tile is held at a time, the (H - 1, W - 1) cases at the end).
    :meth:`without` gives the cases of a filled band, as
    :meth:`._kernel.cells.PackedCases.without` does for the kernel's.

    Examples
    --------
    >>> import dask.array as da
    >>> image = da.from_array(np.array([[0.0, 1.0], [2.0, 3.0]]), chunks=1)
    >>> ChunkedCases(image, 0.5)().tolist(), ChunkedCases(image, 0.5).without(
    ...     ChunkedCases(image, 2.5))().tolist()
    ([[8]], [[10]])
    """

    def __init__(self, array, iso, upper=None):
        self.array, self.iso, self.upper = array, iso, upper

    def without(self, other: ChunkedCases) -> ChunkedCases:
        """The cases of the pixels above this level and at or below `other`'s."""
        if other.array is not self.array or self.upper is not None or other.upper is not None:
            raise ValueError("band cases need two levels of the same array")
        return ChunkedCases(self.array, self.iso, other.iso)

    def __call__(self) -> np.ndarray:
        height, width = self.array.shape
        cases = np.full((max(height - 1, 0), max(width - 1, 0)), 15, dtype=np.uint8)
        tiles = _tiles(self.array.chunks)
        results = _map_tiles(self.array, _tile_cases, self.iso, self.upper)
        for (_, _, tile), tile_cases in zip(tiles, results, strict=True):
            rows, cols = tile_cases.shape
            cases[tile.row0 : tile.row0 + rows, tile.col0 : tile.col0 + cols] = tile_cases
        return cases


class PixelReader:
    """A 2-D dask array read only where indexed: ``reader[rows, cols]``.

    What the filled bands' re-linking needs of an image (the values at a
    few pixels, see :func:`chunked_pixels`), without loading the rest:
    ``vindex`` computes just the blocks that hold the pixels asked for.

    Examples
    --------
    >>> import dask.array as da
    >>> reader = PixelReader(da.arange(12.0, chunks=5).reshape(3, 4))
    >>> reader.shape, reader[np.array([0, 2]), np.array([1, 3])].tolist()
    ((3, 4), [1.0, 11.0])
    """

    def __init__(self, array):
        self.array = array
        self.shape = tuple(int(n) for n in array.shape)
        self.dtype = array.dtype

    def __getitem__(self, index) -> np.ndarray:
        rows, cols = (np.asarray(i, dtype=np.int64) for i in index)
        if rows.size == 0:
            return np.zeros(rows.shape, dtype=self.dtype)
        picked = self.array.vindex[rows.reshape(-1), cols.reshape(-1)].compute()
        return np.asarray(picked).reshape(rows.shape)


def chunked_pixels(array):
    """Readers of a dask array's values and of its mask of missing pixels.

    Returns ``(values, invalid)`` as :func:`marching_squares._validation.as_image`
    does for an ndarray, but as :class:`PixelReader` objects (`invalid` is
    None unless the chunks are masked arrays).
    """
    da = _dask("contouring a dask array").array
    if not isinstance(getattr(array, "_meta", None), np.ma.MaskedArray):
        return PixelReader(array), None
    return PixelReader(da.ma.getdata(array)), PixelReader(da.ma.getmaskarray(array))


# -- the entry points ------------------------------------------------------------


def _checked_array(array):
    """The 2-D dask array, its dtype checked as :func:`as_image` checks one,
    without empty chunks (a tile needs a row and a column of its neighbours)."""
    meta = np.empty((0, 0) if array.ndim == 2 else (0,) * array.ndim, dtype=array.dtype)
    as_image(meta)
    if any(np.isnan(size) for sizes in array.chunks for size in sizes):
        raise ValueError(
            "the dask array has unknown chunk sizes; call array.compute_chunk_sizes() first"
        )
    if all(all(sizes) for sizes in array.chunks) or 0 in array.shape:
        return array
    return array.rechunk(tuple(tuple(n for n in sizes if n) for sizes in array.chunks))


#: The longest side of a tile's chunk: larger chunks are split (see :func:`_split_chunks`).
MAX_CHUNK_SIDE = 2048


def _chunk_parts(sizes, longest: int) -> tuple[int, ...]:
    """Chunk sizes along one axis with each chunk over `longest` split into
    nearly equal parts.

    >>> _chunk_parts((4096, 100), 1024), _chunk_parts((2000,), 1024)
    ((1024, 1024, 1024, 1024, 100), (1000, 1000))
    """
    parts = []
    for size in sizes:
        count = max(1, -(-size // longest))
        small, extra = divmod(size, count)
        parts += [small + 1] * extra + [small] * (count - extra)
    return tuple(parts)


def _split_chunks(array, longest: int | None = None):
    """The array with chunks no longer than `longest` a side (only split, never merged).

    `longest` defaults to :data:`MAX_CHUNK_SIDE`.  An array of one large
    chunk (``dask.array.from_array``'s default for a 4096 x 4096 float64
    image) would be one task: split, it gives every worker a share, and
    each tile's ring traversal (SciPy's depth-first search, which holds
    the GIL and runs faster on graphs that fit the cache) is shorter.
    The limit is not lower because every tile costs a fixed overhead and
    adds to the fragments the stitch joins.  The result does not depend
    on the chunking.
    """
    longest = MAX_CHUNK_SIDE if longest is None else longest
    chunks = tuple(_chunk_parts(sizes, longest) for sizes in array.chunks)
    return array if chunks == array.chunks else array.rechunk(chunks)


def contour_chunked_levels(
    array, levels, *, interpolate, pad, saddle, keep_flat=False
) -> list[Contours]:
    """Contour a 2-D dask array at each of `levels`, chunk by chunk.

    Parameters
    ----------
    array : dask.array.Array, shape (H, W)
        Real data, any chunking (chunks of one row or column included);
        masked chunks (``dask.array.ma``) are honoured.
    levels : list of float
        Checked iso values.
    interpolate, pad : bool
        As for :func:`marching_squares.marching_squares`.
    saddle : SaddleRule
        The checked saddle rule.
    keep_flat : bool, optional
        Keep the closed rings of zero area (a filled band's levels need
        them: :func:`._kernel.cleanup.clean_rings`).

    Returns
    -------
    list of Contours
        One per level, in the pixel frame, with the rings (possibly in
        another order and from another start vertex) and vertices that
        ``marching_squares(np.asarray(array), level, ...)`` gives, bitwise.
        ``cases`` is computed from the array on first access.

    Notes
    -----
    Each tile is one task that contours all levels, so the array is read
    once.  Chunks longer than :data:`MAX_CHUNK_SIDE` a side are split
    first, so that a large chunk still gives every worker a share.  The
    computation runs on dask's current scheduler (a
    ``dask.distributed`` client if one is active); wrap the call in
    ``dask.diagnostics.ProgressBar()`` to see its progress.
    """
    array = _split_chunks(_checked_array(array))
    shape = (int(array.shape[0]), int(array.shape[1]))
    if shape[0] < 2 or shape[1] < 2:
        return [
            Contours.empty(shape, iso, saddle.value, cases=ChunkedCases(array, iso))
            for iso in levels
        ]
    per_tile = _map_tiles(array, _tile_levels, list(levels), saddle, interpolate, pad, keep_flat)
    return [
        _stitch(
            [tile[k] for tile in per_tile],
            iso,
            shape,
            saddle,
            ChunkedCases(array, iso),
            pad,
            keep_flat,
        )
        for k, iso in enumerate(levels)
    ]


def contour_chunked(array, iso, *, interpolate, pad, saddle) -> Contours:
    """Contour a 2-D dask array chunk by chunk: one task per chunk, then a stitch.

    Parameters
    ----------
    array : dask.array.Array, shape (H, W)
        See :func:`contour_chunked_levels`.
    iso : float
        The checked iso value.
    interpolate, pad : bool
    saddle : SaddleRule

    Returns
    -------
    Contours
        What ``marching_squares(np.asarray(array), iso, ...)`` gives, up to
        the order of the rings and the start vertex of each closed ring.

    Examples
    --------
    >>> import dask.array as da
    >>> from marching_squares import SaddleRule, marching_squares
    >>> image = np.zeros((6, 7)); image[1:5, 1:6] = 1.0
    >>> lazy = da.from_array(image, chunks=(2, 3))
    >>> c = contour_chunked(lazy, 0.5, interpolate=True, pad=True, saddle=SaddleRule.MEAN)
    >>> c.signed_areas()
    array([19.5])
    >>> in_memory = marching_squares(image, 0.5)
    >>> sorted(c.vertices.tolist()) == sorted(in_memory.vertices.tolist())
    True
    """
    (result,) = contour_chunked_levels(
        array, [iso], interpolate=interpolate, pad=pad, saddle=saddle
    )
    return result
