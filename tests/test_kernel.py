"""The kernel's parts on their own (marching_squares._kernel).

The kernel as a whole is held equal to the readable reference in
test_kernel_matches_reference.py; here each part meets an independent
oracle: slow loops, brute force, or the definition it documents.
"""

from __future__ import annotations

import numpy as np
import pytest
from geometry import slow_cases
from hypothesis import given, settings
from hypothesis import strategies as st

from marching_squares import marching_squares
from marching_squares._kernel import STEPS, border, cells, cleanup, edge_codes, gluing, pixels
from marching_squares.case_table import SADDLE_CASES, case_edges
from marching_squares.pipeline import traced_marching_squares

STEP = settings(max_examples=100, deadline=None)


# -- edge codes ---------------------------------------------------------------


def test_edge_code_round_trip_and_table_layout():
    cell = np.array([0, 7, 123456789], dtype=np.int64)
    entry = np.array([0, 33, edge_codes.ENTRY_MASK], dtype=np.int64)
    code = cell << edge_codes.ENTRY_BITS | entry
    np.testing.assert_array_equal(edge_codes.cell_of(code), cell)
    np.testing.assert_array_equal(edge_codes.entry_of(code), entry)
    tables = edge_codes.EDGE_TABLES
    for case in range(16):
        for joined in (0, 1):
            edges = case_edges(case, bool(joined))
            for slot in (0, 1):
                k = edge_codes.entry_index(case, joined, slot)
                expected = edges[slot] if slot < len(edges) else (-1, -1)
                assert (tables["from_side"][k], tables["to_side"][k]) == expected


def test_every_ring_has_a_seed_edge():
    # Rings of random masks: each one contains a seed edge, so the seeded
    # traversal can start every ring (glue_cycles raises otherwise).
    rng = np.random.default_rng(3)
    for _ in range(50):
        image = rng.random((9, 11))
        for rule in ("mean", "separate", "join", "asymptotic"):
            assert len(marching_squares(image, 0.5, saddle=rule)) >= 0
    assert set(edge_codes.SEED_CASES) == {2, 13}


# -- cells ----------------------------------------------------------------------


def test_padded_inside_is_the_mask_with_a_border_of_outside():
    image = np.array([[0.0, 2.0, np.nan], [1.5, 1.0, 3.0]])
    padded = cells.padded_inside(image, 1.0)
    assert padded.shape == (4, 5) and padded.dtype == np.uint8
    assert padded[[0, -1]].sum() == padded[:, [0, -1]].sum() == 0
    np.testing.assert_array_equal(padded[1:-1, 1:-1], (image > 1.0).astype(np.uint8))


@STEP
@given(st.integers(2, 9), st.integers(2, 9), st.integers(0, 2**32 - 1))
def test_crossed_cells_and_their_cases_match_a_slow_loop(height, width, seed):
    inside = np.random.default_rng(seed).random((height, width)) < 0.5
    padded = np.pad(inside, 1).astype(np.uint8)
    expected = slow_cases(padded, 0.5)  # cases of every padded cell
    crossed = [
        (r, c) for r in range(height + 1) for c in range(width + 1) if expected[r, c] not in (0, 15)
    ]
    got = cells.crossed_cells(padded)
    assert got.tolist() == [r * (width + 2) + c for r, c in crossed]
    np.testing.assert_array_equal(cells.crossed_cases(padded, got), [expected[p] for p in crossed])
    np.testing.assert_array_equal(cells.cases_at(padded, got), [expected[p] for p in crossed])
    np.testing.assert_array_equal(cells.PackedCases(np.pad(inside, 1))(), slow_cases(inside, 0.5))


def test_packed_cases_of_a_thin_image_are_empty():
    assert cells.PackedCases(np.pad(np.ones((1, 5), bool), 1))().shape == (0, 4)


def test_saddle_joins_reads_the_corners_in_order():
    # One saddle cell (case 10: A and C inside) in a 2 x 2 image, padded.
    image = np.array([[0.0, 3.0], [2.0, 0.0]])  # D C / A B
    padded = cells.padded_inside(image, 1.5)
    crossed = cells.crossed_cells(padded)
    cases = cells.crossed_cases(padded, crossed)
    assert 10 in cases.tolist()
    # mean 1.25 < 1.5; asymptotic: (2 - 1.5)(3 - 1.5) < (0 - 1.5)(0 - 1.5)
    for rule, joined in (("join", 1), ("separate", 0), ("mean", 0), ("asymptotic", 0)):
        from marching_squares._options import SaddleRule

        at, got = cells.saddle_joins(
            cases, crossed, image.reshape(-1), None, 1.5, SaddleRule(rule), 4
        )
        assert cases[at].tolist() == [10] and got.tolist() == [joined]
    assert set(SADDLE_CASES) == {5, 10}


# -- gluing and border ------------------------------------------------------------


@STEP
@given(st.integers(1, 60), st.integers(0, 2**32 - 1))
def test_glue_cycles_finds_the_cycles_of_a_random_permutation(n, seed):
    rng = np.random.default_rng(seed)
    successor = rng.permutation(n).astype(np.int32)
    order, offsets = gluing.glue_cycles(successor)
    rings = [order[a:b].tolist() for a, b in zip(offsets[:-1], offsets[1:], strict=True)]
    seen, expected = set(), []
    for start in range(n):  # slow oracle: walk each cycle from its smallest vertex
        if start not in seen:
            ring, v = [], start
            while v not in seen:
                seen.add(v)
                ring.append(v)
                v = int(successor[v])
            expected.append(ring)
    assert rings == expected


