"""The kernel's step pieces on their own, against slow loops.

The teaching functions (threshold, cells, case table use, vertex ids,
interpolation, gluing, padding, saddles) are tested in
``tests/test_reference_steps.py`` against :mod:`marching_squares.reference`.
What stays here are kernel parts: the padded threshold, the crossed cells and
their cases, and cutting rings open at the border.
"""

from __future__ import annotations

import numpy as np
from geometry import slow_cases
from hypothesis import given, settings
from hypothesis import strategies as st

from marching_squares import border, dual_grid
from marching_squares.threshold import threshold

STEP = settings(max_examples=150, deadline=None)

# ----------------------------------------------------------------------------
# threshold into a padded mask
# ----------------------------------------------------------------------------


def test_padded_inside_matches_threshold():
    image = np.array([[0.0, 2.0, np.nan], [1.5, 1.0, 3.0]])
    padded = border.padded_inside(image, 1.0)
    assert padded.shape == (4, 5) and padded.dtype == np.uint8
    assert padded[[0, -1]].sum() == padded[:, [0, -1]].sum() == 0
    np.testing.assert_array_equal(padded[1:-1, 1:-1], threshold(image, 1.0).astype(np.uint8))
    outside = border.pad_outside(threshold(image, 1.0))
    np.testing.assert_array_equal(outside, 1 - padded)


# ----------------------------------------------------------------------------
# dual grid
# ----------------------------------------------------------------------------


@STEP
@given(st.integers(1, 8), st.integers(1, 8), st.integers(0, 2**32 - 1))
def test_cell_cases_match_a_slow_loop(height, width, seed):
    rng = np.random.default_rng(seed)
    image = rng.integers(0, 3, (height, width)).astype(float)
    inside = image > 1.0
    cases = dual_grid.cell_cases(inside)
    assert cases.dtype == np.uint8
    assert cases.shape == (max(height - 1, 0), max(width - 1, 0))
    np.testing.assert_array_equal(cases, slow_cases(image, 1.0))
    if height >= 2 and width >= 2:
        np.testing.assert_array_equal(
            dual_grid.cases_from_outside((~inside).astype(np.uint8)), cases
        )
        # The crossed cells are those with a case other than 0 and 15.
        as_uint8 = inside.astype(np.uint8)
        crossed = dual_grid.crossed_cells(as_uint8)
        r, c = np.nonzero((cases != 0) & (cases != 15))
        np.testing.assert_array_equal(crossed, r * width + c)
        np.testing.assert_array_equal(dual_grid.cases_at(as_uint8, crossed), cases[r, c])


# ----------------------------------------------------------------------------
# border
# ----------------------------------------------------------------------------


def slow_split(lengths, on_border):
    """Maximal cyclic runs of kept vertices; whole rings without border vertices."""
    chains, start = [], 0
    for length in lengths:
        ring = list(range(start, start + length))
        flags = [bool(on_border[i]) for i in ring]
        start += length
        if not any(flags):
            chains.append((tuple(ring), True))
            continue
        first = flags.index(True)
        rotated = ring[first + 1 :] + ring[: first + 1]
        run = []
        for v in rotated:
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
    assert closed.shape == (new_offsets.size - 1,)
    got = [
        (tuple(index[a:b].tolist()), bool(c))
        for a, b, c in zip(new_offsets[:-1], new_offsets[1:], closed, strict=True)
    ]
    assert sorted(got) == sorted(slow_split(lengths, on_border))


def test_split_at_border_docstring_example():
    index, offsets, closed = border.split_at_border(
        np.array([0, 6]), np.array([False, True, True, False, False, False])
    )
    assert index.tolist() == [3, 4, 5, 0] and offsets.tolist() == [0, 4]
    assert closed.tolist() == [False]
