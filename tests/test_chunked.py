"""Chunked contouring of dask arrays (:mod:`marching_squares._chunked`).

The oracle is the in-memory call on the computed array: the chunked result
must have the same rings with the same vertices, bit for bit, and the same
``vertex_pixels``, ``closed``, open chains (direction and ends), nesting and
cases, for any chunking.  Ring order and the start vertex of a closed ring
may differ, so rings are compared in a canonical form.
"""

from __future__ import annotations

import pickle
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from kernel_steps import kernel_edges

from marching_squares import SaddleRule, marching_squares
from marching_squares import _chunked as chunked_engine
from marching_squares._chunked import (
    _fragment_positions,
    _glue_runs,
    _split_chunks,
    _tiles,
    contour_chunked,
    contour_chunked_levels,
)
from marching_squares._kernel.border import split_at_border
from marching_squares._kernel.gluing import glue_cycles

da = pytest.importorskip("dask.array")
dask = pytest.importorskip("dask")


def canonical_rings(contours) -> list[tuple]:
    """Each ring as (closed, vertices with their pixel pairs), closed rings
    rotated to their smallest entry, the rings sorted."""
    if len(contours) == 0:
        return []
    pixels = np.split(contours.vertex_pixels, contours.offsets[1:-1])
    rings = []
    for ring, closed, pairs in zip(contours.rings(), contours.closed, pixels, strict=True):
        entries = [(*xy, *pair) for xy, pair in zip(ring.tolist(), pairs.tolist(), strict=True)]
        if closed:
            start = entries.index(min(entries))
            entries = entries[start:] + entries[:start]
        rings.append((bool(closed), tuple(entries)))
    return sorted(rings)


def ring_properties(contours) -> list[tuple]:
    """(canonical ring, signed area, depth) of every ring, in canonical order."""
    canon = canonical_rings_by_index(contours)
    areas = contours.signed_areas()
    depth = contours.depth if contours.closed.all() else np.zeros(len(contours), int)
    return sorted((canon[k], float(areas[k]), int(depth[k])) for k in range(len(contours)))


def canonical_rings_by_index(contours) -> list[tuple]:
    """The canonical form of ring k, for every k (in the result's order)."""
    single = []
    for k in range(len(contours)):
        lo, hi = contours.offsets[k], contours.offsets[k + 1]
        entries = [
            (*xy, *pair)
            for xy, pair in zip(
                contours.vertices[lo:hi].tolist(),
                contours.vertex_pixels[lo:hi].tolist(),
                strict=True,
            )
        ]
        if contours.closed[k]:
            start = entries.index(min(entries))
            entries = entries[start:] + entries[:start]
        single.append((bool(contours.closed[k]), tuple(entries)))
    return single


def assert_same_result(expected, got) -> None:
    """The chunked result `got` equals the in-memory `expected` (see the module docstring)."""
    assert got.shape == expected.shape
    assert got.iso == expected.iso and got.saddle == expected.saddle
    assert canonical_rings(got) == canonical_rings(expected)
    assert len(got.vertices) == len(expected.vertices)
    want, have = ring_properties(expected), ring_properties(got)
    assert [(ring, depth) for ring, _, depth in have] == [(ring, depth) for ring, _, depth in want]
    # The shoelace sum depends on the start vertex: equal up to rounding.
    np.testing.assert_allclose([a for _, a, _ in have], [a for _, a, _ in want], atol=1e-9)
    np.testing.assert_array_equal(got.cases, expected.cases)


def chunked(image, chunks):
    """`image` as a dask array with the given chunks (masked arrays stay masked)."""
    return da.from_array(image, chunks=chunks, asarray=not np.ma.isMaskedArray(image))


def contour_both(image, chunks, iso, *, pad=True, saddle="mean", interpolate=True):
    rule = SaddleRule(saddle)
    expected = marching_squares(image, iso, pad=pad, saddle=saddle, interpolate=interpolate)
    got = contour_chunked(
        chunked(image, chunks), iso, interpolate=interpolate, pad=pad, saddle=rule
    )
    return expected, got


# -- random fields, random chunkings ------------------------------------------

#: Values that make every special case: exactly at iso, NaN, both infinities.
PALETTE = (-np.inf, -1.0, 0.0, 0.5, 1.0, 2.0, np.inf, np.nan)