def test_glue_cycles_needs_a_start_on_every_cycle():
    with pytest.raises(RuntimeError, match="no start candidate"):
        gluing.glue_cycles(np.array([1, 0, 3, 2], dtype=np.int32), np.array([0]))


def slow_split(lengths, on_border):
    """Maximal cyclic runs of kept vertices; whole rings without border vertices."""
    chains, start = [], 0
    for length in lengths:
        ring = list(range(start, start + length))
        start += length
        flags = [bool(on_border[i]) for i in ring]
        if not any(flags):
            chains.append((tuple(ring), True))
            continue
        first = flags.index(True)
        run = []
        for v in ring[first + 1 :] + ring[: first + 1]:
            if on_border[v]:
                if run:
                    chains.append((tuple(run), False))
                run = []
            else:
                run.append(v)
        if run:
            chains.append((tuple(run), False))
    return chains


@STEP
@given(st.lists(st.integers(1, 8), max_size=6), st.integers(0, 2**32 - 1), st.floats(0, 1))
def test_split_at_border_matches_a_slow_loop(lengths, seed, border_fraction):
    rng = np.random.default_rng(seed)
    offsets = np.concatenate([[0], np.cumsum(lengths)]).astype(np.int64)
    on_border = rng.random(int(offsets[-1])) < border_fraction
    index, new_offsets, closed = border.split_at_border(offsets, on_border)
    assert new_offsets[0] == 0 and new_offsets[-1] == index.size
    got = [
        (tuple(index[a:b].tolist()), bool(c))
        for a, b, c in zip(new_offsets[:-1], new_offsets[1:], closed, strict=True)
    ]
    assert sorted(got) == sorted(slow_split(lengths, on_border))


# -- clean-up and vertex pixels -----------------------------------------------------


@STEP
@given(st.integers(1, 40), st.integers(0, 2**32 - 1))
def test_kept_positions_follow_the_compacted_array(n, seed):
    rng = np.random.default_rng(seed)
    keep = rng.random(n) < 0.6
    padded = np.concatenate([[False], keep, [False]])
    starts = np.flatnonzero(padded[1:] & ~padded[:-1])
    stops = np.flatnonzero(~padded[1:] & padded[:-1])
    positions = np.flatnonzero(rng.random(n) < 0.5)
    survives, new = cleanup.kept_positions(positions, (starts, stops))
    np.testing.assert_array_equal(survives, keep[positions])
    new_index = np.cumsum(keep) - 1
    np.testing.assert_array_equal(new, new_index[positions[keep[positions]]])


def test_vertex_pixels_name_the_grid_edge_of_every_vertex():
    rng = np.random.default_rng(5)
    image = rng.random((30, 40))
    image[rng.random(image.shape) < 0.1] = 0.5  # vertices on pixel centres
    image[rng.random(image.shape) < 0.05] = np.nan  # and next to missing pixels
    for pad in (True, False):
        c = marching_squares(image, 0.5, pad=pad)
        first, second = c.vertex_pixels.T
        p0 = np.column_stack([first % 40, first // 40])
        p1 = np.column_stack([second % 40, second // 40])
        # Every vertex lies on the segment between its two pixels ...
        t = np.where(p1 != p0, (c.vertices - p0) / np.where(p1 != p0, p1 - p0, 1), 0.0)
        on_segment = (t >= 0) & (t <= 1) & (np.abs(p1 - p0).sum(axis=1) <= 1)[:, None]
        assert on_segment.all()
        np.testing.assert_array_equal(p0 + t * (p1 - p0), c.vertices)
        # ... and they straddle iso, or name a missing pixel, or the border.
        values = image.reshape(-1)
        same = first == second
        low, high = values[first], values[second]
        straddle = (low > 0.5) != (high > 0.5)
        assert np.all(same | straddle | np.isnan(low) | np.isnan(high))


def test_vertex_pixels_docstring_layout():
    vertices = np.array([[2.5, 1.0], [3.0, 0.5]])
    got = pixels.VertexPixels(vertices, np.zeros(0, int), np.zeros((0, 2), int), 5)()
    assert got.tolist() == [[7, 8], [3, 8]]


def test_a_result_keeps_no_kernel_temporaries():
    image = np.random.default_rng(0).random((256, 256))
    c = marching_squares(image, 0.5)
    held = [c._vertex_pixels, c._cases]
    sizes = []
    for lazy in held:
        assert callable(lazy)
        for value in vars(lazy).values():
            if isinstance(value, np.ndarray) and not np.shares_memory(value, c.vertices):
                sizes.append(value.nbytes)
    # The packed mask (one bit per pixel), and a position and a pixel pair
    # for each vertex on a pixel centre (here: the border closure).
    on_centre = np.all(c.vertices == np.rint(c.vertices), axis=1).sum()
    assert 0 < on_centre < 3 * 256
    assert sum(sizes) <= (256 + 2) ** 2 // 8 + 1 + 24 * on_centre
    assert c.vertex_pixels.shape == c.vertices.shape and c.cases.shape == (255, 255)


# -- the composition ------------------------------------------------------------------


def test_traced_steps_are_reported_in_order():
    seen = []
    traced_marching_squares(
        np.random.default_rng(1).random((20, 20)), 0.5, pad=False, on_step=seen.append
    )
    assert tuple(seen) == STEPS
    seen.clear()
    traced_marching_squares(np.zeros((5, 5)), 0.5, on_step=seen.append)
    assert tuple(seen) == STEPS[:3]  # nothing crossed: back after "crossed cells"


def test_glue_cycles_of_nothing():
    order, offsets = gluing.glue_cycles(np.zeros(0, dtype=np.int32))
    assert order.size == 0 and offsets.tolist() == [0]
