"""Notebook 14's helpers (tutorial.chunks) and experiment (widgets.chunks), against oracles."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from marching_squares import marching_squares
from marching_squares.tutorial import chunks

dask_array = pytest.importorskip("dask.array")


def _random_case(seed: int, max_side: int = 16, max_chunk: int = 7):
    rng = np.random.default_rng(seed)
    image = rng.random(tuple(int(n) for n in rng.integers(2, max_side, 2)))
    chunking = tuple(int(n) for n in rng.integers(1, max_chunk, 2))
    return image, chunking


def test_chunk_sizes_are_dasks():
    for length in (1, 5, 12, 17):
        for chunk in (1, 2, 5, 20):
            expected = dask_array.zeros(length, chunks=chunk).chunks[0]
            assert chunks.chunk_sizes(length, chunk) == expected


def test_chunk_sizes_refuse_nonsense():
    with pytest.raises(ValueError, match="at least 1"):
        chunks.chunk_sizes(5, 0)


@pytest.mark.parametrize("shape, chunking", [((12, 16), (4, 6)), ((7, 9), (1, 2)), ((5, 5), 4)])
def test_tiles_own_every_cell_once_and_hold_its_corners(shape, chunking):
    owners = np.zeros((shape[0] - 1, shape[1] - 1), dtype=int)
    for tile in chunks.chunk_tiles(shape, chunking):
        assert tile.row0 + tile.height <= shape[0] and tile.col0 + tile.width <= shape[1]
        owners[tile.row0 : tile.row0 + tile.height - 1, tile.col0 : tile.col0 + tile.width - 1] += 1
    assert np.all(owners == 1)


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 10_000), st.sampled_from(["mean", "separate", "join"]), st.booleans())
def test_pieces_stitch_to_the_in_memory_rings(seed, saddle, pad):
    image, chunking = _random_case(seed)
    pieces = chunks.chunk_pieces(image, 0.5, chunking, saddle=saddle, pad=pad)
    whole = marching_squares(image, 0.5, saddle=saddle, pad=pad)
    assert chunks.canonical_rings(pieces.result) == chunks.canonical_rings(whole)
    assert pieces.closed_count + pieces.stitched_count == len(whole)


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 10_000), st.booleans())
def test_fragment_ends_are_twice_the_border_crossings(seed, pad):
    image, chunking = _random_case(seed)
    pieces = chunks.chunk_pieces(image, 0.5, chunking, pad=pad)
    assert pieces.fragment_end_count == 2 * chunks.border_crossings(image, 0.5, chunking)


def test_one_tile_has_no_fragments():
    image = chunks.blob_image()
    pieces = chunks.chunk_pieces(image, 0.5, image.shape)
    assert pieces.fragment_count == 0 and chunks.border_crossings(image, 0.5, image.shape) == 0
    assert pieces.closed_count == len(marching_squares(image, 0.5))


def test_fragment_ends_meet_starts_on_shared_borders_with_notebook_04_ids():
    image = chunks.blob_image()
    pieces = chunks.chunk_pieces(image, 0.5, (4, 6))
    starts, ends = np.concatenate(pieces.start_keys), np.concatenate(pieces.end_keys)
    assert sorted(starts.tolist()) == sorted(ends.tolist())
    first, second, ids = chunks.fragment_end_edges(ends, image.shape)
    height, width = image.shape
    for (r0, c0), (r1, c1), edge_id in zip(first.tolist(), second.tolist(), ids, strict=True):
        assert abs(r1 - r0) + abs(c1 - c0) == 1
        if 0 <= r0 and r1 < height and 0 <= c0 and c1 < width:  # not out to the padding
            # Notebook 04's formula, written out here independently.
            expected = r0 * (width - 1) + c0 if r0 == r1 else height * (width - 1) + r0 * width + c0
            assert edge_id == expected
        else:
            assert edge_id == -1


def test_fragment_end_edges_refuse_a_negative_key():
    with pytest.raises(ValueError, match="negative key"):
        chunks.fragment_end_edges([-1], (3, 3))


class _Rings:
    """What canonical_rings reads of a result: rings() and closed."""

    def __init__(self, rings, closed):
        self._rings, self.closed = rings, np.asarray(closed, dtype=bool)

    def rings(self):
        return self._rings


def test_canonical_rings_ignore_ring_order_and_start_but_not_vertices():
    image = np.zeros((8, 8))
    image[1:3, 1:3] = image[5:7, 4:7] = 1.0
    result = marching_squares(image, 0.5)
    rings = chunks.canonical_rings(result)
    rolled = [np.roll(ring, 3, axis=0) for ring in result.rings()[::-1]]
    assert chunks.canonical_rings(_Rings(rolled, result.closed[::-1])) == rings
    nudged = [ring.copy() for ring in result.rings()]
    nudged[0][2, 0] += 1e-12
    assert chunks.canonical_rings(_Rings(nudged, result.closed)) != rings
    assert len(rings) == 2 and all(ring[0] is True for ring in rings)


def test_the_experiment_counts_what_it_draws():
    pytest.importorskip("ipywidgets")
    import matplotlib

    matplotlib.use("Agg")
    from marching_squares.widgets.chunks import chunks_explorer

    experiment = chunks_explorer(chunk=6)
    first = experiment.result
    assert str(first.fragment_count) in experiment.title.get_text()
    experiment.controls["chunk"].value = 40
    assert experiment.result.fragment_count == 0 and len(experiment.result.tiles) == 1
    assert experiment.error is None and experiment.updates == 2