@st.composite
def images(draw):
    height = draw(st.integers(1, 12))
    width = draw(st.integers(1, 12))
    kind = draw(st.sampled_from(["palette", "normal", "uint8", "bool", "masked"]))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    if kind == "palette":
        image = rng.choice(PALETTE, size=(height, width))
    elif kind == "normal":
        image = rng.normal(size=(height, width))
    elif kind == "uint8":
        image = rng.integers(0, 3, size=(height, width)).astype(np.uint8)
    elif kind == "bool":
        image = rng.random((height, width)) > 0.5
    else:
        image = np.ma.masked_array(
            rng.integers(-1, 3, size=(height, width)), mask=rng.random((height, width)) < 0.2
        )
    return image


@st.composite
def chunkings(draw, size):
    """Chunk sizes along one axis: any split of `size`, ones included."""
    sizes, left = [], size
    while left:
        step = draw(st.integers(1, left))
        sizes.append(step)
        left -= step
    return tuple(sizes)


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    image=images(),
    data=st.data(),
    iso=st.sampled_from([0.0, 0.25, 0.5, 1.0]),
    pad=st.booleans(),
    saddle=st.sampled_from([rule.value for rule in SaddleRule]),
    interpolate=st.booleans(),
)
def test_random_fields_and_chunkings_match_in_memory(image, data, iso, pad, saddle, interpolate):
    chunks = (data.draw(chunkings(image.shape[0])), data.draw(chunkings(image.shape[1])))
    expected, got = contour_both(
        image, chunks, iso, pad=pad, saddle=saddle, interpolate=interpolate
    )
    assert_same_result(expected, got)


# -- fixed cases ---------------------------------------------------------------


@pytest.mark.parametrize("chunks", [(1, 1), (1, 40), (40, 1), (7, 5), (40, 40), (3, 17)])
@pytest.mark.parametrize("pad", [True, False])
def test_smooth_field_every_chunking(smooth_field, chunks, pad):
    image = smooth_field((11, 14) if chunks == (1, 1) else (23, 31), seed=4)
    for iso in (-0.3, 0.0, 0.4):
        assert_same_result(*contour_both(image, chunks, iso, pad=pad))


@pytest.mark.parametrize("sliced", [0, 10**9])  # always gather, always copy slices
@pytest.mark.parametrize("pad", [True, False])
def test_fragments_copied_as_slices_or_gathered(smooth_field, monkeypatch, sliced, pad):
    """Both ways of writing the stitched fragments give the in-memory rings,
    values exactly at iso and pixel centres on the chunk borders included."""
    monkeypatch.setattr(chunked_engine, "_SLICED_FRAGMENTS", sliced)
    image = smooth_field((37, 41), seed=12, sigma=3.0)
    image[::6, :] = np.round(image[::6, :], 1)  # rows of values at the levels below
    for chunks, iso in [((9, 10), 0.0), ((1, 41), 0.1), ((37, 7), -0.1), ((5, 5), 0.3)]:
        assert_same_result(*contour_both(image, chunks, iso, pad=pad))


@pytest.mark.parametrize("block_size", [1, 7, 1 << 16])
def test_tiles_in_any_block_size_match_in_memory(smooth_field, monkeypatch, block_size):
    """The tiles' blocks of edges (linking, vertex placement) change no bit,
    down to blocks of one edge, with NaN and saddles in the tiles."""
    monkeypatch.setattr(chunked_engine, "TILE_BLOCK_SIZE", block_size)
    image = smooth_field((29, 33), seed=5, sigma=1.5)
    image[3, 4:9] = np.nan
    for chunks, pad, saddle in [((8, 9), True, "mean"), ((29, 5), False, "asymptotic")]:
        assert_same_result(*contour_both(image, chunks, 0.1, pad=pad, saddle=saddle))


def test_one_ring_through_every_chunk():
    """A disc cut by every chunk border, in chunks of one pixel."""
    yy, xx = np.mgrid[:12, :12]
    image = 5.0 - np.hypot(xx - 5.5, yy - 5.5)
    expected, got = contour_both(image, (1, 1), 0.0)
    assert len(got) == 1
    assert_same_result(expected, got)


def test_open_chains_keep_direction_and_ends():
    """pad=False: chains run between border edges, in the in-memory direction."""
    yy, xx = np.mgrid[:20, :30]
    image = np.sin(xx / 4.0) + np.cos(yy / 3.0)
    expected, got = contour_both(image, (6, 4), 0.2, pad=False)
    assert not got.closed.all()
    assert_same_result(expected, got)


