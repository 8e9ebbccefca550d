"""One vertex placement for the in-memory kernel and the chunked engine.

``place_vertices_in_frame`` is the loop both call; ``place_vertices`` is its
thin wrapper for a whole image, which notebook 11 unpacks into three values.
The oracles: the engine's own copy of the loop (``_chunked._place_vertices``,
the behaviour before the two were merged), the kernel's vertices of the whole
image (a tile's vertices in the image's frame are the same bits), and the
tile geometry for the padding beyond a cut.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from kernel_steps import kernel_edges

from marching_squares import marching_squares
from marching_squares._chunked import Tile, _place_vertices
from marching_squares._kernel.gluing import glue_cycles
from marching_squares._kernel.vertices import (
    PlacedVertices,
    edge_pixels,
    place_vertices,
    place_vertices_in_frame,
    vertex_tables,
)


def rings_of(values, iso=0.5, invalid=None):
    """The kernel's edge codes and ring order for a (tile) image; None if nothing is crossed."""
    edges = kernel_edges(values, iso, invalid=invalid)
    if edges is None:
        return None
    order, _ = glue_cycles(edges.successor, edges.seeds)
    return edges.code, order, edges.split_codes()


def random_image(seed, shape):
    rng = np.random.default_rng(seed)
    image = rng.random(shape)
    image[rng.random(shape) < 0.08] = 0.5  # at iso: vertices on pixel centres
    image[rng.random(shape) < 0.05] = np.nan
    return image


@settings(max_examples=25, deadline=None)
@given(
    st.integers(0, 2**32 - 1),
    st.integers(2, 9),
    st.integers(2, 9),
    st.integers(0, 6),
    st.integers(0, 6),
    st.booleans(),
    st.booleans(),
)
def test_a_tile_is_placed_as_the_engine_placed_it(
    seed, height, width, row0, col0, interpolate, masked
):
    """Against the chunked engine's own copy of the loop, on tiles of a larger image."""
    image_height, image_width = row0 + height + 3, col0 + width + 3
    full = random_image(seed, (image_height, image_width))
    tile_values = np.ascontiguousarray(full[row0 : row0 + height, col0 : col0 + width])
    invalid = np.isnan(tile_values) if masked else None
    rings = rings_of(tile_values, invalid=invalid)
    assume(rings is not None)
    code, order, split = rings
    tile = Tile(row0, col0, height, width, image_height, image_width)
    old = _place_vertices(code, order, tile_values.reshape(-1), invalid, 0.5, interpolate, tile)
    for codes in (code, split):
        new = place_vertices_in_frame(
            codes,
            order,
            tile_values.reshape(-1),
            invalid,
            0.5,
            interpolate,
            width,
            height,
            origin=(row0, col0),
            image_shape=(image_height, image_width),
            cut_sides=tuple(not side for side in tile.true_sides),
        )
        for want, got in zip(old[:3], new[:3], strict=True):
            np.testing.assert_array_equal(got, want)
        on_cut = np.zeros(order.size, dtype=bool) if new.on_cut is None else new.on_cut
        np.testing.assert_array_equal(on_cut, old[3])


@pytest.mark.parametrize("seed", range(3))
def test_the_wrapper_is_the_frame_function_with_its_defaults(seed):
    image = random_image(seed, (17, 23))
    code, order, _ = rings_of(image)
    three = place_vertices(code, order, image.reshape(-1), None, 0.5, True, 23, 17)
    assert isinstance(three, tuple) and len(three) == 3  # notebook 11 unpacks three
    placed = place_vertices_in_frame(code, order, image.reshape(-1), None, 0.5, True, 23, 17)
    assert isinstance(placed, PlacedVertices) and placed.on_cut is None
    for want, got in zip(placed[:3], three, strict=True):
        np.testing.assert_array_equal(got, want)
    # The kernel's result is made from these vertices.
    result = marching_squares(image, 0.5)
    assert set(map(tuple, result.vertices)) <= set(map(tuple, three[0]))


def test_on_cut_marks_the_padding_beyond_the_cut_sides():
    """Only the sides named as cuts count; the others are the image border."""
    image = random_image(5, (8, 8))
    code, order, _ = rings_of(image)
    padding = np.empty(order.size, dtype=bool)
    _, _, row, col, _ = edge_pixels(code.take(order), vertex_tables(8), 8, 8, padding)
    beyond = {"top": row < 0, "bottom": row >= 8, "left": col < 0, "right": col >= 8}
    for cut in ((True, False, False, False), (False, True, True, False), (True, True, True, True)):
        placed = place_vertices_in_frame(
            code, order, image.reshape(-1), None, 0.5, True, 8, 8, cut_sides=cut
        )
        expected = np.zeros(order.size, dtype=bool)
        for is_cut, side in zip(cut, ("top", "bottom", "left", "right"), strict=True):
            if is_cut:
                expected |= padding & beyond[side]
        np.testing.assert_array_equal(placed.on_cut, expected)
    assert (
        place_vertices_in_frame(
            code, order, image.reshape(-1), None, 0.5, True, 8, 8, cut_sides=(False,) * 4
        ).on_cut
        is None
    )


@pytest.mark.parametrize("row0, col0", [(0, 0), (3, 5), (7, 2)])
def test_a_tile_in_the_image_frame_has_the_whole_image_bits(row0, col0):
    """Vertices strictly inside a tile are the whole image's vertices, bit for bit."""
    full = random_image(11, (20, 24))
    full[np.isnan(full)] = 0.2
    height, width = 9, 10
    tile_values = np.ascontiguousarray(full[row0 : row0 + height, col0 : col0 + width])
    code, order, _ = rings_of(tile_values)
    placed = place_vertices_in_frame(
        code,
        order,
        tile_values.reshape(-1),
        None,
        0.5,
        True,
        width,
        height,
        origin=(row0, col0),
        image_shape=full.shape,
    )
    whole = set(map(tuple, marching_squares(full, 0.5).vertices))
    inner = ~placed.on_padding
    assert inner.any()
    assert set(map(tuple, placed.vertices[inner])) <= whole