def test_values_at_iso_on_chunk_borders():
    """Vertices exactly on pixel centres where the chunks meet merge as in memory."""
    image = np.zeros((9, 9))
    image[::2, ::2] = 1.0
    image[4, :] = 0.5
    for chunks in [(4, 4), (1, 2), (5, 3)]:
        for pad in (True, False):
            assert_same_result(*contour_both(image, chunks, 0.5, pad=pad))


def test_levels_match_single_calls(smooth_field):
    image = smooth_field((18, 21), seed=1)
    levels = [-0.5, 0.0, 0.5]
    results = contour_chunked_levels(
        chunked(image, (5, 8)), levels, interpolate=True, pad=True, saddle=SaddleRule.MEAN
    )
    assert [c.iso for c in results] == levels
    for iso, got in zip(levels, results, strict=True):
        assert_same_result(marching_squares(image, iso), got)


@pytest.mark.parametrize("shape", [(0, 0), (1, 5), (5, 1), (2, 2)])
def test_tiny_images(shape):
    image = np.arange(np.prod(shape), dtype=float).reshape(shape)
    assert_same_result(*contour_both(image, (1, 1), 0.5))


def test_tiles_partition_the_cells():
    """Every cell (r, c) of the image is owned by exactly one tile."""
    chunks = ((1, 3, 1, 1), (2, 1, 4))
    owners = np.zeros((5, 6), dtype=int)
    for _, _, tile in _tiles(chunks):
        owners[tile.row0 : tile.row0 + tile.height - 1, tile.col0 : tile.col0 + tile.width - 1] += 1
    np.testing.assert_array_equal(owners, 1)


def test_errors_name_the_problem():
    with pytest.raises(TypeError, match="complex"):
        contour_chunked(
            da.zeros((4, 4), dtype=complex), 0.0, interpolate=True, pad=True, saddle=SaddleRule.MEAN
        )
    with pytest.raises(ValueError, match="two-dimensional"):
        contour_chunked(da.zeros(4), 0.0, interpolate=True, pad=True, saddle=SaddleRule.MEAN)
    with pytest.raises(ValueError, match="unknown chunk sizes"):
        contour_chunked(_unknown_2d(), 0.0, interpolate=True, pad=True, saddle=SaddleRule.MEAN)


def _unknown_2d():
    """A 2-D dask array whose chunk sizes are unknown (NaN)."""
    values = da.from_array(np.ones((4, 4)), chunks=2)
    return values[values[:, 0] > 0]


# -- memory, pickling, the scheduler ---------------------------------------------


@pytest.mark.parametrize("in_process", [True, False])
def test_no_task_holds_more_than_a_tile(smooth_field, monkeypatch, in_process):
    """Every array any task produces is at most one tile (a chunk plus one
    row and column), whether the tiles take their neighbours' chunks whole
    (dask's threads) or slicing tasks cut the pieces (any other scheduler)."""
    from dask.callbacks import Callback

    monkeypatch.setattr(chunked_engine, "_runs_in_process", lambda _: in_process)
    largest, slices = [], []

    class Sizes(Callback):
        def _posttask(self, key, result, dsk, state, worker_id):
            if isinstance(result, np.ndarray):
                largest.append(result.size)
            if str(key[0]).startswith(f"{chunked_engine.TILE_TASK}-edge-"):
                slices.append(result.shape)

    image = da.from_array(smooth_field((60, 60), seed=2), chunks=10) * 1.0  # chunks made by tasks
    with Sizes():
        contour_chunked(image, 0.0, interpolate=True, pad=True, saddle=SaddleRule.MEAN)
    assert largest and max(largest) <= 11 * 11
    if in_process:
        assert not slices
    else:  # the first column, row and pixel of each chunk a tile needs
        assert sorted(set(slices)) == [(1, 1), (1, 10), (10, 1)]
        assert len(slices) == 5 * 6 + 6 * 5 + 5 * 5


@pytest.mark.parametrize("in_process", [True, False])
def test_tiles_from_slices_or_whole_chunks_match_in_memory(smooth_field, monkeypatch, in_process):
    """Both ways of giving a tile its neighbours' pixels give the in-memory
    rings, masked chunks and chunks of one row or column included."""
    monkeypatch.setattr(chunked_engine, "_runs_in_process", lambda _: in_process)
    image = smooth_field((19, 23), seed=8)
    for chunks in [(5, 6), (1, 23), (19, 1), (7, 4)]:
        assert_same_result(*contour_both(image, chunks, 0.1, pad=False))
    mask = np.zeros(image.shape, dtype=bool)
    mask[4:9, 6:8] = True
    masked = da.ma.masked_array(da.from_array(image, chunks=(6, 5)), mask=mask)
    got = contour_chunked(masked, 0.1, interpolate=True, pad=True, saddle=SaddleRule.MEAN)
    assert_same_result(marching_squares(np.ma.masked_array(image, mask=mask), 0.1), got)


def test_runs_in_process_names_the_local_schedulers():
    from dask.delayed import Delayed

    for scheduler, expected in [("threads", True), ("sync", True), ("processes", False)]:
        with dask.config.set(scheduler=scheduler):
            assert chunked_engine._runs_in_process(Delayed) is expected


def test_result_pickles_and_keeps_every_field(smooth_field):
    image = smooth_field((16, 16), seed=3)
    got = contour_chunked(
        chunked(image, 5), 0.1, interpolate=True, pad=True, saddle=SaddleRule.JOIN
    )
    again = pickle.loads(pickle.dumps(got))
    assert_same_result(marching_squares(image, 0.1, saddle="join"), again)


def test_is_dask_array_does_not_import_dask():
    code = textwrap.dedent(
        """
        import sys
        import numpy as np
        from marching_squares._chunked import is_dask_array
        assert not is_dask_array(np.zeros((2, 2)))
        assert "dask" not in sys.modules, "importing the module imported dask"
        import dask.array as da
        assert is_dask_array(da.zeros((2, 2)))
        """
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_distributed_cluster_gives_the_threaded_result(smooth_field):
    """A LocalCluster of two processes: tasks and results travel by pickle."""
    distributed = pytest.importorskip("distributed")
    image = chunked(smooth_field((40, 48), seed=5), (13, 11))
    threaded = contour_chunked(
        image, 0.0, interpolate=True, pad=False, saddle=SaddleRule.ASYMPTOTIC
    )
    try:
        cluster = distributed.LocalCluster(
            n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None
        )
    except Exception as error:  # pragma: no cover - depends on the machine
        pytest.skip(f"dask.distributed could not start a local cluster: {error}")
    with cluster, distributed.Client(cluster):
        remote = contour_chunked(
            image, 0.0, interpolate=True, pad=False, saddle=SaddleRule.ASYMPTOTIC
        )
        assert_same_result(threaded, remote)


def test_vertex_placement_mirrors_the_kernel(smooth_field):
    """The engine's copy of the kernel's vertex placement, on a tile that is
    the whole image, gives the kernel's vertices and centre flags exactly."""
    from marching_squares._chunked import Tile, _place_vertices
    from marching_squares._kernel.vertices import place_vertices

    image = smooth_field((30, 41), seed=7)
    image[3, 4] = np.nan
    image[10, :5] = 0.0  # values at iso
    height, width = image.shape
    edges = kernel_edges(image, 0.0)
    code = edges.code
    order, _ = glue_cycles(edges.successor, edges.seeds)
    for interpolate in (True, False):
        expected = place_vertices(
            code, order, image.reshape(-1), None, 0.0, interpolate, width, height
        )
        tile = Tile(0, 0, height, width, height, width)
        got = _place_vertices(code, order, image.reshape(-1), None, 0.0, interpolate, tile)
        for want, have in zip(expected, got[:3], strict=True):
            np.testing.assert_array_equal(have, want)
        assert not got[3].any()  # a whole-image tile has no internal side


def test_dask_progress_bar_reports_the_tiles(smooth_field):
    """dask's own ProgressBar works around the call (the documented way to see progress)."""
    import io

    from dask.diagnostics import ProgressBar

    shown = io.StringIO()
    image = chunked(smooth_field((30, 30), seed=6), 10)
    with ProgressBar(out=shown, dt=0.001):
        got = contour_chunked(image, 0.0, interpolate=True, pad=True, saddle=SaddleRule.MEAN)
    assert "100%" in shown.getvalue()
    assert_same_result(marching_squares(smooth_field((30, 30), seed=6), 0.0), got)


def test_empty_chunks_are_skipped(smooth_field):
    image = smooth_field((9, 10), seed=8)
    lazy = da.from_array(image, chunks=((3, 0, 6), (4, 0, 0, 6)))
    got = contour_chunked(lazy, 0.0, interpolate=True, pad=True, saddle=SaddleRule.MEAN)
    assert_same_result(marching_squares(image, 0.0), got)


@st.composite
def permutations_with_runs(draw):
    """A permutation whose cycles each take a block of consecutive numbers and walk
    it up, down (runs, as the kernel's rings along rows of cells) or shuffled,
    and sorted seeds: each cycle's smallest number (as the kernel's seeds
    hold every ring's smallest edge) and any others."""
    sizes = draw(st.lists(st.integers(1, 9), min_size=1, max_size=12))
    blocks = np.split(np.arange(sum(sizes)), np.cumsum(sizes)[:-1])
    successor = np.empty(sum(sizes), dtype=np.int32)
    seeds = set()
    for block in blocks:
        how = draw(st.sampled_from(["up", "down", "shuffled"]))
        walk = {"up": block, "down": block[::-1]}.get(how)
        if walk is None:
            walk = np.array(draw(st.permutations(block.tolist())))
        successor[walk] = np.roll(walk, -1)
        seeds.add(int(block[0]))
        seeds.update(draw(st.sets(st.sampled_from(block.tolist()), max_size=len(block))))
    return successor, np.array(sorted(seeds), dtype=np.int32)


@settings(max_examples=100, deadline=None)
@given(permutations_with_runs())
def test_glue_runs_finds_every_cycle(problem):
    successor, seeds = problem
    order, offsets = _glue_runs(successor, seeds)
    assert sorted(order.tolist()) == list(range(successor.size))
    expected_order, expected_offsets = glue_cycles(successor, seeds)
    assert sorted(np.diff(offsets).tolist()) == sorted(np.diff(expected_offsets).tolist())
    for start, stop in zip(offsets[:-1], offsets[1:], strict=True):
        ring = order[start:stop]
        assert np.array_equal(successor[ring], np.roll(ring, -1))


@settings(max_examples=60, deadline=None)
@given(
    st.integers(0, 2**32 - 1),
    st.sampled_from([1.0, 0.5]),
    st.sampled_from(list(SaddleRule)),
)
def test_ring_seeds_hold_every_rings_smallest_edge(seed, iso, rule):
    """What `_glue_runs` relies on to leave most seed runs out: on images with
    saddles and values at iso, every ring's smallest edge is a seed."""
    rng = np.random.default_rng(seed)
    image = rng.integers(0, 3, size=tuple(rng.integers(2, 14, size=2))).astype(float)
    edges = kernel_edges(image, iso, rule)
    if edges is None:
        return
    successor, seeds = edges.successor, edges.seeds
    order, offsets = glue_cycles(successor, np.arange(successor.size))  # every edge a start
    smallest = np.minimum.reduceat(order, offsets[:-1])
    assert np.isin(smallest, seeds).all()
    ordered, ring_offsets = _glue_runs(successor, seeds)
    assert sorted(ordered.tolist()) == list(range(successor.size))
    assert ring_offsets.size == offsets.size


@settings(max_examples=200, deadline=None)
@given(st.lists(st.lists(st.booleans(), min_size=1, max_size=8), min_size=1, max_size=6))
def test_fragment_positions_cut_rings_as_split_at_border(rings):
    """Rings cut at their flagged vertices: the open pieces, in the same
    order, that the kernel's border step gives (flags at the ends, side by
    side, everywhere, once; rings with no flag give no piece)."""
    offsets = np.cumsum([0] + [len(ring) for ring in rings])
    flagged = np.concatenate([np.array(ring) for ring in rings])
    index, chain_offsets, closed = split_at_border(offsets, flagged)
    open_chains = [
        index[start:stop]
        for start, stop, whole in zip(chain_offsets[:-1], chain_offsets[1:], closed, strict=True)
        if not whole
    ]
    positions, piece_offsets = _fragment_positions(offsets, np.flatnonzero(flagged))
    pieces = np.split(positions, piece_offsets[1:-1]) if positions.size else []
    assert piece_offsets[0] == 0 and piece_offsets[-1] == positions.size
    assert [piece.tolist() for piece in pieces] == [chain.tolist() for chain in open_chains]


def test_large_chunks_are_split_into_nearly_equal_parts():
    split = _split_chunks(da.zeros((10, 7), chunks=((10,), (3, 4))), 3)
    assert split.chunks == ((3, 3, 2, 2), (3, 2, 2))
    small = da.zeros((10, 7), chunks=3)
    assert _split_chunks(small, 3) is small


def test_a_single_large_chunk_gives_many_tasks_and_the_same_result(smooth_field, monkeypatch):
    from dask.callbacks import Callback

    tiles = []

    class Tiles(Callback):
        def _posttask(self, key, result, dsk, state, worker_id):
            if str(key[0]).startswith(f"{chunked_engine.TILE_TASK}-") and len(key) == 3:
                tiles.append(key)  # one tile's pieces

    monkeypatch.setattr(chunked_engine, "MAX_CHUNK_SIDE", 8)
    image = smooth_field((23, 31), seed=9)
    with Tiles():
        got = contour_chunked(
            da.from_array(image, chunks=-1), 0.1, interpolate=True, pad=True, saddle=SaddleRule.MEAN
        )
    assert len(tiles) == 3 * 4  # 23 rows in parts of 8, 8, 7; 31 columns in 8, 8, 8, 7
    assert_same_result(marching_squares(image, 0.1), got)


# -- what filled bands need (the lead's integration recipe) ----------------------


def test_pixel_readers_read_what_numpy_indexing_reads():
    from marching_squares._chunked import chunked_pixels

    rng = np.random.default_rng(9)
    image = np.ma.masked_array(rng.normal(size=(11, 13)), mask=rng.random((11, 13)) < 0.3)
    rows, cols = rng.integers(0, 11, 40), rng.integers(0, 13, 40)
    values, invalid = chunked_pixels(chunked(image, (4, 5)))
    np.testing.assert_array_equal(values[rows, cols], image.data[rows, cols])
    np.testing.assert_array_equal(invalid[rows, cols], image.mask[rows, cols])
    plain_values, plain_invalid = chunked_pixels(chunked(image.data, 3))
    assert plain_invalid is None and plain_values.shape == image.shape
    assert values[np.zeros(0, int), np.zeros(0, int)].shape == (0,)


def test_band_cases_match_the_band_mask(smooth_field):
    from marching_squares._chunked import ChunkedCases
    from marching_squares.reference.cells import cell_cases

    image = smooth_field((17, 19), seed=10)
    image[4, 5] = np.nan
    lazy = chunked(image, (5, 1))
    with np.errstate(invalid="ignore"):
        mask = (image > -0.2) & (image <= 0.3)
    band_cases = ChunkedCases(lazy, -0.2).without(ChunkedCases(lazy, 0.3))()
    np.testing.assert_array_equal(band_cases, cell_cases(mask))


@pytest.mark.parametrize("masked", [False, True])
def test_bands_from_chunked_levels(smooth_field, monkeypatch, masked):
    """bands() on a dask array: the chunked levels, read-where-indexed pixels
    and lazy band cases in place of the in-memory ones give the same bands."""
    import importlib

    from marching_squares import bands

    bands_module = importlib.import_module("marching_squares.bands")  # the function shadows it
    from marching_squares._chunked import chunked_pixels

    image = smooth_field((21, 24), seed=11)
    if masked:
        image = np.ma.masked_array(image, mask=np.abs(image) > 0.9)
    levels = [-0.4, 0.0, 0.5]
    expected = bands(image, levels=levels)
    lazy = chunked(image, (6, 7))

    def chunked_levels(pixels, invalid, levels, rule, interpolate, pad, keep_flat):
        return iter(
            contour_chunked_levels(
                lazy, levels, interpolate=interpolate, pad=pad, saddle=rule, keep_flat=keep_flat
            )
        )

    monkeypatch.setattr(bands_module, "contour_levels", chunked_levels)
    monkeypatch.setattr(
        bands_module,
        "_lazy_band_cases",
        lambda values, invalid, low, high: low._cases.without(high._cases),
    )
    values, invalid = chunked_pixels(lazy)
    got = bands_module._bands_of_levels(values, invalid, levels, SaddleRule.MEAN, True)
    assert len(got) == len(expected)
    for want, have in zip(expected, got, strict=True):
        assert (have.iso, have.upper) == (want.iso, want.upper)
        assert_same_result(want, have)


@pytest.mark.parametrize("shape", [(0, 0), (1, 5), (5, 1), (2, 3)])
def test_band_cases_of_tiny_images(shape):
    """Every chunked level carries ChunkedCases, tiny images too, so a band's cases stay lazy."""
    image = np.arange(np.prod(shape), dtype=float).reshape(shape)
    low, high = contour_chunked_levels(
        chunked(image, 1), [0.5, 2.5], interpolate=True, pad=True, saddle=SaddleRule.MEAN
    )
    band = low._cases.without(high._cases)()
    expected = marching_squares(image, 0.5).cases.shape
    assert band.shape == expected
